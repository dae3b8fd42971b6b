// Inputs a hostile (or careless) user gives the command line that once gave a wrong answer with
// exit 0: a log holding two runs or every event twice, a controller that published no
// reference, output to a full disk, two launches into one new --out, non-finite model inputs,
// edited throw plans. Each now gets one run's answer, a named failure, or a refusal.
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cosim/lcm_log_reader.h"
#include "integration/run_helpers.h"

namespace aerocosim::testing {
namespace {

namespace fs = std::filesystem;

struct Event {
  std::string channel, data;
};

std::vector<Event> readEvents(const std::string& path) {
  LcmLogReader log(path);
  std::vector<Event> out;
  while (const LcmLogReader::Event* e = log.next())
    out.push_back({e->channel, std::string(reinterpret_cast<const char*>(e->data), e->datalen)});
  return out;
}

void putBigEndian(std::string& out, uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

/// Writes events as an LCM log (sync word, number, time stamp, lengths, channel, data).
void writeEvents(const std::string& path, const std::vector<Event>& events) {
  std::string bytes;
  for (std::size_t i = 0; i < events.size(); ++i) {
    putBigEndian(bytes, 0xEDA1DA01u, 4);
    putBigEndian(bytes, i, 8);
    putBigEndian(bytes, 0, 8);
    putBigEndian(bytes, events[i].channel.size(), 4);
    putBigEndian(bytes, events[i].data.size(), 4);
    bytes += events[i].channel + events[i].data;
  }
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
}

/// Reading a log hands the pages read back to the page cache every few MB (a bounded resident
/// set); the data of every event handed out must still read the same after, and after a rewind.
TEST(Hostile, EveryEventsBytesStayValidPastTheReadersReleasedPages) {
  const std::string path = freshDir("reader-window") + "/long.lcm";
  const std::size_t n = 12000, bytes = 3000;  // 36 MB: several release windows
  std::vector<Event> events(n);
  for (std::size_t i = 0; i < n; ++i) {
    events[i].channel = i % 3 == 0 ? "PLANT_STATE" : "SENSOR";
    events[i].data.resize(bytes);
    for (std::size_t k = 0; k < bytes; ++k) events[i].data[k] = static_cast<char>((i * 131 + k * 7) & 0xff);
  }
  writeEvents(path, events);
  LcmLogReader log(path);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::pair<const uint8_t*, int32_t>> seen;
    while (const LcmLogReader::Event* e = log.next()) seen.emplace_back(e->data, e->datalen);
    ASSERT_EQ(seen.size(), n) << "pass " << pass;
    for (std::size_t i = 0; i < n; i += 997)  // read back after every page was handed back
      ASSERT_EQ(std::string(reinterpret_cast<const char*>(seen[i].first), seen[i].second), events[i].data)
          << "event " << i << ", pass " << pass;
    log.rewind();
  }
  EXPECT_FALSE(log.truncated());
  EXPECT_EQ(log.skippedBytes(), 0);
}

/// The tick in an aerocosim message's header (after the 8-byte fingerprint and sim_time_ns).
int64_t tickOf(const std::string& data) {
  int64_t t = 0;
  for (int i = 0; i < 8; ++i) t = (t << 8) | static_cast<unsigned char>(data[16 + static_cast<std::size_t>(i)]);
  return t;
}

/// Two short runs of rc_tracking (seeds 1 and 2), made once for the tests of this file.
class TwoRuns : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = freshDir("hostile");
    for (int seed : {1, 2}) {
      const CommandResult r =
          runCommand(aerocosim() + " run rc_tracking --inprocess --no-progress --seed " + std::to_string(seed) +
                     " --set duration_s=0.3 --out " + dir_ + "/seed" + std::to_string(seed));
      ASSERT_EQ(r.exit_code, 0) << r.output;
    }
  }
  static std::string run(int seed) { return dir_ + "/seed" + std::to_string(seed); }
  static nlohmann::json analyzed(const std::string& run_dir, const std::string& flags = "") {
    const std::string out = run_dir + "-analyze.json";
    runCommand("(" + aerocosim() + " analyze --json " + run_dir + " " + flags + " > " + out + " 2> /dev/null)");
    return readJson(out);
  }
  static int exportedRows(const std::string& run_dir) {
    const CommandResult r = runCommand("(" + aerocosim() + " export " + run_dir + " 2> /dev/null) | wc -l");
    return std::stoi(r.output);
  }
  static std::string dir_;
};
std::string TwoRuns::dir_;

