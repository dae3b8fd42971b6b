#include "controller/composite_trajectory.h"

#include <cmath>
#include <stdexcept>

namespace aerocosim {

int flatOutputIndex(const std::string& name) {
  if (name == "x_m") return 0;
  if (name == "z_m") return 1;
  if (name == "theta12") return 2;
  throw std::invalid_argument("unknown flat output '" + name + "' (use x_m, z_m or theta12)");
}

Jet<4> smoothStep(const Jet<4>& tau) {
  if (tau.value() <= 0.0) return Jet<4>(0.0);
  if (tau.value() >= 1.0) return Jet<4>(1.0);
  const Jet<4> t2 = tau * tau, t5 = t2 * t2 * tau;
  return t5 * (126.0 - 420.0 * tau + 540.0 * t2 - 315.0 * t2 * tau + 70.0 * t2 * t2);
}

CompositeTrajectory::CompositeTrajectory(const TrajectoryConfig& c) : start_(c.start) {
  for (const auto& m : c.moves) moves_.push_back({flatOutputIndex(m.output), m.t0_s, m.t1_s, m.delta});
  for (const auto& s : c.sines)
    sines_.push_back({flatOutputIndex(s.output), s.t0_s, s.t1_s, s.amplitude, 2.0 * M_PI * s.frequency_hz, s.fade_s});
}

std::array<Jet<4>, 3> CompositeTrajectory::jets(double t) const {
  const Jet<4> time = Jet<4>::variable(t, 1.0);
  std::array<Jet<4>, 3> y{Jet<4>(start_[0]), Jet<4>(start_[1]), Jet<4>(start_[2])};
  for (const auto& m : moves_) y[m.output] += m.delta * smoothStep((time - m.t0) / (m.t1 - m.t0));
  for (const auto& s : sines_) {
    if (t <= s.t0 || t >= s.t1) continue;
    const Jet<4> window = smoothStep((time - s.t0) / s.fade) * smoothStep((s.t1 - time) / s.fade);
    y[s.output] += s.amplitude * window * sin(s.omega * (time - s.t0));
  }
  return y;
}

FlatOutputReference CompositeTrajectory::at(double t) const {
  const auto y = jets(t);
  FlatOutputReference r;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i < 3; ++i) r.d[j][i] = y[i].derivative(j);
  return r;
}

}  // namespace aerocosim
