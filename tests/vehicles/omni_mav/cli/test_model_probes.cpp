// `aerocosim model omni_mav accel|equilibrium|closed-loop` (the omni MAV package's probes,
// vehicles/omni_mav/cli/) prints what the library computes.
#include <gtest/gtest.h>

#include "integration/run_helpers.h"
#include "models/omni_mav/equilibrium.h"
#include "models/omni_mav/model.h"

namespace aerocosim::testing {
namespace {

TEST(ModelCli, OmniAccelMatchesTheLibrary) {
  const CommandResult r =
      runCommand(aerocosim() +
                 " model omni_mav accel --design PJD2 --p 1,-1,2 --quat 0.9,0.1,-0.3,0.2"
                 " --v 0.1,0.2,-0.3 --w 0.4,-0.2,0.1 --qt 0.1,-0.2,0.3,0.05,-0.1,0.2"
                 " --qtd 0.5,0,-0.5,0.2,0.1,-0.3 --q5 0.2,-0.1 --f 7,8,6.5,7.5 --uv 0.3,-0.2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  omni_mav::State s;
  s.p << 1, -1, 2;
  s.R = omni_mav::rotationFromQuaternion<double>(Eigen::Vector4d(0.9, 0.1, -0.3, 0.2));
  s.v << 0.1, 0.2, -0.3;
  s.w << 0.4, -0.2, 0.1;
  s.qt << 0.1, -0.2, 0.3, 0.05, -0.1, 0.2;
  s.qtd << 0.5, 0, -0.5, 0.2, 0.1, -0.3;
  s.q5 << 0.2, -0.1;
  omni_mav::Input u;
  u.f << 7, 8, 6.5, 7.5;
  u.uv << 0.3, -0.2;
  const omni_mav::Accel a = omni_mav::accelerations(omni_mav::nominalParams(omni_mav::Design::PJD2), s, u);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(j["p_dd"][i].get<double>(), a.p_dd[i], 1e-12);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(j["w_d"][i].get<double>(), a.w_d[i], 1e-12);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(j["qt_dd"][i].get<double>(), a.qt_dd[i], 1e-12);
}

TEST(ModelCli, OmniEquilibriumSaysWhereNoneExists) {
  const CommandResult pjd1 = runCommand(aerocosim() + " model omni_mav equilibrium --design PJD1 --rpy 0,60,0 --json");
  ASSERT_EQ(pjd1.exit_code, 0) << pjd1.output;
  const auto j = nlohmann::json::parse(pjd1.output);
  ASSERT_TRUE(j["exists"].get<bool>());
  const omni_mav::Equilibrium e = omni_mav::equilibrium(omni_mav::nominalParams(omni_mav::Design::PJD1),
                                                        omni_mav::rotationFromRpy<double>(0.0, M_PI / 3, 0.0));
  EXPECT_NEAR(j["thrust_ratio"].get<double>(), e.thrust_ratio, 1e-12);
  EXPECT_GT(j["thrust_ratio"].get<double>(), 1.01);  // internal force (Prop. 1, statement 4)
  const CommandResult pjd2 = runCommand(aerocosim() + " model omni_mav equilibrium --design PJD2 --rpy 0,60,0 --json");
  EXPECT_NEAR(nlohmann::json::parse(pjd2.output)["thrust_ratio"].get<double>(), 1.0, 1e-9);
  // --rpy means what a scenario's rpy_deg means (rotationFromRpy, R = Rx Ry Rz): about three axes.
  const CommandResult tilted =
      runCommand(aerocosim() + " model omni_mav equilibrium --design PJD2 --rpy 20,-30,40 --json");
  ASSERT_EQ(tilted.exit_code, 0) << tilted.output;
  const omni_mav::Equilibrium et =
      omni_mav::equilibrium(omni_mav::nominalParams(omni_mav::Design::PJD2),
                            omni_mav::rotationFromRpy<double>(20 * M_PI / 180, -30 * M_PI / 180, 40 * M_PI / 180));
  ASSERT_TRUE(et.exists);
  const auto jt = nlohmann::json::parse(tilted.output);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(jt["q_te"][i].get<double>(), et.q_te[i], 1e-12) << i;
  const CommandResult none = runCommand(aerocosim() + " model omni_mav equilibrium --design PJD1 --rpy 0,80,0 --json");
  ASSERT_EQ(none.exit_code, 0) << none.output;
  EXPECT_FALSE(nlohmann::json::parse(none.output)["exists"].get<bool>());
  const CommandResult bad = runCommand(aerocosim() + " model omni_mav equilibrium --design PJD3 --rpy 0,0,0");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("PJD1 or PJD2"), std::string::npos) << bad.output;
}

}  // namespace
// `model closed-loop`: the modes and the spread of the closed loop at an equilibrium; the two
// readings of (27) scale the spread by the square root of their intensities (31.6 at 1 ms).
TEST(ModelCli, OmniClosedLoopGivesModesAndSpread) {
  const std::string base = aerocosim() + " model omni_mav closed-loop --design PJD2 --rpy 0,60,0 --json";
  const CommandResult held = runCommand(base);
  ASSERT_EQ(held.exit_code, 0) << held.output;
  const CommandResult white = runCommand(base + " --noise white");
  ASSERT_EQ(white.exit_code, 0) << white.output;
  const auto h = nlohmann::json::parse(held.output), w = nlohmann::json::parse(white.output);
  EXPECT_TRUE(h["stable"].get<bool>());
  EXPECT_NEAR(h["max_real_part"].get<double>(), -0.1, 1e-6);  // the kinematic loop, K_p
  const double ratio =
      std::sqrt(w["noise"]["white_intensity"].get<double>() / h["noise"]["white_intensity"].get<double>());
  EXPECT_NEAR(ratio, 31.6, 0.2);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(w["stationary_std"]["thrust_commands_n"][i].get<double>() /
                    h["stationary_std"]["thrust_commands_n"][i].get<double>(),
                ratio, 1e-6 * ratio);
  const CommandResult text = runCommand(aerocosim() + " model omni_mav closed-loop --design PJD1 --rpy 0,60,0");
  EXPECT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("stable"), std::string::npos) << text.output;
  const CommandResult bad = runCommand(base + " --noise pink");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("per_step or white"), std::string::npos) << bad.output;
  const CommandResult none = runCommand(aerocosim() + " model omni_mav closed-loop --design PJD1 --rpy 0,80,0 --json");
  ASSERT_EQ(none.exit_code, 0) << none.output;
  EXPECT_FALSE(nlohmann::json::parse(none.output)["equilibrium_exists"].get<bool>());
}

}  // namespace aerocosim::testing
