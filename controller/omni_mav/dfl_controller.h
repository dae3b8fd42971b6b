#pragma once
/// @file
/// DFL + backstepping controller on SE(3) of the omnidirectional MAV, the omni MAV paper (Ali,
/// Gabellieri, Franchi), Sec. IV: Theorem 1 (precompensator (16), linearizing feedback (17)),
/// Proposition 2 (backstepping (92)-(105)), Remark 3 (integral term (108)), gains of Sec. V.
/// Pure math: Eigen and the omni model only (no bus, no logging, no files).
///
/// Extended state xbar = (measured plant state, z). The precompensator (16) makes the four
/// thrusts a controller state, z = f, zdot = wbar; the new input is w = (wbar, u_v) with
/// q5dot = u_v. The caller (the controller process) owns z and the integral of (108) and
/// integrates them: z += h * f_dot, integral += h * integrand.
///
/// Output and frames. h_y = V_1 = (omega, v_o), the spatial (right-invariant) twist of the
/// base, angular part first, world axes, about a FIXED inertial origin o (see
/// models/omni_mav/kinematics.h): omega = s.w, v_o = s.v - s.w x (s.p - o). The
/// spatial twist depends on o; the controller takes o = the set-point position p_e by default
/// (so the kinematic law (92) has no position term in its angular part and does not depend
/// on where the world origin is), or o = 0, the paper's F_w literally. Poses C = (R, p - o)
/// and C_e = (R_e, p_e - o) are taken about the same o. With a set-point step of p_e the
/// origin moves with it; the caller's integral then refers to the new origin (the Sec. V
/// scenario never moves p_e). det D2 does not depend on o.
///
/// Linearization. Vdot_1 = F_1 + M_b^-1 D_1 u depends on the state, on f and on q5 only
/// (M_B5 S_5 = 0, models/omni_mav/eom.h); so along the extended motion, with f(s) = z + wbar s and
/// q5(s) = q5 + u_v s, Vddot_1 = a(xbar) + B(xbar) w exactly. a and B are computed by
/// forward-mode differentiation of the articulated-body algorithm of Sec. IV-C
/// (models/omni_mav/aba.h), one pass on first-order duals with seven directions
/// (models/math/tangent.h): a is the derivative along (xdot, 0), column i of B the derivative along
/// the unit direction of w_i with the state frozen. Mapping
/// to the paper's (67)-(68): a = F_2, B = M_b^-1 D_2, M_b = M_bb - M_bt M_tt^-1 M_bt^T (61)
/// (= the base's articulated inertia M_1^A of (24)), so (17) w = D_2^-1 M_b (-F_2 + v)
/// = B^-1 (v - a). D_2's printed columns (68) are checked against M_b B in the tests.
///
/// Backstepping (92)-(105), with x = p - o, x_e = p_e - o:
///   zeta_1e = -K_p Phat((C_e^-1)^T E_c C^T), E_c = C_e^-1 C - I
///           = -K_p (vee(asym(R R_e^T)) + 1/2 x × (x - x_e),  x - x_e)        (closed form)
///   v = zeta_1e'' + Kd_bar (zeta_1e' - zeta_2) + Ka_bar (zeta_1e - zeta_1) + K_I int(zeta_1e - zeta_1)
/// zeta_1e' and zeta_1e'' are computed on second-order jets of C(t) with Cdot = [zeta_1] C and
/// Cddot = ([zeta_2] + [zeta_1]^2) C (exact; no numerical differentiation).
///
/// Printed formulas checked (errata in docs/errata.md, derivations in the tests):
///  - (104), second line: the left side is zeta_1e'' and its first term is Eddot_c (C_1^0)^T
///    (printed Edot_c (C_1^0)^T): zeta_1e'' = -K_p Phat(C_e^-T (Eddot_c C^T + 2 Edot_c C^T [zeta_1]^T
///    + E_c C^T (([zeta_1]^T)^2 + [zeta_2]^T))).
///  - (107): e_2 := e_1' = zeta_1e' - zeta_2 (printed e_2 := zeta_1'); only then is (A - BK) of
///    (21) the error system.
///  - (98)-(99): Vdot_1 = Phat^T L zeta_1 (91) holds for any zeta_1, so with zeta_1 != zeta_1e
///    it carries the cross term Phat^T L (zeta_1 - zeta_1e), which (97)-(100) do not cancel;
///    (99) "< 0" does not follow as written. The law (105) is still locally asymptotically
///    stabilizing (an exponentially stable linear error system in cascade with the
///    exponentially stable kinematic loop (93)). (93)'s last form also drops L.
///  - Sec. V: LQR on (107) with Q = 1e-4 I_12, R = 1e-4 I_6 gives, per channel, Ka_bar = 1,
///    Kd_bar = sqrt(3), not 14.9433, 5.5576. With K_I = 60 the error system
///    s^3 + 5.5576 s^2 + 14.9433 s + 60 has poles -4.98 and -0.29 +- 3.46j (damping 0.084):
///    a lightly damped ~25 s transient of the inner loop.
///  - (68): D_2 as printed is right (B_j Ad^T fbar_j, Ad^T fbar_5, -ad^T_{S_5i} Ad^T fbar_5 z_5).
///  - (92) depends on the origin o through the 1/2 x × (x - x_e) term of its angular part (with
///    o = 0 far from the vehicle, attitude and position commands couple); hence o = p_e here.

