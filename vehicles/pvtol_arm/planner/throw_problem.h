#pragma once
/// @file
/// The aerial-throwing optimal control problem (the PVTOL paper, Sec. VII-B (97) with the cost
/// (99)-(100) of Sec. VIII-D) as a nonlinear program over the coefficients of the flat outputs'
/// splines (controller/pvtol_arm/flat_output_spline.h). Flatness makes every state and input an
/// algebraic function of y, ..., y^(4) (the flatness map), so the extended dynamics (94) / (96)
/// hold by construction and only the bounds of Table V remain, enforced at the points of a
/// grid. Exact first derivatives: the flatness map runs on jets of Tangent numbers whose 15
/// directions are y_i^(r) (i = output, r = 0..4), chained with the spline's basis weights.
///
/// The plan runs from rest at t = 0 (Table V's initial state: hovering at y0 = (0, z*, 0)) to
/// the release at t_L, carrying the object at P_E, then without it to rest again at t_end
/// (so that the co-simulation has a reference to track after the throw). (97)'s workspace
/// bounds on x_m and z_m hold up to t_L, as in the paper; the angles and inputs stay bounded
/// to the end, so the braking after the throw is flyable too.
///
/// The paper's own problem ends at the release (ThrowHorizon::ToRelease): the plan spans [0, t_L],
/// the cost is integrated to t_L, nothing is constrained after it, and the robot may arrive at t_L
/// in any state (its optimum releases at the bounds, still accelerating), so it is not flown.
///
/// Cost (99): J = -d^2 + int_0^t_end ((z_m - z*)^2 + tau^2) dt, trapezoidal on the grid, with
/// d = x_e + xdot_e t_f (100) at t_L and, in the paper's NED frame, erratum 9's flight time
/// t_f = (-zdot_e + sqrt(zdot_e^2 + 2 g (z_g - z_e))) / g (the printed +zdot_e rewards
/// throwing downward).

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "controller/pvtol_arm/flat_output_spline.h"
#include "models/pvtol_arm/params.h"

namespace aerocosim::pvtol_arm {

/// Table V, with erratum 10's reading of the garbled z_m row (-1.5 <= z_m <= -0.5).
struct ThrowBounds {
  Eigen::Vector2d x_m{-0.5, 0.5};                                    ///< [m]
  Eigen::Vector2d z_m{-1.5, -0.5};                                   ///< [m] erratum 10
  Eigen::Vector2d theta1{-0.7853981633974483, 0.7853981633974483};   ///< [rad] +-45 deg
  Eigen::Vector2d theta12{-0.7853981633974483, 0.7853981633974483};  ///< [rad] +-45 deg
  Eigen::Vector2d psi{-0.3490658503988659, 0.3490658503988659};      ///< [rad] +-20 deg, EC only
  Eigen::Vector3d u_min{0.1, -1.75, -1.5};                           ///< [N, Nm, Nm] u_t, u_r, tau
  Eigen::Vector3d u_max{28.0, 1.75, 1.5};
};

/// Where the plan ends.
enum class ThrowHorizon {
  ToRest,     ///< at rest at end_s, after the release (a plan the co-simulation can fly)
  ToRelease,  ///< at the release t_L = end_s: (97)-(100) as the paper poses them
};

struct ThrowSpec {
  Case plant_case = Case::RC;   ///< RC or EC (the coinciding cases, Sec. VII-A)
  Params params;                ///< the nominal model (Table III; k_e for EC)
  double object_mass_kg = 0.1;  ///< carried at P_E until the release
  double release_s = 1.0;       ///< t_L
  double end_s = 2.0;           ///< the plan ends here (at rest, or = release_s for ToRelease)
  ThrowHorizon horizon = ThrowHorizon::ToRest;
  double segment_s = 0.1;      ///< spline knot spacing
  double grid_s = 0.01;        ///< spacing of the points where the bounds are enforced
  bool hold_altitude = false;  ///< z_m = z* throughout (what J_z aims at)
  double z_star_m = -1.0;      ///< hovering height z_m* (NED: 1 m above the ground)
  double z_ground_m = 0.0;     ///< z_g, the ground (NED, z down)
  /// epsilon of the running term epsilon (u_r^2 + ((u_t - m g) / 10 N)^2) added to (99): the
  /// paper's cost leaves u_r and u_t free of any cost, so its optimum rides their bounds with
  /// bang-bang switching that a smooth spline and an interior-point solver only approach
  /// slowly. 1e-3 regularises that and moves the distance by far less than a centimetre.
  double input_regularization = 1e-3;
  ThrowBounds bounds;
  int max_iterations = 3000;  ///< IPOPT's limit for each solve (a refinement round is one)
  /// IPOPT's Hessian of the Lagrangian: exact (ThrowProblem::hessian), or its limited-memory
  /// quasi-Newton approximation (what the plans before the exact one were made with).
  bool exact_hessian = true;
  /// What a refinement round adds where a bound is overshot between the grid's points: the ends
  /// and the worst point of each run of overshooting points of the 100x check (a few per bump),
  /// or every such point (thousands; how the plans before the exact Hessian were refined).
  bool refine_every_point = false;
};

/// The bounded quantities at a point, in this order (psi only for EC).
enum class ThrowQuantity { XM, ZM, Theta1, Theta12, Psi, Ut, Ur, Tau };
const char* quantityName(ThrowQuantity q);

/// The release state and what (100) makes of it.
struct ReleaseState {
  Eigen::Vector2d p_e = Eigen::Vector2d::Zero();  ///< [m] end effector at t_L
  Eigen::Vector2d v_e = Eigen::Vector2d::Zero();  ///< [m/s]
  double flight_time_s = 0.0;                     ///< t_f
  double distance_m = 0.0;                        ///< d (from the origin)
  double distance_past_ee_m = 0.0;                ///< d_f = xdot_e t_f
};

/// States and inputs of the plan at one time (from the flatness map).
struct ThrowSample {
  double t = 0.0;
  std::array<std::array<double, 3>, 5> y{};  ///< y[r][i] = y_i^(r)
  std::array<double, 5> q{}, qd{};           ///< canonical coordinates (theta1m for EC)
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  double psi = 0.0;
  bool holding = true;  ///< the object is still at P_E (t < t_L, or t = t_L on its left)
};

/// A time where the bounds are enforced, with the model in force: at t_L both sides count.
struct ThrowGridPoint {
  double t = 0.0;
  bool holding = true;
};

class ThrowProblem {
 public:
  /// extra_points: more points where the bounds are enforced (the refinement adds them).
  explicit ThrowProblem(const ThrowSpec& spec, const std::vector<ThrowGridPoint>& extra_points = {});

