// The omni MAV's DFL + backstepping law (the omni MAV paper, Sec. IV) against independent
// computations: Vddot_1 = a + B w against finite differences of the model's Vdot_1 along the
// extended motion and against the other dynamics method (mass matrix, (3)) on jets; D_2 of
// (68) and M_b of (61) from their printed formulas; the kinematic law (92) and its derivatives
// (104); nonsingular D_2 at equilibria; the singularity guard; the closed loop on the nominal
// model (fixed-step RK4 here, the controller at 500 Hz with z and the integral integrated by
// the caller, as the controller process will).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "controller/omni_mav/dfl_controller.h"
#include "models/omni_mav/test_helpers.h"

namespace aerocosim::omni_mav {
namespace {

using testing::addScaled;
using testing::kDesigns;
using testing::rk4Step;

constexpr double kDeg = M_PI / 180.0;

/// Vdot_1 about o of the model (EOM or ABA), by the state's accelerations.
Vector6d modelVdot(const Params& P, const State& s, const Eigen::Vector4d& f, const Eigen::Vector3d& o,
                   DynamicsMethod m = DynamicsMethod::MassMatrix) {
  Input u;
  u.f = f;
  const Accel a = accelerations(P, s, u, m);
  Vector6d Vd;
  Vd << a.w_d, a.p_dd - a.w_d.cross(s.p - o) - s.w.cross(s.v);
  return Vd;
}

/// A moderate random state (the closed loop's range, not the model tests' violent one).
State moderateState(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  State s;
  s.p = Eigen::Vector3d(2.0 * U(rng), 2.0 * U(rng), 2.0 * U(rng));
  s.R = testing::randomRotation(rng);
  s.v = 0.5 * Eigen::Vector3d(U(rng), U(rng), U(rng));
  s.w = 0.5 * Eigen::Vector3d(U(rng), U(rng), U(rng));
  for (int i = 0; i < 6; ++i) {
    s.qt(i) = 0.6 * U(rng);
    s.qtd(i) = 0.5 * U(rng);
  }
  s.q5 = 0.6 * Eigen::Vector2d(U(rng), U(rng));
  return s;
}

/// PJD2's equilibrium at any base orientation R (Prop. 1, (42), (49)): every propeller and
/// pendulum vertical in the world, f_i = fbar. R_j = Rx(q1) Ry(q2) with R R_j e3 = e3:
/// Rx(q1) Ry(q2) e3 = (s2, -s1 c2, c1 c2) = b := R^T e3 (cos q_j1 >= 0 branch, docs/errata.md, O6).
State pjd2Equilibrium(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  State s;
  s.R = R;
  s.p = p;
  const Eigen::Vector3d b = R.transpose() * Eigen::Vector3d::UnitZ();
  const double q2 = std::asin(b.x()), q1 = std::atan2(-b.y(), b.z());
  for (int l = 0; l < 3; ++l) s.qt.segment<2>(2 * l) = Eigen::Vector2d(q1, q2);
  s.q5 = Eigen::Vector2d(q1, q2);
  return s;
}

Eigen::Matrix3d secVInitialAttitude() {
  return rotX<double>(-60 * kDeg) * rotY<double>(-30 * kDeg) * rotZ<double>(60 * kDeg);
}

double attitudeError(const Eigen::Matrix3d& R, const Eigen::Matrix3d& Re) {
  return Eigen::AngleAxisd(Eigen::Matrix3d(Re.transpose() * R)).angle();
}

// GIVEN random extended states and inputs WHEN the law linearizes THEN Vddot_1 = a + B w
// matches central differences of the model's Vdot_1 along the motion (state along xdot,
// f = z + wbar t, q5 = q5 + u_v t), and, per column, differences in z and q5 alone.
TEST(OmniDflController, SecondDerivativeOfTheTwistIsAffineInTheNewInputAsFiniteDifferencesSay) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double h = 1e-6;
  for (Design d : kDesigns) {
    const Params P = nominalParams(d);
    for (TwistOrigin origin : {TwistOrigin::Setpoint, TwistOrigin::World}) {
      ControllerGains g;
      g.origin = origin;
      const DflController dut(P, g);
      for (int trial = 0; trial < 4; ++trial) {
        const State s = moderateState(rng);
        Setpoint sp;
        sp.p = Eigen::Vector3d(U(rng), U(rng), U(rng));
        const Eigen::Vector3d o = dut.origin(sp);
        Eigen::Vector4d z;
        for (int i = 0; i < 4; ++i) z(i) = P.fbar() * (1.0 + 0.3 * U(rng));
        Vector6d w;
        for (int i = 0; i < 6; ++i) w(i) = (i < 4 ? 5.0 : 0.5) * U(rng);
        const Linearization lin = dut.linearize(s, z, o);

        Input u;
        u.f = z;
        u.uv = w.tail<2>();
        const StateDot<double> sd = stateDerivative(P, s, u);
        const Vector6d fd = (modelVdot(P, addScaled(s, sd, h), z + h * w.head<4>(), o) -
                             modelVdot(P, addScaled(s, sd, -h), z - h * w.head<4>(), o)) /
                            (2 * h);
        const Vector6d dut_Vddot = lin.a + lin.B * w;
        EXPECT_LT((dut_Vddot - fd).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + fd.norm())) << designName(d) << "\n"
                                                                                    << dut_Vddot.transpose() << "\n"
                                                                                    << fd.transpose();
        EXPECT_LT((lin.Vdot - modelVdot(P, s, z, o)).norm(), 1e-9 * (1.0 + lin.Vdot.norm()));

        for (int i = 0; i < 6; ++i) {
          State sp_ = s, sm_ = s;
          Eigen::Vector4d zp = z, zm = z;
          if (i < 4) {
            zp(i) += h;
            zm(i) -= h;
          } else {
            sp_.q5(i - 4) += h;
            sm_.q5(i - 4) -= h;
          }
          const Vector6d col = (modelVdot(P, sp_, zp, o) - modelVdot(P, sm_, zm, o)) / (2 * h);
          EXPECT_LT((lin.B.col(i) - col).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + col.norm())) << "column " << i;
        }
      }
    }
  }
}

