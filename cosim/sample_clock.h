#pragma once
/// @file
/// When a sensor samples: at times n / rate, on the first sensor tick at or after them.

#include <cstdint>

namespace aerocosim {

class SampleClock {
 public:
  explicit SampleClock(double rate_hz) : period_s_(1.0 / rate_hz) {}
  bool due(double t) const { return t + 1e-12 >= next_ * period_s_; }
  void taken(double t) {
    while (due(t)) ++next_;
  }

 private:
  double period_s_;
  int64_t next_ = 0;
};

}  // namespace aerocosim
