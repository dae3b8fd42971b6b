#pragma once
/// @file
/// The progress bar of a sweep on a terminal: runs done of all, how many failed, elapsed and
/// estimated time left, redrawn on one line of stderr.

#include <chrono>
#include <cstddef>

namespace aerocosim {

class SweepProgress {
 public:
  /// Draws nothing unless `enabled` and stderr is a terminal.
  SweepProgress(std::size_t total, bool enabled);
  /// A run ended (failed: it did not complete).
  void runEnded(bool failed);
  /// Draws again if half a second has passed since the last time (the clock and the estimate).
  void redraw();
  /// Ends the line.
  void finish();

 private:
  void draw();
  std::size_t total_, done_ = 0, failed_ = 0;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, drawn_;
};

}  // namespace aerocosim
