// `aerocosim model pvtol_arm accel|energy` (the PVTOL package's probes, vehicles/pvtol_arm/cli/)
// prints what the library computes, and names the option that is wrong.
#include <gtest/gtest.h>

#include "integration/run_helpers.h"
#include "models/pvtol_arm/model.h"

namespace aerocosim::testing {
namespace {

TEST(ModelCli, AccelMatchesTheLibraryForEveryCase) {
  struct Probe {
    const char* args;
    pvtol_arm::Case c;
  };
  for (const Probe& p :
       {Probe{"--case RC", pvtol_arm::Case::RC}, Probe{"--case RG --d1 0.03,-0.02", pvtol_arm::Case::RG},
        Probe{"--case EC --ke 12", pvtol_arm::Case::EC},
        Probe{"--case EG --d1 0.01,0.05 --ke 5", pvtol_arm::Case::EG}}) {
    pvtol_arm::Params params = nominalParams(p.c);
    const bool elastic = isElastic(p.c);
    if (p.c == pvtol_arm::Case::RG) params.d1 = Eigen::Vector2d(0.03, -0.02);
    if (p.c == pvtol_arm::Case::EG) params.d1 = Eigen::Vector2d(0.01, 0.05);
    if (p.c == pvtol_arm::Case::EC) params.ke = 12;
    if (p.c == pvtol_arm::Case::EG) params.ke = 5;
    const std::string q = elastic ? "0.1,-1,0.2,0.3,0.25" : "0.1,-1,0.2,0.3";
    const std::string qd = elastic ? "0.5,0,1,-2,0.4" : "0.5,0,1,-2";
    const CommandResult r = runCommand(aerocosim() + " model pvtol_arm accel " + p.args + " --q " + q + " --qd " + qd +
                                       " --u 15,0.1,0.4 --json");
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
    const Eigen::VectorXd expected = pvtol_arm::accelerations(params, qv, qdv, Eigen::Vector3d(15, 0.1, 0.4));
    ASSERT_EQ(j["qdd"].size(), static_cast<std::size_t>(params.nq())) << p.args;
    for (int i = 0; i < params.nq(); ++i) EXPECT_NEAR(j["qdd"][i].get<double>(), expected[i], 1e-12) << p.args;
  }
}

TEST(ModelCli, EnergyAndBadArguments) {
  const CommandResult e = runCommand(aerocosim() + " model pvtol_arm energy --case RC --q 0,-1,0,0 --json");
  ASSERT_EQ(e.exit_code, 0) << e.output;
  const auto j = nlohmann::json::parse(e.output);
  EXPECT_NEAR(j["kinetic"].get<double>(), 0.0, 1e-15);
  EXPECT_NEAR(j["total"].get<double>(), j["potential"].get<double>(), 1e-15);
  const CommandResult bad = runCommand(aerocosim() + " model pvtol_arm accel --case EC --q 0,0,0,0 --u 1,0,0");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("--q needs 5"), std::string::npos) << bad.output;
  const CommandResult offset =
      runCommand(aerocosim() + " model pvtol_arm accel --case RC --d1 0.1,0 --q 0,0,0,0 --u 1,0,0");
  EXPECT_EQ(offset.exit_code, 2);
  EXPECT_NE(offset.output.find("generic cases"), std::string::npos) << offset.output;
}

}  // namespace
}  // namespace aerocosim::testing
