#include "covnav/core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "covnav/core/error.h"

namespace covnav::core {

namespace fs = std::filesystem;

void writeFileAtomicWith(const std::string& path,
                         const std::function<void(const std::string& tmp_path)>& write) {
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  const std::string tmp = path + ".tmp";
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
    fs::remove(tmp, ec);
    throw Error(path + ": cannot rename the temporary file into place: " + ec.message());
  }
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
