#include "controller/omni_mav/closed_loop.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "models/omni_mav/equilibrium.h"
#include "models/omni_mav/model.h"

namespace aerocosim::omni_mav {
namespace {

constexpr int kN = 36;     // closed-loop state
constexpr int kNoise = 6;  // beta
using VecN = Eigen::Matrix<double, kN, 1>;
using Input6 = Eigen::Matrix<double, kNoise, 1>;

/// The closed loop about one equilibrium (see the header for the coordinates).
class LoopLinearization {
 public:
  LoopLinearization(const Params& P, const Equilibrium& e, const Eigen::Matrix3d& R, const ControllerGains& g)
      : P_(P), law_(P, g), f_e_(e.f_e) {
    s0_.p = Eigen::Vector3d::Zero();
    s0_.R = R;
    s0_.qt = e.q_te;
    s0_.q5 = e.q_5e;
    sp_.p = s0_.p;
    sp_.R = R;
  }

  State stateOf(const VecN& x) const {
    State s = s0_;
    s.p += x.segment<3>(0);
    const Eigen::Vector3d th = x.segment<3>(3);
    const double a = th.norm();
    if (a > 0) s.R = Eigen::AngleAxisd(a, th / a).toRotationMatrix() * s0_.R;
    s.v = x.segment<3>(6);
    s.w = x.segment<3>(9);
    s.qt += x.segment<6>(12);
    s.qtd = x.segment<6>(18);
    s.q5 += x.segment<2>(24);
    return s;
  }

  /// x' with the input noise beta. theta' = w holds to first order about w = 0.
  VecN derivative(const VecN& x, const Input6& beta) const {
    const State s = stateOf(x);
    const Eigen::Vector4d z = f_e_ + x.segment<4>(26);
    const DflController::Output out = law_.compute(s, z, sp_, x.segment<6>(30));
    Input in;
    in.f = z + beta.head<4>();
    in.uv = out.u_v + beta.tail<2>();
    const Accel acc = accelerations(P_, s, in);
    VecN d;
    d << s.v, s.w, acc.p_dd, acc.w_d, s.qtd, acc.qt_dd, in.uv, out.f_dot, out.integrand;
    return d;
  }

  /// Each propeller axis at x (world), stacked.
  Eigen::Matrix<double, 12, 1> axes(const VecN& x) const {
    const auto props = propellers(P_, stateOf(x));
    Eigen::Matrix<double, 12, 1> a;
    for (int i = 0; i < 4; ++i) a.segment<3>(3 * i) = props[i].axis;
    return a;
  }

