#pragma once
/// @file
/// Second-order forward-mode numbers in K directions: x = v + g.e + (1/2) e^T H e, with the
/// gradient g and the symmetric Hessian H (its lower triangle, packed) carried through every
/// operation. Evaluating a model templated on the scalar on these gives its value, gradient and
/// exact Hessian in the K variables in one pass; the throw planner gets the Hessian of its
/// Lagrangian this way (models/math/tangent.h is the first-order counterpart). Provided: + - * /,
/// sin, cos, sincos, sqrt, atan2 and Eigen's NumTraits, as for Tangent.

#include <array>
#include <cmath>

#include <Eigen/Core>

namespace aerocosim {

template <int K>
struct HyperDual {
  static constexpr int kPacked = K * (K + 1) / 2;
  /// Where H(i, j), i >= j, sits in h.
  static constexpr int at(int i, int j) { return i * (i + 1) / 2 + j; }

  double v = 0.0;
  std::array<double, K> g{};
  std::array<double, kPacked> h{};

  HyperDual() = default;
  HyperDual(double x) : v(x) {}  // NOLINT: constants promote implicitly, as in arithmetic
  /// The variable x with derivative dx along direction k (and no curvature).
  static HyperDual variable(double x, int k, double dx = 1.0) {
    HyperDual t(x);
    t.g[k] = dx;
    return t;
  }
  double value() const { return v; }
  double hessian(int i, int j) const { return i >= j ? h[at(i, j)] : h[at(j, i)]; }

  /// f(a) from f(v), f'(v), f''(v): g = f' g_a, H = f' H_a + f'' g_a g_a^T.
  static HyperDual chain(const HyperDual& a, double f, double df, double ddf) {
    HyperDual r(f);
    for (int i = 0; i < K; ++i) r.g[i] = df * a.g[i];
    for (int i = 0, e = 0; i < K; ++i)
      for (int j = 0; j <= i; ++j, ++e) r.h[e] = df * a.h[e] + ddf * a.g[i] * a.g[j];
    return r;
  }

  HyperDual& operator+=(const HyperDual& o) {
    v += o.v;
    for (int k = 0; k < K; ++k) g[k] += o.g[k];
    for (int e = 0; e < kPacked; ++e) h[e] += o.h[e];
    return *this;
  }
  HyperDual& operator-=(const HyperDual& o) {
    v -= o.v;
    for (int k = 0; k < K; ++k) g[k] -= o.g[k];
    for (int e = 0; e < kPacked; ++e) h[e] -= o.h[e];
    return *this;
  }
  HyperDual& operator*=(const HyperDual& o) { return *this = *this * o; }
  HyperDual& operator/=(const HyperDual& o) { return *this = *this / o; }

  friend HyperDual operator+(HyperDual a, const HyperDual& b) { return a += b; }
  friend HyperDual operator-(HyperDual a, const HyperDual& b) { return a -= b; }
  friend HyperDual operator-(HyperDual a) { return -1.0 * a; }
  /// (ab)'' = a b'' + b a'' + a' b'^T + b' a'^T.
  friend HyperDual operator*(const HyperDual& a, const HyperDual& b) {
    HyperDual r(a.v * b.v);
    for (int k = 0; k < K; ++k) r.g[k] = a.v * b.g[k] + a.g[k] * b.v;
    for (int i = 0, e = 0; i < K; ++i)
      for (int j = 0; j <= i; ++j, ++e) r.h[e] = a.v * b.h[e] + b.v * a.h[e] + a.g[i] * b.g[j] + b.g[i] * a.g[j];
    return r;
  }
  friend HyperDual operator*(double s, HyperDual a) {
    a.v *= s;
    for (auto& x : a.g) x *= s;
    for (auto& x : a.h) x *= s;
    return a;
  }
  friend HyperDual operator*(HyperDual a, double s) { return s * a; }
  friend HyperDual operator/(const HyperDual& a, const HyperDual& b) {
    const double inv = 1.0 / b.v;
    return a * chain(b, inv, -inv * inv, 2.0 * inv * inv * inv);
  }
  friend HyperDual operator/(HyperDual a, double s) { return a * (1.0 / s); }
  friend bool operator<(const HyperDual& a, const HyperDual& b) { return a.v < b.v; }
  friend bool operator>(const HyperDual& a, const HyperDual& b) { return a.v > b.v; }
};

template <int K>
void sincos(const HyperDual<K>& a, HyperDual<K>& s, HyperDual<K>& c) {
  const double sv = std::sin(a.v), cv = std::cos(a.v);
  s = HyperDual<K>::chain(a, sv, cv, -sv);
  c = HyperDual<K>::chain(a, cv, -sv, -cv);
}
template <int K>
HyperDual<K> sin(const HyperDual<K>& a) {
  return HyperDual<K>::chain(a, std::sin(a.v), std::cos(a.v), -std::sin(a.v));
}
template <int K>
HyperDual<K> cos(const HyperDual<K>& a) {
  return HyperDual<K>::chain(a, std::cos(a.v), -std::sin(a.v), -std::cos(a.v));
}
template <int K>
HyperDual<K> sqrt(const HyperDual<K>& a) {
  const double r = std::sqrt(a.v);
  return HyperDual<K>::chain(a, r, 0.5 / r, -0.25 / (r * a.v));
}
/// atan2(y, x) with its partials: f_y = x / r^2, f_x = -y / r^2, f_yy = -2xy / r^4 = -f_xx,
/// f_xy = (y^2 - x^2) / r^4.
template <int K>
HyperDual<K> atan2(const HyperDual<K>& y, const HyperDual<K>& x) {
  const double r2 = x.v * x.v + y.v * y.v, inv2 = 1.0 / r2, inv4 = inv2 * inv2;
  const double fy = x.v * inv2, fx = -y.v * inv2;
  const double fyy = -2.0 * x.v * y.v * inv4, fxx = -fyy, fxy = (y.v * y.v - x.v * x.v) * inv4;
  HyperDual<K> r(std::atan2(y.v, x.v));
  for (int k = 0; k < K; ++k) r.g[k] = fy * y.g[k] + fx * x.g[k];
  for (int i = 0, e = 0; i < K; ++i)
    for (int j = 0; j <= i; ++j, ++e)
      r.h[e] = fy * y.h[e] + fx * x.h[e] + fyy * y.g[i] * y.g[j] + fxx * x.g[i] * x.g[j] +
               fxy * (x.g[i] * y.g[j] + y.g[i] * x.g[j]);
  return r;
}
template <int K>
bool isExactlyZero(const HyperDual<K>& a) {
  if (a.v != 0.0) return false;
  for (double x : a.g)
    if (x != 0.0) return false;
  for (double x : a.h)
    if (x != 0.0) return false;
  return true;
}

}  // namespace aerocosim

namespace Eigen {

template <int K>
struct NumTraits<aerocosim::HyperDual<K>> : NumTraits<double> {
  using Real = aerocosim::HyperDual<K>;
  using NonInteger = aerocosim::HyperDual<K>;
  using Nested = aerocosim::HyperDual<K>;
  using Literal = aerocosim::HyperDual<K>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = K * (K + 3) / 2 + 1,
    AddCost = K * (K + 3) / 2 + 1,
    MulCost = 2 * K * (K + 3) + 1
  };
};

}  // namespace Eigen
