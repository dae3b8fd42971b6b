#pragma once
/// @file
/// Spatial (screw) algebra of the omni MAV paper, Sec. II-B, generic in the scalar (double or Jet).
/// Twists V = (omega, v_o) and wrenches W = (n_o, f) are 6-vectors with the ANGULAR part
/// FIRST (the paper's Ad_C = [[R, 0], [[p] R, R]] and fbar_i = (0 0 k_i 0 0 1)); spatial
/// quantities are expressed in an inertial frame (world axes, a fixed origin o):
/// v_o is the velocity of the body point passing through o, n_o the moment about o.

#include <Eigen/Core>

#include "models/math/jet.h"
#include "models/math/jet_eigen.h"

namespace aerocosim::omni_mav {

template <typename T>
using Vec2 = Eigen::Matrix<T, 2, 1>;
template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Vec4 = Eigen::Matrix<T, 4, 1>;
template <typename T>
using Vec6 = Eigen::Matrix<T, 6, 1>;
template <typename T>
using Mat3 = Eigen::Matrix<T, 3, 3>;
template <typename T>
using Mat6 = Eigen::Matrix<T, 6, 6>;

/// [x], the cross-product matrix: [x] y = x × y.
template <typename T>
Mat3<T> skew(const Vec3<T>& x) {
  Mat3<T> S;
  S << T(0.0), -x(2), x(1), x(2), T(0.0), -x(0), -x(1), x(0), T(0.0);
  return S;
}

template <typename T>
Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return Vec3<T>(a(1) * b(2) - a(2) * b(1), a(2) * b(0) - a(0) * b(2), a(0) * b(1) - a(1) * b(0));
}

template <typename T>
Mat3<T> rotX(const T& angle) {
  T s, c;
  sincos(angle, s, c);
  Mat3<T> R;
  R << T(1.0), T(0.0), T(0.0), T(0.0), c, -s, T(0.0), s, c;
  return R;
}
template <typename T>
Mat3<T> rotY(const T& angle) {
  T s, c;
  sincos(angle, s, c);
  Mat3<T> R;
  R << c, T(0.0), s, T(0.0), T(1.0), T(0.0), -s, T(0.0), c;
  return R;
}
template <typename T>
Mat3<T> rotZ(const T& angle) {
  T s, c;
  sincos(angle, s, c);
  Mat3<T> R;
  R << c, -s, T(0.0), s, c, T(0.0), T(0.0), T(0.0), T(1.0);
  return R;
}

template <typename T>
Vec6<T> stack(const Vec3<T>& top, const Vec3<T>& bottom) {
  Vec6<T> x;
  x << top, bottom;
  return x;
}

/// ad_V X = [V, X] = (w × w', w × v' + v × w') for V = (w, v), X = (w', v').
template <typename T>
Vec6<T> adTimes(const Vec6<T>& V, const Vec6<T>& X) {
  const Vec3<T> w = V.template head<3>(), v = V.template tail<3>();
  const Vec3<T> wx = X.template head<3>(), vx = X.template tail<3>();
  return stack<T>(cross<T>(w, wx), Vec3<T>(cross<T>(w, vx) + cross<T>(v, wx)));
}

/// ad_V^T W for a wrench W = (n, f): (-w × n - v × f, -w × f).
template <typename T>
Vec6<T> adTransposeTimes(const Vec6<T>& V, const Vec6<T>& W) {
  const Vec3<T> w = V.template head<3>(), v = V.template tail<3>();
  const Vec3<T> n = W.template head<3>(), f = W.template tail<3>();
  return stack<T>(Vec3<T>(-cross<T>(w, n) - cross<T>(v, f)), Vec3<T>(-cross<T>(w, f)));
}

/// Spatial inertia about o of a body of mass m with CoM at x (relative to o) and rotational
/// inertia J about its CoM, world axes: M = [[J - m [x]^2, m [x]], [-m [x], m I]]
/// (= Ad_{C^-1}^T diag(J_body, m I) Ad_{C^-1}, Table I's M_Bj^0).
template <typename T>
Mat6<T> spatialInertia(const T& m, const Vec3<T>& x, const Mat3<T>& J) {
  const Mat3<T> X = skew<T>(x);
  Mat6<T> M;
  M.template topLeftCorner<3, 3>() = J - m * (X * X);
  M.template topRightCorner<3, 3>() = m * X;
  M.template bottomLeftCorner<3, 3>() = -m * X;
  M.template bottomRightCorner<3, 3>() = m * Mat3<T>::Identity();
  return M;
}

/// Wrench about o of a force f applied at the point x (relative to o) plus a free torque n.
template <typename T>
Vec6<T> wrenchAt(const Vec3<T>& x, const Vec3<T>& f, const Vec3<T>& n) {
  return stack<T>(Vec3<T>(cross<T>(x, f) + n), f);
}

/// Unit screw of a revolute joint with axis a (unit) through the point c: (a, c × a).
template <typename T>
Vec6<T> revoluteScrew(const Vec3<T>& axis, const Vec3<T>& c) {
  return stack<T>(axis, cross<T>(c, axis));
}

/// In-place solve of A x = b for a symmetric positive definite A (Gaussian elimination without
/// pivoting, stable for SPD), generic in the scalar; b becomes x.
template <typename T, int N>
void solveSpd(Eigen::Matrix<T, N, N> A, Eigen::Matrix<T, N, 1>& b) {
  for (int k = 0; k < N; ++k) {
    for (int i = k + 1; i < N; ++i) {
      const T f = A(i, k) / A(k, k);
      for (int j = k + 1; j < N; ++j) A(i, j) -= f * A(k, j);
      b(i) -= f * b(k);
    }
  }
  for (int i = N - 1; i >= 0; --i) {
    T acc = b(i);
    for (int j = i + 1; j < N; ++j) acc -= A(i, j) * b(j);
    b(i) = acc / A(i, i);
  }
}

}  // namespace aerocosim::omni_mav
