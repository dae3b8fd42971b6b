// `aerocosim export` for real: the same header for the rigid and the elastic PVTOL, units in
// it, the reference held on every row, error columns, --channels, --every, --csv, the omni MAV.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "integration/run_helpers.h"

namespace aerocosim::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  for (char c : line) {
    if (c == ',')
      out.push_back(cell), cell.clear();
    else
      cell += c;
  }
  out.push_back(cell);
  return out;
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double at(std::size_t row, const std::string& name) const { return std::stod(rows[row][column(name)]); }
};

Csv readCsv(const std::string& path) {
  Csv c;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  c.header = split(line);
  while (std::getline(in, line)) c.rows.push_back(split(line));
  return c;
}

TEST(Export, RigidAndElasticPvtolHaveOneHeaderWithUnitsAndHeldReferences) {
  const std::string dir = freshDir("export-rc-ec");
  for (const char* name : {"rc_tracking", "ec_tracking"}) {
    const std::string run = shortInProcessRun(dir, name, "1");
    const CommandResult r = runCommand(aerocosim() + " export " + run + " --out " + dir + "/" + name + ".csv");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const Csv rc = readCsv(dir + "/rc_tracking.csv"), ec = readCsv(dir + "/ec_tracking.csv");
  EXPECT_EQ(rc.header, ec.header) << "the same columns for every case of the vehicle";
  ASSERT_EQ(rc.rows.size(), 1001u);
  ASSERT_EQ(ec.rows.size(), 1001u);
  for (const auto& h : rc.header) {
    EXPECT_EQ(h.back(), ']') << h << " carries its unit";
    EXPECT_NE(h.find('['), std::string::npos) << h;
  }
  for (const char* h : {"t[s]", "tick[-]", "x_m[m]", "theta1m[rad]", "theta1m_dot[rad/s]", "u_t[N]", "tau_saturated[-]",
                        "spring_deflection[rad]", "x_ref[m]", "theta12_ref[rad]", "e_x[m]", "e_theta12[rad]", "e_p[m]"})
    EXPECT_NO_FATAL_FAILURE(rc.column(h)) << h;
  const int motor = rc.column("theta1m[rad]"), ref = rc.column("x_ref[m]");
  std::size_t referenced = 0;
  for (std::size_t i = 0; i < rc.rows.size(); ++i) {
    EXPECT_EQ(rc.rows[i][motor], "") << "a rigid joint has no motor angle (row " << i << ")";
    EXPECT_NE(ec.rows[i][motor], "") << "the elastic one has (row " << i << ")";
    if (!rc.rows[i][ref].empty()) {
      ++referenced;
      // The RC law tracks P_M: the error is the row's reference minus x_m of the same row.
      EXPECT_NEAR(rc.at(i, "e_x[m]"), rc.at(i, "x_ref[m]") - rc.at(i, "x_m[m]"), 1e-12) << "row " << i;
      EXPECT_NEAR(rc.at(i, "e_p[m]"), std::hypot(rc.at(i, "e_x[m]"), rc.at(i, "e_z[m]")), 1e-12);
    } else {
      EXPECT_EQ(referenced, 0u) << "once published, the reference is on every row (row " << i << ")";
    }
  }
  // The controller samples every 2nd tick at 500 Hz; the reference is on all but the first rows.
  EXPECT_GE(referenced, 999u);
  EXPECT_EQ(rc.rows[1000][rc.column("ref_point[-]")], "0");
}

// Between the controller's 500 Hz samples, the row of a 1 kHz plant tick has the reference of
// its own time (the latest sample's Taylor polynomial): no sawtooth of a held reference in it or
// in the errors.
TEST(Export, TheReferenceBetweenTheControllersSamplesIsAtTheRowsTime) {
  const std::string dir = freshDir("export-reference-time");
  const std::string run = shortInProcessRun(dir, "rc_tracking", "3");  // x_ref moves at ~1 m/s from 2 s on
  ASSERT_EQ(runCommand(aerocosim() + " export " + run + " --out " + dir + "/rc.csv").exit_code, 0);
  const Csv rc = readCsv(dir + "/rc.csv");
  ASSERT_EQ(rc.rows.size(), 3001u);
  double step = 0.0, bend = 0.0;  // the largest change of x_ref from a row to the next, and of that change
  for (std::size_t i = 2000; i < rc.rows.size(); ++i) {
    const double d1 = rc.at(i - 1, "x_ref[m]") - rc.at(i - 2, "x_ref[m]"),
                 d2 = rc.at(i, "x_ref[m]") - rc.at(i - 1, "x_ref[m]");
    step = std::max(step, std::fabs(d2));
    bend = std::max(bend, std::fabs(d2 - d1));
  }
  ASSERT_GT(step, 0.0) << "the reference moves";
  // Held, every other change would be 0 and the next twice as large: bend = 2 step.
  EXPECT_LT(bend, 0.05 * step) << "step " << step << ", bend " << bend;
}

TEST(Export, ChannelsEveryAndOneFilePerSensorChannel) {
  const std::string dir = freshDir("export-options");
  const std::string run = shortInProcessRun(dir, "ec_tracking", "1");
  const CommandResult thin =
      runCommand(aerocosim() + " export " + run + " --channels '^(x_m|e_p)$' --every 10 --out " + dir + "/thin.csv");
  ASSERT_EQ(thin.exit_code, 0) << thin.output;
  const Csv t = readCsv(dir + "/thin.csv");
  EXPECT_EQ(t.header, (std::vector<std::string>{"t[s]", "tick[-]", "x_m[m]", "e_p[m]"}));
  ASSERT_EQ(t.rows.size(), 101u);
  EXPECT_EQ(t.rows[3][1], "30");
  EXPECT_EQ(t.rows[3][0], "0.03");

  const CommandResult files = runCommand(aerocosim() + " export " + run + " --csv " + dir + "/files");
  ASSERT_EQ(files.exit_code, 0) << files.output;
  for (const char* f : {"ticks.csv", "SENSOR_POSITION.csv", "SENSOR_ATTITUDE.csv", "SENSOR_JOINT.csv", "events.csv"})
    EXPECT_TRUE(fs::exists(dir + "/files/" + f)) << f;
  const Csv position = readCsv(dir + "/files/SENSOR_POSITION.csv");
  EXPECT_EQ(position.header,
            (std::vector<std::string>{"t[s]", "tick[-]", "x_c1[m]", "z_c1[m]", "x_c1_dot[m/s]", "z_c1_dot[m/s]"}));
  EXPECT_NEAR(static_cast<double>(position.rows.size()), 31.0, 1.0) << "30 Hz over 1 s";
  const Csv joint = readCsv(dir + "/files/SENSOR_JOINT.csv");
  EXPECT_NEAR(static_cast<double>(joint.rows.size()), 501.0, 1.0) << "500 Hz over 1 s";
  EXPECT_NE(joint.rows[5][joint.column("theta_m[rad]")], "") << "the elastic joint's motor encoder";
  EXPECT_EQ(readCsv(dir + "/files/ticks.csv").rows.size(), 1001u);

  // Only the position sensor, by its channel name: one sensor file (and the events).
  const CommandResult some =
      runCommand(aerocosim() + " export " + run + " --channels SENSOR_POSITION --csv " + dir + "/some");
  ASSERT_EQ(some.exit_code, 0) << some.output;
  EXPECT_TRUE(fs::exists(dir + "/some/SENSOR_POSITION.csv"));
  EXPECT_FALSE(fs::exists(dir + "/some/SENSOR_JOINT.csv"));
  EXPECT_FALSE(fs::exists(dir + "/some/ticks.csv"));

  // Bad options are usage errors that leave nothing behind.
  const CommandResult none =
      runCommand(aerocosim() + " export " + run + " --channels '^nothing$' --out " + dir + "/n.csv");
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_NE(none.output.find("matches no column"), std::string::npos) << none.output;
  EXPECT_NE(none.output.find("theta1m"), std::string::npos) << "it lists the columns: " << none.output;
  EXPECT_FALSE(fs::exists(dir + "/n.csv"));
  const CommandResult bad = runCommand(aerocosim() + " export " + run + " --channels '(' --out " + dir + "/b.csv");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("not a regular expression"), std::string::npos) << bad.output;
  EXPECT_EQ(runCommand(aerocosim() + " export " + run + " --every 0 --out " + dir + "/z.csv").exit_code, 2);
  const CommandResult again = runCommand(aerocosim() + " export " + run + " --csv " + dir + "/files");
  EXPECT_EQ(again.exit_code, 2) << "existing files are not overwritten: " << again.output;
}

