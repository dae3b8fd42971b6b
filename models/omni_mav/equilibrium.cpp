#include "models/omni_mav/equilibrium.h"

#include <cmath>

#include <Eigen/Dense>

#include "models/omni_mav/model.h"

namespace aerocosim::omni_mav {
namespace {

using Vec12d = Eigen::Matrix<double, 12, 1>;
using Mat12d = Eigen::Matrix<double, 12, 12>;

template <typename T>
Vec12<T> residualOf(const Params& P, const Eigen::Matrix3d& R, const Vec12<T>& x, double lambda) {
  StateT<T> s;
  s.p.setZero();
  s.R = R.cast<T>();
  s.qt = x.template head<6>();
  s.q5 = x.template segment<2>(6);
  const Vec4<T> f = x.template tail<4>();
  Terms<T> t;
  computeTerms<T>(P, s, f, t, Vec3<T>::Zero(), lambda);
  EomTerms<T> e;
  computeEomTerms<T>(t, e);
  return e.rhs();  // zero velocities: h = 0, friction 0; PJD2's spring is in tau_f
}

/// Residual and its exact Jacobian (one first-order jet per unknown).
void residualAndJacobian(const Params& P, const Eigen::Matrix3d& R, const Vec12d& x, double lambda, Vec12d& r,
                         Mat12d& J) {
  using J1 = Jet<1>;
  for (int k = 0; k < 12; ++k) {
    Vec12<J1> xj;
    for (int i = 0; i < 12; ++i) xj(i) = J1::variable(x(i), i == k ? 1.0 : 0.0);
    const Vec12<J1> rj = residualOf<J1>(P, R, xj, lambda);
    for (int i = 0; i < 12; ++i) {
      J(i, k) = rj(i).derivative(1);
      if (k == 0) r(i) = rj(i).value();
    }
  }
}

/// One point of a path: base orientation and drag scale.
struct PathPoint {
  Eigen::Matrix3d R;
  double lambda;
};

/// Newton from x at a path point; true when it converged (|r| < 1e-12), x is updated and
/// detSign is the sign of det J there.
bool newton(const Params& P, const PathPoint& at, Vec12d& x, double& detSign, int maxIterations = 60) {
  constexpr double kTol = 1e-12;
  Vec12d r;
  Mat12d J;
  for (int it = 0; it < maxIterations; ++it) {
    residualAndJacobian(P, at.R, x, at.lambda, r, J);
    const Eigen::PartialPivLU<Mat12d> lu(J);
    const double det = lu.determinant();
    if (!std::isfinite(det) || det == 0.0) return false;
    const Vec12d dx = lu.solve(-r);
    if (!dx.allFinite()) return false;
    if (r.cwiseAbs().maxCoeff() < kTol && dx.cwiseAbs().maxCoeff() < 1e-9) {
      detSign = det > 0.0 ? 1.0 : -1.0;
      return true;
    }
    // Damp long steps (0.5 rad in the angles, 3 N in the thrusts): far from the branch the
    // full Newton step is not trusted.
    const double big = std::max(dx.head<8>().cwiseAbs().maxCoeff() / 0.5, dx.tail<4>().cwiseAbs().maxCoeff() / 3.0);
    x += big > 1.0 ? (1.0 / big) * dx : dx;
  }
  return false;
}

/// Natural-parameter continuation along path(s), s from s0 to 1, starting from the solution x
/// at path(s0) (xPrev at sPrev for the first secant prediction). A step is accepted when
/// Newton converges, det J keeps its sign (no fold or branch crossing in between) and the
/// solution moved by less than 0.3 (rad or N); otherwise the step is halved, down to 1e-6.
/// Returns false when the branch cannot be followed to s = 1 (sEnd = the last s reached).
template <typename Path>
bool follow(const Params& P, Path&& path, double s0, Vec12d& x, Vec12d xPrev, double sPrev, double detSign,
            double& sEnd) {
  double s = s0, step = 0.02;
  while (s < 1.0) {
    const double next = std::min(1.0, s + step);
    Vec12d guess = x + (x - xPrev) * ((next - s) / (s - sPrev));
    double sign = 0.0;
    const bool ok =
        newton(P, path(next), guess, sign, 15) && sign == detSign && (guess - x).cwiseAbs().maxCoeff() < 0.3;
    if (!ok) {
      step *= 0.5;
      if (step < 1e-6) {
        sEnd = s;
        return false;
      }
      continue;
    }
    xPrev = x;
    sPrev = s;
    x = guess;
    s = next;
    step = std::min(0.1, step * 1.5);
  }
  sEnd = 1.0;
  return true;
}

double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

Equilibrium fromUnknowns(const Params& P, const Vec12d& x) {
  Equilibrium e;
  for (int i = 0; i < 6; ++i) e.q_te(i) = wrapAngle(x(i));
  for (int i = 0; i < 2; ++i) e.q_5e(i) = wrapAngle(x(6 + i));
  e.f_e = x.tail<4>();
  e.thrust_ratio = e.f_e.sum() / (P.m_tot() * P.g);
  e.internal_force_excess = e.thrust_ratio - 1.0;
  return e;
}

Vec12d unknownsOf(const Equilibrium& e) {
  Vec12d x;
  x << e.q_te, e.q_5e, e.f_e;
  return x;
}

/// Plugs e into the dynamics (both methods) at zero velocities: the largest acceleration.
double maxAccelerationAt(const Params& P, const Eigen::Matrix3d& R, const Equilibrium& e) {
  State s;
  s.R = R;
  s.qt = e.q_te;
  s.q5 = e.q_5e;
  Input u;
  u.f = e.f_e;
  double worst = 0.0;
  for (DynamicsMethod m : {DynamicsMethod::MassMatrix, DynamicsMethod::ArticulatedBody}) {
    const Accel a = accelerations(P, s, u, m);
    worst = std::max({worst, a.p_dd.cwiseAbs().maxCoeff(), a.w_d.cwiseAbs().maxCoeff(), a.qt_dd.cwiseAbs().maxCoeff()});
  }
  return worst;
}

Equilibrium notFound(std::string why) {
  Equilibrium e;
  e.exists = false;
  e.reason = std::move(why);
  return e;
}

}  // namespace

Eigen::Vector2d verticalJointAngles(const Eigen::Matrix3d& R) {
  const double r31 = R(2, 0), r32 = R(2, 1), r33 = R(2, 2);
  const double q2 = std::atan2(r31, std::hypot(r32, r33));
  const double q1 = (r32 == 0.0 && r33 == 0.0) ? 0.0 : std::atan2(-r32, r33);
  return {q1, q2};
}

Equilibrium verticalConfiguration(const Params& P, const Eigen::Matrix3d& R) {
  const Eigen::Vector2d q = verticalJointAngles(R);
  Equilibrium e;
  for (int l = 0; l < 3; ++l) e.q_te.segment<2>(2 * l) = q;
  e.q_5e = q;
  e.f_e.setConstant(P.fbar());  // (49)
  e.thrust_ratio = e.f_e.sum() / (P.m_tot() * P.g);
  e.internal_force_excess = e.thrust_ratio - 1.0;
  return e;
}

Vec12d staticResidual(const Params& P, const Eigen::Matrix3d& R, const Vec12d& x, double lambda) {
  return residualOf<double>(P, R, x, lambda);
}

/// The pose with the same tilt R^T e3 reached from the identity by the shortest rotation
/// (about a horizontal axis). Gravity is invariant under rotations about z_w, so the
/// equilibrium (q_t, q_5, f) of R and of tiltOnly(R) are the same; solving at tiltOnly(R)
/// makes the answer exactly independent of the yaw.
Eigen::Matrix3d tiltOnly(const Eigen::Matrix3d& R) {
  const Eigen::Vector3d zb = R.transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ().cross(zb);
  const double tilt = std::atan2(axis.norm(), zb.z());
  if (axis.norm() == 0.0) return zb.z() > 0.0 ? Eigen::Matrix3d::Identity() : Eigen::Matrix3d(rotX<double>(M_PI));
  // R'^T e3 = zb for R'^T = Rot(axis, tilt), i.e. R' = Rot(axis, -tilt).
  return Eigen::AngleAxisd(-tilt, axis.normalized()).toRotationMatrix();
}

Equilibrium equilibrium(const Params& P, const Eigen::Matrix3d& R_given, EquilibriumSearch search) {
  constexpr double kCheck = 1e-9;
  const Eigen::Matrix3d R = tiltOnly(R_given);
  const Equilibrium vertical = verticalConfiguration(P, R);
  const auto finish = [&](const Vec12d& x, const char* path) {
    Equilibrium e = fromUnknowns(P, x);
    e.path = path;
    if (e.f_e.minCoeff() < 0.0) {
      e.exists = false;
      e.reason = "the continued branch needs a negative thrust";
      return e;
    }
    e.max_acceleration = maxAccelerationAt(P, R_given, e);
    e.exists = e.max_acceleration < kCheck;
    if (!e.exists) e.reason = "the continued solution fails the dynamics check";
    return e;
  };
  // PJD2 (nominal, or any design without drag): the vertical configuration holds for every
  // drag scale, so it is the continued branch itself when it balances.
  const Vec12d x0 = unknownsOf(vertical);
  if (staticResidual(P, R, x0, 1.0).cwiseAbs().maxCoeff() < 1e-12) return finish(x0, "vertical");
  // 1) Continuation in the drag scale lambda at the given pose. At lambda = 0 the alternating
  //    thrust pattern (+ - + -) is free (no yaw balance without drag), so start just above 0.
  constexpr double kLambda0 = 1e-4;
  const auto dragPath = [&](double lambda) { return PathPoint{R, lambda}; };
  Vec12d x = x0;
  double detSign = 0.0, sEnd = 0.0;
  std::string why;
  if (search != EquilibriumSearch::PoseOnly) {
    if (newton(P, dragPath(kLambda0), x, detSign) && follow(P, dragPath, kLambda0, x, x0, 0.0, detSign, sEnd))
      return finish(x, "drag");
    why = "the branch from the vertical configuration does not reach the full drag (it ends at " +
          std::to_string(sEnd) + " k)";
  }
  if (search == EquilibriumSearch::DragOnly) return notFound(why);
  // 2) Near the poses where the lambda -> 0 start degenerates (the yaw balance of the + - + -
  //    thrust pattern vanishes to first order in the drag, e.g. about -19.5 deg pitch) the drag
  //    path folds although the equilibrium family is smooth in the pose: follow it at full drag
  //    along the geodesic from the identity, where the vertical configuration is exact.
  //    R is tilt-only (see tiltOnly), so this is the shortest rotation from the identity.
  const Eigen::AngleAxisd aa(R);
  const auto posePath = [&](double s) {
    return PathPoint{Eigen::AngleAxisd(s * aa.angle(), aa.axis()).toRotationMatrix(), 1.0};
  };
  const Equilibrium atIdentity = verticalConfiguration(P, Eigen::Matrix3d::Identity());
  x = unknownsOf(atIdentity);
  if (newton(P, posePath(0.0), x, detSign)) {
    // The first secant needs two points: take a tiny first step by Newton.
    Vec12d x1 = x;
    double sign1 = 0.0;
    constexpr double kS0 = 1e-4;
    if (newton(P, posePath(kS0), x1, sign1) && sign1 == detSign && follow(P, posePath, kS0, x1, x, 0.0, detSign, sEnd))
      return finish(x1, "pose");
    why += std::string(why.empty() ? "" : "; ") + "followed at full drag from the identity it ends at " +
           std::to_string(sEnd) + " of the rotation";
  }
  return notFound(why);
}

}  // namespace aerocosim::omni_mav
