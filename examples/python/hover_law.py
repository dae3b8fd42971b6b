"""A hover law for the PVTOL aerial manipulator with a rigid joint at the PVTOL's centre of mass
(case RC), in the simplest form that holds it: a PID on the position of the joint point P_M gives
the acceleration the thrust must produce, which sets the thrust and the PVTOL angle theta1 to aim
it; a PD on theta1 gives the PVTOL torque, a PD with gravity compensation on the link angle
theta12 the motor torque. Pure math: no bus, no clock (hover_controller.py feeds it). The same
law as examples/java/HoverLaw.java.

Conventions (docs/equations.md): plane x-z, NED (z down, gravity +z); thrust -u_t z1 at P_G, so
with R(theta1) = [[c, s], [-s, c]] it accelerates the vehicle by (-sin theta1, -cos theta1) u_t / m.
Nominal parameters of Table III of B. Yuksel, A. Franchi, "PVTOL Aerial Manipulators with a Rigid
or an Elastic Joint: Analysis, Control, and Comparison", 2016, HAL hal-01388462 (the law does not
know the true ones).
"""

import math

# Table III, nominal.
G = 9.81  # [m/s^2]
MASS = 1.00 + 0.20 + 0.30  # [kg] PVTOL + motor + link
J1 = 0.028  # [kg m^2] PVTOL inertia
ARM_INERTIA = 0.30 * 0.2 * 0.2 + 0.004 + 0.4101  # [kg m^2] link about P_M + reflected motor
LINK_GRAVITY = 0.30 * G * 0.2  # [Nm] m2 g |d2|: the link's weight torque at theta12 = 90 deg
DG_X = 0.01  # [m] thrust line offset: moment dG_x u_t on the PVTOL

# Gains: position 2 rad/s, PVTOL angle 25 rad/s, link 8 rad/s (each well inside the one below).
KP_POS, KD_POS, KI_POS = 4.0, 3.6, 1.0
KP_ATT, KD_ATT = 625.0, 50.0
KP_ARM, KD_ARM = 64.0, 16.0


class HoverLaw:
    """The set-point: P_M at (x, z) [m] and the link at theta12 [rad], at rest."""

    def __init__(self, x, z, theta12):
        self.x_ref, self.z_ref, self.theta12_ref = x, z, theta12
        self._integral_x = self._integral_z = 0.0

    def inputs(self, p, v, theta1, theta1_dot, theta2, theta2_dot, dt):
        """[u_t (N), u_r (Nm), tau (Nm)] from the measured P_M position and velocity [m, m/s],
        the PVTOL angle and rate theta1 [rad, rad/s] and the link angle and rate relative to the
        PVTOL theta2 [rad, rad/s]; dt [s] is the time since the last call (for the integral)."""
        ex, ez = p[0] - self.x_ref, p[1] - self.z_ref
        self._integral_x += ex * dt
        self._integral_z += ez * dt
        ax = -KP_POS * ex - KD_POS * v[0] - KI_POS * self._integral_x
        az = -KP_POS * ez - KD_POS * v[1] - KI_POS * self._integral_z
        # -sin(theta1) u_t = m ax, -cos(theta1) u_t = m (az - g)
        ut = MASS * math.hypot(ax, G - az)
        theta1_ref = math.atan2(-ax, G - az)
        theta12, theta12_dot = theta1 + theta2, theta1_dot + theta2_dot
        tau = ARM_INERTIA * (-KP_ARM * (theta12 - self.theta12_ref) - KD_ARM * theta12_dot) + LINK_GRAVITY * math.sin(
            theta12)
        # J1 theta1'' = dG_x u_t + u_r - tau
        ur = J1 * (-KP_ATT * (theta1 - theta1_ref) - KD_ATT * theta1_dot) - DG_X * ut + tau
        return [ut, ur, tau]
