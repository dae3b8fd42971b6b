// The sensor process, seen in a run's log: sample rates (undersampling) and Table IV noise.
#include <cmath>
#include <map>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include "aerocosim/plant_state_t.hpp"
#include "aerocosim/sensor_attitude_t.hpp"
#include "aerocosim/sensor_joint_t.hpp"
#include "aerocosim/sensor_position_t.hpp"

#include "integration/run_helpers.h"

namespace aerocosim::testing {
namespace {

struct Stats {
  long n = 0;
  double sum = 0, sum2 = 0;
  void add(double e) {
    ++n;
    sum += e;
    sum2 += e * e;
  }
  double mean() const { return sum / n; }
  double sigma() const { return std::sqrt(sum2 / n - mean() * mean()); }
};

TEST(Sensors, SampleAtTheirRatesWithTableIVNoise) {
  const std::string dir = freshDir("sensors");
  const CommandResult r = runCommand(aerocosim() + " run " + scenarioPath("rc_tracking.yaml") +
                                     " --inprocess --no-progress --out " + dir + "/run");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  lcm::LogFile log(dir + "/run/log.lcm", "r");
  ASSERT_TRUE(log.good());
  std::map<int64_t, plant_state_t> truth;
  std::vector<sensor_position_t> positions;
  std::vector<sensor_attitude_t> attitudes;
  std::vector<sensor_joint_t> joints;
  while (const lcm::LogEvent* ev = log.readNextEvent()) {
    const std::string ch = ev->channel;
    if (ch == "PLANT_STATE") {
      plant_state_t m;
      ASSERT_GE(m.decode(ev->data, 0, ev->datalen), 0);
      truth[m.header.tick] = m;
    } else if (ch == "SENSOR_POSITION") {
      positions.emplace_back();
      ASSERT_GE(positions.back().decode(ev->data, 0, ev->datalen), 0);
    } else if (ch == "SENSOR_ATTITUDE") {
      attitudes.emplace_back();
      ASSERT_GE(attitudes.back().decode(ev->data, 0, ev->datalen), 0);
    } else if (ch == "SENSOR_JOINT") {
      joints.emplace_back();
      ASSERT_GE(joints.back().decode(ev->data, 0, ev->datalen), 0);
    }
  }
  // 10 s: 30 Hz and 500 Hz from t = 0 (the samples of the final tick are not logged).
  EXPECT_NEAR(static_cast<double>(positions.size()), 300.0, 1.0);
  EXPECT_NEAR(static_cast<double>(attitudes.size()), 5000.0, 1.0);
  EXPECT_EQ(joints.size(), attitudes.size());
  // pvtol_arm::Noise: sigma = 3-sigma / 3 of Table IV; the position is of P_C1 = P_M for Case RC.
  Stats px, vx, th1, th1d, th2;
  for (const auto& p : positions) {
    const plant_state_t& s = truth.at(p.header.tick);
    px.add(p.p[0] - s.q[0]);
    vx.add(p.v[0] - s.v[0]);
  }
  for (const auto& a : attitudes) {
    const plant_state_t& s = truth.at(a.header.tick);
    th1.add(a.theta1 - s.q[2]);
    th1d.add(a.theta1_dot - s.v[2]);
  }
  for (const auto& j : joints) th2.add(j.theta2 - (truth.at(j.header.tick).q[3] - truth.at(j.header.tick).q[2]));
  EXPECT_NEAR(px.sigma(), 0.01 / 3, 0.15 * 0.01 / 3);  // 300 samples: ~4 % standard error
  EXPECT_NEAR(vx.sigma(), 0.02 / 3, 0.15 * 0.02 / 3);
  EXPECT_NEAR(th1.sigma(), 0.01 / 3, 0.05 * 0.01 / 3);
  EXPECT_NEAR(th1d.sigma(), 0.02 / 3, 0.05 * 0.02 / 3);
  EXPECT_NEAR(th2.sigma(), 0.001 / 3, 0.05 * 0.001 / 3);
  EXPECT_NEAR(th1.mean(), 0.0, 3 * 0.01 / 3 / std::sqrt(5000.0));
  // Time stamps are the sample times, on the sensors' 2-ms grid.
  for (const auto& a : attitudes) EXPECT_EQ(a.header.sim_time_ns % 2000000, 0);
  EXPECT_TRUE(std::isnan(joints.front().theta_m)) << "a rigid joint has no motor encoder";
}

}  // namespace
}  // namespace aerocosim::testing