TEST_F(TwoRuns, ALogHoldingTwoRunsIsReadForTheFirstAndSaysSo) {
  const std::string mixed = dir_ + "/concatenated";
  fs::create_directories(mixed);
  ASSERT_EQ(runCommand("cat " + run(1) + "/log.lcm " + run(2) + "/log.lcm > " + mixed + "/log.lcm").exit_code, 0);
  const nlohmann::json one = analyzed(run(1)), two = analyzed(run(2)), m = analyzed(mixed);
  EXPECT_EQ(m["seed"], 1);
  EXPECT_EQ(m["effort"], one["effort"]) << "effort of one run, not of both";
  EXPECT_EQ(m["energy_balance_error"], one["energy_balance_error"]);
  EXPECT_EQ(m["log"]["runs_in_log"].size(), 2u);
  int64_t events_of_two = 0;
  for (const auto& n : two["messages_per_channel"]) events_of_two += n.get<int64_t>();
  EXPECT_EQ(m["log"]["skipped"]["other_runs"][std::to_string(two["run_id"].get<int64_t>())], events_of_two);
  const CommandResult said = runCommand(aerocosim() + " analyze " + mixed);
  EXPECT_EQ(said.exit_code, 0) << said.output;
  EXPECT_NE(said.output.find("holds 2 runs"), std::string::npos) << said.output;
  EXPECT_NE(said.output.find("--run-id picks another run"), std::string::npos) << said.output;
  // The other run, by its id; and a run id the log does not hold.
  const nlohmann::json second = analyzed(mixed, "--run-id " + std::to_string(two["run_id"].get<int64_t>()));
  EXPECT_EQ(second["seed"], 2);
  EXPECT_EQ(second["effort"], two["effort"]);
  const CommandResult unknown = runCommand(aerocosim() + " analyze " + mixed + " --run-id 5");
  EXPECT_EQ(unknown.exit_code, 1) << unknown.output;
  EXPECT_NE(unknown.output.find("holds no run 5"), std::string::npos) << unknown.output;
  // info names the run it describes and lists every run the log holds.
  runCommand("(" + aerocosim() + " info --json " + mixed + " > " + mixed + "-info.json 2> /dev/null)");
  const nlohmann::json info = readJson(mixed + "-info.json");
  EXPECT_EQ(info["seed"], 1);
  EXPECT_EQ(info["runs_in_log"], m["log"]["runs_in_log"]);
  // export: one row per tick of one run.
  EXPECT_EQ(exportedRows(mixed), exportedRows(run(1)));
}

TEST_F(TwoRuns, InterleavedRunsAndEveryEventTwiceGiveEachTickOnce) {
  const auto a = readEvents(run(1) + "/log.lcm"), b = readEvents(run(2) + "/log.lcm");
  std::vector<Event> interleaved, twice;
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    if (i < a.size()) interleaved.push_back(a[i]);
    if (i < b.size()) interleaved.push_back(b[i]);
  }
  for (const auto& e : a) {
    twice.push_back(e);
    twice.push_back(e);
  }
  writeEvents(dir_ + "/interleaved/log.lcm", interleaved);
  writeEvents(dir_ + "/twice/log.lcm", twice);
  const nlohmann::json one = analyzed(run(1));
  for (const char* name : {"interleaved", "twice"}) {
    const nlohmann::json m = analyzed(dir_ + "/" + name);
    EXPECT_EQ(m["effort"], one["effort"]) << name;
    EXPECT_EQ(m["rms_error"], one["rms_error"]) << name;
    EXPECT_EQ(m["messages_per_channel"], one["messages_per_channel"]) << name;
    EXPECT_EQ(exportedRows(dir_ + "/" + name), exportedRows(run(1))) << name;
  }
  const nlohmann::json t = analyzed(dir_ + "/twice");
  EXPECT_EQ(t["log"]["skipped"]["duplicates"]["PLANT_STATE"], one["messages_per_channel"]["PLANT_STATE"]);
  const CommandResult said = runCommand(aerocosim() + " export " + dir_ + "/twice --out " + dir_ + "/twice.csv");
  EXPECT_EQ(said.exit_code, 0) << said.output;
  EXPECT_NE(said.output.find("duplicates (ACTUATOR_CMD"), std::string::npos) << said.output;
}

