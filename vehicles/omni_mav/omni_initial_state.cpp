#include "vehicles/omni_mav/omni_initial_state.h"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

#include "models/omni_mav/omni_mav_model.h"

namespace aerocosim {
namespace {

/// Base accelerations (p_dd, w_d) at the start state with thrusts and servo angles y = (f, q5).
Eigen::Matrix<double, 6, 1> baseAcceleration(const omni::OmniMavParams& P, omni::State s,
                                             const Eigen::Matrix<double, 6, 1>& y) {
  s.q5 = y.tail<2>();
  omni::Input u;
  u.f = y.head<4>();
  const omni::Accel a = omni::accelerations(P, s, u);
  Eigen::Matrix<double, 6, 1> r;
  r << a.p_dd, a.w_d;
  return r;
}

}  // namespace

OmniStart omniStart(const OmniInitialState& in, const omni::OmniMavParams& P) {
  omni::State s;
  s.p = in.p;
  s.R = rotationXyzDeg(in.rpy_deg);
  s.qt.setConstant(in.q_t_rad);
  s.qtd.setConstant(in.q_t_dot_radps);
  s.q5.setConstant(in.q5_rad);
  Eigen::Matrix<double, 6, 1> y;
  y << Eigen::Vector4d::Constant(in.thrust_scale * P.fbar()), s.q5;  // Sec. V: f(0) = 1.05 f_e (49)
  if (in.on_zero_dynamics) {
    // Newton on the six base accelerations in the six unknowns (f, q5), from a grid of servo
    // angles; of the balances found, the one with the smallest thrusts and propeller 5 within
    // 90 deg of the base's normal (other branches flip it over, with large internal forces).
    // A start-up computation, so a central-difference Jacobian serves (residual checked to 1e-10).
    bool found = false;
    Eigen::Matrix<double, 6, 1> best;
    for (double a = -1.2; a <= 1.2 + 1e-9; a += 0.4)
      for (double b = -1.2; b <= 1.2 + 1e-9; b += 0.4) {
        Eigen::Matrix<double, 6, 1> z;
        z << Eigen::Vector4d::Constant(P.fbar()), a, b;
        for (int iter = 0; iter < 40; ++iter) {
          const Eigen::Matrix<double, 6, 1> r = baseAcceleration(P, s, z);
          if (!(r.norm() > 1e-12)) break;
          Eigen::Matrix<double, 6, 6> J;
          for (int k = 0; k < 6; ++k) {
            Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Zero();
            d[k] = 1e-6;
            J.col(k) = (baseAcceleration(P, s, z + d) - baseAcceleration(P, s, z - d)) / 2e-6;
          }
          z -= J.fullPivLu().solve(r);
        }
        const bool balanced = baseAcceleration(P, s, z).norm() < 1e-10;
        const bool upright = std::fabs(z[4]) < M_PI / 2 && std::fabs(z[5]) < M_PI / 2;
        if (balanced && upright && (!found || z.head<4>().squaredNorm() < best.head<4>().squaredNorm())) {
          best = z;
          found = true;
        }
      }
    if (!found)
      throw std::runtime_error("vehicle.initial.on_zero_dynamics: no thrusts and servo angles hold the base at rest "
                               "at these joint angles; start nearer the vertical");
    y = best;
    s.q5 = y.tail<2>();
  }
  OmniStart st;
  Eigen::Map<Eigen::Vector3d>(st.x.data()) = s.p;
  Eigen::Map<Eigen::Vector4d>(st.x.data() + 3) = omni::quaternionFromRotation(s.R);
  Eigen::Map<Eigen::Matrix<double, 6, 1>>(st.x.data() + 13) = s.qt;
  Eigen::Map<Eigen::Matrix<double, 6, 1>>(st.x.data() + 19) = s.qtd;
  Eigen::Map<Eigen::Vector2d>(st.x.data() + 25) = s.q5;
  for (int i = 0; i < 4; ++i) st.u[i] = y[i];
  return st;
}

}  // namespace aerocosim
