#pragma once
/// @file
/// State, input and accelerations of the omnidirectional MAV (the omni MAV paper, (1)-(4)), generic in
/// the scalar, plus rotation/quaternion helpers.
///
/// State (frames as in docs/omni_mav.md):
///   p    [m]      base CoM (= base frame origin) position, world frame
///   R    [-]      base orientation, world <- base (R maps base-frame vectors to world)
///   v    [m/s]    base CoM linear velocity, world frame (= pdot)
///   w    [rad/s]  base angular velocity, WORLD frame (Rdot = [w] R); body frame w_b = R^T w
///   qt   [rad]    passive joint angles (q21, q22, q31, q32, q41, q42)
///   qtd  [rad/s]  their rates
///   q5   [rad]    actuated joint angles (q51, q52); q5dot = u_v
/// Input: f = (f2, f3, f4, f5) [N] thrust magnitudes, u_v = (u_v1, u_v2) [rad/s] servo rates.
/// Accelerations: p_dd [m/s^2] (world), w_d [rad/s^2] (world; body: R^T w_d, since
/// d/dt (R^T w) = R^T wdot), qt_dd [rad/s^2].
/// The paper's twist V_1^0 = (w, v - w × p) is the spatial (right-invariant) twist; it is
/// derived from (p, R, v, w), never stored.
///
/// Quaternions are Hamilton, scalar first, (w, x, y, z), unit, rotating base -> world (the
/// same R); the world-frame rate is qdot = 1/2 (0, w) ⊗ q = 1/2 q ⊗ (0, w_b).

#include <algorithm>
#include <cmath>

#include "models/omni_mav/spatial.h"

namespace aerocosim::omni_mav {

template <typename T>
struct StateT {
  Vec3<T> p = Vec3<T>::Zero();
  Mat3<T> R = Mat3<T>::Identity();
  Vec3<T> v = Vec3<T>::Zero();
  Vec3<T> w = Vec3<T>::Zero();
  Vec6<T> qt = Vec6<T>::Zero();
  Vec6<T> qtd = Vec6<T>::Zero();
  Vec2<T> q5 = Vec2<T>::Zero();

  Vec3<T> angularVelocityBody() const { return R.transpose() * w; }
  void setAngularVelocityBody(const Vec3<T>& w_b) { w = R * w_b; }
};

template <typename T>
struct InputT {
  Vec4<T> f = Vec4<T>::Zero();   ///< [N] (f2, f3, f4, f5)
  Vec2<T> uv = Vec2<T>::Zero();  ///< [rad/s] (u_v1, u_v2) = q5dot
};

template <typename T>
struct AccelT {
  Vec3<T> p_dd = Vec3<T>::Zero();   ///< [m/s^2] base CoM acceleration, world
  Vec3<T> w_d = Vec3<T>::Zero();    ///< [rad/s^2] base angular acceleration, world
  Vec6<T> qt_dd = Vec6<T>::Zero();  ///< [rad/s^2] passive joints

