// The message types read from their .lcm texts: every type parses and is found by its
// fingerprint, the generic decode gives what lcm-gen's decode gives (numbers, strings, nested
// header, variable arrays, booleans), and bytes that are not one whole message are refused.
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "aerocosim/plant_state_t.hpp"
#include "aerocosim/run_meta_t.hpp"
#include "aerocosim/tick_t.hpp"

#include "cosim/lcm_type_catalog.h"

namespace aerocosim {
namespace {

template <typename Msg>
std::string encoded(Msg& m) {
  std::string s(static_cast<std::size_t>(m.getEncodedSize()), '\0');
  m.encode(s.data(), 0, static_cast<int>(s.size()));
  return s;
}

const LcmTypeCatalog& catalog() { return LcmTypeCatalog::aerocosim(); }

TEST(LcmTypeCatalog, EveryTypeIsFoundByItsFingerprint) {
  ASSERT_FALSE(lcmTypeSources().empty());
  for (const auto& src : lcmTypeSources()) {
    const LcmType* t = catalog().byHash(src.hash);
    ASSERT_NE(t, nullptr) << src.name;
    EXPECT_EQ(t->name, src.name);
    EXPECT_FALSE(t->fields.empty()) << src.name;
  }
  EXPECT_EQ(catalog().byHash(plant_state_t::getHash())->name, "plant_state_t");
}

TEST(LcmTypeCatalog, TheGenericDecodeGivesWhatLcmGensDecodeGives) {
  plant_state_t s{};
  s.header.sim_time_ns = 1234000000;
  s.header.tick = 1234;
  s.header.seq = -1;  // signed: sign-extended
  s.header.run_id = 593032840977089307;
  s.nq = 2;
  s.q = {0.25, -1e-300};
  s.nv = 1;
  s.v = {3.5};
  s.nu = 2;
  s.u_cmd = {1, 2};
  s.u_applied = {1, 1.5};
  s.saturated = {0, 1};
  s.input_power = {0.1, 0.2};
  s.work = {-4, 5};
  s.energy = 9.81;
  s.internal_work = -0.5;
  s.n_extra = 0;
  const std::string bytes = encoded(s);
  const LcmType* t = catalog().typeOf(bytes.data(), bytes.size());
  ASSERT_NE(t, nullptr);
  const auto j = catalog().toJson(*t, bytes.data(), bytes.size());
  ASSERT_TRUE(j.has_value());
  EXPECT_EQ((*j)["header"]["tick"], 1234);
  EXPECT_EQ((*j)["header"]["seq"], -1);
  EXPECT_EQ((*j)["header"]["run_id"].get<int64_t>(), 593032840977089307);
  EXPECT_EQ((*j)["q"], nlohmann::json({0.25, -1e-300}));
  EXPECT_EQ((*j)["saturated"], nlohmann::json({0, 1}));
  EXPECT_EQ((*j)["work"], nlohmann::json({-4.0, 5.0}));
  EXPECT_EQ((*j)["energy"], 9.81);
  EXPECT_EQ((*j)["extra"], nlohmann::json::array());

  run_meta_t m{};
  m.scenario_yaml = "name: x\n";
  m.nq = 2;
  m.q_names = {"x_m[m]", ""};  // an empty string too
  m.revision_dirty = true;
  m.step_s = 0.001;
  const std::string mb = encoded(m);
  const auto mj = catalog().toJson(*catalog().byName("run_meta_t"), mb.data(), mb.size());
  ASSERT_TRUE(mj.has_value());
  EXPECT_EQ((*mj)["q_names"], nlohmann::json({"x_m[m]", ""}));
  EXPECT_EQ((*mj)["revision_dirty"], true);
  EXPECT_EQ((*mj)["scenario_yaml"], "name: x\n");
  EXPECT_EQ((*mj)["step_s"], 0.001);
}

TEST(LcmTypeCatalog, BytesThatAreNotOneWholeMessageAreRefused) {
  tick_t k{};
  k.n_channels = 2;
  k.channel = {"PLANT_STATE", "REFERENCE"};
  k.last_seq = {7, -1};
  const std::string bytes = encoded(k);
  const LcmType& t = *catalog().byName("tick_t");
  ASSERT_TRUE(catalog().toJson(t, bytes.data(), bytes.size()).has_value());
  for (std::size_t cut = 0; cut < bytes.size(); ++cut)
    EXPECT_FALSE(catalog().toJson(t, bytes.data(), cut).has_value()) << "cut at " << cut;
  EXPECT_FALSE(catalog().toJson(t, (bytes + "x").data(), bytes.size() + 1).has_value()) << "a byte left over";
  EXPECT_FALSE(catalog().toJson(*catalog().byName("done_t"), bytes.data(), bytes.size()).has_value())
      << "another type's fingerprint";
  // n_channels forged to 2^31 - 1: refused before anything is allocated.
  std::string forged = bytes;
  const std::size_t at = 8 + 4 * 8 + 1;  // fingerprint, header, final_tick
  forged[at] = '\x7f';
  forged[at + 1] = forged[at + 2] = forged[at + 3] = '\xff';
  EXPECT_FALSE(catalog().toJson(t, forged.data(), forged.size()).has_value());
}

TEST(LcmTypeCatalog, TheSchemaDescribesEveryFieldWithItsComment) {
  const LcmType& t = *catalog().byName("plant_state_t");
  const nlohmann::json s = catalog().jsonSchema(t);
  EXPECT_EQ(s["type"], "object");
  for (const auto& f : t.fields) EXPECT_TRUE(s["properties"].contains(f.name)) << f.name;
  EXPECT_EQ(s["properties"]["q"]["type"], "array");
  EXPECT_EQ(s["properties"]["q"]["items"]["type"], "number");
  EXPECT_EQ(s["properties"]["nq"]["type"], "integer");
  EXPECT_EQ(s["properties"]["header"]["properties"]["sim_time_ns"]["type"], "integer");
  const auto energy =
      std::find_if(t.fields.begin(), t.fields.end(), [](const LcmField& f) { return f.name == "energy"; });
  ASSERT_NE(energy, t.fields.end());
  EXPECT_EQ(energy->unit(), "J");
  // A comment that goes on over the next line belongs to its field.
  const auto iw =
      std::find_if(t.fields.begin(), t.fields.end(), [](const LcmField& f) { return f.name == "internal_work"; });
  EXPECT_NE(iw->comment.find("sum(work) + internal_work"), std::string::npos) << iw->comment;
}

}  // namespace
}  // namespace aerocosim
