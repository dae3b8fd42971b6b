#include "vehicles/pvtol_arm/planner/throw_problem.h"

#include <cmath>
#include <map>
#include <stdexcept>
#include <type_traits>

#include "controller/pvtol_arm/flatness_jets.h"
#include "models/math/hyper_dual.h"
#include "models/math/tangent.h"
#include "models/pvtol_arm/grasp.h"

namespace aerocosim::pvtol_arm {

namespace {

constexpr int kOrders = 5;                // y, y', ..., y^(4): all a coinciding case needs
constexpr int kDirections = 3 * kOrders;  // tangent direction of y_i^(r): i * kOrders + r
using Grad = Tangent<kDirections>;
using GradJet = Jet<kOrders - 1, Grad>;
constexpr int kQuantities = 8;
constexpr double kFactorial[kOrders] = {1.0, 1.0, 2.0, 6.0, 24.0};

using Derivatives = std::array<std::array<double, 3>, kOrders>;  // d[r][i] = y_i^(r)

/// Jets of the flat outputs with Taylor coefficients y_i^(r) / r!: of doubles, or of Tangent
/// numbers whose direction i * kOrders + r is the variable y_i^(r).
template <class S>
std::array<Jet<kOrders - 1, S>, 3> outputJets(const Derivatives& d) {
  std::array<Jet<kOrders - 1, S>, 3> y;
  for (int i = 0; i < 3; ++i)
    for (int r = 0; r < kOrders; ++r) {
      if constexpr (std::is_same_v<S, double>)
        y[i].c[r] = d[r][i] / kFactorial[r];
      else
        y[i].c[r] = S::variable(d[r][i] / kFactorial[r], i * kOrders + r, 1.0 / kFactorial[r]);
    }
  return y;
}

/// The bounded quantities (ThrowQuantity order) of the flatness map f of the outputs y.
template <class S>
std::array<S, kQuantities> quantitiesOf(const Params& p, const std::array<Jet<kOrders - 1, S>, 3>& y,
                                        const FlatJets<Jet<kOrders - 1, S>>& f) {
  std::array<S, kQuantities> v;
  v[static_cast<int>(ThrowQuantity::XM)] = y[0].value();
  v[static_cast<int>(ThrowQuantity::ZM)] = y[1].value();
  v[static_cast<int>(ThrowQuantity::Theta1)] = f.q[2].value();
  v[static_cast<int>(ThrowQuantity::Theta12)] = y[2].value();
  // psi = theta_e = theta12 - theta1m, the spring's deflection (Sec. VII-B)
  v[static_cast<int>(ThrowQuantity::Psi)] = p.joint == JointType::Elastic ? S(f.q[3].value() - f.q[4].value()) : S(0.0);
  v[static_cast<int>(ThrowQuantity::Ut)] = f.ut.value();
  v[static_cast<int>(ThrowQuantity::Ur)] = f.ur.value();
  v[static_cast<int>(ThrowQuantity::Tau)] = f.tau.value();
  return v;
}

/// The quantities with their gradients in y_i^(r).
std::array<Grad, kQuantities> quantitiesAt(const Params& p, const Derivatives& d) {
  const auto y = outputJets<Grad>(d);
  return quantitiesOf<Grad>(p, y, flatJets(p, false, y));
}

/// (100) at the release from the output jets y: of Tangent numbers (the gradient of d in
/// y_i^(r)), or of HyperDual numbers (its Hessian too).
template <class S>
struct ReleaseOf {
  S xe, ze, vxe, vze, tf, d;
};
template <class S>
ReleaseOf<S> releaseOf(const Params& p, const std::array<Jet<kOrders - 1, S>, 3>& y, double z_ground) {
  using std::sqrt;
  Jet<kOrders - 1, S> s12, c12;
  sincos(y[2], s12, c12);
  const auto arm = pvtol_arm::rotate(s12, c12, Eigen::Vector2d(p.d2 + p.de));  // P_E - P_M = R12 (d2 + de)
  const Jet<kOrders - 1, S> xe = y[0] + arm.x, ze = y[1] + arm.z;
  ReleaseOf<S> r;
  r.xe = xe.value();
  r.ze = ze.value();
  r.vxe = xe.derivative(1);
  r.vze = ze.derivative(1);
  // Erratum 9 (NED, z down): z_e + zdot_e t + g t^2 / 2 = z_g.
  const double g = p.g;
  r.tf = (-1.0 * r.vze + sqrt(r.vze * r.vze + 2.0 * g * (z_ground - r.ze))) / g;
  r.d = r.xe + r.vxe * r.tf;
  return r;
}
using ReleaseGrad = ReleaseOf<Grad>;
ReleaseGrad releaseAt(const Params& p, const Derivatives& d, double z_ground) {
  return releaseOf<Grad>(p, outputJets<Grad>(d), z_ground);
}

/// The running cost (z_m - z*)^2 + tau^2 + eps (u_r^2 + ((u_t - m g) / 10 N)^2) of the
/// quantities v at a point (of the model p).
template <class S>
S runningCost(const std::array<S, kQuantities>& v, const Params& p, const ThrowSpec& spec) {
  const S dz = v[static_cast<int>(ThrowQuantity::ZM)] - spec.z_star_m;
  const S& tau = v[static_cast<int>(ThrowQuantity::Tau)];
  const S& ur = v[static_cast<int>(ThrowQuantity::Ur)];
  const S dut = (v[static_cast<int>(ThrowQuantity::Ut)] - p.ms() * p.g) / 10.0;
  return dz * dz + tau * tau + spec.input_regularization * (ur * ur + dut * dut);
}

/// Output jets of HyperDual numbers in the free outputs' derivatives only (direction
/// fi * kOrders + r is y_free[fi]^(r)); a held output is a constant.
template <int K>
std::array<Jet<kOrders - 1, HyperDual<K>>, 3> freeOutputJets(const Derivatives& d, const std::vector<int>& free) {
  std::array<Jet<kOrders - 1, HyperDual<K>>, 3> y;
  for (int i = 0; i < 3; ++i)
    for (int r = 0; r < kOrders; ++r) y[i].c[r] = HyperDual<K>(d[r][i] / kFactorial[r]);
  for (int fi = 0; fi < static_cast<int>(free.size()); ++fi)
    for (int r = 0; r < kOrders; ++r)
      y[free[fi]].c[r] = HyperDual<K>::variable(d[r][free[fi]] / kFactorial[r], fi * kOrders + r, 1.0 / kFactorial[r]);
  return y;
}

}  // namespace

const char* quantityName(ThrowQuantity q) {
  switch (q) {
    case ThrowQuantity::XM:
      return "x_m";
    case ThrowQuantity::ZM:
      return "z_m";
    case ThrowQuantity::Theta1:
      return "theta1";
    case ThrowQuantity::Theta12:
      return "theta12";
    case ThrowQuantity::Psi:
      return "psi";
    case ThrowQuantity::Ut:
      return "u_t";
    case ThrowQuantity::Ur:
      return "u_r";
    case ThrowQuantity::Tau:
      return "tau";
  }
  return "?";
}

ThrowProblem::ThrowProblem(const ThrowSpec& spec, const std::vector<ThrowGridPoint>& extra_points) : spec_(spec) {
  if (spec.plant_case != Case::RC && spec.plant_case != Case::EC)
    throw std::invalid_argument("throw planner: case must be RC or EC (the coinciding cases of Sec. VII-A)");
  if (spec.horizon == ThrowHorizon::ToRelease) {
    if (!(spec.release_s > 0.0) || spec.end_s != spec.release_s)
      throw std::invalid_argument("throw planner: a plan to the release ends at t_L (end = t_L > 0)");
  } else if (!(spec.release_s > 0.0) || !(spec.end_s > spec.release_s)) {
    throw std::invalid_argument("throw planner: need 0 < t_L < end");
  }
  if (!(spec.object_mass_kg >= 0.0)) throw std::invalid_argument("throw planner: object mass must be >= 0");
  empty_params_ = spec.params;
  holding_params_ = pvtol_arm::withGraspedObject(spec.params, spec.object_mass_kg);
  segments_ = static_cast<int>(std::lround(spec.end_s / spec.segment_s));
  if (std::abs(segments_ * spec.segment_s - spec.end_s) > 1e-9 * spec.end_s)
    throw std::invalid_argument("throw planner: the plan's end must be a whole number of segments");
  n_coef_ = FlatOutputSpline::coefficientCount(segments_);
  free_ = spec.hold_altitude ? std::vector<int>{0, 2} : std::vector<int>{0, 1, 2};
  // The basis weights depend on the times only: computed once, for every evaluation.
  shape_ = spline(restGuess());
  start_basis_ = shape_.basis(0.0, kOrders - 1);
  end_basis_ = shape_.basis(spec.end_s, kOrders - 1);
  release_basis_ = shape_.basis(spec.release_s, kOrders - 1);

  // The grid, both sides of the release; trapezoid weights of the running cost on each side.
  const int n_before = static_cast<int>(std::lround(spec.release_s / spec.grid_s));
  const double h_before = spec.release_s / n_before;
  for (int k = 0; k <= n_before; ++k) addPoint(k * h_before, true, (k == 0 || k == n_before ? 0.5 : 1.0) * h_before);
  if (!toRelease()) {  // the paper's problem has no "after"
    const int n_after = static_cast<int>(std::lround((spec.end_s - spec.release_s) / spec.grid_s));
    const double h_after = (spec.end_s - spec.release_s) / n_after;
    for (int k = 0; k <= n_after; ++k)
      addPoint(spec.release_s + k * h_after, false, (k == 0 || k == n_after ? 0.5 : 1.0) * h_after);
  }
  for (const ThrowGridPoint& e : extra_points) addPoint(e.t, e.holding, 0.0);

  // Rows: rest at both ends (y0 at t = 0, derivatives 1..4 zero at both ends; a plan to the
  // release has its start only), then the bounds.
  const std::array<double, 3> y0{0.0, spec.z_star_m, 0.0};
  std::vector<double> rest_times{0.0};
  if (!toRelease()) rest_times.push_back(spec.end_s);
  for (int i : free_)
    for (double t : rest_times)
      for (int r = (t == 0.0 ? 0 : 1); r < kOrders; ++r) {
        Row row{Row::Rest};
        row.output = i;
        row.order = r;
        row.t = t;
        row.target = r == 0 ? y0[i] : 0.0;
        rows_.push_back(row);
      }
  const auto qs = quantities();
  for (int p = 0; p < static_cast<int>(points_.size()); ++p)
    for (ThrowQuantity q : qs) {
      if (!enforced(q, points_[p])) continue;
      Row row{Row::Bound};
      row.point = p;
      row.quantity = q;
      rows_.push_back(row);
    }
  // (97) with J_d = d^2 rewards a throw backwards (d < 0) as much as one forwards; the task
  // (Figs. 8, 9) throws in +x. Without this row a solve can wander between the two (the soft
  // springs' did, and never converged).
  rows_.push_back(Row{Row::Forward});
  // Jacobian structure: a rest row touches its output's 8 coefficients of the end segment; a
  // bound row all free outputs' 8 coefficients of its point's segment, the forward row those of
  // the release's segment.
  for (int r = 0; r < constraintCount(); ++r) {
    row_jac_start_.push_back(static_cast<int>(jac_row_.size()));
    const Row& row = rows_[r];
    const int s = row.kind == Row::Bound     ? points_[row.point].basis.segment
                  : row.kind == Row::Forward ? release_basis_.segment
                                             : (row.t == 0.0 ? start_basis_ : end_basis_).segment;
    for (int fi = 0; fi < static_cast<int>(free_.size()); ++fi) {
      if (row.kind == Row::Rest && free_[fi] != row.output) continue;
      for (int k = 0; k <= FlatOutputSpline::kDegree; ++k) {
        jac_row_.push_back(r);
        jac_col_.push_back(fi * n_coef_ + s + k);
      }
    }
  }
  row_jac_start_.push_back(static_cast<int>(jac_row_.size()));

  // Hessian structure: each segment's coefficients of every free output, pairwise (lower
  // triangle); neighbouring segments share most of theirs, so the entries are numbered once,
  // in (row, column) order.
  const int nf = static_cast<int>(free_.size()), local = nf * (FlatOutputSpline::kDegree + 1);
  auto column = [&](int s, int l) {
    return (l / (FlatOutputSpline::kDegree + 1)) * n_coef_ + s + l % (FlatOutputSpline::kDegree + 1);
  };
  std::map<std::pair<int, int>, int> entries;
  for (int s = 0; s < segments_; ++s)
    for (int a = 0; a < local; ++a)
      for (int b = 0; b <= a; ++b) entries.emplace(std::make_pair(column(s, a), column(s, b)), 0);
  for (auto& [rc, index] : entries) {
    index = static_cast<int>(hess_row_.size());
    hess_row_.push_back(rc.first);
    hess_col_.push_back(rc.second);
  }
  segment_entries_.assign(segments_, std::vector<int>(local * local));
  for (int s = 0; s < segments_; ++s)
    for (int a = 0; a < local; ++a)
      for (int b = 0; b < local; ++b)
        segment_entries_[s][a * local + b] =
            entries.at({std::max(column(s, a), column(s, b)), std::min(column(s, a), column(s, b))});
}

void ThrowProblem::addPoint(double t, bool holding, double weight) {
  points_.push_back({t, holding, weight, shape_.basis(t, kOrders - 1)});  // fixed for every evaluation
}

bool ThrowProblem::enforced(ThrowQuantity q, const Point& p) const {
  // (97) bounds the workspace (x_m, z_m) over [t0, t_L] only: after the release the robot may
  // leave it to brake. Its angles and inputs are bounded to the end of the plan.
  if (q == ThrowQuantity::XM || q == ThrowQuantity::ZM)
    return p.holding && !(spec_.hold_altitude && q == ThrowQuantity::ZM);
  return true;
}

std::vector<ThrowQuantity> ThrowProblem::quantities() const {
  std::vector<ThrowQuantity> qs{ThrowQuantity::XM, ThrowQuantity::ZM, ThrowQuantity::Theta1, ThrowQuantity::Theta12};
  if (spec_.plant_case == Case::EC) qs.push_back(ThrowQuantity::Psi);
  for (auto q : {ThrowQuantity::Ut, ThrowQuantity::Ur, ThrowQuantity::Tau}) qs.push_back(q);
  return qs;
}

void ThrowProblem::bounds(ThrowQuantity q, double& lo, double& hi) const {
  const ThrowBounds& b = spec_.bounds;
  Eigen::Vector2d r = Eigen::Vector2d::Zero();
  switch (q) {
    case ThrowQuantity::XM:
      r = b.x_m;
      break;
    case ThrowQuantity::ZM:
      r = b.z_m;
      break;
    case ThrowQuantity::Theta1:
      r = b.theta1;
      break;
    case ThrowQuantity::Theta12:
      r = b.theta12;
      break;
    case ThrowQuantity::Psi:
      r = b.psi;
      break;
    case ThrowQuantity::Ut:
      r = {b.u_min[0], b.u_max[0]};
      break;
    case ThrowQuantity::Ur:
      r = {b.u_min[1], b.u_max[1]};
      break;
    case ThrowQuantity::Tau:
      r = {b.u_min[2], b.u_max[2]};
      break;
  }
  lo = r[0];
  hi = r[1];
}

Eigen::VectorXd ThrowProblem::restGuess() const {
  Eigen::VectorXd x(variableCount());
  const std::array<double, 3> y0{0.0, spec_.z_star_m, 0.0};
  for (int fi = 0; fi < static_cast<int>(free_.size()); ++fi)
    x.segment(fi * n_coef_, n_coef_).setConstant(y0[free_[fi]]);
  return x;
}

Eigen::VectorXd ThrowProblem::variablesOf(const FlatOutputSpline& s) const {
  if (s.segments() != segments_ || std::abs(s.segmentLength() - spec_.segment_s) > 1e-12 || s.t0() != 0.0)
    throw std::invalid_argument("the starting plan has " + std::to_string(s.segments()) + " segments of " +
                                std::to_string(s.segmentLength()) + " s from t = " + std::to_string(s.t0()) +
                                "; this problem needs " + std::to_string(segments_) + " of " +
                                std::to_string(spec_.segment_s) + " s from 0 (same --end and --segment)");
  if (spec_.hold_altitude)
    for (double z : s.coefficients()[1])
      if (z != spec_.z_star_m) throw std::invalid_argument("the starting plan moves z_m, but --hold-altitude holds it");
  Eigen::VectorXd x(variableCount());
  for (int fi = 0; fi < static_cast<int>(free_.size()); ++fi)
    for (int k = 0; k < n_coef_; ++k) x[fi * n_coef_ + k] = s.coefficients()[free_[fi]][k];
  return x;
}

void ThrowProblem::constraintBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower.resize(constraintCount());
  upper.resize(constraintCount());
  for (int r = 0; r < constraintCount(); ++r) {
    const Row& row = rows_[r];
    if (row.kind == Row::Rest) {
      lower[r] = upper[r] = row.target;
    } else if (row.kind == Row::Forward) {
      lower[r] = 0.0;
      upper[r] = 2e19;  // IPOPT's infinity
    } else {
      bounds(row.quantity, lower[r], upper[r]);
    }
  }
}