TEST_F(TwoRuns, MissingOrStaleReferencesFailTheTrackingMetricInsteadOfReadingZero) {
  const auto a = readEvents(run(1) + "/log.lcm");
  std::vector<Event> none, stale;
  for (const auto& e : a) {
    if (e.channel == "REFERENCE") {
      if (tickOf(e.data) < 100) stale.push_back(e);
      continue;
    }
    none.push_back(e);
    stale.push_back(e);
  }
  writeEvents(dir_ + "/no-reference/log.lcm", none);
  writeEvents(dir_ + "/stale-reference/log.lcm", stale);
  for (const char* name : {"no-reference", "stale-reference"}) {
    const std::string d = dir_ + "/" + name;
    const CommandResult r = runCommand(aerocosim() + " analyze " + d);
    EXPECT_EQ(r.exit_code, 1) << name << r.output;
    EXPECT_NE(r.output.find("FAILED metric tracking"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("tracking RMS"), std::string::npos) << "no numbers for it: " << r.output;
    const nlohmann::json m = analyzed(d);
    EXPECT_TRUE(m["tracking_error_m"].is_null()) << name;
    EXPECT_TRUE(m["rms_error"]["p_m"].is_null()) << name;
    EXPECT_EQ(m["failed_metrics"][0]["name"], "tracking") << name;
  }
  EXPECT_NE(analyzed(dir_ + "/no-reference")["failed_metrics"][0]["why"].get<std::string>().find("no REFERENCE"),
            std::string::npos);
  EXPECT_NE(analyzed(dir_ + "/stale-reference")["failed_metrics"][0]["why"].get<std::string>().find("stale"),
            std::string::npos);
  // compare shows it as no number, not as 0.
  const CommandResult c = runCommand(aerocosim() + " compare " + run(1) + " " + dir_ + "/no-reference");
  EXPECT_NE(c.output.find("nan"), std::string::npos) << c.output;
}

TEST_F(TwoRuns, OutputThatCannotBeWrittenIsAnErrorNamingIt) {
  for (const std::string& cmd : {aerocosim() + " scenarios", aerocosim() + " analyze --json " + run(1),
                                 aerocosim() + " info " + run(1), aerocosim() + " export " + run(1)}) {
    const CommandResult r = runCommand("(" + cmd + " > /dev/full)");  // its stderr still reaches us
    EXPECT_EQ(r.exit_code, 1) << cmd << "\n" << r.output;
    EXPECT_NE(r.output.find("cannot write standard output"), std::string::npos) << cmd << "\n" << r.output;
  }
}

TEST(Hostile, ARunDirectoryIsClaimedByOneLaunchOnly) {
  const std::string dir = freshDir("claim");
  // Being written by another launch: refused, nothing touched.
  fs::create_directories(dir + "/busy");
  writeText(dir + "/busy/.aerocosim-launch", "1\n");
  const CommandResult busy =
      runCommand(aerocosim() + " run rc_tracking --inprocess --no-progress --out " + dir + "/busy");
  EXPECT_EQ(busy.exit_code, 2) << busy.output;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir + "/busy"), fs::directory_iterator()), 1);
  // Two launches into one new --out at the same moment, ten times: one wins, and what the
  // directory holds is the winner's (its scenario.yaml has the winner's seed).
  for (int trial = 0; trial < 10; ++trial) {
    const std::string out = dir + "/race" + std::to_string(trial);
    std::vector<pid_t> pids;
    for (int seed : {1, 2}) {
      const pid_t pid = fork();
      if (pid == 0) {
        const std::string cmd = aerocosim() + " run rc_tracking --inprocess --no-progress -q --set duration_s=0.05 " +
                                "--seed " + std::to_string(seed) + " --out " + out + " > " + out + "-" +
                                std::to_string(seed) + ".txt 2>&1";
        execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
        _exit(127);
      }
      pids.push_back(pid);
    }
    std::vector<int> codes;
    for (pid_t p : pids) {
      int status = 0;
      waitpid(p, &status, 0);
      codes.push_back(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    }
    ASSERT_EQ((codes[0] == 0) + (codes[1] == 0), 1) << "trial " << trial << ": exits " << codes[0] << ", " << codes[1];
    const int winner = codes[0] == 0 ? 1 : 2;
    std::ifstream in(out + "/scenario.yaml");
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NE(text.str().find("seed: " + std::to_string(winner) + "\n"), std::string::npos) << text.str();
    EXPECT_EQ(readJson(out + "/summary.json")["seed"], winner);
    EXPECT_FALSE(fs::exists(out + "/.aerocosim-launch")) << "the claim ends with the launch";
  }
}