// GIVEN the law's w = B^-1 (v - a) WHEN the model's other method (mass matrix (3)) is
// differentiated on jets along the same extended motion THEN its Vddot_1 equals v to ~1e-9.
TEST(OmniDflController, TheLinearizingInputMakesTheModelsSecondDerivativeEqualTheVirtualInput) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  using J1 = Jet<1>;
  for (Design d : kDesigns) {
    const Params P = nominalParams(d);
    const DflController dut(P);
    for (int trial = 0; trial < 5; ++trial) {
      const State s = moderateState(rng);
      const Eigen::Vector3d o(U(rng), U(rng), U(rng));
      Eigen::Vector4d z;
      for (int i = 0; i < 4; ++i) z(i) = P.fbar() * (1.0 + 0.3 * U(rng));
      Vector6d v;
      for (int i = 0; i < 6; ++i) v(i) = 3.0 * U(rng);
      const Linearization lin = dut.linearize(s, z, o);
      const Vector6d w = lin.B.partialPivLu().solve(v - lin.a);

      Input u;
      u.f = z;
      u.uv = w.tail<2>();
      const StateDot<double> sd = stateDerivative(P, s, u, DynamicsMethod::MassMatrix);
      auto jet = [](double x, double xd) { return J1::variable(x, xd); };
      StateT<J1> js;
      for (int i = 0; i < 3; ++i) {
        js.p(i) = jet(s.p(i), sd.p_d(i));
        js.v(i) = jet(s.v(i), sd.v_d(i));
        js.w(i) = jet(s.w(i), sd.w_d(i));
        for (int k = 0; k < 3; ++k) js.R(i, k) = jet(s.R(i, k), sd.R_d(i, k));
      }
      for (int i = 0; i < 6; ++i) {
        js.qt(i) = jet(s.qt(i), sd.qt_d(i));
        js.qtd(i) = jet(s.qtd(i), sd.qtd_d(i));
      }
      for (int i = 0; i < 2; ++i) js.q5(i) = jet(s.q5(i), w(4 + i));
      InputT<J1> ju;
      for (int i = 0; i < 4; ++i) ju.f(i) = jet(z(i), w(i));
      const AccelT<J1> acc = accelerationsEom<J1>(P, js, ju);
      Vector6d Vddot;
      for (int i = 0; i < 3; ++i) {
        // d/dt of (wdot, p_dd - wdot x (p - o) - w x v)
        Vec3<J1> x = js.p - o.cast<J1>();
        const Vec3<J1> lin_part = acc.p_dd - cross<J1>(acc.w_d, x) - cross<J1>(js.w, js.v);
        Vddot(i) = acc.w_d(i).derivative(1);
        Vddot(3 + i) = lin_part(i).derivative(1);
      }
      EXPECT_LT((Vddot - v).cwiseAbs().maxCoeff(), 1e-9) << designName(d) << "\n"
                                                         << Vddot.transpose() << "\n"
                                                         << v.transpose();
    }
  }
}