std::array<std::vector<double>, 3> ThrowProblem::coefficients(const Eigen::VectorXd& x) const {
  std::array<std::vector<double>, 3> c;
  const std::array<double, 3> y0{0.0, spec_.z_star_m, 0.0};
  for (int i = 0; i < 3; ++i) c[i].assign(n_coef_, y0[i]);
  for (int fi = 0; fi < static_cast<int>(free_.size()); ++fi)
    for (int k = 0; k < n_coef_; ++k) c[free_[fi]][k] = x[fi * n_coef_ + k];
  return c;
}

FlatOutputSpline ThrowProblem::spline(const Eigen::VectorXd& x) const {
  return FlatOutputSpline(0.0, spec_.segment_s, segments_, coefficients(x));
}

namespace {
/// y_i^(r) at t from the spline's basis.
Derivatives derivativesAt(const FlatOutputSpline& s, const FlatOutputSpline::Basis& b) {
  Derivatives d{};
  for (int r = 0; r < kOrders; ++r)
    for (int i = 0; i < 3; ++i) {
      double acc = 0.0;
      for (int k = 0; k <= FlatOutputSpline::kDegree; ++k) acc += s.coefficients()[i][b.segment + k] * b.w[r][k];
      d[r][i] = acc;
    }
  return d;
}
}  // namespace

