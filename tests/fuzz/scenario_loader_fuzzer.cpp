// libFuzzer target: the scenario format v1 (scenarios::parseScenario) on arbitrary text. yaml-cpp
// is not instrumented; covnav's checks (sizes, types, ranges, depth) stand before it. Refusals
// are covnav::Error; an accepted scenario written back by scenarioToYaml() reads back to the
// same map, episodes and delta.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "covnav/core/error.h"
#include "covnav/scenarios/scenario.h"

namespace {

void require(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace covnav::scenarios;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Scenario s;
  try {
    // Relative paths (an occupancy grid) resolve against a folder that does not exist: the fuzzer
    // reads no file of the machine.
    s = parseScenario(text, "fuzz.yaml", "/nonexistent-covnav-fuzz", {"cv", "covnet", "sfm_goal"});
  } catch (const covnav::Error&) {
    return 0;  // refused: the expected outcome for most inputs
  }
  require(!s.episodes.empty());
  require(s.planner.delta > 0.0 && s.planner.delta < 1.0);
  // What was accepted is written back and read back to the same values.
  Scenario back;
  try {
    back = parseScenario(scenarioToYaml(s), "fuzz-back.yaml", "/nonexistent-covnav-fuzz");
  } catch (const covnav::Error&) {
    std::abort();  // scenarioToYaml wrote a file its own reader refuses
  }
  require(back.episodes.size() == s.episodes.size());
  require(back.obstacles.size() == s.obstacles.size());
  require(back.lo_m == s.lo_m && back.hi_m == s.hi_m);
  require(back.planner.delta == s.planner.delta);
  for (std::size_t i = 0; i < s.episodes.size(); ++i) {
    require(back.episodes[i].start_m == s.episodes[i].start_m);
    require(back.episodes[i].goal_m == s.episodes[i].goal_m);
  }
  return 0;
}
