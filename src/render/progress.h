// Progress on stderr for long work: a bar with ETA on a terminal, a line every 10%
// otherwise; silent when disabled (--quiet) and for work that ends within half a second.
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace igacast {

class ProgressBar {
 public:
  ProgressBar(std::string label, bool enabled);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // Thread-safe; fraction in [0, 1]. `what` replaces the label when not empty.
  void update(double fraction, const std::string& what = {});
  void finish();

 private:
  std::string label_;
  bool enabled_;
  bool tty_;
  bool shown_ = false;
  bool finished_ = false;
  int lastDecile_ = -1;
  std::chrono::steady_clock::time_point start_, lastDraw_;
  std::mutex mutex_;
};

}  // namespace igacast