#include <Eigen/Core>

#include "models/omni_mav/model.h"

namespace aerocosim::omni_mav {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Which fixed inertial point the spatial twist (and the pose error) are taken about.
enum class TwistOrigin {
  Setpoint,  ///< o = p_e, the set-point position (default)
  World,     ///< o = 0, the paper's F_w
};

/// What the law commands while the singularity guard is active.
enum class GuardPolicy {
  DampedLeastSquares,  ///< w from a damped least-squares solve of (17) (default; keeps controlling)
  Hold,                ///< zdot = 0, u_v = 0 (thrusts and servo angles frozen)
};

/// Gains (diagonals of the 6 x 6 matrices; rows angular first, then linear) and guard settings.
struct ControllerGains {
  Vector6d Kp = Vector6d::Constant(0.1);          ///< [1/s] kinematic controller (92)
  Vector6d Kd_bar = Vector6d::Constant(5.5576);   ///< [1/s] (105), Sec. V
  Vector6d Ka_bar = Vector6d::Constant(14.9433);  ///< [1/s^2] (105), Sec. V
  Vector6d KI = Vector6d::Constant(60.0);         ///< [1/s^3] integral term (108), Sec. V
  TwistOrigin origin = TwistOrigin::Setpoint;
  /// Singularity guard (D_2's last two columns are proportional to z5, (68)): active when
  /// z5 < f5_min [N] or when the reciprocal condition number of D_2 diag(1,1,1,1,1/fbar,1/fbar)
  /// (columns in wrench per newton) is below rcond_min.
  double f5_min = 0.2;
  double rcond_min = 1e-5;
  /// Under the guard, w solves D_2 w = M_b (v - a) by damped least squares in the scaled
  /// columns with damping lambda = dls_damping * sigma_max.
  double dls_damping = 0.05;
  GuardPolicy guard_policy = GuardPolicy::DampedLeastSquares;
};

/// The desired base pose C_1e (world frame): position [m] and orientation (world <- base).
struct Setpoint {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
};

/// Vddot_1 = a + B w at one extended state, with the lower derivatives there (all about o).
struct Linearization {
  Vector6d V = Vector6d::Zero();     ///< zeta_1 = V_1 [rad/s, m/s]
  Vector6d Vdot = Vector6d::Zero();  ///< zeta_2 = Vdot_1 from the model at (x, z, q5)
  Vector6d a = Vector6d::Zero();     ///< F_2 (67)
  Matrix6d B = Matrix6d::Zero();     ///< M_b^-1 D_2; columns: wbar (4, per N/s), u_v (2, per rad/s)
};

/// zeta_1e of (92) and its first two time derivatives (104) along Cdot = [zeta_1] C,
/// zeta_1dot = zeta_2.
struct KinematicReference {
  Vector6d zeta1e = Vector6d::Zero();
  Vector6d zeta1e_dot = Vector6d::Zero();
  Vector6d zeta1e_ddot = Vector6d::Zero();
};

class DflController {
 public:
  /// nominal: the parameters the law believes (design included: PJD2 adds the spring).
  explicit DflController(const Params& nominal, const ControllerGains& gains = {});

