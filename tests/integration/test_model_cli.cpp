// `aerocosim model accel|energy` prints what the library computes.
#include <gtest/gtest.h>

#include "integration/run_helpers.h"
#include "models/pvtol_arm/pvtol_arm_model.h"

namespace aerocosim::testing {
namespace {

TEST(ModelCli, AccelMatchesTheLibraryForEveryCase) {
  struct Probe {
    const char* args;
    PvtolCase c;
  };
  for (const Probe& p : {Probe{"--case RC", PvtolCase::RC}, Probe{"--case RG --d1 0.03,-0.02", PvtolCase::RG},
                         Probe{"--case EC --ke 12", PvtolCase::EC}, Probe{"--case EG --d1 0.01,0.05 --ke 5", PvtolCase::EG}}) {
    PvtolArmParams params = nominalParams(p.c);
    const bool elastic = isElastic(p.c);
    if (p.c == PvtolCase::RG) params.d1 = Eigen::Vector2d(0.03, -0.02);
    if (p.c == PvtolCase::EG) params.d1 = Eigen::Vector2d(0.01, 0.05);
    if (p.c == PvtolCase::EC) params.ke = 12;
    if (p.c == PvtolCase::EG) params.ke = 5;
    const std::string q = elastic ? "0.1,-1,0.2,0.3,0.25" : "0.1,-1,0.2,0.3";
    const std::string qd = elastic ? "0.5,0,1,-2,0.4" : "0.5,0,1,-2";
    const CommandResult r =
        runCommand(aerocosim() + " model accel " + p.args + " --q " + q + " --qd " + qd + " --u 15,0.1,0.4 --json");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto j = nlohmann::json::parse(r.output);
    Eigen::VectorXd qv(params.nq()), qdv(params.nq());
    if (elastic) {
      qv << 0.1, -1, 0.2, 0.3, 0.25;
      qdv << 0.5, 0, 1, -2, 0.4;
    } else {
      qv << 0.1, -1, 0.2, 0.3;
      qdv << 0.5, 0, 1, -2;
    }
    const Eigen::VectorXd expected = pvtol::accelerations(params, qv, qdv, Eigen::Vector3d(15, 0.1, 0.4));
    ASSERT_EQ(j["qdd"].size(), static_cast<std::size_t>(params.nq())) << p.args;
    for (int i = 0; i < params.nq(); ++i) EXPECT_NEAR(j["qdd"][i].get<double>(), expected[i], 1e-12) << p.args;
  }
}

TEST(ModelCli, EnergyAndBadArguments) {
  const CommandResult e = runCommand(aerocosim() + " model energy --case RC --q 0,-1,0,0 --json");
  ASSERT_EQ(e.exit_code, 0) << e.output;
  const auto j = nlohmann::json::parse(e.output);
  EXPECT_NEAR(j["kinetic"].get<double>(), 0.0, 1e-15);
  EXPECT_NEAR(j["total"].get<double>(), j["potential"].get<double>(), 1e-15);
  const CommandResult bad = runCommand(aerocosim() + " model accel --case EC --q 0,0,0,0 --u 1,0,0");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("--q needs 5"), std::string::npos) << bad.output;
  const CommandResult offset = runCommand(aerocosim() + " model accel --case RC --d1 0.1,0 --q 0,0,0,0 --u 1,0,0");
  EXPECT_EQ(offset.exit_code, 2);
  EXPECT_NE(offset.output.find("generic cases"), std::string::npos) << offset.output;
}

}  // namespace
}  // namespace aerocosim::testing