 private:
  const Params& P_;
  DflController law_;
  Eigen::Vector4d f_e_;
  State s0_;
  Setpoint sp_;
};

/// Central differences of f about 0, column by column.
template <int Rows, int Cols, typename F>
Eigen::Matrix<double, Rows, Cols> jacobian(F f) {
  constexpr double h = 1e-6;
  Eigen::Matrix<double, Rows, Cols> J;
  for (int i = 0; i < Cols; ++i) {
    Eigen::Matrix<double, Cols, 1> d = Eigen::Matrix<double, Cols, 1>::Zero();
    d[i] = h;
    J.col(i) = (f(d) - f(-d)) / (2.0 * h);
  }
  return J;
}

}  // namespace

/// With A = U T U^H (complex Schur), Y = U^H X U solves T Y + Y T^H = -U^H Q U, element by
/// element from the bottom right (Bartels-Stewart).
Eigen::MatrixXd stationaryCovariance(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q) {
  const Eigen::ComplexSchur<Eigen::MatrixXd> schur(A);
  const Eigen::MatrixXcd& T = schur.matrixT();
  const Eigen::MatrixXcd& U = schur.matrixU();
  const Eigen::MatrixXcd C = U.adjoint() * Q.cast<std::complex<double>>() * U;
  const int n = static_cast<int>(A.rows());
  Eigen::MatrixXcd Y = Eigen::MatrixXcd::Zero(n, n);
  for (int i = n - 1; i >= 0; --i)
    for (int j = n - 1; j >= 0; --j) {
      std::complex<double> r = -C(i, j);
      for (int k = i + 1; k < n; ++k) r -= T(i, k) * Y(k, j);
      for (int k = j + 1; k < n; ++k) r -= Y(i, k) * std::conj(T(j, k));
      Y(i, j) = r / (T(i, i) + std::conj(T(j, j)));
    }
  return (U * Y * U.adjoint()).real();
}

double noiseIntensity(double l, double k, bool held_per_step, double h) {
  if (!held_per_step) return l * l;
  const double a = std::exp(-k * h);
  const double var = l * l * (1.0 - a) * (1.0 - a) / (k * k * (1.0 - a * a));
  return 2.0 * k * var;  // the white intensity with the same stationary variance var = q / 2k
}

ClosedLoop analyzeClosedLoop(const Params& P, const Eigen::Matrix3d& R, const ControllerGains& gains, double noise_k,
                             double noise_intensity) {
  ClosedLoop out;
  const Equilibrium e = equilibrium(P, R);
  out.equilibrium_exists = e.exists;
  if (!e.exists) return out;
  const LoopLinearization lin(P, e, R, gains);
  const Input6 no_noise = Input6::Zero();
  const auto A = jacobian<kN, kN>([&](const VecN& d) { return lin.derivative(d, no_noise); });
  const auto B = jacobian<kN, kNoise>([&](const Input6& d) { return lin.derivative(VecN::Zero(), d); });

  const Eigen::EigenSolver<Eigen::Matrix<double, kN, kN>> es(A);
  out.max_real_part = -1e300;
  for (int i = 0; i < kN; ++i) {
    const std::complex<double> l = es.eigenvalues()[i];
    out.max_real_part = std::max(out.max_real_part, l.real());
    if (l.imag() < 0.0) continue;  // its conjugate is listed
    const Eigen::Matrix<std::complex<double>, kN, 1> v = es.eigenvectors().col(i).normalized();
    ClosedLoopMode m;
    m.eigenvalue = l;
    m.damping = std::abs(l) > 0 ? -l.real() / std::abs(l) : 1.0;
    m.base = v.segment<12>(0).squaredNorm();
    m.pendula = v.segment<12>(12).squaredNorm();
    m.servos = v.segment<2>(24).squaredNorm();
    m.thrusts = v.segment<4>(26).squaredNorm();
    m.integral = v.segment<6>(30).squaredNorm();
    out.modes.push_back(m);
  }
  std::sort(out.modes.begin(), out.modes.end(),
            [](const ClosedLoopMode& a, const ClosedLoopMode& b) { return a.eigenvalue.real() > b.eigenvalue.real(); });
  if (out.max_real_part >= 0.0) return out;  // no stationary spread

  constexpr int M = kN + kNoise;
  Eigen::MatrixXd Ab = Eigen::MatrixXd::Zero(M, M), Q = Eigen::MatrixXd::Zero(M, M);
  Ab.topLeftCorner(kN, kN) = A;
  Ab.topRightCorner(kN, kNoise) = B;
  for (int j = 0; j < kNoise; ++j) {
    Ab(kN + j, kN + j) = -noise_k;
    Q(kN + j, kN + j) = noise_intensity;
  }
  const Eigen::MatrixXd Pc = stationaryCovariance(Ab, Q);
  const auto sd = [&](int i) { return std::sqrt(std::max(0.0, Pc(i, i))); };
  for (int i = 0; i < 3; ++i) {
    out.position_std_m[i] = sd(i);
    out.attitude_std_rad[i] = sd(3 + i);
  }
  for (int i = 0; i < 6; ++i) out.joint_std_rad[i] = sd(12 + i);
  for (int i = 0; i < 2; ++i) out.servo_std_rad[i] = sd(24 + i);
  for (int i = 0; i < 4; ++i) out.thrust_std_n[i] = sd(26 + i);
  const Eigen::Matrix<double, 12, 1> a0 = lin.axes(VecN::Zero());
  const auto Ja = jacobian<12, kN>([&](const VecN& d) { return Eigen::Matrix<double, 12, 1>(lin.axes(d) - a0); });
  const Eigen::Matrix<double, 12, 12> Paxes = Ja * Pc.topLeftCorner(kN, kN) * Ja.transpose();
  for (int i = 0; i < 4; ++i) out.tilt_std_rad[i] = std::sqrt(std::max(0.0, Paxes.block<3, 3>(3 * i, 3 * i).trace()));
  return out;
}

}  // namespace aerocosim::omni_mav
