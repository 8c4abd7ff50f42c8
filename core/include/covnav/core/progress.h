#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace covnav::core {

/// A progress bar on stderr: redrawn in place on a terminal, a line every 10 % otherwise (so CI
/// logs stay short). Shows done/total, rate, ETA and an optional status text. Not thread-safe.
class ProgressBar final {
 public:
  ProgressBar(std::string label, std::size_t total, bool enabled = true);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Sets the number of finished units (clamped to total) and redraws when due.
  void update(std::size_t done, const std::string& status = "");
  /// Finishes the bar (prints the final line once).
  void finish(const std::string& status = "");

 private:
  void draw(bool final_line);

  std::string label_;
  std::size_t total_;
  std::size_t done_ = 0;
  std::string status_;
  bool enabled_;
  bool tty_;
  bool finished_ = false;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace covnav::core