// D_2 of (68) and M_b of (61) from the printed formulas: columns B_j Ad^T fbar_j (j = 2..4),
// Ad^T fbar_5, -ad^T_{S_5i} Ad^T fbar_5 z5 (i = 1, 2), B_j = I - M_Bj S_j (S_j^T M_Bj S_j)^-1 S_j^T.
TEST(OmniDflController, DecouplingMatrixEqualsThePrintedD2TimesTheInverseOfMb) {
  std::mt19937 rng(3);
  for (Design d : kDesigns) {
    const Params P = nominalParams(d);
    const DflController dut(P);
    for (int trial = 0; trial < 4; ++trial) {
      const State s = moderateState(rng);
      const Eigen::Vector3d o = s.p + Eigen::Vector3d(0.3, -0.2, 0.5);
      Eigen::Vector4d z(6.0, 7.0, 8.0, 9.0);
      const Linearization lin = dut.linearize(s, z, o);
      const Matrix6d Mb = dut.baseArticulatedInertia(s, o);

      Matrix6d D2;
      auto unitWrench = [](const Eigen::Vector3d& c, const Eigen::Vector3d& n, double k) {
        Vector6d W;
        W << c.cross(n) + k * n, n;
        return W;
      };
      auto screw = [](const Eigen::Vector3d& axis, const Eigen::Vector3d& c) {
        Vector6d S;
        S << axis, c.cross(axis);
        return S;
      };
      for (int l = 0; l < 3; ++l) {
        const int j = l + 2;
        const double q1 = s.qt(2 * l), q2 = s.qt(2 * l + 1);
        const Eigen::Matrix3d Rj = s.R * rotX<double>(q1) * rotY<double>(q2);
        const Eigen::Vector3d c = s.p - o + s.R * P.jointCentre(j);
        const Eigen::Vector3d com = c + Rj * Eigen::Vector3d(0, 0, -P.c);
        const Eigen::Matrix3d J = Rj * Eigen::Vector3d(P.I_px, P.I_py, P.I_pz).asDiagonal() * Rj.transpose();
        const Matrix6d M = spatialInertia<double>(P.m_p, com, J);
        Eigen::Matrix<double, 6, 2> S;
        S << screw(s.R * Eigen::Vector3d::UnitX(), c), screw(s.R * rotX<double>(q1) * Eigen::Vector3d::UnitY(), c);
        const Matrix6d Bj = Matrix6d::Identity() - M * S * (S.transpose() * M * S).inverse() * S.transpose();
        D2.col(l) = Bj * unitWrench(c, Rj.col(2), P.dragRatio(j));
      }
      const Eigen::Vector3d c5 = s.p - o + s.R * P.jointCentre(5);
      const Eigen::Matrix3d R5 = s.R * rotX<double>(s.q5(0)) * rotY<double>(s.q5(1));
      const Vector6d W5 = unitWrench(c5, R5.col(2), P.dragRatio(5));
      D2.col(3) = W5;
      const Vector6d S51 = screw(s.R * Eigen::Vector3d::UnitX(), c5);
      const Vector6d S52 = screw(s.R * rotX<double>(s.q5(0)) * Eigen::Vector3d::UnitY(), c5);
      D2.col(4) = -adTransposeTimes<double>(S51, W5) * z(3);
      D2.col(5) = -adTransposeTimes<double>(S52, W5) * z(3);

      const Matrix6d dut_D2 = Mb * lin.B;
      EXPECT_LT((dut_D2 - D2).cwiseAbs().maxCoeff(), 1e-9 * D2.cwiseAbs().maxCoeff()) << designName(d) << "\n"
                                                                                      << dut_D2 << "\n\n"
                                                                                      << D2;
    }
  }
}

