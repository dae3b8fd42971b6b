#pragma once
/// @file
/// Truncated Taylor series in time ("jets"): x(t0 + s) = sum_k c[k] s^k, k = 0..N.
/// Evaluating a model on jets gives its exact time derivatives x^(k) = k! c[k]
/// (Taylor-mode automatic differentiation), which the DFL controllers and the
/// trajectory generators use instead of numerical differentiation.
///
/// The coefficients are doubles, or any scalar with the same arithmetic (S): the throw planner
/// runs the flatness map on jets of Tangent numbers (models/math/tangent.h) to get the exact
/// first derivatives of states and inputs with respect to the flat outputs' derivatives.

#include <array>
#include <cmath>
#include <type_traits>

namespace aerocosim {

template <int N, typename S = double>
struct Jet {
  static constexpr int kOrder = N;
  using Scalar = S;
  std::array<S, N + 1> c{};

  Jet() = default;
  Jet(double v) { c[0] = S(v); }  // NOLINT: constants promote implicitly, as in arithmetic
  template <typename T = S, typename = std::enable_if_t<!std::is_same_v<T, double>>>
  // NOLINTNEXTLINE: so do the coefficients' own scalars
  Jet(const S& v) {
    c[0] = v;
  }
  /// A jet with value v and first derivative d (time itself is Jet(t, 1)).
  static Jet variable(double v, double d) {
    Jet j(v);
    if constexpr (N >= 1) j.c[1] = S(d);
    return j;
  }
  const S& value() const { return c[0]; }
  /// k-th time derivative x^(k) = k! c[k].
  S derivative(int k) const {
    double f = 1.0;
    for (int i = 2; i <= k; ++i) f *= i;
    return f * c[k];
  }
  /// The same series cut at order M <= N. Every operation here but timeDerivative computes a
  /// coefficient from its operands' coefficients of the same or lower order only, in the same
  /// order of operations at any N, so arithmetic on the cut jets gives the first M + 1
  /// coefficients bit for bit (what controller/common/taylor_expansion.h relies on).
  template <int M>
  Jet<M, S> truncated() const {
    static_assert(M <= N, "a jet cannot be extended by truncation");
    Jet<M, S> t;
    for (int k = 0; k <= M; ++k) t.c[k] = c[k];
    return t;
  }
  /// The jet of dx/dt, truncated (its highest coefficient is unknown and left 0).
  Jet timeDerivative() const {
    Jet d;
    for (int k = 0; k < N; ++k) d.c[k] = (k + 1) * c[k + 1];
    return d;
  }

  Jet& operator+=(const Jet& o) {
    for (int k = 0; k <= N; ++k) c[k] += o.c[k];
    return *this;
  }
  Jet& operator-=(const Jet& o) {
    for (int k = 0; k <= N; ++k) c[k] -= o.c[k];
    return *this;
  }
  Jet& operator*=(const Jet& o) {
    *this = *this * o;
    return *this;
  }
  Jet& operator/=(const Jet& o) {
    *this = *this / o;
    return *this;
  }

  friend Jet operator+(Jet a, const Jet& b) { return a += b; }
  friend Jet operator-(Jet a, const Jet& b) { return a -= b; }
  friend Jet operator-(Jet a) {
    for (auto& v : a.c) v = -v;
    return a;
  }
  friend Jet operator*(const Jet& a, const Jet& b) {
    Jet r;
    for (int k = 0; k <= N; ++k)
      for (int j = 0; j <= k; ++j) r.c[k] += a.c[j] * b.c[k - j];
    return r;
  }
  friend Jet operator*(double s, Jet a) {
    for (auto& v : a.c) v *= s;
    return a;
  }
  friend Jet operator*(Jet a, double s) { return s * a; }
  friend Jet operator/(const Jet& a, const Jet& b) {
    Jet r;
    for (int k = 0; k <= N; ++k) {
      S acc = a.c[k];
      for (int j = 1; j <= k; ++j) acc -= b.c[j] * r.c[k - j];
      r.c[k] = acc / b.c[0];
    }
    return r;
  }
  friend Jet operator/(Jet a, double s) {
    for (auto& v : a.c) v /= s;
    return a;
  }
  friend bool operator<(const Jet& a, const Jet& b) { return a.c[0] < b.c[0]; }
  friend bool operator>(const Jet& a, const Jet& b) { return a.c[0] > b.c[0]; }
};

/// sin and cos together (each recurrence needs the other).
template <int N, typename S>
void sincos(const Jet<N, S>& a, Jet<N, S>& s, Jet<N, S>& co) {
  using std::cos;
  using std::sin;
  s = Jet<N, S>();
  co = Jet<N, S>();
  s.c[0] = sin(a.c[0]);
  co.c[0] = cos(a.c[0]);
  for (int k = 1; k <= N; ++k) {
    S ss(0.0), cc(0.0);
    for (int j = 1; j <= k; ++j) {
      ss += j * a.c[j] * co.c[k - j];
      cc -= j * a.c[j] * s.c[k - j];
    }
    s.c[k] = ss / k;
    co.c[k] = cc / k;
  }
}
template <int N, typename S>
Jet<N, S> sin(const Jet<N, S>& a) {
  Jet<N, S> s, c;
  sincos(a, s, c);
  return s;
}
template <int N, typename S>
Jet<N, S> cos(const Jet<N, S>& a) {
  Jet<N, S> s, c;
  sincos(a, s, c);
  return c;
}
template <int N, typename S>
Jet<N, S> sqrt(const Jet<N, S>& a) {
  using std::sqrt;
  Jet<N, S> r;
  r.c[0] = sqrt(a.c[0]);
  for (int k = 1; k <= N; ++k) {
    S acc = a.c[k];
    for (int j = 1; j < k; ++j) acc -= r.c[j] * r.c[k - j];
    r.c[k] = acc / (2.0 * r.c[0]);
  }
  return r;
}

/// atan2 on jets: phi' = (x y' - y x') / (x^2 + y^2), integrated term by term.
template <int N, typename S>
Jet<N, S> atan2(const Jet<N, S>& y, const Jet<N, S>& x) {
  using std::atan2;
  const Jet<N, S> rate = (x * y.timeDerivative() - y * x.timeDerivative()) / (x * x + y * y);
  Jet<N, S> phi;
  phi.c[0] = atan2(y.c[0], x.c[0]);
  for (int k = 1; k <= N; ++k) phi.c[k] = rate.c[k - 1] / k;
  return phi;
}

inline void sincos(double a, double& s, double& c) {
  s = std::sin(a);
  c = std::cos(a);
}
inline double value(double x) { return x; }
template <int N>
double value(const Jet<N>& x) {
  return x.c[0];
}
inline bool isExactlyZero(double x) { return x == 0.0; }
template <int N, typename S>
bool isExactlyZero(const Jet<N, S>& x) {
  for (const S& v : x.c)
    if (!isExactlyZero(v)) return false;
  return true;
}

}  // namespace aerocosim
