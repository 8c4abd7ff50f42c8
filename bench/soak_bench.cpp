// The navigation loop's long soak (covnav::scenarios::runSoak): prints what it measured and exits
// 1 when an exception escaped, a command was over the robot's limits, a fault went unnamed or the
// peak RSS of the last quarter is more than 5 % above the first quarter's.
#include <cstdio>
#include <string>

#include "covnav/core/error.h"
#include "covnav/core/number_text.h"
#include "covnav/scenarios/soak.h"

int main(int argc, char** argv) {
  covnav::scenarios::SoakOptions o;
  for (int i = 1; i < argc; i += 2) {
    const std::string k = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "bench_soak: %s needs a value\n", k.c_str());
      return 2;
    }
    const std::string v = argv[i + 1];
    std::string problem;
    if (k == "--cycles" || k == "--seed") {
      std::int64_t n = 0;
      problem = covnav::core::parseInteger(v, 1, 10000000, &n);
      (k == "--cycles" ? o.cycles : o.seed) = static_cast<std::size_t>(n);
    } else if (k == "--fault-rate") {
      problem = covnav::core::parseFiniteNumber(v, &o.fault_rate);
    } else {
      std::fprintf(stderr,
                   "bench_soak: unknown option %s (known: --cycles, --seed, --fault-rate)\n",
                   k.c_str());
      return 2;
    }
    if (!problem.empty()) {
      std::fprintf(stderr, "bench_soak: %s: %s\n", k.c_str(), problem.c_str());
      return 2;
    }
  }
  try {
    const covnav::scenarios::SoakReport r = covnav::scenarios::runSoak(o);
    std::printf("%s", r.text().c_str());
    bool unnamed = false;
    for (const auto n : r.unnamed) unnamed |= n > 0;
    const bool flat = r.rss_last_quarter_kib <= 1.05 * r.rss_first_quarter_kib;
    return r.exceptions == 0 && r.commands_over_limits == 0 && !unnamed && flat ? 0 : 1;
  } catch (const covnav::Error& e) {
    std::fprintf(stderr, "bench_soak: %s\n", e.what());
    return 2;
  }
}