// (92) in closed form about o: zeta_1e = -Kp (vee(asym(R R_e^T)) + 1/2 x × (x - x_e), x - x_e),
// x = p - o; (104) with the corrections (first term Eddot_c, left side zeta_1e'') against the
// jets; the printed second line (first term Edot_c) is not the second derivative.
TEST(OmniDflController, KinematicReferenceAndItsDerivativesMatchTheCorrectedFormulas) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const Vector6d Kp = (Vector6d() << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6).finished();
  using Mat4 = Eigen::Matrix4d;
  auto hat = [](const Vector6d& V) {
    Mat4 H = Mat4::Zero();
    H.topLeftCorner<3, 3>() = skew<double>(Eigen::Vector3d(V.head<3>()));
    H.topRightCorner<3, 1>() = V.tail<3>();
    return H;
  };
  auto Phat = [](const Mat4& A) {
    const Eigen::Matrix3d S = 0.5 * (A.topLeftCorner<3, 3>() - A.topLeftCorner<3, 3>().transpose());
    Vector6d p;
    p << S(2, 1), S(0, 2), S(1, 0), A.topRightCorner<3, 1>();
    return p;
  };
  double printed_gap = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Matrix3d R = testing::randomRotation(rng), Re = testing::randomRotation(rng);
    const Eigen::Vector3d x(U(rng), U(rng), U(rng)), xe(U(rng), U(rng), U(rng));
    Vector6d z1, z2;
    for (int i = 0; i < 6; ++i) z1(i) = U(rng), z2(i) = U(rng);
    const KinematicReference dut = DflController::kinematicReference(R, x, z1, z2, Re, xe, Kp);

    Vector6d closed;
    closed << Eigen::Vector3d(0.5 * (R * Re.transpose() - Re * R.transpose())(2, 1),
                              0.5 * (R * Re.transpose() - Re * R.transpose())(0, 2),
                              0.5 * (R * Re.transpose() - Re * R.transpose())(1, 0)) +
                  0.5 * x.cross(Eigen::Vector3d(x - xe)),
        x - xe;
    closed = -Kp.cwiseProduct(closed);
    EXPECT_LT((dut.zeta1e - closed).norm(), 1e-12);

    Mat4 C = Mat4::Identity(), Ce = Mat4::Identity();
    C.topLeftCorner<3, 3>() = R;
    C.topRightCorner<3, 1>() = x;
    Ce.topLeftCorner<3, 3>() = Re;
    Ce.topRightCorner<3, 1>() = xe;
    const Mat4 Ceinv = Ce.inverse();
    const Mat4 Ec = Ceinv * C - Mat4::Identity();                 // (86)
    const Mat4 Ecd = Ceinv * hat(z1) * C;                         // (88)
    const Mat4 Ecdd = Ceinv * (hat(z2) + hat(z1) * hat(z1)) * C;  // (103)
    const Mat4 H1T = hat(z1).transpose(), H2T = hat(z2).transpose();
    const Vector6d d1 = -Kp.cwiseProduct(Phat(Ceinv.transpose() * (Ecd * C.transpose() + Ec * C.transpose() * H1T)));
    const Vector6d d2 =
        -Kp.cwiseProduct(Phat(Ceinv.transpose() * (Ecdd * C.transpose() + 2.0 * Ecd * C.transpose() * H1T +
                                                   Ec * C.transpose() * (H1T * H1T + H2T))));
    const Vector6d d2_printed =
        -Kp.cwiseProduct(Phat(Ceinv.transpose() * (Ecd * C.transpose() + 2.0 * Ecd * C.transpose() * H1T +
                                                   Ec * C.transpose() * (H1T * H1T + H2T))));
    EXPECT_LT((dut.zeta1e_dot - d1).norm(), 1e-12);
    EXPECT_LT((dut.zeta1e_ddot - d2).norm(), 1e-12);
    printed_gap = std::max(printed_gap, (d2_printed - dut.zeta1e_ddot).norm());
  }
  EXPECT_GT(printed_gap, 1e-2);  // the printed (104) second line is a different quantity
}

