#pragma once
/// @file
/// Dynamic feedback linearization of the four PVTOL aerial manipulators, as pure math.
/// Along the extended dynamics (see dfl_structure.h) y_i^(r_i) = h_i(xbar) + Gbar_i(xbar) ubar.
/// The paper prints Gbar ((16), (42), (67), (86)) and its determinant but leaves h implicit;
/// both are computed here exactly by Taylor-mode differentiation of the model (the same
/// code as the plant's, evaluated on jets), and ubar = Gbar^-1 (v - h) with the outer loop
/// of outer_loop.h. No numerical differentiation anywhere (Remark 3).

#include <array>

#include <Eigen/Core>

#include "controller/common/outer_loop.h"
#include "controller/pvtol_arm/composite_trajectory.h"
#include "controller/pvtol_arm/dfl_structure.h"
#include "models/pvtol_arm/params.h"

namespace aerocosim::pvtol_arm {

/// The extended state xbar: the plant's (q, qd) and the controller's own states.
struct DflState {
  std::array<double, 5> q{}, qd{};  ///< canonical coordinates, nq of them
  /// u[j][i]: i-th time derivative of input j (u_t, u_r, tau), i < integrators_j.
  std::array<std::array<double, 4>, 3> u{};
  double theta_r = 0.0, theta_r_dot = 0.0;  ///< EG compensator (54)
};

/// y_i^(r_i) = h_i + Gbar_i ubar at one extended state, and the lower derivatives there.
struct DflLinearization {
  std::array<std::array<double, kMaxRelativeDegree>, 3> y{};  ///< y[i][j] = y_i^(j), j < r_i
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  Eigen::Matrix3d Gbar = Eigen::Matrix3d::Zero();
};

class DflLaw {
 public:
  /// model_case: the case the law is derived for; nominal: the parameters it believes
  /// (its d1 is forced to 0 for the coinciding cases RC and EC).
  DflLaw(Case model_case, const Params& nominal, const std::array<ChannelGains, 3>& gains,
         const CompensatorParams& compensator = {});

  const DflStructure& structure() const { return structure_; }
  const Params& model() const { return model_; }
  const CompensatorParams& compensator() const { return compensator_; }

  DflLinearization linearize(const DflState& x) const;
  /// The extended state s seconds later (s may be negative) with ubar held.
  DflState predict(const DflState& x, const Eigen::Vector3d& ubar, double s) const;
  /// The same at several times from one expansion: out[i] at times[i].
  void predict(const DflState& x, const Eigen::Vector3d& ubar, const double* times, int count, DflState* out) const;
  /// Only the extension's integrator chains advanced by s (exact: they are polynomials).
  DflState advanceIntegrators(const DflState& x, const Eigen::Vector3d& ubar, double s) const;

  struct Result {
    Eigen::Vector3d ubar;  ///< the new input
    Eigen::Vector3d v;     ///< outer-loop virtual input
    DflLinearization lin;
  };
  /// integral_e: running integral of e = y_d - y per channel.
  Result compute(const DflState& x, const FlatOutputReference& ref, const Eigen::Vector3d& integral_e) const;

  /// The physical input u = [u_t u_r tau] at x under the new input ubar.
  Eigen::Vector3d inputs(const DflState& x, const Eigen::Vector3d& ubar) const;
  /// The extended state hovering at rest at y0 = [x z theta12] (of the output point).
  DflState hover(const Eigen::Vector3d& y0) const;
  /// det Gbar in closed form: (17) RG, (43) RC, (68) EG, (88) EC.
  double closedFormDeterminant(const DflState& x) const;

  /// Evaluate the Taylor expansions with every pass at full order (the first implementation): the
  /// same results to the bit at several times the cost; the oracle of the tests.
  void useFullOrderExpansion(bool on) { full_order_expansion_ = on; }

 private:
  /// first_pass > 0: config holds an expansion at x whose inputs agree up to that order
  /// (expandConfiguration resumes it).
  template <int K>
  void outputJets(const DflState& x, const Eigen::Vector3d& ubar, Jet<K> (&y)[3], Jet<K> (&config)[6],
                  int first_pass = 0) const;
  template <int K>
  DflLinearization linearizeImpl(const DflState& x) const;
  template <int K>
  void predictImpl(const DflState& x, const Eigen::Vector3d& ubar, const double* times, int count, DflState* out) const;

  DflStructure structure_;
  Params model_;
  std::array<ChannelLoop, 3> loops_;
  CompensatorParams compensator_;
  bool full_order_expansion_ = false;
};

}  // namespace aerocosim::pvtol_arm
