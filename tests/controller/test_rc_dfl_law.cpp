// The RC DFL law: decoupling matrix against the closed form (43), the affine map
// y^(4) = h + Gbar ubar against finite differences of the simulated extended dynamics.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "controller/rc_dfl_law.h"
#include "models/pvtol_arm/pvtol_arm_model.h"

namespace aerocosim {
namespace {

struct ExtendedState {
  Eigen::Vector4d q, qd;
  RcExtension ext;
};

ExtendedState randomState(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  ExtendedState s;
  for (int i = 0; i < 4; ++i) {
    s.q[i] = 0.7 * U(rng);
    s.qd[i] = U(rng);
  }
  s.ext = {12.0 + 3.0 * U(rng), 5.0 * U(rng), 0.5 * U(rng), 2.0 * U(rng)};
  return s;
}

const std::array<ChannelLoop, 3> kNoLoops{};

TEST(RcDflLaw, DecouplingDeterminantMatchesClosedForm43) {
  std::mt19937 rng(11);
  const PvtolArmParams p = nominalParams(PvtolCase::RC);
  const RcDflLaw dut(p, kNoLoops);
  for (int trial = 0; trial < 30; ++trial) {
    const ExtendedState s = randomState(rng);
    const RcLinearization lin = dut.linearize(s.q, s.qd, s.ext);
    const double expected = dut.decouplingDeterminant(s.ext.ut);
    EXPECT_NEAR(lin.Gbar.determinant(), expected, 1e-9 * std::fabs(expected));
  }
}

// ydd(t) = C qdd(q(t), qd(t), u(t)) along the extended dynamics with ubar held constant,
// integrated with RK4 at a tiny step; y^(4) is its second central difference.
Eigen::Vector3d outputAccelerationAfter(const PvtolArmParams& p, ExtendedState s, const Eigen::Vector3d& ubar,
                                        double T) {
  const int steps = 200;
  const double h = T / steps;
  // state z = [q, qd, ut, ut_dot, tau, tau_dot]
  Eigen::Matrix<double, 12, 1> z;
  z << s.q, s.qd, s.ext.ut, s.ext.ut_dot, s.ext.tau, s.ext.tau_dot;
  auto f = [&](const Eigen::Matrix<double, 12, 1>& x) {
    Eigen::Matrix<double, 12, 1> dx;
    const Eigen::Vector3d u(x[8], ubar[1], x[10]);
    dx.head<4>() = x.segment<4>(4);
    dx.segment<4>(4) = pvtol::accelerations(p, x.head<4>(), x.segment<4>(4), u);
    dx[8] = x[9];
    dx[9] = ubar[0];
    dx[10] = x[11];
    dx[11] = ubar[2];
    return dx;
  };
  for (int i = 0; i < steps; ++i) {
    const auto k1 = f(z), k2 = f(z + 0.5 * h * k1), k3 = f(z + 0.5 * h * k2), k4 = f(z + h * k3);
    z += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  const Eigen::Vector4d qdd = pvtol::accelerations(p, z.head<4>(), z.segment<4>(4), Eigen::Vector3d(z[8], ubar[1], z[10]));
  return Eigen::Vector3d(qdd[0], qdd[1], qdd[3]);
}

TEST(RcDflLaw, FourthOutputDerivativeMatchesFiniteDifferences) {
  std::mt19937 rng(12);
  const PvtolArmParams p = nominalParams(PvtolCase::RC);
  const RcDflLaw dut(p, kNoLoops);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    const ExtendedState s = randomState(rng);
    const Eigen::Vector3d ubar(20.0 * U(rng), 0.5 * U(rng), 5.0 * U(rng));
    const RcLinearization lin = dut.linearize(s.q, s.qd, s.ext);
    const double T = 2e-3;
    const Eigen::Vector3d ydd0 = outputAccelerationAfter(p, s, ubar, 0.0);
    const Eigen::Vector3d y4 = (outputAccelerationAfter(p, s, ubar, T) - 2.0 * ydd0 +
                                outputAccelerationAfter(p, s, ubar, -T)) / (T * T);
    const Eigen::Vector3d predicted = lin.h + lin.Gbar * ubar;
    EXPECT_LT((predicted - y4).norm(), 1e-4 * (1.0 + y4.norm())) << "predicted " << predicted.transpose()
                                                                   << " vs fd " << y4.transpose();
    // The lower derivatives too: y'' from the model directly.
    EXPECT_LT((lin.y[2] - ydd0).norm(), 1e-12 * (1.0 + ydd0.norm()));
  }
}

}  // namespace
}  // namespace aerocosim