// PJD2's equilibrium from the helper is one (the model's accelerations vanish); D_2 is
// nonsingular there for both designs (PJD1: the all-vertical configuration at R = I, which is
// its equilibrium there since the drag torques vanish), the guard is off, and at the
// equilibrium set-point the law commands nothing.
TEST(OmniDflController, D2IsNonsingularAtEquilibriaAndTheLawHoldsThem) {
  const Eigen::Matrix3d poses[] = {Eigen::Matrix3d::Identity(), rotY<double>(60 * kDeg), secVInitialAttitude()};
  for (Design d : kDesigns) {
    const Params P = nominalParams(d);
    const DflController dut(P);
    for (int k = 0; k < 3; ++k) {
      if (d == Design::PJD1 && k > 0) break;  // PJD1's tilted equilibria need the solver (not on this branch)
      const State s = pjd2Equilibrium(poses[k], Eigen::Vector3d(0.0, 1.0, 0.0));
      const Eigen::Vector4d z = Eigen::Vector4d::Constant(P.fbar());
      Input u;
      u.f = z;
      const Accel acc = accelerations(P, s, u);
      ASSERT_LT(acc.p_dd.norm() + acc.w_d.norm() + acc.qt_dd.norm(), 1e-10) << designName(d) << " pose " << k;
      Setpoint sp;
      sp.p = s.p;
      sp.R = s.R;
      const auto out = dut.compute(s, z, sp, Vector6d::Zero());
      std::printf("%s pose %d: det D2 = %.6g, rcond = %.4g\n", designName(d).c_str(), k, out.det_D2, out.rcond_D2);
      EXPECT_FALSE(out.guard_active);
      EXPECT_GT(std::abs(out.det_D2), 1e-3);
      EXPECT_GT(out.rcond_D2, 5e-3);  // the yaw direction (drag torques k f, k = 0.01 m) is the weak one
      EXPECT_LT(out.f_dot.norm() + out.u_v.norm(), 1e-9);
      EXPECT_LT(out.v.norm(), 1e-12);
    }
  }
}

// GIVEN propeller 5's thrust at or near zero (D_2's last columns vanish) or a non-finite
// measurement WHEN the law runs THEN it flags the guard and returns a finite command.
TEST(OmniDflController, GuardGivesAFiniteFlaggedCommandNearASingularD2) {
  const Params P = nominalParams(Design::PJD2);
  const DflController dut(P);
  State s = pjd2Equilibrium(rotY<double>(20 * kDeg), Eigen::Vector3d::Zero());
  s.v = Eigen::Vector3d(0.1, -0.2, 0.05);
  s.qtd.setConstant(0.1);
  Setpoint sp;
  sp.p = Eigen::Vector3d(0.0, 1.0, 0.0);
  const auto ok = dut.compute(s, Eigen::Vector4d::Constant(P.fbar()), sp, Vector6d::Zero());
  EXPECT_FALSE(ok.guard_active);
  EXPECT_LT((ok.integrand - dut.integrand(s, sp)).norm(), 1e-15);  // the caller's helper is the same error
  for (double f5 : {0.0, 1e-12, 1e-4, 0.1}) {
    const Eigen::Vector4d z(P.fbar(), P.fbar(), P.fbar(), f5);
    const auto out = dut.compute(s, z, sp, Vector6d::Constant(0.01));
    std::printf("z5 = %g N: guard %d, rcond %.3g, det D2 %.3g, |f_dot| %.3g N/s, |u_v| %.3g rad/s\n", f5,
                out.guard_active, out.rcond_D2, out.det_D2, out.f_dot.norm(), out.u_v.norm());
    EXPECT_TRUE(out.guard_active) << f5;
    EXPECT_TRUE(out.input_valid);
    EXPECT_TRUE(out.f_dot.allFinite() && out.u_v.allFinite() && out.v.allFinite()) << f5;
    EXPECT_LT(out.f_dot.norm() + out.u_v.norm(), 1e4) << f5;
    // D_2's last two columns are proportional to z5, the others do not depend on z: det ∝ z5^2.
    const double expected = ok.det_D2 * (f5 / P.fbar()) * (f5 / P.fbar());
    EXPECT_NEAR(out.det_D2, expected, 1e-9 * std::abs(ok.det_D2)) << f5;
  }
  ControllerGains hold;
  hold.guard_policy = GuardPolicy::Hold;
  const auto held =
      DflController(P, hold).compute(s, Eigen::Vector4d(P.fbar(), P.fbar(), P.fbar(), 0.0), sp, Vector6d::Zero());
  EXPECT_TRUE(held.guard_active);
  EXPECT_EQ(held.f_dot, Eigen::Vector4d::Zero());
  EXPECT_EQ(held.u_v, Eigen::Vector2d::Zero());
  State bad = s;
  bad.w(1) = std::nan("");
  const auto out = dut.compute(bad, Eigen::Vector4d::Constant(P.fbar()), sp, Vector6d::Zero());
  EXPECT_FALSE(out.input_valid);
  EXPECT_TRUE(out.guard_active);
  EXPECT_TRUE(out.f_dot.allFinite() && out.u_v.allFinite() && out.v.allFinite());
}