TEST(Export, OmniHasItsOwnColumnsAndSetPointErrors) {
  const std::string dir = freshDir("export-omni");
  const std::string run = shortInProcessRun(dir, "omni_pjd2", "1");
  const CommandResult r = runCommand(aerocosim() + " export " + run + " --out " + dir + "/o.csv");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Csv o = readCsv(dir + "/o.csv");
  ASSERT_EQ(o.rows.size(), 1001u);
  for (const char* h : {"x[m]", "quat_w[-]", "roll[rad]", "q51[rad]", "tilt5[rad]", "thrust_ratio[-]", "f2[N]",
                        "u_v1[rad/s]", "u_v1_saturated[-]", "x_ref[m]", "yaw_ref[rad]", "e_p[m]", "e_att[rad]"})
    EXPECT_NO_FATAL_FAILURE(o.column(h)) << h;
  const std::size_t last = o.rows.size() - 1;
  EXPECT_NEAR(o.at(last, "e_z[m]"), o.at(last, "z_ref[m]") - o.at(last, "z[m]"), 1e-12);
  EXPECT_GE(o.at(last, "e_att[rad]"), 0.0);
  EXPECT_EQ(o.rows[last][o.column("phase[-]")], "0");
}

TEST(Export, TheThrownObjectFliesFromTheReleaseToWhereTheRunSaysItLands) {
  const std::string dir = freshDir("export-throw");
  const std::string run = shortInProcessRun(dir, "ec_throw", "3");
  const CommandResult r =
      runCommand(aerocosim() + " export " + run + " --channels '^(x_e|z_e|x_o|z_o)$' --out " + dir + "/t.csv");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Csv t = readCsv(dir + "/t.csv");
  ASSERT_EQ(t.rows.size(), 3001u);
  const std::size_t release = 1000;  // t_L = 1 s at 1 kHz
  for (std::size_t i : {std::size_t{0}, std::size_t{500}, release}) {
    EXPECT_EQ(t.at(i, "x_o[m]"), t.at(i, "x_e[m]")) << "held at row " << i;
    EXPECT_EQ(t.at(i, "z_o[m]"), t.at(i, "z_e[m]")) << "held at row " << i;
  }
  // In flight: a parabola in NED, the second difference g dt^2, whatever the arm does.
  const double g = 9.81, dt = 0.001;
  for (std::size_t i = release + 2; i < release + 200; i += 37) {
    EXPECT_NEAR(t.at(i + 1, "z_o[m]") - 2 * t.at(i, "z_o[m]") + t.at(i - 1, "z_o[m]"), g * dt * dt, 1e-12) << i;
    EXPECT_NEAR(t.at(i + 1, "x_o[m]") - 2 * t.at(i, "x_o[m]") + t.at(i - 1, "x_o[m]"), 0.0, 1e-12) << i;
  }
  // It lies on the ground where the plant's landing event puts it.
  const std::size_t last = t.rows.size() - 1;
  EXPECT_NEAR(t.at(last, "z_o[m]"), 0.0, 1e-12);  // z_g of the plan
  const nlohmann::json summary = readJson(run + "/summary.json");
  EXPECT_NEAR(t.at(last, "x_o[m]") - t.at(release, "x_e[m]"), summary["throw_distance_m"].get<double>(), 1e-9);

  // Without a throw the columns are empty.
  const std::string tracking = shortInProcessRun(dir, "rc_tracking", "0.1");
  ASSERT_EQ(runCommand(aerocosim() + " export " + tracking + " --out " + dir + "/r.csv").exit_code, 0);
  const Csv rc = readCsv(dir + "/r.csv");
  EXPECT_EQ(rc.rows[50][rc.column("x_o[m]")], "");
}

}  // namespace
}  // namespace aerocosim::testing