void ThrowProblem::evaluate(const Eigen::VectorXd& x, Evaluation& out) const {
  const FlatOutputSpline s = spline(x);
  const int nf = static_cast<int>(free_.size());
  out.g.resize(constraintCount());
  out.jacobian.resize(jacobianNonzeros());
  out.gradient = Eigen::VectorXd::Zero(variableCount());
  out.objective = 0.0;
  // d(value)/d(coefficients) of a quantity with gradient v in y_i^(r), into the columns of
  // the point's segment: sum_r v_{i,r} w[r][k].
  auto chain = [&](const Grad& v, const FlatOutputSpline::Basis& b, int fi, int k) {
    double acc = 0.0;
    for (int r = 0; r < kOrders; ++r) acc += v.d[free_[fi] * kOrders + r] * b.w[r][k];
    return acc;
  };
  // Bound rows come in blocks per point, in points_ order, after the rest rows.
  int r = 0;
  for (; r < constraintCount() && rows_[r].kind == Row::Rest; ++r) {
    const Row& row = rows_[r];
    const FlatOutputSpline::Basis& b = row.t == 0.0 ? start_basis_ : end_basis_;
    out.g[r] = derivativesAt(s, b)[row.order][row.output];
    int e = row_jac_start_[r];
    for (int k = 0; k <= FlatOutputSpline::kDegree; ++k) out.jacobian[e++] = b.w[row.order][k];
  }
  for (int p = 0; p < static_cast<int>(points_.size()); ++p) {
    const Point& pt = points_[p];
    const FlatOutputSpline::Basis& b = pt.basis;
    const auto v = quantitiesAt(pt.holding ? holding_params_ : empty_params_, derivativesAt(s, b));
    for (; r < constraintCount() && rows_[r].point == p; ++r) {
      const Grad& q = v[static_cast<int>(rows_[r].quantity)];
      out.g[r] = q.value();
      int e = row_jac_start_[r];
      for (int fi = 0; fi < nf; ++fi)
        for (int k = 0; k <= FlatOutputSpline::kDegree; ++k) out.jacobian[e++] = chain(q, b, fi, k);
    }
    if (pt.weight > 0.0) {
      const Grad running = runningCost(v, pt.holding ? holding_params_ : empty_params_, spec_);
      out.objective += pt.weight * running.value();
      for (int fi = 0; fi < nf; ++fi)
        for (int k = 0; k <= FlatOutputSpline::kDegree; ++k)
          out.gradient[fi * n_coef_ + b.segment + k] += pt.weight * chain(running, b, fi, k);
    }
  }
  // The forward row and -d^2 at the release, holding the object.
  const FlatOutputSpline::Basis& b = release_basis_;
  const ReleaseGrad rel = releaseAt(holding_params_, derivativesAt(s, b), spec_.z_ground_m);
  out.g[r] = rel.vxe.value();
  int e = row_jac_start_[r];
  for (int fi = 0; fi < nf; ++fi)
    for (int k = 0; k <= FlatOutputSpline::kDegree; ++k) out.jacobian[e++] = chain(rel.vxe, b, fi, k);
  const Grad jd = rel.d * rel.d;
  out.objective -= jd.value();
  for (int fi = 0; fi < nf; ++fi)
    for (int k = 0; k <= FlatOutputSpline::kDegree; ++k)
      out.gradient[fi * n_coef_ + b.segment + k] -= chain(jd, b, fi, k);
}

