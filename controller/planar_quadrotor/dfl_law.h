#pragma once
/// @file
/// Dynamic feedback linearization of the planar quadrotor, as pure math.
///
/// The flat outputs are the position y = (x, z). Their second derivative holds the thrust but
/// not the torque, m y'' = -u_t [sin theta, cos theta] + [0, m g], so the thrust gets a double
/// integrator (state extension u_t, u_t'), after which, with ubar = [u_t'', u_r],
///   y^(4) = h(xbar) + G(xbar) ubar,   xbar = (q, q', u_t, u_t'),
///   h = (1/m) (u_t theta'^2 [s, c] - 2 u_t' theta' [c, -s]),
///   G = (1/m) [[-s, -u_t c / J], [-c, u_t s / J]],   det G = -u_t / (m^2 J),
/// invertible for u_t > 0; both outputs have relative degree 4 and the extended system (8
/// states) has no zero dynamics. The law computes h and G by Taylor-mode differentiation of the
/// model on jets (the plant's own code); linearizeClosedForm() is the hand derivation above,
/// which the tests hold it to. ubar = G^-1 (v - h), v from the outer loop of
/// controller/outer_loop.h (poles at -p, optional integral).

#include <array>

#include <Eigen/Core>

#include "controller/common/outer_loop.h"
#include "controller/planar_quadrotor/reference.h"
#include "models/planar_quadrotor/params.h"

namespace aerocosim::planar_quadrotor {

/// The law's extended state: the plant's configuration and rates, the thrust's integrators.
struct ExtendedState {
  Eigen::Vector3d q = Eigen::Vector3d::Zero();  ///< [x z theta] (m, m, rad)
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  ///< their rates (m/s, m/s, rad/s)
  double ut = 0.0;                              ///< [N] thrust
  double ut_dot = 0.0;                          ///< [N/s] its rate
};

/// y^(4) = h + G ubar at one extended state, and the lower derivatives there.
struct Linearization {
  std::array<Eigen::Vector2d, 4> y;  ///< y[j] = y^(j), j < 4
  Eigen::Vector2d h = Eigen::Vector2d::Zero();
  Eigen::Matrix2d G = Eigen::Matrix2d::Zero();
};

class DflLaw {
 public:
  /// nominal: the parameters the law believes; x, z: each output's outer loop.
  DflLaw(const Params& nominal, const ChannelGains& x, const ChannelGains& z);

  const Params& model() const { return model_; }

  /// From the model on jets (exact derivatives).
  Linearization linearize(const ExtendedState& x) const;
  /// The same from the hand-derived formulas of the file note.
  static Linearization linearizeClosedForm(const Params& p, const ExtendedState& x);

  /// The extended state s seconds later (s may be negative) with ubar held: the model's Taylor
  /// expansion of order 4 for (q, q'), the extension's integrators exactly.
  ExtendedState predict(const ExtendedState& x, const Eigen::Vector2d& ubar, double s) const;
  /// The same at several times from one expansion: out[i] at times[i].
  void predict(const ExtendedState& x, const Eigen::Vector2d& ubar, const double* times, int count,
               ExtendedState* out) const;
  /// Only the extension (u_t, u_t') advanced by s under ubar (exact: a polynomial).
  static ExtendedState advanceExtension(const ExtendedState& x, const Eigen::Vector2d& ubar, double s);

  struct Result {
    Eigen::Vector2d ubar;  ///< the new input [u_t'', u_r]
    Eigen::Vector2d v;     ///< outer-loop virtual input (the desired y^(4))
    Linearization lin;
  };
  /// integral_e: running integral of e = y_d - y per output.
  Result compute(const ExtendedState& x, const FlatReference& ref, const Eigen::Vector2d& integral_e) const;

  /// The physical input u = [u_t, u_r] at x under the new input ubar.
  static Eigen::Vector2d inputs(const ExtendedState& x, const Eigen::Vector2d& ubar) { return {x.ut, ubar[1]}; }
  /// Hovering at rest, level, at y0.
  ExtendedState hover(const Eigen::Vector2d& y0) const;

 private:
  Params model_;
  std::array<ChannelLoop, 2> loops_;
};

}  // namespace aerocosim::planar_quadrotor
