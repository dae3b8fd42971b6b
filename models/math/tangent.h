#pragma once
/// @file
/// First-order forward-mode dual numbers with K tangent directions at once:
/// x = v + sum_k d_k eps_k (eps_i eps_j = 0). Evaluating a model templated on the scalar on
/// these gives its value and K exact directional derivatives in one pass (the same
/// information as K passes on first-order Taylor jets, models/math/jet.h, at a fraction of
/// the cost). Provided: + - * /, sin, cos, sincos, sqrt, atan2, and Eigen's NumTraits.

#include <array>
#include <cmath>

#include <Eigen/Core>

namespace aerocosim {

template <int K>
struct Tangent {
  double v = 0.0;
  std::array<double, K> d{};

  Tangent() = default;
  Tangent(double x) : v(x) {}  // NOLINT: constants promote implicitly, as in arithmetic
  /// The variable x with unit derivative along direction k.
  static Tangent variable(double x, int k, double dx = 1.0) {
    Tangent t(x);
    t.d[k] = dx;
    return t;
  }
  double value() const { return v; }

  Tangent& operator+=(const Tangent& o) {
    v += o.v;
    for (int k = 0; k < K; ++k) d[k] += o.d[k];
    return *this;
  }
  Tangent& operator-=(const Tangent& o) {
    v -= o.v;
    for (int k = 0; k < K; ++k) d[k] -= o.d[k];
    return *this;
  }
  Tangent& operator*=(const Tangent& o) { return *this = *this * o; }
  Tangent& operator/=(const Tangent& o) { return *this = *this / o; }

  friend Tangent operator+(Tangent a, const Tangent& b) { return a += b; }
  friend Tangent operator-(Tangent a, const Tangent& b) { return a -= b; }
  friend Tangent operator-(Tangent a) {
    a.v = -a.v;
    for (auto& x : a.d) x = -x;
    return a;
  }
  friend Tangent operator*(const Tangent& a, const Tangent& b) {
    Tangent r(a.v * b.v);
    for (int k = 0; k < K; ++k) r.d[k] = a.v * b.d[k] + a.d[k] * b.v;
    return r;
  }
  friend Tangent operator*(double s, Tangent a) {
    a.v *= s;
    for (auto& x : a.d) x *= s;
    return a;
  }
  friend Tangent operator*(Tangent a, double s) { return s * a; }
  friend Tangent operator/(const Tangent& a, const Tangent& b) {
    const double inv = 1.0 / b.v;
    Tangent r(a.v * inv);
    for (int k = 0; k < K; ++k) r.d[k] = (a.d[k] - r.v * b.d[k]) * inv;
    return r;
  }
  friend Tangent operator/(Tangent a, double s) { return a * (1.0 / s); }
  friend bool operator<(const Tangent& a, const Tangent& b) { return a.v < b.v; }
  friend bool operator>(const Tangent& a, const Tangent& b) { return a.v > b.v; }
};

template <int K>
void sincos(const Tangent<K>& a, Tangent<K>& s, Tangent<K>& c) {
  const double sv = std::sin(a.v), cv = std::cos(a.v);
  s = Tangent<K>(sv);
  c = Tangent<K>(cv);
  for (int k = 0; k < K; ++k) {
    s.d[k] = cv * a.d[k];
    c.d[k] = -sv * a.d[k];
  }
}
template <int K>
Tangent<K> sin(const Tangent<K>& a) {
  Tangent<K> s, c;
  sincos(a, s, c);
  return s;
}
template <int K>
Tangent<K> cos(const Tangent<K>& a) {
  Tangent<K> s, c;
  sincos(a, s, c);
  return c;
}
template <int K>
Tangent<K> sqrt(const Tangent<K>& a) {
  Tangent<K> r(std::sqrt(a.v));
  for (int k = 0; k < K; ++k) r.d[k] = a.d[k] / (2.0 * r.v);
  return r;
}
/// d atan2(y, x) = (x dy - y dx) / (x^2 + y^2).
template <int K>
Tangent<K> atan2(const Tangent<K>& y, const Tangent<K>& x) {
  Tangent<K> r(std::atan2(y.v, x.v));
  const double inv = 1.0 / (x.v * x.v + y.v * y.v);
  for (int k = 0; k < K; ++k) r.d[k] = (x.v * y.d[k] - y.v * x.d[k]) * inv;
  return r;
}
template <int K>
bool isExactlyZero(const Tangent<K>& a) {
  if (a.v != 0.0) return false;
  for (double x : a.d)
    if (x != 0.0) return false;
  return true;
}

}  // namespace aerocosim

namespace Eigen {

template <int K>
struct NumTraits<aerocosim::Tangent<K>> : NumTraits<double> {
  using Real = aerocosim::Tangent<K>;
  using NonInteger = aerocosim::Tangent<K>;
  using Nested = aerocosim::Tangent<K>;
  using Literal = aerocosim::Tangent<K>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = K + 1,
    AddCost = K + 1,
    MulCost = 2 * K + 1
  };
};

}  // namespace Eigen
