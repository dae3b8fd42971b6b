#pragma once
/// @file
/// A flat-output reference as the controller publishes it (reference_t: y and its first four
/// derivatives at the tick it is stamped with), evaluated at a later time by its Taylor
/// polynomial. The controller samples at its own rate (500 Hz) and the plant-tick tables of
/// export and report have a row per plant tick (1 kHz): holding the last sample would give every
/// other row the reference of the tick before, and the error columns the sawtooth of that hold
/// (the reference's speed times a plant step). At the controller's own ticks the value is the
/// sample itself, bit for bit.

#include <cstdint>

#include "aerocosim/reference_t.hpp"

namespace aerocosim {

class ReferenceSample {
 public:
  void set(const reference_t& r) {
    const double* rows[5] = {r.y, r.y_d1, r.y_d2, r.y_d3, r.y_d4};
    for (int n = 0; n < 5; ++n)
      for (int i = 0; i < 3; ++i) d_[n][i] = rows[n][i];
    stamp_ns_ = r.header.sim_time_ns;
    stamp_tick_ = r.header.tick;
    center_of_mass_ = r.center_of_mass != 0;
    valid_ = true;
  }
  bool valid() const { return valid_; }
  bool centerOfMass() const { return center_of_mass_; }
  /// Entry i (0..2) at sim time t_ns (at or after the stamp).
  double at(int i, int64_t t_ns) const { return taylor(0, i, t_ns); }
  /// Its first derivative there.
  double rateAt(int i, int64_t t_ns) const { return taylor(1, i, t_ns); }
  /// Its derivative of `order` (0..4) h seconds after the stamp (a split controller's law
  /// carries the heard reference to the middle of its hold interval this way).
  double derivativeAfter(int order, int i, double h) const { return h == 0.0 ? d_[order][i] : series(order, i, h); }
  int64_t stampNs() const { return stamp_ns_; }
  int64_t stampTick() const { return stamp_tick_; }

 private:
  double taylor(int from, int i, int64_t t_ns) const {
    if (t_ns == stamp_ns_) return d_[from][i];
    return series(from, i, static_cast<double>(t_ns - stamp_ns_) * 1e-9);
  }
  /// sum over n >= from of d_n h^(n - from) / (n - from)!, by Horner's rule.
  double series(int from, int i, double h) const {
    double sum = d_[4][i];
    for (int n = 3; n >= from; --n) sum = d_[n][i] + sum * h / static_cast<double>(n + 1 - from);
    return sum;
  }

  double d_[5][3] = {};
  int64_t stamp_ns_ = 0, stamp_tick_ = -1;
  bool center_of_mass_ = false, valid_ = false;
};

}  // namespace aerocosim