template <int K>
void ThrowProblem::addHessian(const FlatOutputSpline& s, double sigma, const double* lambda,
                              Eigen::VectorXd& values) const {
  using H = HyperDual<K>;
  constexpr int nk = FlatOutputSpline::kDegree + 1;
  const int local = static_cast<int>(free_.size()) * nk;
  // d2 L / dc dc of a scalar L(y) at a point: W^T (d2 L / dy dy) W with the basis weights W.
  auto add = [&](const H& l, const FlatOutputSpline::Basis& b) {
    std::array<std::array<double, 3 * nk>, K> t;  // (d2 L / dy dy) W
    for (int a = 0; a < K; ++a)
      for (int c = 0; c < local; ++c) {
        double acc = 0.0;
        for (int r = 0; r < kOrders; ++r) acc += l.hessian(a, (c / nk) * kOrders + r) * b.w[r][c % nk];
        t[a][c] = acc;
      }
    const std::vector<int>& entries = segment_entries_[b.segment];
    for (int a = 0; a < local; ++a)
      for (int c = 0; c <= a; ++c) {
        double acc = 0.0;
        for (int r = 0; r < kOrders; ++r) acc += b.w[r][a % nk] * t[(a / nk) * kOrders + r][c];
        values[entries[a * local + c]] += acc;
      }
  };
  values.setZero(hessianNonzeros());
  int r = 0;
  while (r < constraintCount() && rows_[r].kind == Row::Rest) ++r;  // linear in the coefficients
  for (int p = 0; p < static_cast<int>(points_.size()); ++p) {
    const Point& pt = points_[p];
    const Params& params = pt.holding ? holding_params_ : empty_params_;
    const auto y = freeOutputJets<K>(derivativesAt(s, pt.basis), free_);
    const auto v = quantitiesOf<H>(params, y, flatJets(params, false, y));
    H l(0.0);
    for (; r < constraintCount() && rows_[r].point == p; ++r)
      if (lambda[r] != 0.0) l += lambda[r] * v[static_cast<int>(rows_[r].quantity)];
    if (pt.weight > 0.0 && sigma != 0.0) l += (sigma * pt.weight) * runningCost(v, params, spec_);
    add(l, pt.basis);
  }
  // The forward row (the last) and -d^2 at the release.
  const auto y = freeOutputJets<K>(derivativesAt(s, release_basis_), free_);
  const ReleaseOf<H> rel = releaseOf<H>(holding_params_, y, spec_.z_ground_m);
  add(lambda[r] * rel.vxe - sigma * (rel.d * rel.d), release_basis_);
}

