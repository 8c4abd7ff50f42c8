#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "covnav/core/atomic_file.h"
#include "covnav/core/error.h"

namespace fs = std::filesystem;

namespace {
std::string readAll(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}
}  // namespace

TEST(AtomicFile, WritesAndReplaces) {
  const auto dir = fs::temp_directory_path() / ("covnav_atomic_" + std::to_string(getpid()));
  const std::string p = (dir / "sub" / "a.txt").string();
  covnav::core::writeFileAtomic(p, "first");
  EXPECT_EQ(readAll(p), "first");
  covnav::core::writeFileAtomic(p, "second");
  EXPECT_EQ(readAll(p), "second");
  for (const auto& e : fs::directory_iterator(dir / "sub"))
    EXPECT_EQ(e.path().filename().string(), "a.txt") << "a temporary file was left behind";
  // A failing writer leaves the previous file untouched.
  EXPECT_THROW(covnav::core::writeFileAtomicWith(
                   p, [](const std::string&) { throw covnav::Error("disk full"); }),
               covnav::Error);
  EXPECT_EQ(readAll(p), "second");
  fs::remove_all(dir);
}

TEST(AtomicFile, KillMidWriteLeavesACompleteFile) {
  // A child rewrites a 4 MB file again and again, each version filled with one letter; the
  // parent kills it at random moments. The file must always hold one complete version.
  const auto dir = fs::temp_directory_path() / ("covnav_kill_" + std::to_string(getpid()));
  const std::string p = (dir / "model.bin").string();
  constexpr std::size_t kSize = 4 << 20;
  covnav::core::writeFileAtomic(p, std::string(kSize, 'a'));
  std::mt19937 rng(5);
  for (int round = 0; round < 6; ++round) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      for (int v = 0;; ++v) {
        covnav::core::writeFileAtomicWith(p, [&](const std::string& tmp) {
          std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
          const std::string chunk(4096, static_cast<char>('b' + v % 20));
          for (std::size_t i = 0; i < kSize / chunk.size(); ++i) f << chunk;  // slow-ish write
        });
      }
    }
    usleep(20000 + rng() % 80000);
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    const std::string s = readAll(p);
    ASSERT_EQ(s.size(), kSize) << "round " << round;
    EXPECT_EQ(s.find_first_not_of(s[0]), std::string::npos) << "mixed versions, round " << round;
  }
  fs::remove_all(dir);
}

// Two processes replacing one file at once: each writes its own temporary file (named after
// its process), so neither fails on the other's rename, and the file is always one whole version.
TEST(AtomicFile, ConcurrentWritersOfOneFileDoNotCollide) {
  const auto dir = fs::temp_directory_path() / ("covnav_concurrent_" + std::to_string(getpid()));
  const std::string p = (dir / "results.json").string();
  covnav::core::writeFileAtomic(p, std::string(1000, 'a'));
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    try {
      for (int i = 0; i < 300; ++i) covnav::core::writeFileAtomic(p, std::string(1000, 'c'));
    } catch (...) {
      _exit(1);
    }
    _exit(0);
  }
  for (int i = 0; i < 300; ++i)
    EXPECT_NO_THROW(covnav::core::writeFileAtomic(p, std::string(1000, 'p')));
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the other writer failed";
  const std::string s = readAll(p);
  ASSERT_EQ(s.size(), 1000u);
  EXPECT_EQ(s.find_first_not_of(s[0]), std::string::npos);
  fs::remove_all(dir);
}

// A failed rename reports its own error, not "Success" (the clean-up used to overwrite the
// error code before the message was made).
TEST(AtomicFile, AFailedRenameSaysWhy) {
  const auto dir = fs::temp_directory_path() / ("covnav_rename_" + std::to_string(getpid()));
  const std::string p = (dir / "out").string();
  fs::create_directories(dir);
  try {
    covnav::core::writeFileAtomicWith(p, [&](const std::string& tmp) {
      std::ofstream(tmp) << "x";
      fs::create_directories(fs::path(p) / "inside");  // the target becomes a full folder
    });
    FAIL() << "renamed a file over a folder";
  } catch (const covnav::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot rename the temporary file into place"), std::string::npos) << what;
    EXPECT_EQ(what.find("Success"), std::string::npos) << what;
  }
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string(), "out") << "a temporary file was left behind";
  fs::remove_all(dir);
}