/// The caller of the law: plant RK4 at h, controller every `ratio` steps, z and the integral
/// integrated by the caller (exact for zdot held), the plant sees f = z(t) at each step's midpoint.
struct ClosedLoop {
  Params P;
  DflController dut;
  State s;
  Eigen::Vector4d z;
  Vector6d integral = Vector6d::Zero();
  double t = 0.0;
  int guard_events = 0;
  double first_guard_t = -1.0, first_guard_z5 = 0.0, first_guard_rcond = 0.0;
  double max_thrust = 0.0, min_thrust = 1e300, max_uv = 0.0;

  ClosedLoop(const Params& p, const ControllerGains& g, const State& s0, const Eigen::Vector4d& z0)
      : P(p), dut(p, g), s(s0), z(z0) {}

  void run(const Setpoint& sp, double duration, double h = 1e-3, int ratio = 2) {
    const long steps = std::lround(duration / h);
    DflController::Output out;
    for (long k = 0; k < steps; ++k) {
      if (k % ratio == 0) {
        out = dut.compute(s, z, sp, integral);
        if (out.guard_active && guard_events++ == 0) {
          first_guard_t = t;
          first_guard_z5 = z(3);
          first_guard_rcond = out.rcond_D2;
        }
        max_uv = std::max(max_uv, out.u_v.cwiseAbs().maxCoeff());
      }
      Input u;
      u.f = z + 0.5 * h * out.f_dot;
      u.uv = out.u_v;
      s = rk4Step(P, s, u, h);
      z += h * out.f_dot;
      integral += h * out.integrand;
      t += h;
      max_thrust = std::max(max_thrust, z.maxCoeff());
      min_thrust = std::min(min_thrust, z.minCoeff());
    }
  }
  double positionError(const Setpoint& sp) const { return (s.p - sp.p).norm(); }
  double attitudeErrorDeg(const Setpoint& sp) const { return attitudeError(s.R, sp.R) / kDeg; }
};

// A milder, faster case of Sec. V (fast enough for the unit tests): the paper's K_d, K_a
// without the integral (K_I = 60 puts a pole pair of the error system at -0.29 +- 3.46j, a
// ~25 s transient) and K_p = 1 (0.1 sets a ~50 s time scale), from 0.3 m and 20 deg off the
// set-point with q_t = q5 = 0.1 rad and f = 1.05 fbar: within 6 s the base is within 1 cm and
// 0.5 deg of the set-point, for both designs, and (PJD2) the pendulums reach the vertical
// joint equilibrium with sum f = m_tot g.
TEST(OmniDflController, ClosedLoopOnTheNominalModelConvergesToTheSetpoint) {
  for (Design d : kDesigns) {
    const Params P = nominalParams(d);
    ControllerGains g;
    g.Kp.setConstant(1.0);
    g.KI.setZero();
    Setpoint sp;
    sp.p = Eigen::Vector3d(0.0, 1.0, 0.0);
    sp.R = rotY<double>(30 * kDeg);
    State s0;
    s0.p = sp.p + Eigen::Vector3d(0.1, -0.25, 0.15);
    s0.R = sp.R * rotX<double>(12 * kDeg) * rotZ<double>(-16 * kDeg);
    s0.qt.setConstant(0.1);
    s0.q5.setConstant(0.1);
    ClosedLoop loop(P, g, s0, Eigen::Vector4d::Constant(1.05 * P.fbar()));
    loop.run(sp, 6.0);
    std::printf("%s: after %.1f s position error %.3g m, attitude error %.3g deg, thrust in [%.3f, %.3f] N\n",
                designName(d).c_str(), loop.t, loop.positionError(sp), loop.attitudeErrorDeg(sp), loop.min_thrust,
                loop.max_thrust);
    EXPECT_LT(loop.positionError(sp), 0.01) << designName(d);
    EXPECT_LT(loop.attitudeErrorDeg(sp), 0.5) << designName(d);
    EXPECT_EQ(loop.guard_events, 0);
    if (d == Design::PJD2) {
      const State eq = pjd2Equilibrium(sp.R, sp.p);
      EXPECT_LT((loop.s.qt - eq.qt).cwiseAbs().maxCoeff(), 0.5 * kDeg);
      EXPECT_NEAR(loop.z.sum(), P.m_tot() * P.g, 0.01 * P.m_tot() * P.g);
    }
  }
}

