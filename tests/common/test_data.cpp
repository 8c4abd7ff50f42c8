#include "common/test_data.h"

#include <unistd.h>
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <tuple>

#include "covnav/core/error.h"
#include "covnav/prediction/splits.h"

namespace covnav::test {

std::string sharedDataRoot() { return prediction::findDataRoot(); }

bool runningInCi() {
  const char* ci = std::getenv("CI");
  return ci && (std::strcmp(ci, "true") == 0 || std::strcmp(ci, "1") == 0);
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string modelsWithFallbacks(const std::string& models_dir, const std::string& fallback_dir) {
  namespace fs = std::filesystem;
  struct Folder {
    fs::path path;
    ~Folder() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static const Folder folder{[&] {
    const fs::path out =
        fs::temp_directory_path() / ("covnav_test_models_" + std::to_string(::getpid()));
    fs::remove_all(out);
    fs::create_directories(out);
    for (const auto& src : {fs::path(models_dir), fs::path(fallback_dir)}) {
      for (const auto& e : fs::directory_iterator(src)) {
        if (!e.is_regular_file() || fs::exists(out / e.path().filename())) continue;
        fs::create_symlink(fs::absolute(e.path()), out / e.path().filename());
      }
    }
    return out;
  }()};
  return folder.path.string();
}

std::string walkersToText(const std::vector<Walker>& walkers) {
  std::vector<std::tuple<std::int64_t, int, double, double>> rows;
  for (const auto& w : walkers) {
    for (int k = 0; k < w.frames; ++k) {
      const Eigen::Vector2d p = w.p0 + w.v * (0.4 * k);
      rows.emplace_back(w.first + 10 * k, w.id, p.x(), p.y());
    }
  }
  std::sort(rows.begin(), rows.end());
  std::ostringstream os;
  os.precision(10);
  for (const auto& [f, id, x, y] : rows) {
    os << static_cast<double>(f) << ".0\t" << id << ".0\t" << x << "\t" << y << "\n";
  }
  return os.str();
}

}  // namespace covnav::test