TEST(Hostile, ModelProbesRefuseNonFiniteInputAndNormaliseHugeQuaternions) {
  const std::string accel = aerocosim() + " model omni_mav accel --design PJD1 --f 10,10,10,10 --json --quat ";
  const CommandResult unit = runCommand(accel + "1,1,0,0"), huge = runCommand(accel + "1e200,1e200,0,0");
  ASSERT_EQ(unit.exit_code, 0) << unit.output;
  ASSERT_EQ(huge.exit_code, 0) << huge.output;
  EXPECT_EQ(unit.output, huge.output) << "1e200,1e200,0,0 is the 90 deg roll 1,1,0,0 is";
  for (const std::string& bad : {accel + "nan,0,0,1", accel + "1,inf,0,0",
                                 aerocosim() + " model omni_mav equilibrium --design PJD1 --rpy nan,0,0",
                                 aerocosim() + " model pvtol_arm accel --case RC --q 0,0,nan,0 --u 15,0,0",
                                 aerocosim() + " model pvtol_arm energy --case EC --ke inf --q 0,0,0,0,0"}) {
    const CommandResult r = runCommand(bad);
    EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.output;
    EXPECT_NE(r.output.find("not a finite number"), std::string::npos) << bad << "\n" << r.output;
  }
}

TEST(Hostile, EditedThrowPlansAreRefusedWholeBeforeAnythingIsWritten) {
  const std::string dir = freshDir("plans");
  std::ifstream in(scenarioPath("plans/rc_throw.json"));
  const nlohmann::json plan = nlohmann::json::parse(in);
  const std::vector<std::pair<std::string, std::function<void(nlohmann::json&)>>> edits = {
      {"release_time_s", [](nlohmann::json& p) { p["release_time_s"] = -1; }},
      {"release_time_s", [](nlohmann::json& p) { p["t0_s"] = p["release_time_s"].get<double>() + 0.5; }},
      {"outputs",
       [](nlohmann::json& p) {
         p["outputs"] = {"z_m", "x_m", "theta12"};
       }},
      {"unknown key 'release_time'", [](nlohmann::json& p) { p["release_time"] = 1.0; }},
      {"object_mass_kg", [](nlohmann::json& p) { p["object_mass_kg"] = -0.1; }},
  };
  for (std::size_t i = 0; i < edits.size(); ++i) {
    nlohmann::json edited = plan;
    edits[i].second(edited);
    const std::string path = dir + "/plan" + std::to_string(i) + ".json";
    writeText(path, edited.dump());
    const std::string out = dir + "/run" + std::to_string(i);
    const CommandResult r = runCommand(
        aerocosim() + " run rc_throw --inprocess --no-progress --set vehicle.throw.plan=" + path + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << edits[i].first << "\n" << r.output;
    EXPECT_NE(r.output.find(edits[i].first), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(path), std::string::npos) << "names the file: " << r.output;
    EXPECT_FALSE(fs::exists(out)) << "nothing written for " << edits[i].first;
  }
}

TEST(Hostile, ArgumentsThatAreNotUtf8AreRefusedBeforeAnythingIsWritten) {
  const std::string dir = freshDir("utf8");
  for (const std::string& args :
       {std::string("--out ") + dir + "/bad$'\\xff'name", "--out " + dir + "/good --set name=$'\\xc3\\x28'"}) {
    const CommandResult r =
        runCommand("bash -c \"" + aerocosim() + " run rc_tracking --inprocess --no-progress " + args + "\"");
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("is not valid UTF-8"), std::string::npos) << r.output;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 0) << "nothing written";
}