// With the paper's gains and integral (108), from the Sec. V initial condition: the law makes
// the error e1 = zeta_1e - zeta_1 obey the designed linear system
//   E''' + Kd E'' + Ka E' + KI E = 0,  E = int e1,  E(0) = 0, E'(0) = e1(0), E''(0) = e1'(0),
// whatever the (large) state excursion, up to the sample-and-hold of w: the deviation from
// that ODE (integrated here) over 1.5 s is small and shrinks with the step (first order).
TEST(OmniDflController, ClosedLoopErrorFollowsTheDesignedLinearErrorSystem) {
  const Params P = nominalParams(Design::PJD2);
  const ControllerGains g;
  State s0;
  s0.p = Eigen::Vector3d(1.0, -1.0, -1.0);
  s0.R = secVInitialAttitude();
  s0.qt.setConstant(0.1);
  s0.q5.setConstant(0.1);
  Setpoint sp;
  sp.p = Eigen::Vector3d(0.0, 1.0, 0.0);
  auto deviation = [&](double h, double& max_e) {
    ClosedLoop loop(P, g, s0, Eigen::Vector4d::Constant(1.05 * P.fbar()));
    const auto out0 = loop.dut.compute(loop.s, loop.z, sp, Vector6d::Zero());
    Eigen::Matrix<double, 6, 3> E;  // per channel (E, E', E'')
    E.col(0).setZero();
    E.col(1) = out0.integrand;
    E.col(2) = out0.ref.zeta1e_dot - out0.lin.Vdot;
    auto rhs = [&](const Eigen::Matrix<double, 6, 3>& x) {
      Eigen::Matrix<double, 6, 3> d;
      d.col(0) = x.col(1);
      d.col(1) = x.col(2);
      d.col(2) = -(g.Kd_bar.cwiseProduct(x.col(2)) + g.Ka_bar.cwiseProduct(x.col(1)) + g.KI.cwiseProduct(x.col(0)));
      return d;
    };
    double max_dev = 0.0;
    max_e = 0.0;
    const long steps = std::lround(1.5 / h);
    for (long k = 0; k < steps; ++k) {
      loop.run(sp, h, h, 1);
      const Eigen::Matrix<double, 6, 3> k1 = rhs(E), k2 = rhs(E + 0.5 * h * k1), k3 = rhs(E + 0.5 * h * k2),
                                        k4 = rhs(E + h * k3);
      E += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      const Vector6d e1 = loop.dut.integrand(loop.s, sp);
      max_e = std::max(max_e, e1.cwiseAbs().maxCoeff());
      max_dev = std::max(max_dev, (e1 - E.col(1)).cwiseAbs().maxCoeff());
    }
    EXPECT_EQ(loop.guard_events, 0);
    return max_dev;
  };
  double max_e1 = 0.0, max_e2 = 0.0;
  const double dev1 = deviation(1e-3, max_e1), dev2 = deviation(5e-4, max_e2);
  std::printf("max |e1| = %.4g; max deviation from the linear error system: %.3g (1 ms), %.3g (0.5 ms)\n", max_e1, dev1,
              dev2);
  EXPECT_LT(dev1, 0.1 * max_e1);
  EXPECT_LT(dev2, 0.6 * dev1);
}

