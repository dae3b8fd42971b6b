#pragma once
// Shared helpers of the omni MAV tests: random states and a plain RK4 on the model's state.
#include <random>

#include <Eigen/Dense>

#include "models/omni_mav/model.h"

namespace aerocosim::omni_mav::testing {

constexpr Design kDesigns[] = {Design::PJD1, Design::PJD2};

inline Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> N(0.0, 1.0);
  Eigen::Vector4d q(N(rng), N(rng), N(rng), N(rng));
  return rotationFromQuaternion<double>(q);
}

inline State randomState(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  State s;
  s.p = Eigen::Vector3d(3.0 * U(rng), 3.0 * U(rng), 3.0 * U(rng));
  s.R = randomRotation(rng);
  s.v = Eigen::Vector3d(U(rng), U(rng), U(rng));
  s.w = Eigen::Vector3d(2.0 * U(rng), 2.0 * U(rng), 2.0 * U(rng));
  for (int i = 0; i < 6; ++i) {
    s.qt(i) = 1.2 * U(rng);
    s.qtd(i) = 2.0 * U(rng);
  }
  s.q5 = Eigen::Vector2d(U(rng), U(rng));
  return s;
}

inline Input randomInput(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Input u;
  for (int i = 0; i < 4; ++i) u.f(i) = 7.0 + 3.0 * U(rng);
  u.uv = Eigen::Vector2d(U(rng), U(rng));
  return u;
}

inline State addScaled(const State& s, const StateDot<double>& d, double h) {
  State r = s;
  r.p += h * d.p_d;
  r.R += h * d.R_d;
  r.v += h * d.v_d;
  r.w += h * d.w_d;
  r.qt += h * d.qt_d;
  r.qtd += h * d.qtd_d;
  r.q5 += h * d.q5_d;
  return r;
}

/// One classical RK4 step of size h (negative h integrates backwards); R is re-orthonormalized.
inline State rk4Step(const Params& P, const State& s, const Input& u, double h) {
  const auto k1 = stateDerivative(P, s, u);
  const auto k2 = stateDerivative(P, addScaled(s, k1, 0.5 * h), u);
  const auto k3 = stateDerivative(P, addScaled(s, k2, 0.5 * h), u);
  const auto k4 = stateDerivative(P, addScaled(s, k3, h), u);
  State r = s;
  r.p += h / 6.0 * (k1.p_d + 2.0 * k2.p_d + 2.0 * k3.p_d + k4.p_d);
  r.R += h / 6.0 * (k1.R_d + 2.0 * k2.R_d + 2.0 * k3.R_d + k4.R_d);
  r.v += h / 6.0 * (k1.v_d + 2.0 * k2.v_d + 2.0 * k3.v_d + k4.v_d);
  r.w += h / 6.0 * (k1.w_d + 2.0 * k2.w_d + 2.0 * k3.w_d + k4.w_d);
  r.qt += h / 6.0 * (k1.qt_d + 2.0 * k2.qt_d + 2.0 * k3.qt_d + k4.qt_d);
  r.qtd += h / 6.0 * (k1.qtd_d + 2.0 * k2.qtd_d + 2.0 * k3.qtd_d + k4.qtd_d);
  r.q5 += h / 6.0 * (k1.q5_d + 2.0 * k2.q5_d + 2.0 * k3.q5_d + k4.q5_d);
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(r.R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  r.R = svd.matrixU() * svd.matrixV().transpose();
  return r;
}

}  // namespace aerocosim::omni_mav::testing
