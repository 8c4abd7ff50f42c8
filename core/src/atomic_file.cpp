#include "covnav/core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include "covnav/core/error.h"

namespace covnav::core {

namespace fs = std::filesystem;

void writeFileAtomicWith(const std::string& path,
                         const std::function<void(const std::string& tmp_path)>& write) {
  const fs::path target(path);
  std::error_code ec;
  if (fs::is_directory(target, ec)) throw Error(path + " is a folder; give a file name");
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  // A name of this process and call: two writers of one path never share a temporary file.
  static std::atomic<unsigned> calls{0};
  const std::string tmp =
      path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(calls.fetch_add(1));
  try {
    write(tmp);
  } catch (const Error&) {
    fs::remove(tmp, ec);
    throw;
  } catch (const std::exception& e) {
    fs::remove(tmp, ec);
    throw Error(path + ": write failed: " + e.what());
  }
  // Flush the data before the rename makes it current.
  const int fd = ::open(tmp.c_str(), O_RDONLY);
  if (fd < 0) throw Error(path + ": the temporary file " + tmp + " was not written");
  ::fsync(fd);
  ::close(fd);
  fs::rename(tmp, target, ec);
  if (ec) {
    const std::string why = ec.message();  // before the clean-up overwrites the error code
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw Error(path + ": cannot rename the temporary file into place: " + why);
  }
}

namespace {

/// The nearest existing ancestor of `p` (or "." for a relative path with none) must be a folder
/// we may write in.
std::string ancestorProblem(const fs::path& p) {
  std::error_code ec;
  fs::path a = p.has_parent_path() ? p.parent_path() : fs::path(".");
  while (!a.empty() && !fs::exists(a, ec)) a = a.has_parent_path() ? a.parent_path() : fs::path();
  if (a.empty()) a = ".";
  if (!fs::is_directory(a, ec)) return a.string() + " is not a folder";
  if (::access(a.c_str(), W_OK | X_OK) != 0) return "the folder " + a.string() + " is not writable";
  return {};
}

}  // namespace

std::string outputFileProblem(const std::string& path) {
  if (path.empty()) return "empty path";
  std::error_code ec;
  const fs::path p(path);
  if (fs::is_directory(p, ec)) return path + " is a folder; give a file name";
  if (fs::exists(p, ec) && ::access(p.c_str(), W_OK) != 0) return path + " is not writable";
  if (const auto problem = ancestorProblem(p); !problem.empty()) return path + ": " + problem;
  return {};
}

std::string outputFolderProblem(const std::string& path) {
  if (path.empty()) return "empty path";
  std::error_code ec;
  const fs::path p(path);
  if (fs::exists(p, ec)) {
    if (!fs::is_directory(p, ec)) return path + " exists and is not a folder";
    if (::access(p.c_str(), W_OK | X_OK) != 0) return "the folder " + path + " is not writable";
    return {};
  }
  if (const auto problem = ancestorProblem(p); !problem.empty()) return path + ": " + problem;
  return {};
}

void writeFileAtomic(const std::string& path, const std::string& text) {
  writeFileAtomicWith(path, [&](const std::string& tmp) {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw Error(path + ": cannot create " + tmp);
    f << text;
    f.flush();
    if (!f) throw Error(path + ": write failed (disk full?)");
  });
}

}  // namespace covnav::core
