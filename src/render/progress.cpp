#include "render/progress.h"

#include <unistd.h>

#include <cstdio>

namespace igacast {

ProgressBar::ProgressBar(std::string label, bool enabled)
    : label_(std::move(label)),
      enabled_(enabled),
      tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      lastDraw_(start_) {}

ProgressBar::~ProgressBar() {
  finish();
}

void ProgressBar::update(double fraction, const std::string& what) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  if (!what.empty()) label_ = what;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < 0.5) return;
  if (fraction < 0) fraction = 0;
  if (fraction > 1) fraction = 1;
  const double eta = fraction > 1e-3 ? elapsed * (1.0 - fraction) / fraction : -1.0;
  if (tty_) {
    if (std::chrono::duration<double>(now - lastDraw_).count() < 0.1 && shown_) return;
    lastDraw_ = now;
    const int width = 30;
    const int filled = static_cast<int>(fraction * width);
    char bar[width + 1];
    for (int i = 0; i < width; ++i) bar[i] = i < filled ? '#' : '.';
    bar[width] = 0;
    if (eta >= 0)
      std::fprintf(stderr, "\r%-24.24s [%s] %3d%%  ETA %5.1fs ", label_.c_str(), bar,
                   static_cast<int>(fraction * 100), eta);
    else
      std::fprintf(stderr, "\r%-24.24s [%s] %3d%%  ETA   ?   ", label_.c_str(), bar,
                   static_cast<int>(fraction * 100));
    shown_ = true;
  } else {
    const int decile = static_cast<int>(fraction * 10);
    if (decile == lastDecile_) return;
    lastDecile_ = decile;
    std::fprintf(stderr, "%s: %d%% (%.1fs, ETA %.1fs)\n", label_.c_str(), decile * 10, elapsed,
                 eta < 0 ? 0.0 : eta);
    shown_ = true;
  }
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (!shown_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (tty_)
    std::fprintf(stderr, "\r%-24.24s done in %.2fs%40s\n", label_.c_str(), elapsed, "");
  else
    std::fprintf(stderr, "%s: done in %.2fs\n", label_.c_str(), elapsed);
  std::fflush(stderr);
}

}  // namespace igacast