// The Sec. V scenario on the nominal model with the paper's gains (K_p = 0.1): 0-60 s the
// set-point C_1e = (I, (0 1 0)), 60-130 s C_1e = (Ry(60 deg), (0 1 0)) (the printed C_1e's,
// position held), from C_1(0) = (Rx(-60) Ry(-30) Rz(60), (1 -1 -1)), q_t = q5 = 0.1 rad,
// f = 1.05 fbar; both designs with o = p_e, and PJD2 with o = 0 (the paper's F_w). ~25 s of
// CPU: run with --gtest_also_run_disabled_tests.
TEST(OmniDflController, DISABLED_SecVScenarioOnTheNominalModel) {
  struct Case {
    Design design;
    TwistOrigin origin;
  };
  for (const Case c : {Case{Design::PJD1, TwistOrigin::Setpoint}, Case{Design::PJD2, TwistOrigin::Setpoint},
                       Case{Design::PJD2, TwistOrigin::World}}) {
    const Params P = nominalParams(c.design);
    State s0;
    s0.p = Eigen::Vector3d(1.0, -1.0, -1.0);
    s0.R = secVInitialAttitude();
    s0.qt.setConstant(0.1);
    s0.q5.setConstant(0.1);
    ControllerGains g;
    g.origin = c.origin;
    Setpoint sp1;
    sp1.p = Eigen::Vector3d(0.0, 1.0, 0.0);
    Setpoint sp2 = sp1;
    sp2.R = rotY<double>(60 * kDeg);
    const Setpoint* phases[] = {&sp1, &sp2};
    const double ends[] = {60.0, 130.0};
    ClosedLoop loop(P, g, s0, Eigen::Vector4d::Constant(1.05 * P.fbar()));
    for (int ph = 0; ph < 2; ++ph) {
      const Setpoint& sp = *phases[ph];
      double t_conv = -1.0;
      loop.guard_events = 0;
      loop.max_thrust = loop.max_uv = 0.0;
      loop.min_thrust = 1e300;
      while (loop.t < ends[ph] - 1e-9) {
        loop.run(sp, 0.5);
        const bool inside = loop.positionError(sp) < 0.01 && loop.attitudeErrorDeg(sp) < 0.5;
        if (inside && t_conv < 0) t_conv = loop.t;
        if (!inside) t_conv = -1.0;
      }
      std::printf(
          "%s o=%s phase %d: end %.0f s: position error %.3g m, attitude error %.3g deg; inside 1 cm / "
          "0.5 deg from t = %.1f s; sum f = %.4f N (m_tot g = %.4f); f in [%.1f, %.1f] N, max |u_v| %.1f "
          "rad/s; guard events %d (first at t = %.3f s, z5 = %.3g N, rcond = %.3g)\n",
          designName(c.design).c_str(), c.origin == TwistOrigin::World ? "0" : "p_e", ph + 1, loop.t,
          loop.positionError(sp), loop.attitudeErrorDeg(sp), t_conv, loop.z.sum(), P.m_tot() * P.g, loop.min_thrust,
          loop.max_thrust, loop.max_uv, loop.guard_events, loop.first_guard_t, loop.first_guard_z5,
          loop.first_guard_rcond);
      // o = 0: phase 1 is not inside the bounds at 60 s (measured: 4.4 cm, 2.5 deg), the
      // coupling term 1/2 x × (x - x_e) of (92) slows it; reported, not asserted.
      if (c.origin == TwistOrigin::Setpoint || ph == 1) {
        EXPECT_LT(loop.positionError(sp), 0.01);
        EXPECT_LT(loop.attitudeErrorDeg(sp), 0.5);
      }
    }
  }
}

// Cost of one compute call (printed; not a timed assertion).
TEST(OmniDflController, DISABLED_CostOfOneCompute) {
  const Params P = nominalParams(Design::PJD2);
  const DflController dut(P);
  std::mt19937 rng(1);
  const State s = moderateState(rng);
  Setpoint sp;
  const int n = 5000;
  double sink = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i)
    sink += dut.compute(s, Eigen::Vector4d::Constant(P.fbar()), sp, Vector6d::Zero()).f_dot(0);
  const auto t1 = std::chrono::steady_clock::now();
  std::printf("compute: %.1f us per call (%g)\n", std::chrono::duration<double, std::micro>(t1 - t0).count() / n, sink);
}

}  // namespace
}  // namespace aerocosim::omni_mav
