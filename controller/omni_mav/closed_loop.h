#pragma once
/// @file
/// The omni MAV's closed loop (plant + the DFL/backstepping law of controller/omni_mav/dfl_controller.h)
/// linearized at a forced equilibrium: its modes, and the stationary spread of every state
/// under the actuator noise (27). Pure math (Eigen, the omni model and law).
///
/// Closed-loop state (36): base position error (3, world), attitude error (3, world rotation
/// vector, R = exp([theta]) R_e), v (3), w (3), q_t - q_te (6), q_t' (6), q5 - q5e (2),
/// z - f_e (4, the precompensator's thrusts), the integral of (108) (6). The plant and the law
/// share one parameter set (the law's model is exact), the set-point is the equilibrium pose,
/// the controller acts continuously (its 500 Hz hold and the prediction of the controller host
/// are left out: they matter for modes far above the ones here). The Jacobian is by central
/// differences of the exact law and model (step 1e-6).
///
/// pvtol_arm::Noise: the six inputs (f2..f5 [N], u_v1, u_v2 [rad/s]) get beta, beta' = -k beta + mu with
/// mu white of intensity `intensity` per channel (for (27) read as white: l^2; read as a sample
/// held over each step h: the same stationary spread needs 2k var = 2k l^2 (1-a)^2 / (k^2 (1-a^2)),
/// a = exp(-k h), see noiseIntensity()). The stationary covariance P of (state, beta) solves
/// A P + P A^T + Q = 0 (Bartels-Stewart on the complex Schur form).

#include <complex>
#include <vector>

#include <Eigen/Core>

#include "controller/omni_mav/dfl_controller.h"
#include "models/omni_mav/params.h"

namespace aerocosim::omni_mav {

struct ClosedLoopMode {
  std::complex<double> eigenvalue;  ///< [1/s]
  double damping = 1.0;             ///< -Re / |lambda| (1 for a real eigenvalue)
  /// Share of the (unit) eigenvector in each group: base pose+twist, pendula (angles+rates),
  /// servo angles, thrusts (z), integral.
  double base = 0, pendula = 0, servos = 0, thrusts = 0, integral = 0;
};

struct ClosedLoop {
  bool equilibrium_exists = false;
  std::vector<ClosedLoopMode> modes;  ///< every eigenvalue, conjugate pairs once, slowest first
  double max_real_part = 0.0;         ///< [1/s] < 0: locally exponentially stable
  // Stationary standard deviations under the noise.
  Eigen::Vector3d position_std_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d attitude_std_rad = Eigen::Vector3d::Zero();  ///< world rotation-vector components
  Eigen::Matrix<double, 6, 1> joint_std_rad = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Vector2d servo_std_rad = Eigen::Vector2d::Zero();
  Eigen::Vector4d thrust_std_n = Eigen::Vector4d::Zero();  ///< of the commanded thrusts z
  Eigen::Vector4d tilt_std_rad = Eigen::Vector4d::Zero();  ///< of each propeller axis' deviation
};

/// White-noise intensity per channel that gives (27)'s stationary spread for a per-step held
/// sample (held_per_step = true, step h [s]) or for white mu (false).
double noiseIntensity(double l, double k, bool held_per_step, double h);

/// X with A X + X A^T + Q = 0 for a stable real A and symmetric Q (the stationary covariance of
/// x' = A x + white noise of intensity Q).
Eigen::MatrixXd stationaryCovariance(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q);

/// Linearize at the equilibrium of P.design at base attitude R (position p_e) and analyse.
ClosedLoop analyzeClosedLoop(const Params& P, const Eigen::Matrix3d& R, const ControllerGains& gains, double noise_k,
                             double noise_intensity);

}  // namespace aerocosim::omni_mav