void ThrowProblem::hessian(const Eigen::VectorXd& x, double sigma, const double* lambda,
                           Eigen::VectorXd& values) const {
  const FlatOutputSpline s = spline(x);
  if (free_.size() == 2)
    addHessian<2 * kOrders>(s, sigma, lambda, values);
  else
    addHessian<3 * kOrders>(s, sigma, lambda, values);
}

ReleaseState ThrowProblem::release(const Eigen::VectorXd& x) const {
  const FlatOutputSpline s = spline(x);
  const ReleaseGrad r = releaseAt(holding_params_, derivativesAt(s, release_basis_), spec_.z_ground_m);
  ReleaseState out;
  out.p_e = {r.xe.value(), r.ze.value()};
  out.v_e = {r.vxe.value(), r.vze.value()};
  out.flight_time_s = r.tf.value();
  out.distance_m = r.d.value();
  out.distance_past_ee_m = (r.vxe * r.tf).value();
  return out;
}

ThrowSample ThrowProblem::sample(const FlatOutputSpline& s, double t, bool holding) const {
  const Params& p = holding ? holding_params_ : empty_params_;
  const Derivatives d = derivativesAt(s, s.basis(t, kOrders - 1));
  const auto y = outputJets<double>(d);
  const auto f = flatJets(p, false, y);
  ThrowSample out;
  out.t = t;
  out.holding = holding;
  for (int r = 0; r < kOrders; ++r) out.y[r] = d[r];
  for (int i = 0; i < p.nq(); ++i) {
    out.q[i] = f.q[i].value();
    out.qd[i] = f.q[i].derivative(1);
  }
  const auto v = quantitiesOf<double>(p, y, f);
  out.u = {v[static_cast<int>(ThrowQuantity::Ut)], v[static_cast<int>(ThrowQuantity::Ur)],
           v[static_cast<int>(ThrowQuantity::Tau)]};
  out.psi = v[static_cast<int>(ThrowQuantity::Psi)];
  return out;
}

