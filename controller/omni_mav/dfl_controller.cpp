#include "controller/omni_mav/dfl_controller.h"

#include <cmath>

#include <Eigen/Dense>

#include "models/math/jet.h"
#include "models/math/jet_eigen.h"
#include "models/math/tangent.h"

namespace aerocosim::omni_mav {
namespace {

using J2 = Jet<2>;

/// Vdot_1 about o from the model's accelerations: (wdot, p_dd - wdot x (p - o) - w x v)
/// (the derivative of v_o = v - w x (p - o) with o fixed).
template <typename T>
Vec6<T> spatialAcceleration(const StateT<T>& s, const AccelT<T>& acc, const Vec3<T>& o) {
  const Vec3<T> x = s.p - o;
  return stack<T>(acc.w_d, Vec3<T>(acc.p_dd - cross<T>(acc.w_d, x) - cross<T>(s.w, s.v)));
}

/// Seven tangent directions at once: 0 = the drift (the state along its own motion xdot,
/// wbar = 0, u_v = 0), 1..4 = a unit rate of z_i (state frozen), 5..6 = a unit u_v,i.
using Tan = Tangent<7>;

template <int R, int C>
Eigen::Matrix<Tan, R, C> driftOf(const Eigen::Matrix<double, R, C>& x, const Eigen::Matrix<double, R, C>& xdot) {
  Eigen::Matrix<Tan, R, C> j;
  for (int r = 0; r < R; ++r)
    for (int c = 0; c < C; ++c) j(r, c) = Tan::variable(x(r, c), 0, xdot(r, c));
  return j;
}

template <typename T>
Vec3<T> vee(const Mat3<T>& S) {
  return Vec3<T>(S(2, 1), S(0, 2), S(1, 0));
}

bool allFinite(const State& s) {
  return s.p.allFinite() && s.R.allFinite() && s.v.allFinite() && s.w.allFinite() && s.qt.allFinite() &&
         s.qtd.allFinite() && s.q5.allFinite();
}

}  // namespace

DflController::DflController(const Params& nominal, const ControllerGains& gains) : model_(nominal), gains_(gains) {}

Eigen::Vector3d DflController::origin(const Setpoint& sp) const {
  return gains_.origin == TwistOrigin::Setpoint ? sp.p : Eigen::Vector3d::Zero();
}

Vector6d DflController::spatialTwist(const State& s, const Eigen::Vector3d& o) {
  return stack<double>(s.w, Eigen::Vector3d(s.v - s.w.cross(s.p - o)));
}

Linearization DflController::linearize(const State& x, const Eigen::Vector4d& z, const Eigen::Vector3d& o,
                                       const Vector6d& vdot_bias, const Vector6d& qtdd_bias) const {
  Linearization lin;
  Input u;
  u.f = z;
  u.uv.setZero();  // the accelerations do not depend on u_v (M_B5 S_5 = 0)
  Accel acc = accelerationsAba<double>(model_, x, u);
  // The drift follows the observed motion: the model's accelerations plus the observed mismatch
  // (spatial about o: w_d += alpha_w, p_dd += alpha_o + alpha_w x (p - o)).
  const Eigen::Vector3d bw = vdot_bias.head<3>();
  acc.w_d += bw;
  acc.p_dd += Eigen::Vector3d(vdot_bias.tail<3>()) + bw.cross(Eigen::Vector3d(x.p - o));
  acc.qt_dd += qtdd_bias;
  lin.V = spatialTwist(x, o);
  lin.Vdot = spatialAcceleration<double>(x, acc, o);
  // Vddot_1 = d/dt Vdot_1(x, f, q5) along xdot, fdot = wbar, q5dot = u_v: one forward-mode
  // pass of the ABA with the seven directions above (exact; Vddot_1 is affine in w).
  StateT<Tan> js;
  js.p = driftOf<3, 1>(x.p, x.v);
  js.R = driftOf<3, 3>(x.R, Eigen::Matrix3d(skew<double>(x.w) * x.R));
  js.v = driftOf<3, 1>(x.v, acc.p_dd);
  js.w = driftOf<3, 1>(x.w, acc.w_d);
  js.qt = driftOf<6, 1>(x.qt, x.qtd);
  js.qtd = driftOf<6, 1>(x.qtd, acc.qt_dd);
  for (int i = 0; i < 2; ++i) js.q5(i) = Tan::variable(x.q5(i), 5 + i);
  InputT<Tan> ju;
  for (int i = 0; i < 4; ++i) ju.f(i) = Tan::variable(z(i), 1 + i);
  const AccelT<Tan> jacc = accelerationsAba<Tan>(model_, js, ju);
  const Vec6<Tan> Vd = spatialAcceleration<Tan>(js, jacc, o.cast<Tan>());
  for (int r = 0; r < 6; ++r) {
    lin.a(r) = Vd(r).d[0];
    for (int c = 0; c < 6; ++c) lin.B(r, c) = Vd(r).d[1 + c];
  }
  return lin;
}

Matrix6d DflController::baseArticulatedInertia(const State& x, const Eigen::Vector3d& o) const {
  const Eigen::Matrix<double, 12, 12> M = massMatrix(model_, x, o);
  const Matrix6d Mbb = M.topLeftCorner<6, 6>();
  const Matrix6d Mbt = M.topRightCorner<6, 6>();
  const Matrix6d Mtt = M.bottomRightCorner<6, 6>();
  return Mbb - Mbt * Mtt.ldlt().solve(Mbt.transpose());
}

KinematicReference DflController::kinematicReference(const Eigen::Matrix3d& R, const Eigen::Vector3d& x,
                                                     const Vector6d& zeta1, const Vector6d& zeta2,
                                                     const Eigen::Matrix3d& sp_R, const Eigen::Vector3d& sp_x,
                                                     const Vector6d& Kp) {
  using Mat4 = Eigen::Matrix4d;
  auto hat = [](const Vector6d& V) {
    Mat4 H = Mat4::Zero();
    H.topLeftCorner<3, 3>() = skew<double>(Eigen::Vector3d(V.head<3>()));
    H.topRightCorner<3, 1>() = V.tail<3>();
    return H;
  };
  Mat4 C = Mat4::Identity();
  C.topLeftCorner<3, 3>() = R;
  C.topRightCorner<3, 1>() = x;
  // Cdot = [zeta1] C, Cddot = ([zeta2] + [zeta1]^2) C (the kinematics (75) and (103)).
  const Mat4 H1 = hat(zeta1);
  const Mat4 C1 = H1 * C;
  const Mat4 C2 = (hat(zeta2) + H1 * H1) * C;
  Eigen::Matrix<J2, 4, 4> Cj;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      J2 j(C(r, c));
      j.c[1] = C1(r, c);
      j.c[2] = 0.5 * C2(r, c);
      Cj(r, c) = j;
    }
  // C_e^-1 and its transpose (constant set-point).
  Mat4 Ce_inv = Mat4::Identity();
  Ce_inv.topLeftCorner<3, 3>() = sp_R.transpose();
  Ce_inv.topRightCorner<3, 1>() = -sp_R.transpose() * sp_x;
  const Eigen::Matrix<J2, 4, 4> Ceinv = Ce_inv.cast<J2>();
  const Eigen::Matrix<J2, 4, 4> Ec = Ceinv * Cj - Eigen::Matrix<J2, 4, 4>::Identity();  // (86)
  const Eigen::Matrix<J2, 4, 4> A = Ceinv.transpose() * Ec * Cj.transpose();            // argument of (92)
  // P_se(3) (90) and the vee map, angular part first.
  const Mat3<J2> A11 = A.template topLeftCorner<3, 3>();
  const Mat3<J2> asym = J2(0.5) * (A11 - Mat3<J2>(A11.transpose()));
  Vec6<J2> P;
  P << vee<J2>(asym), A.template topRightCorner<3, 1>();
  KinematicReference ref;
  for (int i = 0; i < 6; ++i) {
    ref.zeta1e(i) = -Kp(i) * P(i).value();
    ref.zeta1e_dot(i) = -Kp(i) * P(i).derivative(1);
    ref.zeta1e_ddot(i) = -Kp(i) * P(i).derivative(2);
  }
  return ref;
}

