// The omni MAV's closed loop linearized at an equilibrium (controller/omni_mav/closed_loop.h):
// the covariance solver against closed forms, and the modes against what the law is built to
// give (the error system (107) with (108) and the kinematic loop (93)), at the Sec. V attitudes.
#include <random>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "controller/omni_mav/closed_loop.h"

namespace aerocosim::omni_mav {
namespace {

TEST(OmniClosedLoop, StationaryCovarianceSolvesTheLyapunovEquation) {
  // Scalar Ornstein-Uhlenbeck: x' = -k x + w, intensity q: var = q / 2k.
  Eigen::MatrixXd a(1, 1), q(1, 1);
  a << -45.0;
  q << 0.01;
  EXPECT_NEAR(stationaryCovariance(a, q)(0, 0), 0.01 / 90.0, 1e-15);
  // A random stable 10 x 10 system with complex modes.
  std::mt19937 rng(3);
  std::normal_distribution<double> n;
  Eigen::MatrixXd A(10, 10), L(10, 10);
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      A(i, j) = n(rng);
      L(i, j) = n(rng);
    }
  const double shift = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues().real().maxCoeff() + 0.5;
  A -= shift * Eigen::MatrixXd::Identity(10, 10);
  const Eigen::MatrixXd Q = L * L.transpose();
  const Eigen::MatrixXd P = stationaryCovariance(A, Q);
  EXPECT_LT((A * P + P * A.transpose() + Q).norm(), 1e-10 * Q.norm());
  EXPECT_LT((P - P.transpose()).norm(), 1e-12 * P.norm());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(P).eigenvalues().minCoeff(), 0.0);
}

TEST(OmniClosedLoop, PerStepNoiseIntensityGivesTheHeldSamplesSpread) {
  // A held sample mu over each step h adds (1 - a)/k mu to beta, a = exp(-k h).
  const double l = 0.1, k = 45.0, h = 0.001, a = std::exp(-k * h);
  const double var = l * l * (1 - a) * (1 - a) / (k * k * (1 - a * a));
  EXPECT_NEAR(noiseIntensity(l, k, true, h) / (2 * k), var, 1e-18);
  EXPECT_DOUBLE_EQ(noiseIntensity(l, k, false, h), l * l);
}

/// The roots of s^3 + kd s^2 + ka s + ki.
Eigen::VectorXcd errorSystemPoles(double kd, double ka, double ki) {
  Eigen::Matrix3d c;
  c << 0, 1, 0, 0, 0, 1, -ki, -ka, -kd;
  return Eigen::EigenSolver<Eigen::Matrix3d>(c).eigenvalues();
}

bool hasEigenvalue(const ClosedLoop& c, std::complex<double> l, double tol) {
  for (const ClosedLoopMode& m : c.modes)
    if (std::abs(m.eigenvalue - l) < tol || std::abs(std::conj(m.eigenvalue) - l) < tol) return true;
  return false;
}

// Under (17) the output obeys the linear error system exactly, so the roots of its
// characteristic polynomial and the kinematic loop's -K_p are closed-loop eigenvalues at every
// equilibrium; the rest (the pendula, the zero dynamics) must be stable too. Sec. V attitudes,
// both designs, K_I as in the scenarios (15) and the paper's (60).
TEST(OmniClosedLoop, ModesAreTheErrorSystemsAndTheZeroDynamicsAreStable) {
  for (Design d : {Design::PJD1, Design::PJD2})
    for (double pitch_deg : {0.0, 60.0})
      for (double ki : {15.0, 60.0}) {
        ControllerGains g;
        g.KI.setConstant(ki);
        const Eigen::Matrix3d R =
            Eigen::AngleAxisd(pitch_deg * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
        const ClosedLoop c = analyzeClosedLoop(nominalParams(d), R, g, 45.0, 1e-5);
        const std::string what = designName(d) + " at " + std::to_string(pitch_deg) + " deg, K_I " + std::to_string(ki);
        ASSERT_TRUE(c.equilibrium_exists) << what;
        EXPECT_LT(c.max_real_part, -0.05) << what;
        EXPECT_EQ(c.modes.size() >= 18, true) << what;
        for (const auto& p : errorSystemPoles(5.5576, 14.9433, ki))
          EXPECT_TRUE(hasEigenvalue(c, p, 1e-4)) << what << " " << p;
        EXPECT_TRUE(hasEigenvalue(c, {-0.1, 0.0}, 1e-4)) << what;
        EXPECT_GT(c.thrust_std_n.minCoeff(), 0.0) << what;
      }
}

}  // namespace
}  // namespace aerocosim::omni_mav