  const ThrowSpec& spec() const { return spec_; }
  int variableCount() const { return static_cast<int>(free_.size()) * n_coef_; }
  int constraintCount() const { return static_cast<int>(rows_.size()); }
  int jacobianNonzeros() const { return static_cast<int>(jac_row_.size()); }
  /// The rest point: every coefficient at y0 (feasible; the solver's start).
  Eigen::VectorXd restGuess() const;
  /// The variables of a spline of this problem's span (throws std::invalid_argument naming what
  /// differs: knots, span, or a z_m that is not held when the problem holds it).
  Eigen::VectorXd variablesOf(const FlatOutputSpline& s) const;
  void constraintBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;
  void jacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const {
    rows = jac_row_;
    cols = jac_col_;
  }

  /// Objective, its gradient, constraints and their Jacobian (values in the structure's order).
  struct Evaluation {
    double objective = 0.0;
    Eigen::VectorXd gradient, g, jacobian;
  };
  void evaluate(const Eigen::VectorXd& x, Evaluation& out) const;

  /// The Hessian of the Lagrangian sigma f + sum_r lambda_r g_r in the coefficients, its lower
  /// triangle (row >= column): the structure is every pair of coefficients that one spline
  /// segment touches; the values come in that order. Exact: the flatness map runs on
  /// HyperDual numbers (models/math/hyper_dual.h) in the free outputs' y_i^(r).
  int hessianNonzeros() const { return static_cast<int>(hess_row_.size()); }
  void hessianStructure(std::vector<int>& rows, std::vector<int>& cols) const {
    rows = hess_row_;
    cols = hess_col_;
  }
  void hessian(const Eigen::VectorXd& x, double sigma, const double* lambda, Eigen::VectorXd& values) const;

  FlatOutputSpline spline(const Eigen::VectorXd& x) const;
  ReleaseState release(const Eigen::VectorXd& x) const;
  ThrowSample sample(const FlatOutputSpline& s, double t, bool holding) const;
  /// Largest bound violation on a grid of the given spacing (both sides of t_L), and where.
  struct Violation {
    double amount = 0.0;
    double t = 0.0;
    ThrowQuantity quantity = ThrowQuantity::XM;
  };
  /// over: if given, the points whose worst violation exceeds threshold: the first, the worst
  /// and the last of each run of consecutive ones (spec.refine_every_point: every one).
  Violation worstViolation(const Eigen::VectorXd& x, double spacing, std::vector<ThrowGridPoint>* over = nullptr,
                           double threshold = 0.0) const;

 private:
  struct Row {
    enum Kind { Rest, Bound, Forward } kind;  // Forward: xdot_e(t_L) >= 0, the last row
    int output = 0, order = 0;                // Rest: y_output^(order)(t) = target
    double t = 0.0, target = 0.0;
    int point = -1;  // Bound: index into points_
    ThrowQuantity quantity = ThrowQuantity::XM;
  };
  struct Point {
    double t;
    bool holding;
    double weight;                  ///< trapezoid weight of the running cost (0 for extra points)
    FlatOutputSpline::Basis basis;  ///< the spline's basis weights at t
  };
  void addPoint(double t, bool holding, double weight);
  bool enforced(ThrowQuantity q, const Point& p) const;
  bool toRelease() const { return spec_.horizon == ThrowHorizon::ToRelease; }
  std::array<std::vector<double>, 3> coefficients(const Eigen::VectorXd& x) const;
  std::vector<ThrowQuantity> quantities() const;
  void bounds(ThrowQuantity q, double& lo, double& hi) const;

  ThrowSpec spec_;
  Params holding_params_, empty_params_;
  int segments_, n_coef_;
  std::vector<int> free_;  ///< the outputs whose coefficients are variables (z_m is fixed when held)
  FlatOutputSpline shape_{0.0, 1.0, 1, {std::vector<double>(8), std::vector<double>(8), std::vector<double>(8)}};
  FlatOutputSpline::Basis start_basis_, end_basis_, release_basis_;  ///< at 0, t_end, t_L
  std::vector<Point> points_;
  std::vector<Row> rows_;
  std::vector<int> jac_row_, jac_col_;
  std::vector<int> row_jac_start_;  ///< each row's first Jacobian entry
  std::vector<int> hess_row_, hess_col_;
  /// Per segment, the Hessian entry of each pair (a, b) of its local coefficients (a = fi * 8 + k,
  /// (nf * 8)^2 of them): the entry of (max, min) of their columns.
  std::vector<std::vector<int>> segment_entries_;
  template <int K>
  void addHessian(const FlatOutputSpline& s, double sigma, const double* lambda, Eigen::VectorXd& values) const;
};

}  // namespace aerocosim::pvtol_arm