ThrowProblem::Violation ThrowProblem::worstViolation(const Eigen::VectorXd& x, double spacing,
                                                     std::vector<ThrowGridPoint>* over, double threshold) const {
  const FlatOutputSpline s = spline(x);
  const auto qs = quantities();
  Violation worst;
  // The current run of consecutive points over the threshold: its ends and its worst point.
  bool in_run = false;
  ThrowGridPoint run_first, run_last, run_peak;
  double run_amount = 0.0;
  auto endRun = [&] {
    if (in_run && over) {
      over->push_back(run_first);
      if (run_peak.t != run_first.t) over->push_back(run_peak);
      if (run_last.t != run_peak.t) over->push_back(run_last);
    }
    in_run = false;
  };
  auto check = [&](double t, bool holding) {
    const Params& p = holding ? holding_params_ : empty_params_;
    const auto y = outputJets<double>(derivativesAt(s, s.basis(t, kOrders - 1)));
    const auto v = quantitiesOf<double>(p, y, flatJets(p, false, y));
    double worst_here = 0.0;
    for (ThrowQuantity q : qs) {
      if (!enforced(q, Point{t, holding, 0.0, {}})) continue;
      double lo, hi;
      bounds(q, lo, hi);
      const double value = v[static_cast<int>(q)];
      const double amount = std::max(lo - value, value - hi);
      worst_here = std::max(worst_here, amount);
      if (amount > worst.amount) worst = {amount, t, q};
    }
    if (worst_here <= threshold) {
      endRun();
      return;
    }
    if (spec_.refine_every_point) {
      if (over) over->push_back({t, holding});
      return;
    }
    if (!in_run) run_first = {t, holding};
    if (!in_run || worst_here > run_amount) {
      run_peak = {t, holding};
      run_amount = worst_here;
    }
    run_last = {t, holding};
    in_run = true;
  };
  const int n_before = static_cast<int>(std::ceil(spec_.release_s / spacing - 1e-9));
  for (int k = 0; k <= n_before; ++k) check(spec_.release_s * k / n_before, true);
  endRun();
  if (toRelease()) return worst;
  const int n_after = static_cast<int>(std::ceil((spec_.end_s - spec_.release_s) / spacing - 1e-9));
  for (int k = 0; k <= n_after; ++k) check(spec_.release_s + (spec_.end_s - spec_.release_s) * k / n_after, false);
  endRun();
  return worst;
}

}  // namespace aerocosim::pvtol_arm
