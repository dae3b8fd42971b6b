/**
 * A hover law for the PVTOL aerial manipulator with a rigid joint at the PVTOL's centre of mass
 * (case RC), in the simplest form that holds it: a PID on the position of the joint point P_M
 * gives the acceleration the thrust must produce, which sets the thrust and the PVTOL angle
 * theta1 to aim it; a PD on theta1 gives the PVTOL torque, a PD with gravity compensation on the
 * link angle theta12 the motor torque. Pure math: no bus, no clock (HoverController feeds it).
 *
 * Conventions (docs/equations.md): plane x-z, NED (z down, gravity +z); thrust -u_t z1 at P_G,
 * so with R(theta1) = [[c, s], [-s, c]] it accelerates the vehicle by (-sin theta1, -cos theta1) u_t / m.
 * Nominal parameters of Table III (the law does not know the true ones).
 */
public final class HoverLaw {
  // Table III, nominal.
  static final double G = 9.81;                      // [m/s^2]
  static final double MASS = 1.00 + 0.20 + 0.30;     // [kg] PVTOL + motor + link
  static final double J1 = 0.028;                    // [kg m^2] PVTOL inertia
  static final double ARM_INERTIA = 0.30 * 0.2 * 0.2 + 0.004 + 0.4101;  // [kg m^2] link about P_M + reflected motor
  static final double LINK_GRAVITY = 0.30 * G * 0.2;  // [Nm] m2 g |d2|: the link's weight torque at theta12 = 90 deg
  static final double DG_X = 0.01;                   // [m] thrust line offset: moment dG_x u_t on the PVTOL

  // Gains: position 2 rad/s, PVTOL angle 25 rad/s, link 8 rad/s (each well inside the one below).
  static final double KP_POS = 4.0, KD_POS = 3.6, KI_POS = 1.0;
  static final double KP_ATT = 625.0, KD_ATT = 50.0;
  static final double KP_ARM = 64.0, KD_ARM = 16.0;

  /** The set-point: P_M at (x, z) [m] and the link at theta12 [rad], at rest. */
  final double xRef, zRef, theta12Ref;
  private double integralX = 0.0, integralZ = 0.0;

  HoverLaw(double x, double z, double theta12) {
    xRef = x;
    zRef = z;
    theta12Ref = theta12;
  }

  /**
   * The inputs [u_t (N), u_r (Nm), tau (Nm)] from the measured P_M position and velocity [m, m/s],
   * PVTOL angle and rate theta1 [rad, rad/s] and link angle and rate relative to the PVTOL
   * theta2 [rad, rad/s]; dt [s] is the time since the last call (for the integral).
   */
  double[] inputs(double[] p, double[] v, double theta1, double theta1Dot, double theta2, double theta2Dot,
                  double dt) {
    final double ex = p[0] - xRef, ez = p[1] - zRef;
    integralX += ex * dt;
    integralZ += ez * dt;
    final double ax = -KP_POS * ex - KD_POS * v[0] - KI_POS * integralX;
    final double az = -KP_POS * ez - KD_POS * v[1] - KI_POS * integralZ;
    // -sin(theta1) u_t = m ax, -cos(theta1) u_t = m (az - g)
    final double ut = MASS * Math.hypot(ax, G - az);
    final double theta1Ref = Math.atan2(-ax, G - az);
    final double theta12 = theta1 + theta2, theta12Dot = theta1Dot + theta2Dot;
    final double tau = ARM_INERTIA * (-KP_ARM * (theta12 - theta12Ref) - KD_ARM * theta12Dot)
        + LINK_GRAVITY * Math.sin(theta12);
    // J1 theta1'' = dG_x u_t + u_r - tau
    final double ur = J1 * (-KP_ATT * (theta1 - theta1Ref) - KD_ATT * theta1Dot) - DG_X * ut + tau;
    return new double[] {ut, ur, tau};
  }
}