  const Params& model() const { return model_; }
  const ControllerGains& gains() const { return gains_; }

  /// The origin o [m] used for the set-point sp.
  Eigen::Vector3d origin(const Setpoint& sp) const;

  /// a and B (exact, jets on the ABA) at the state x with thrusts z [N], about origin o.
  /// vdot_bias, qtdd_bias: observed mismatch of the base's spatial acceleration (about o) and of
  /// the joints' accelerations, added to the model's accelerations in the drift direction (the
  /// state along its observed motion).
  Linearization linearize(const State& x, const Eigen::Vector4d& z, const Eigen::Vector3d& o,
                          const Vector6d& vdot_bias = Vector6d::Zero(),
                          const Vector6d& qtdd_bias = Vector6d::Zero()) const;
  /// M_b of (61) about o (Schur complement of the mass matrix of (3)).
  Matrix6d baseArticulatedInertia(const State& x, const Eigen::Vector3d& o) const;

  /// (92) and (104), computed exactly on second-order jets of C(t). C = (R, x) with x = p - o;
  /// zeta1, zeta2: the actual V_1, Vdot_1 about o; sp_R, sp_x: the set-point, x_e = p_e - o.
  static KinematicReference kinematicReference(const Eigen::Matrix3d& R, const Eigen::Vector3d& x,
                                               const Vector6d& zeta1, const Vector6d& zeta2,
                                               const Eigen::Matrix3d& sp_R, const Eigen::Vector3d& sp_x,
                                               const Vector6d& Kp);

  struct Output {
    Eigen::Vector4d f_dot = Eigen::Vector4d::Zero();  ///< [N/s] wbar = zdot (16)
    Eigen::Vector2d u_v = Eigen::Vector2d::Zero();    ///< [rad/s] servo rates q5dot
    Vector6d v = Vector6d::Zero();                    ///< virtual input (108) [rad/s^3, m/s^3]
    Vector6d integrand = Vector6d::Zero();            ///< zeta_1e - zeta_1, to integrate
    bool guard_active = false;                        ///< near-singular D_2 (or invalid input): damped command
    bool input_valid = true;                          ///< false: a non-finite input; the command is zero
    double det_D2 = 0.0;                              ///< det D_2 (SI units, independent of o)
    double rcond_D2 = 0.0;                            ///< sigma_min / sigma_max of D_2 diag(1,1,1,1,1/fbar,1/fbar)
    Linearization lin;
    KinematicReference ref;
  };

  /// One evaluation of (17) with (108). measured: the plant state (pose, twist, joints, q5);
  /// z: the precompensator state (thrusts) [N]; integral_error: the caller's integral of
  /// `integrand` [rad, m]. Always finite.
  /// vdot_bias: an estimate of Vdot_1(true) - Vdot_1(nominal model) about o [rad/s^2, m/s^2]
  /// (the caller's disturbance observer; zero: the nominal model's zeta_2). It is added to
  /// zeta_2 wherever zeta_2 enters (104) and (108). qtdd_bias: the same for the joints'
  /// accelerations q_t'' [rad/s^2]. Both also enter a = F_2 through the drift of the state
  /// (a = d/dt Vdot_1 along the observed motion, not the nominal model's): where the nominal
  /// pendula are not in equilibrium (PJD2's spring at a tilted attitude) the nominal drift
  /// gives a jerk bias that (108) could only absorb in its integral, i.e. as a pose offset.
  /// outer: the kinematic command of an outer loop that runs apart (the cascade of two
  /// processes), used in place of (92) and (104) at the measured state; nullptr: computed here.
  Output compute(const State& measured, const Eigen::Vector4d& z, const Setpoint& sp, const Vector6d& integral_error,
                 const Vector6d& vdot_bias = Vector6d::Zero(), const Vector6d& qtdd_bias = Vector6d::Zero(),
                 const KinematicReference* outer = nullptr) const;

  /// zeta_1e - zeta_1 at the measured state (what the caller integrates for (108)).
  Vector6d integrand(const State& measured, const Setpoint& sp) const;

  /// V_1 about o from the state: (w, v - w x (p - o)).
  static Vector6d spatialTwist(const State& s, const Eigen::Vector3d& o);

 private:
  Params model_;
  ControllerGains gains_;
};

}  // namespace aerocosim::omni_mav