Vector6d DflController::integrand(const State& measured, const Setpoint& sp) const {
  const Eigen::Vector3d o = origin(sp);
  const Vector6d V = spatialTwist(measured, o);
  const KinematicReference ref = kinematicReference(measured.R, Eigen::Vector3d(measured.p - o), V, Vector6d::Zero(),
                                                    sp.R, Eigen::Vector3d(sp.p - o), gains_.Kp);
  return ref.zeta1e - V;
}

DflController::Output DflController::compute(const State& measured, const Eigen::Vector4d& z, const Setpoint& sp,
                                             const Vector6d& integral_error, const Vector6d& vdot_bias,
                                             const Vector6d& qtdd_bias, const KinematicReference* outer) const {
  Output out;
  if (!allFinite(measured) || !z.allFinite() || !sp.p.allFinite() || !sp.R.allFinite() || !integral_error.allFinite() ||
      !vdot_bias.allFinite() || !qtdd_bias.allFinite()) {
    out.input_valid = false;
    out.guard_active = true;  // hold: zdot = 0, u_v = 0
    return out;
  }
  const Eigen::Vector3d o = origin(sp);
  // zeta_2 = the model's Vdot_1 corrected by the observed mismatch (linearize adds it).
  out.lin = linearize(measured, z, o, vdot_bias, qtdd_bias);
  const Linearization& lin = out.lin;
  out.ref = outer ? *outer
                  : kinematicReference(measured.R, Eigen::Vector3d(measured.p - o), lin.V, lin.Vdot, sp.R,
                                       Eigen::Vector3d(sp.p - o), gains_.Kp);
  const KinematicReference& ref = out.ref;
  out.integrand = ref.zeta1e - lin.V;
  // (108): v = zeta1e'' + Kd (zeta1e' - zeta2) + Ka (zeta1e - zeta1) + KI int(zeta1e - zeta1).
  out.v = ref.zeta1e_ddot + gains_.Kd_bar.cwiseProduct(ref.zeta1e_dot - lin.Vdot) +
          gains_.Ka_bar.cwiseProduct(out.integrand) + gains_.KI.cwiseProduct(integral_error);

  // (17): D_2 w = M_b (v - F_2), with D_2 = M_b B.
  const Matrix6d Mb = baseArticulatedInertia(measured, o);
  const Matrix6d D2 = Mb * lin.B;
  const Vector6d rhs = Mb * (out.v - lin.a);
  out.det_D2 = D2.determinant();
  Vector6d col_scale = Vector6d::Ones();
  col_scale.tail<2>().setConstant(1.0 / model_.fbar());
  const Matrix6d D2s = D2 * col_scale.asDiagonal();
  const Eigen::JacobiSVD<Matrix6d> svd(D2s, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vector6d sigma = svd.singularValues();
  out.rcond_D2 = sigma(0) > 0.0 ? sigma(5) / sigma(0) : 0.0;
  out.guard_active = !(z(3) >= gains_.f5_min) || !(out.rcond_D2 >= gains_.rcond_min);
  Vector6d w;
  if (!out.guard_active) {
    w = D2.partialPivLu().solve(rhs);
  } else if (gains_.guard_policy == GuardPolicy::Hold) {
    w.setZero();
  } else {
    // Damped least squares in the scaled columns: what = sum sigma_i/(sigma_i^2 + l^2) u_i.rhs v_i.
    const double lambda = gains_.dls_damping * sigma(0);
    const Vector6d ur = svd.matrixU().transpose() * rhs;
    Vector6d coef;
    for (int i = 0; i < 6; ++i) {
      const double den = sigma(i) * sigma(i) + lambda * lambda;
      coef(i) = den > 0.0 ? sigma(i) * ur(i) / den : 0.0;
    }
    w = col_scale.asDiagonal() * (svd.matrixV() * coef);
  }
  if (!w.allFinite()) {
    w.setZero();
    out.guard_active = true;
  }
  out.f_dot = w.head<4>();
  out.u_v = w.tail<2>();
  return out;
}

}  // namespace aerocosim::omni_mav
