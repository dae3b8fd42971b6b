#pragma once
/// @file
/// The Case RC dynamic feedback linearization of Prop. 2 (eqs. 36-43), as pure math.
/// Output y = [x_m z_m theta12], dynamic extension (u_t, u_t', tau, tau'), new input
/// ubar = [u_t'', u_r, tau'']. Along the extended dynamics y^(4) = h(xbar) + Gbar(xbar) ubar;
/// h and Gbar are computed exactly by Taylor-mode differentiation of the model (the paper
/// prints Gbar (42) but leaves h implicit), and ubar = Gbar^-1 (v - h).

#include <Eigen/Core>
#include <array>

#include "controller/composite_trajectory.h"
#include "controller/outer_loop.h"
#include "models/pvtol_arm/pvtol_arm_params.h"

namespace aerocosim {

/// The controller's integrator states of the dynamic extension.
struct RcExtension {
  double ut = 0.0, ut_dot = 0.0;    ///< [N], [N/s]
  double tau = 0.0, tau_dot = 0.0;  ///< [Nm], [Nm/s]
  /// The extension s seconds later (s may be negative) with ubar held: exact for the integrators.
  RcExtension advanced(double s, const Eigen::Vector3d& ubar) const;
};

/// y^(4) = h + Gbar ubar at one extended state, plus y, y', y'', y''' there.
struct RcLinearization {
  std::array<Eigen::Vector3d, 4> y;  ///< y^(j), j = 0..3
  Eigen::Vector3d h;
  Eigen::Matrix3d Gbar;
};

class RcDflLaw {
 public:
  RcDflLaw(const PvtolArmParams& nominal, const std::array<ChannelLoop, 3>& loops);

  /// Rigid model, q = [x_m z_m theta1 theta12], qd likewise.
  RcLinearization linearize(const Eigen::Vector4d& q, const Eigen::Vector4d& qd, const RcExtension& ext) const;

  struct Result {
    Eigen::Vector3d ubar;  ///< [u_t'', u_r, tau'']
    Eigen::Vector3d v;     ///< outer-loop virtual input
    RcLinearization lin;
  };
  /// integral_e: running integral of e = y_d - y per channel.
  Result compute(const Eigen::Vector4d& q, const Eigen::Vector4d& qd, const RcExtension& ext,
                 const FlatOutputReference& ref, const Eigen::Vector3d& integral_e) const;

  /// (q, qd) after s seconds along the extended dynamics with ubar held (4th-order Taylor).
  void predict(const Eigen::Vector4d& q, const Eigen::Vector4d& qd, const RcExtension& ext,
               const Eigen::Vector3d& ubar, double s, Eigen::Vector4d& q_out, Eigen::Vector4d& qd_out) const;

  /// Closed form (43) of det Gbar.
  double decouplingDeterminant(double ut) const;

 private:
  PvtolArmParams model_;
  std::array<ChannelLoop, 3> loops_;
};

}  // namespace aerocosim