TEST(Hostile, WhatAnExternalControllerStartedEndsWithTheRun) {
  const std::string dir = freshDir("grandchildren");
  // The documented shape of --controller-cmd: a shell that starts the controller; here it also
  // leaves a process of its own behind, which must not outlive the run.
  const std::string marker = "sleep 98765" + std::to_string(getpid() % 10);
  const std::string cmd = marker +
                          " & exec " AEROCOSIM_BIN_DIR
                          "/aerocosim-controller --scenario \"$AEROCOSIM_SCENARIO\" --lcm-url \"$AEROCOSIM_LCM_URL\"";
  const CommandResult r = runCommand(aerocosim() + " run rc_hover --set duration_s=0.5 --netns --no-progress --out " +
                                     dir + "/run --controller-cmd '" + cmd + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  // "[s]leep" matches the process but not this shell's own command line.
  const CommandResult left = runCommand("pgrep -f '[s]" + marker.substr(1) + "' || true");
  EXPECT_EQ(left.output, "") << "still running after the run: " << left.output;
}

TEST(Hostile, AControllerThatNeverStartsIsTheOneNamed) {
  const std::string dir = freshDir("never-started");
  const CommandResult r = runCommand(aerocosim() + " run rc_hover --set duration_s=0.5 --set lockstep.timeout_s=2 " +
                                     "--set lockstep.hang_after_s=1 --netns --no-progress " + "--out " + dir +
                                     "/run --controller-cmd 'exec sleep 30'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const nlohmann::json s = readJson(dir + "/run/summary.json");
  const std::string reason = s.value("reason", "");
  EXPECT_NE(reason.find("no hello within 2 s from: controller"), std::string::npos) << reason;
  EXPECT_EQ(reason.find("sensor process"), std::string::npos) << reason;
  EXPECT_EQ(reason.find("logger process"), std::string::npos) << reason;
}

TEST(Hostile, SizesThatWouldExhaustMemoryAreRefusedBeforeAnythingIsAllocated) {
  const std::string dir = freshDir("sizes");
  writeText(dir + "/seeds.yaml", "scenario: rc_tracking\nseeds: 1000000000\n");
  std::string grid = "scenario: rc_tracking\ngrid:\n";
  for (int axis = 0; axis < 10; ++axis)
    grid += "  vehicle.params.d1[" + std::to_string(axis % 2) + "]: [0,1,2,3,4,5,6,7,8,9]\n";
  writeText(dir + "/grid.yaml", grid);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {aerocosim() + " sweep " + dir + "/seeds.yaml --out " + dir + "/s1", "over the limit of 100000"},
      {aerocosim() +
           " sweep rc_tracking --vary duration_s=1,2,3,4,5,6,7,8,9,10 "
           "--vary rates.controller_hz=100,125,200,250,500,1000,50,40,20,10 "
           "--vary controller_delay_ticks=0,1,2,3,4,5,6,7,8,9 --vary integrator.rtol=1e-3,1e-4,1e-5,1e-6,1e-7,"
           "1e-8,1e-9,1e-10,1e-11,1e-12 --seeds 20 --out " +
           dir + "/s2",
       "over the limit of 100000"},
      {aerocosim() + " sweep " + dir + "/grid.yaml --out " + dir + "/s3", "over the limit of 100000"},
      {aerocosim() + " plan throw --case RC --grid 1e-9 --out " + dir + "/p1", "constraint points, over the limit"},
      {aerocosim() + " plan throw --case RC --segment 1e-6 --out " + dir + "/p2", "spline segments, over the limit"},
      {aerocosim() + " plan throw --case RC --end 100000 --out " + dir + "/p3", "over the limit of 60 s"},
      {aerocosim() + " plan throw --case RC --tL 1.0005 --out " + dir + "/p4", "not on a 1 ms plant tick"},
  };
  for (const auto& [cmd, says] : cases) {
    const CommandResult r = runCommand("ulimit -v 4000000; " + cmd);  // 4 GB: a refusal needs none of it
    EXPECT_EQ(r.exit_code, 2) << cmd << "\n" << r.output;
    EXPECT_NE(r.output.find(says), std::string::npos) << cmd << "\n" << r.output;
  }
  for (const char* out : {"s1", "s2", "s3", "p1", "p2", "p3", "p4"}) EXPECT_FALSE(fs::exists(dir + "/" + out)) << out;
}

TEST(Hostile, SmallerMistakesAreRefusedNamingTheInput) {
  const std::string dir = freshDir("smaller");
  ASSERT_EQ(runCommand("mkfifo " + dir + "/fifo.yaml").exit_code, 0);
  writeText(dir + "/broken-sweep.yaml", "scenario: rc_tracking\ngrid: {duration_s: [1, 2\n");
  const std::string run = aerocosim() + " run rc_tracking --inprocess --no-progress ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {aerocosim() + " run " + dir + "/fifo.yaml --inprocess --out " + dir + "/r1", "not a regular file"},
      {aerocosim() + " run /dev/zero --inprocess --out " + dir + "/r2", "not a regular file"},
      {aerocosim() + " sweep " + dir + "/broken-sweep.yaml --out " + dir + "/r3", "not valid YAML"},
      {run + "--set 'name=\"a\\0b\"' --out " + dir + "/r4", "control character 0x00"},
      {run + "--seed 9223372036854775808 --out " + dir + "/r5", "2^63 or more"},
      {run + "--realtime --speed 1e-300 --out " + dir + "/r6", "give 0.001 to 1000"},
  };
  for (const auto& [cmd, says] : cases) {
    const CommandResult r = runCommand(cmd);
    EXPECT_EQ(r.exit_code, 2) << cmd << "\n" << r.output;
    EXPECT_NE(r.output.find(says), std::string::npos) << cmd << "\n" << r.output;
  }
  for (const char* out : {"r1", "r2", "r3", "r4", "r5", "r6"}) EXPECT_FALSE(fs::exists(dir + "/" + out)) << out;
  // export --out - is standard output, as for most tools (no file named "-").
  const std::string one = shortInProcessRun(dir, "rc_tracking", "0.05");
  const CommandResult e = runCommand("cd " + dir + " && " + aerocosim() + " export " + one + " --out - | head -1");
  EXPECT_EQ(e.output.rfind("t[s],tick[-]", 0), 0u) << e.output;
  EXPECT_FALSE(fs::exists(dir + "/-"));
}

