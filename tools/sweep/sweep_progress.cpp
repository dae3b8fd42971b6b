#include "tools/sweep/sweep_progress.h"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace aerocosim {

SweepProgress::SweepProgress(std::size_t total, bool enabled)
    : total_(total), enabled_(enabled && isatty(STDERR_FILENO)), start_(std::chrono::steady_clock::now()) {
  draw();
}

void SweepProgress::runEnded(bool failed) {
  ++done_;
  failed_ += failed;
  draw();
}

void SweepProgress::redraw() {
  if (std::chrono::steady_clock::now() - drawn_ > std::chrono::milliseconds(500)) draw();
}

void SweepProgress::finish() {
  if (enabled_) std::fprintf(stderr, "\n");
}

void SweepProgress::draw() {
  if (!enabled_) return;
  drawn_ = std::chrono::steady_clock::now();
  constexpr int kWidth = 30;
  const int filled = total_ == 0 ? kWidth : static_cast<int>(kWidth * done_ / total_);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string bar(filled, '#');
  bar.resize(kWidth, '.');
  std::string left = "";
  if (done_ > 0 && done_ < total_)
    left = ", ~" + std::to_string(static_cast<long>(elapsed / done_ * (total_ - done_) + 0.5)) + " s left";
  std::fprintf(stderr, "\r  sweep [%s] %zu / %zu points done%s, %.0f s%s   ", bar.c_str(), done_, total_,
               failed_ > 0 ? (", " + std::to_string(failed_) + " failed").c_str() : "", elapsed, left.c_str());
  std::fflush(stderr);
}

}  // namespace aerocosim