  Vec3<T> angularAccelerationBody(const Mat3<T>& R) const { return R.transpose() * w_d; }
};

/// Time derivative of the state: (pdot, Rdot, vdot, wdot, qtdot, qtddot, q5dot).
template <typename T>
struct StateDot {
  Vec3<T> p_d;
  Mat3<T> R_d;  ///< [w] R
  Vec3<T> v_d;  ///< = p_dd
  Vec3<T> w_d;
  Vec6<T> qt_d;   ///< = qtd
  Vec6<T> qtd_d;  ///< = qt_dd
  Vec2<T> q5_d;   ///< = u_v
};

/// R of a unit quaternion (w, x, y, z) (normalized here, so any nonzero q is accepted).
template <typename T>
Mat3<T> rotationFromQuaternion(const Vec4<T>& q_in) {
  using std::sqrt;
  const Vec4<T> q = q_in / sqrt(q_in.squaredNorm());
  const T w = q(0), x = q(1), y = q(2), z = q(3);
  Mat3<T> R;
  R << T(1.0) - T(2.0) * (y * y + z * z), T(2.0) * (x * y - w * z), T(2.0) * (x * z + w * y), T(2.0) * (x * y + w * z),
      T(1.0) - T(2.0) * (x * x + z * z), T(2.0) * (y * z - w * x), T(2.0) * (x * z - w * y), T(2.0) * (y * z + w * x),
      T(1.0) - T(2.0) * (x * x + y * y);
  return R;
}

/// Unit quaternion (w, x, y, z), w >= 0, of a rotation matrix (double only).
inline Vec4<double> quaternionFromRotation(const Mat3<double>& R) {
  Vec4<double> q;
  const double tr = R.trace();
  if (tr > 0.0) {
    const double s = 2.0 * std::sqrt(1.0 + tr);
    q << 0.25 * s, (R(2, 1) - R(1, 2)) / s, (R(0, 2) - R(2, 0)) / s, (R(1, 0) - R(0, 1)) / s;
  } else if (R(0, 0) > R(1, 1) && R(0, 0) > R(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + R(0, 0) - R(1, 1) - R(2, 2));
    q << (R(2, 1) - R(1, 2)) / s, 0.25 * s, (R(0, 1) + R(1, 0)) / s, (R(0, 2) + R(2, 0)) / s;
  } else if (R(1, 1) > R(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + R(1, 1) - R(0, 0) - R(2, 2));
    q << (R(0, 2) - R(2, 0)) / s, (R(0, 1) + R(1, 0)) / s, 0.25 * s, (R(1, 2) + R(2, 1)) / s;
  } else {
    const double s = 2.0 * std::sqrt(1.0 + R(2, 2) - R(0, 0) - R(1, 1));
    q << (R(1, 0) - R(0, 1)) / s, (R(0, 2) + R(2, 0)) / s, (R(1, 2) + R(2, 1)) / s, 0.25 * s;
  }
  if (q(0) < 0.0) q = -q;
  return q / q.norm();
}

/// qdot = 1/2 (0, w) ⊗ q for the WORLD-frame angular velocity w.
template <typename T>
Vec4<T> quaternionRateWorld(const Vec4<T>& q, const Vec3<T>& w) {
  Vec4<T> d;
  d << -(w(0) * q(1) + w(1) * q(2) + w(2) * q(3)), w(0) * q(0) + w(1) * q(3) - w(2) * q(2),
      w(1) * q(0) + w(2) * q(1) - w(0) * q(3), w(2) * q(0) + w(0) * q(2) - w(1) * q(1);
  return T(0.5) * d;
}

/// The project's one roll, pitch, yaw [rad]: R = Rx(roll) Ry(pitch) Rz(yaw), as in Sec. V of the
/// omni paper. A scenario's rpy_deg, the probes' --rpy and the export's roll, pitch, yaw columns
/// all mean this (docs/architecture.md).
template <typename T>
Mat3<T> rotationFromRpy(const T& roll, const T& pitch, const T& yaw) {
  return rotX<T>(roll) * rotY<T>(pitch) * rotZ<T>(yaw);
}

/// The inverse of rotationFromRpy, pitch in [-pi/2, pi/2]: R(0,2) = sin(pitch),
/// R(1,2) = -sin(roll) cos(pitch), R(2,2) = cos(roll) cos(pitch), R(0,1) = -cos(pitch) sin(yaw),
/// R(0,0) = cos(pitch) cos(yaw).
inline Eigen::Vector3d rollPitchYawOf(const Mat3<double>& R) {
  return {std::atan2(-R(1, 2), R(2, 2)), std::asin(std::clamp(R(0, 2), -1.0, 1.0)), std::atan2(-R(0, 1), R(0, 0))};
}

}  // namespace aerocosim::omni_mav
