// Flatness maps of the four cases: the state and inputs they give reproduce the flat outputs,
// in the law's own terms (y^(j) and y^(r) = h + Gbar ubar) and open loop on the plant model.
#include <gtest/gtest.h>

#include "controller/pvtol_arm/flatness_map.h"
#include "models/pvtol_arm/model.h"
#include "vehicles/pvtol_arm/config.h"

namespace aerocosim::pvtol_arm {
namespace {

const std::array<ChannelGains, 3> kGains{ChannelGains{5.0, true}, ChannelGains{5.0, true}, ChannelGains{10.0, true}};
constexpr Case kAllCases[] = {Case::RC, Case::EC, Case::RG, Case::EG};

/// The composite trajectory of the shipped scenarios: all three outputs moving at t = 2..3 s.
CompositeTrajectory movingTrajectory() {
  return CompositeTrajectory(configOf(loadScenarioFile(AEROCOSIM_SOURCE_DIR "/scenarios/rc_tracking.yaml")).trajectory);
}

DflLaw lawOf(Case c) {
  Params p = nominalParams(c);
  if (!isCoinciding(c)) p.d1 = Eigen::Vector2d(0.05, -0.03);
  return DflLaw(c, p, kGains);
}

TEST(FlatnessMap, GivesTheStateAndNewInputTheLawExpects) {
  const CompositeTrajectory traj = movingTrajectory();
  for (Case c : kAllCases) {
    const DflLaw law = lawOf(c);
    for (double t : {2.2, 2.5, 2.8}) {
      const auto y = traj.jets(t);
      const FlatState f = flatnessMap(law, y);
      const DflLinearization lin = law.linearize(f.x);
      const Eigen::Vector3d yr = lin.h + lin.Gbar * f.ubar;
      for (int i = 0; i < 3; ++i) {
        const int r = law.structure().relative_degree[i];
        for (int j = 0; j < r; ++j)
          EXPECT_NEAR(lin.y[i][j], y[i].derivative(j), 1e-9 * (1 + std::fabs(y[i].derivative(j))))
              << caseName(c) << " y" << i << "^(" << j << ") at t = " << t;
        EXPECT_NEAR(yr[i], y[i].derivative(r), 1e-7 * (1 + std::fabs(y[i].derivative(r))))
            << caseName(c) << " y" << i << "^(" << r << ") at t = " << t;
      }
      EXPECT_LT((law.inputs(f.x, f.ubar) - f.u).norm(), 1e-9) << caseName(c);
    }
  }
}

// The flatness inputs, applied open loop to the nominal plant from the flatness state,
// reproduce the flat-output trajectory.
TEST(FlatnessMap, OpenLoopInputsReproduceTheTrajectory) {
  const CompositeTrajectory traj = movingTrajectory();
  for (Case c : kAllCases) {
    const DflLaw law = lawOf(c);
    const Params& p = law.model();
    const int n = p.nq();
    const double t0 = 2.0, T = 1.0, h = 1e-4;
    const FlatState f0 = flatnessMap(law, traj.jets(t0));
    Eigen::VectorXd z(2 * n);
    for (int i = 0; i < n; ++i) {
      z[i] = f0.x.q[i];
      z[n + i] = f0.x.qd[i];
    }
    auto derivative = [&](double t, const Eigen::VectorXd& s) {
      const Eigen::Vector3d u = flatnessMap(law, traj.jets(t)).u;
      Eigen::VectorXd ds(2 * n);
      ds.head(n) = s.tail(n);
      ds.tail(n) = pvtol_arm::accelerations(p, s.head(n), s.tail(n), u);
      return ds;
    };
    double worst = 0.0;
    const int steps = static_cast<int>(std::lround(T / h));
    for (int k = 0; k < steps; ++k) {
      const double t = t0 + k * h;
      const auto k1 = derivative(t, z), k2 = derivative(t + h / 2, z + h / 2 * k1),
                 k3 = derivative(t + h / 2, z + h / 2 * k2), k4 = derivative(t + h, z + h * k3);
      z += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      const auto yd = traj.at(t + h);
      const Eigen::VectorXd q = z.head(n);
      Eigen::Vector2d point = q.head<2>();
      if (law.structure().com_output) point = pvtol_arm::points(p, q, z.tail(n)).p_c;
      worst = std::max(worst, (point - Eigen::Vector2d(yd.d[0][0], yd.d[0][1])).norm());
      worst = std::max(worst, std::fabs(q[3] - yd.d[0][2]));
    }
    EXPECT_LT(worst, 1e-6) << caseName(c);
  }
}

}  // namespace
}  // namespace aerocosim::pvtol_arm