TEST(Hostile, ASweepOfARelativePlanPathRunsWhatItChecked) {
  // Relative to the scenario's folder, as with `run --set`, from whatever directory it is typed in.
  const std::string dir = freshDir("sweep-relative");
  const CommandResult r = runCommand("cd /tmp && " + aerocosim() +
                                     " sweep rc_throw --vary vehicle.throw.plan=plans/rc_throw.json "
                                     "--set duration_s=1.05 --no-progress --out " +
                                     dir + "/sweep");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("stable"), std::string::npos) << r.output;
}

TEST(Hostile, ANamespaceLeftByAKilledLauncherIsRemovedByTheNext) {
  if (!isRoot() || runCommand("ip netns list").exit_code != 0) GTEST_SKIP() << "needs root and ip netns";
  const pid_t gone = fork();
  if (gone == 0) _exit(0);
  waitpid(gone, nullptr, 0);  // a pid no launcher has any more
  const std::string stale = "aerocosim-" + std::to_string(gone);
  if (runCommand("ip netns add " + stale).exit_code != 0) GTEST_SKIP() << "ip netns add failed";
  const std::string dir = freshDir("stale-netns");
  const CommandResult r =
      runCommand(aerocosim() + " run rc_tracking --set duration_s=0.1 --netns --no-progress --out " + dir + "/run");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const CommandResult list = runCommand("ip netns list");
  EXPECT_EQ(list.output.find(stale), std::string::npos) << list.output;
  runCommand("ip netns del " + stale + " 2> /dev/null");
}

}  // namespace
}  // namespace aerocosim::testing
