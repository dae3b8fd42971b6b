// The command line as a person uses it: --version and provenance, `info`, `--set`, scenarios by
// name, usage errors, and no file left behind by a command that fails.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "integration/run_helpers.h"

namespace aerocosim::testing {
namespace {

namespace fs = std::filesystem;

std::string firstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

std::string hostName() {
  char buf[256] = {0};
  gethostname(buf, sizeof(buf) - 1);
  return buf;
}

/// `git` in the source tree, or "" where there is no git or no repository.
std::string git(const std::string& args) {
  const CommandResult r = runCommand("git -C '" AEROCOSIM_SOURCE_DIR "' " + args);
  return r.exit_code == 0 ? r.output : "";
}

/// A short run of a shipped scenario (by name), in one process.
std::string shortRun(const std::string& dir, const std::string& name, const std::string& extra = "") {
  const std::string out = dir + "/" + name;
  const CommandResult r = runCommand(aerocosim() + " run " + name +
                                     " --inprocess --no-progress --set duration_s=1 --out " + out + " " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return out;
}

TEST(Cli, VersionNamesTheRevisionOfTheTreeAsBuilt) {
  const CommandResult r = runCommand(aerocosim() + " --version");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("aerocosim " AEROCOSIM_VERSION " (revision ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find(" build of "), std::string::npos) << r.output;
  const std::string head = firstLine(git("rev-parse --short=12 HEAD"));
  if (head.empty()) GTEST_SKIP() << "no git repository here: the revision is 'unknown'";
  // (whether the tree is dirty is checked on the generator below: an edit since the build
  // would make the binary's flag stale here)
  EXPECT_NE(r.output.find("revision " + head), std::string::npos)
      << r.output << " (expected " << head << ": rebuild after a commit)";
}

TEST(Cli, BuildInfoIsRewrittenOnlyWhenItChanges) {
  const std::string dir = freshDir("build-info");
  const std::string out = dir + "/build_info.cpp";
  const std::string gen = std::string(AEROCOSIM_CMAKE_COMMAND) + " -DSOURCE_DIR=" AEROCOSIM_SOURCE_DIR " -DOUT=" + out +
                          " -DBUILD_TYPE=Release";
  const std::string script = " -P " AEROCOSIM_SOURCE_DIR "/cmake/build_info.cmake";
  ASSERT_EQ(runCommand(gen + " -DVERSION=1.2.3" + script).exit_code, 0);
  const auto first = fs::last_write_time(out);
  ASSERT_EQ(runCommand("sleep 0.05").exit_code, 0);
  ASSERT_EQ(runCommand(gen + " -DVERSION=1.2.3" + script).exit_code, 0);
  EXPECT_EQ(fs::last_write_time(out), first) << "unchanged: not rewritten (nothing relinks)";
  ASSERT_EQ(runCommand(gen + " -DVERSION=1.2.4" + script).exit_code, 0);
  EXPECT_NE(fs::last_write_time(out), first) << "changed: rewritten";
  std::ifstream in(out);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("kVersion = \"1.2.4\""), std::string::npos) << text;
  EXPECT_NE(text.find("kBuildType = \"Release\""), std::string::npos) << text;
  const std::string head = firstLine(git("rev-parse --short=12 HEAD"));
  if (head.empty()) return;  // no git here: "unknown"
  const bool dirty = !git("status --porcelain --untracked-files=no").empty();
  EXPECT_NE(text.find("kRevision = \"" + head + "\""), std::string::npos) << text;
  EXPECT_NE(text.find(std::string("kDirty = ") + (dirty ? "true" : "false")), std::string::npos) << text;
}

TEST(Cli, InfoDescribesRunsOfBothVehiclesWithTheirProvenance) {
  const std::string dir = freshDir("info");
  const std::string version = runCommand(aerocosim() + " --version").output;
  for (const std::string name : {"rc_tracking", "omni_pjd1"}) {
    const std::string run = shortRun(dir, name, "--seed 5");
    const CommandResult human = runCommand(aerocosim() + " info " + run);
    EXPECT_EQ(human.exit_code, 0) << human.output;
    EXPECT_NE(human.output.find("status:        complete"), std::string::npos) << human.output;
    EXPECT_NE(human.output.find("PLANT_STATE          plant_state_t"), std::string::npos) << human.output;
    const CommandResult r = runCommand(aerocosim() + " info --json " + run + " 2>/dev/null");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto j = nlohmann::json::parse(r.output);
    const bool omni = name == "omni_pjd1";
    EXPECT_EQ(j["vehicle"], omni ? "omni_mav" : "pvtol_arm");
    EXPECT_EQ(j["variant_key"], omni ? "design" : "case");
    EXPECT_EQ(j["case"], omni ? "PJD1" : "RC");
    EXPECT_EQ(j["scenario"]["name"], name);
    EXPECT_EQ(j["scenario"]["file"], AEROCOSIM_SOURCE_DIR "/scenarios/" + name + ".yaml");
    EXPECT_EQ(j["seed"], 5);
    EXPECT_EQ(j["status"], "complete");
    EXPECT_EQ(j["ticks"]["expected"], 1000);
    EXPECT_EQ(j["ticks"]["last_logged"], 1000);
    EXPECT_DOUBLE_EQ(j["duration_s"]["logged"].get<double>(), 1.0);
    EXPECT_EQ(j["log_bytes"].get<int64_t>(), static_cast<int64_t>(fs::file_size(run + "/log.lcm")));
    std::map<std::string, nlohmann::json> channels;
    for (const auto& c : j["channels"]) channels[c["name"].get<std::string>()] = c;
    EXPECT_EQ(channels["PLANT_STATE"]["type"], "plant_state_t");
    EXPECT_EQ(channels["PLANT_STATE"]["messages"], 1001);
    EXPECT_NEAR(channels["PLANT_STATE"]["rate_hz"].get<double>(), 1000.0, 1e-6);
    EXPECT_EQ(channels["RUN_META"]["messages"], 1);
    EXPECT_TRUE(channels["RUN_META"]["rate_hz"].is_null());
    const std::string position = omni ? "OMNI_POSITION" : "SENSOR_POSITION";
    EXPECT_EQ(channels[position]["type"], omni ? "omni_position_t" : "sensor_position_t");
    EXPECT_NEAR(channels[position]["rate_hz"].get<double>(), 30.0, 0.5);
    // Provenance: the build that ran (as --version says), this host, the launch as typed.
    for (const auto& p : {j["provenance"], j["launcher_provenance"], readJson(run + "/summary.json")["provenance"]}) {
      EXPECT_NE(version.find("revision " + p["revision"].get<std::string>() + (p["dirty"].get<bool>() ? "-dirty" : "")),
                std::string::npos)
          << p.dump() << " vs " << version;
      EXPECT_EQ(p["version"], AEROCOSIM_VERSION);
      EXPECT_EQ(p["host"], hostName());
      EXPECT_FALSE(p["build_type"].get<std::string>().empty());
      EXPECT_TRUE(std::regex_match(p["build_date"].get<std::string>(), std::regex("\\d{4}-\\d\\d-\\d\\d"))) << p.dump();
      EXPECT_TRUE(std::regex_match(p["started_utc"].get<std::string>(),
                                   std::regex("\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\dZ")))
          << p.dump();
      EXPECT_EQ(p["command_line"], aerocosim() + " run " + name +
                                       " --inprocess --no-progress --set duration_s=1 --out " + run + " --seed 5");
    }
  }
}

TEST(Cli, EveryProcessOfAMultiProcessRunRecordsTheLaunchAsTyped) {
  const std::string dir = freshDir("provenance-multi");
  // --netns relaunches the launcher inside a namespace (or on loopback multicast without one),
  // which starts the plant as its own process: both still record the command as typed.
  const std::string typed =
      aerocosim() + " run rc_tracking --netns --no-progress --set duration_s=0.5 --out " + dir + "/multi";
  const CommandResult r = runCommand(typed);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CommandResult info = runCommand(aerocosim() + " info --json " + dir + "/multi 2>/dev/null");
  ASSERT_EQ(info.exit_code, 0) << info.output;
  const auto j = nlohmann::json::parse(info.output);
  EXPECT_EQ(j["provenance"]["command_line"], typed) << "RUN_META, by the plant process";
  EXPECT_EQ(j["launcher_provenance"]["command_line"], typed) << "summary.json, by the launcher";
  EXPECT_EQ(j["mode"], "multiprocess");
  // The provenance differs from an in-process run's, the payloads do not: diff leaves it out.
  shortRun(dir, "rc_tracking", "--set duration_s=0.5");
  const CommandResult diff = runCommand(aerocosim() + " diff " + dir + "/multi " + dir + "/rc_tracking");
  EXPECT_EQ(diff.exit_code, 0) << diff.output;
}

// Every command's --help as a person reads it: an option's name and its description never run
// together (at least two spaces between them, or the description on the next line), and what it
// needs or excludes is said in its description.
TEST(Cli, HelpNeverRunsAnOptionIntoItsDescription) {
  for (const char* command : {"",
                              "run",
                              "scenarios",
                              "rerun-controller",
                              "info",
                              "analyze",
                              "export",
                              "compare",
                              "diff",
                              "report",
                              "reproduce",
                              "animate",
                              "sweep",
                              "sweep collect",
                              "plan throw",
                              "model pvtol_arm accel",
                              "model omni_mav equilibrium",
                              "bench",
                              "foxglove",
                              "spy",
                              "replay",
                              "logplayer-gui"}) {
    const CommandResult help = runCommand(aerocosim() + " " + command + " --help");
    ASSERT_EQ(help.exit_code, 0) << command << ": " << help.output;
    EXPECT_EQ(help.output.find("Excludes:"), std::string::npos) << command << ":\n" << help.output;
    EXPECT_EQ(help.output.find("Needs:"), std::string::npos) << command << ":\n" << help.output;
    std::vector<std::string> lines;
    std::istringstream in(help.output);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const std::string& line = lines[i];
      if (line.rfind("  -", 0) != 0 || line.size() <= 30) continue;
      // A name too long for the column stands alone, its description on the next line.
      if (i + 1 < lines.size() && lines[i + 1].rfind(std::string(30, ' '), 0) == 0) continue;
      EXPECT_EQ(line.substr(28, 2), "  ") << command << ": '" << line << "'";
    }
  }
}

// -q leaves only errors and warnings, -v makes every process of a multi-process run say more
// (its scenario and LCM URL), anywhere on the command line; the results do not change.
TEST(Cli, VerbosityReachesEveryProcess) {
  const std::string dir = freshDir("verbosity");
  const std::string run = " run " + scenarioPath("rc_tracking.yaml") + " --set duration_s=0.3";
  const CommandResult quiet = runCommand(aerocosim() + " -q" + run + " --inprocess --out " + dir + "/q");
  EXPECT_EQ(quiet.exit_code, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find("aerocosim: rc_tracking"), std::string::npos) << quiet.output;  // the start line
  EXPECT_EQ(quiet.output.find("tracking RMS"), std::string::npos) << quiet.output;            // the summary
  EXPECT_TRUE(fs::exists(dir + "/q/summary.json")) << "the summary is still written";
  const CommandResult normal = runCommand(aerocosim() + run + " --inprocess --out " + dir + "/n");
  EXPECT_NE(normal.output.find("aerocosim: rc_tracking"), std::string::npos) << normal.output;
  const CommandResult verbose = runCommand(aerocosim() + run + " --out " + dir + "/v -v");
  EXPECT_EQ(verbose.exit_code, 0) << verbose.output;
  EXPECT_EQ(quiet.output.find("scenario /"), std::string::npos) << quiet.output;
  for (const char* process : {"plant", "sensor", "controller", "logger"})
    EXPECT_NE(verbose.output.find(std::string("aerocosim-") + process + ": scenario "), std::string::npos)
        << process << "\n"
        << verbose.output;
  const CommandResult d = runCommand(aerocosim() + " diff " + dir + "/v " + dir + "/n");
  EXPECT_EQ(d.exit_code, 0) << d.output;
}

TEST(Cli, InfoSaysTruncatedOrFailedAndRefusesWhatIsNoRun) {
  const std::string dir = freshDir("info-bad");
  const std::string whole = shortRun(dir, "rc_tracking");
  const auto size = fs::file_size(whole + "/log.lcm");
  // A copy cut in the middle of an event: what it holds is shown, and it says truncated.
  fs::create_directories(dir + "/cut");
  fs::copy_file(whole + "/summary.json", dir + "/cut/summary.json");
  ASSERT_EQ(runCommand("head -c " + std::to_string(size / 2 + 13) + " " + whole + "/log.lcm > " + dir + "/cut/log.lcm")
                .exit_code,
            0);
  const CommandResult cut = runCommand(aerocosim() + " info " + dir + "/cut");
  EXPECT_EQ(cut.exit_code, 1) << cut.output;
  EXPECT_NE(cut.output.find("status:        truncated"), std::string::npos) << cut.output;
  EXPECT_NE(cut.output.find("the log ends at tick"), std::string::npos) << cut.output;
  EXPECT_NE(cut.output.find("an event cut short by the end of the file"), std::string::npos) << cut.output;
  EXPECT_NE(cut.output.find("PLANT_STATE"), std::string::npos) << "still shows the channels: " << cut.output;
  // A failed run says so, with the launcher's reason.
  fs::create_directories(dir + "/failed");
  fs::copy_file(whole + "/log.lcm", dir + "/failed/log.lcm");
  auto summary = readJson(whole + "/summary.json");
  summary["status"] = "failed";
  summary["reason"] = "the controller process exited with code 1";
  writeText(dir + "/failed/summary.json", summary.dump());
  const CommandResult failed = runCommand(aerocosim() + " info " + dir + "/failed");
  EXPECT_EQ(failed.exit_code, 1) << failed.output;
  EXPECT_NE(failed.output.find("status:        failed (the controller process exited with code 1)"), std::string::npos)
      << failed.output;
  // Only the log, whole: complete, and it says the summary is missing.
  fs::create_directories(dir + "/bare");
  fs::copy_file(whole + "/log.lcm", dir + "/bare/log.lcm");
  const CommandResult bare = runCommand(aerocosim() + " info " + dir + "/bare");
  EXPECT_EQ(bare.exit_code, 0) << bare.output;
  EXPECT_NE(bare.output.find("no summary.json"), std::string::npos) << bare.output;
  // A summary.json that is no JSON: said, and the status comes from the log alone.
  writeText(dir + "/bare/summary.json", "{\"status\": \"comp");
  const CommandResult bad_summary = runCommand(aerocosim() + " info " + dir + "/bare");
  EXPECT_EQ(bad_summary.exit_code, 0) << bad_summary.output;
  EXPECT_NE(bad_summary.output.find("summary.json is not readable JSON"), std::string::npos) << bad_summary.output;
  // Garbage, and what is no run directory at all.
  fs::create_directories(dir + "/garbage");
  ASSERT_EQ(runCommand("head -c 100000 /dev/urandom > " + dir + "/garbage/log.lcm").exit_code, 0);
  const CommandResult garbage = runCommand(aerocosim() + " info " + dir + "/garbage");
  EXPECT_EQ(garbage.exit_code, 1) << garbage.output;
  EXPECT_NE(garbage.output.find("not readable as an aerocosim log"), std::string::npos) << garbage.output;
  const CommandResult missing = runCommand(aerocosim() + " info " + dir + "/nowhere");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find(dir + "/nowhere: no such directory"), std::string::npos) << missing.output;
  const CommandResult empty = runCommand(aerocosim() + " info " + dir + "/cut/..");
  EXPECT_EQ(empty.exit_code, 2) << empty.output;
  EXPECT_NE(empty.output.find("holds no log.lcm"), std::string::npos) << empty.output;
}

TEST(Cli, SetOverridesKeysAndTheRunDirectoryShowsThem) {
  const std::string dir = freshDir("set");
  // (a --set before the scenario takes one KEY=VALUE, not the scenario too)
  const CommandResult r = runCommand(aerocosim() + " run --set 'vehicle.params.d1[0]=0.05' rg_tracking --inprocess " +
                                     "--no-progress --out " + dir + "/a --set duration_s=0.5 --seed 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir + "/a/scenario.yaml");
  const std::string resolved((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(resolved.find("d1: [0.05, 0.04]"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("\nduration_s: 0.5\n"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("\nseed: 3\n"), std::string::npos) << resolved;
  const auto summary = readJson(dir + "/a/summary.json");
  EXPECT_EQ(summary["seed"], 3);
  EXPECT_EQ(summary["expected_ticks"], 500);
  // A key the scenario does not have, or a value it does not allow: exit 2, named, nothing written.
  const CommandResult key = runCommand(aerocosim() + " run rg_tracking --out " + dir + "/b --set vehicle.parms.ke=3");
  EXPECT_EQ(key.exit_code, 2) << key.output;
  EXPECT_NE(key.output.find("no key 'vehicle.parms' in the scenario (did you mean 'vehicle.params'?)"),
            std::string::npos)
      << key.output;
  const CommandResult value =
      runCommand(aerocosim() + " run rg_tracking --out " + dir + "/b --set vehicle.params.m1=-1");
  EXPECT_EQ(value.exit_code, 2) << value.output;
  EXPECT_NE(value.output.find("vehicle.params.m1"), std::string::npos) << value.output;
  const CommandResult form = runCommand(aerocosim() + " run rg_tracking --out " + dir + "/b --set seed");
  EXPECT_EQ(form.exit_code, 2) << form.output;
  EXPECT_NE(form.output.find("--set needs KEY=VALUE"), std::string::npos) << form.output;
  EXPECT_FALSE(fs::exists(dir + "/b")) << "nothing written for bad input";
}

TEST(Cli, SeedsMustBeNonNegativeIntegers) {
  const std::string dir = freshDir("seed");
  for (const std::string bad : {"-3", "abc", "3.5", "''"}) {
    const CommandResult r = runCommand(aerocosim() + " run rc_tracking --out " + dir + "/a --seed " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("seed"), std::string::npos) << r.output;
  }
  writeText(dir + "/negative.yaml", "seed: -1\n");
  const std::string sc = scenarioWith(dir, "rc_tracking.yaml", "seed: 7", "seed: -1");
  const CommandResult file = runCommand(aerocosim() + " run " + sc + " --out " + dir + "/a");
  EXPECT_EQ(file.exit_code, 2) << file.output;
  EXPECT_NE(file.output.find("seed: must be a non-negative integer"), std::string::npos) << file.output;
  EXPECT_FALSE(fs::exists(dir + "/a"));
}

TEST(Cli, ScenariosAreListedAndFoundByName) {
  const CommandResult list = runCommand(aerocosim() + " scenarios");
  ASSERT_EQ(list.exit_code, 0) << list.output;
  // Each description is its scenario's first sentence, whole, wrapped under its column: the
  // lines of ec30_throw's (its comment spreads it over three lines and "Sec. VIII-D" is no end).
  const std::string listed = "\n" + list.output;
  const auto at = listed.find("\nec30_throw ");
  ASSERT_NE(at, std::string::npos) << list.output;
  std::istringstream rest(listed.substr(at + 1));
  std::string line, description;
  std::getline(rest, line);
  description = line.substr(line.find_first_not_of(' ', std::string("ec30_throw").size()));
  while (std::getline(rest, line) && line.rfind("    ", 0) == 0)
    description += " " + line.substr(line.find_first_not_of(' '));
  EXPECT_EQ(description.rfind("Aerial throwing (the PVTOL paper, Sec. VIII-D, Fig. 9), Case EC", 0), 0u) << description;
  EXPECT_EQ(description.substr(description.size() - 32), "flown under Table IV conditions.") << description;
  std::istringstream all(list.output);
  while (std::getline(all, line)) EXPECT_LE(line.size(), 100u) << line;
  EXPECT_NE(list.output.find("\nomni_pjd2 "), std::string::npos) << list.output;
  // A scenario of one's own in the current directory is found by name, and listed.
  const std::string dir = freshDir("by-name");
  const std::string own = scenarioWith(dir, "rc_tracking.yaml", "name: rc_tracking", "name: my_case");
  fs::rename(own, dir + "/my_case.yaml");
  writeText(dir + "/notes.yaml", "# not a scenario\nfoo: 1\n");
  const CommandResult mine = runCommand("cd " + dir + " && " + aerocosim() + " scenarios");
  EXPECT_NE(mine.output.find("my_case "), std::string::npos) << mine.output;
  EXPECT_EQ(mine.output.find("notes"), std::string::npos) << "only files that read as scenarios: " << mine.output;
  const CommandResult run = runCommand("cd " + dir + " && " + aerocosim() +
                                       " run my_case --inprocess --no-progress --set duration_s=0.2 --out out");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(readJson(dir + "/out/summary.json")["scenario"], dir + "/my_case.yaml");
  const CommandResult typo = runCommand(aerocosim() + " run rc_trackng --out " + dir + "/x");
  EXPECT_EQ(typo.exit_code, 2) << typo.output;
  EXPECT_NE(typo.output.find("did you mean 'rc_tracking'?"), std::string::npos) << typo.output;
  EXPECT_FALSE(fs::exists(dir + "/x"));
}

TEST(Cli, TheWindowsSayInOneLineWhenThereIsNoDisplay) {
  for (const std::string& cmd :
       {std::string(" spy"), " logplayer-gui " + std::string(AEROCOSIM_SOURCE_DIR) + "/scenarios/rc_tracking.yaml"}) {
    const CommandResult r = runCommand("env -u DISPLAY -u WAYLAND_DISPLAY " + aerocosim() + cmd);
    EXPECT_EQ(r.exit_code, 2) << cmd << ": " << r.output;
    EXPECT_NE(r.output.find("no display (DISPLAY is not set)"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("Exception"), std::string::npos) << r.output;
  }
}

TEST(Cli, AnInstalledAerocosimFindsTheInstalledScenarios) {
  const std::string prefix = freshDir("install");
  const CommandResult install =
      runCommand(std::string(AEROCOSIM_CMAKE_COMMAND) + " --install " AEROCOSIM_BUILD_DIR " --prefix " + prefix);
  ASSERT_EQ(install.exit_code, 0) << install.output;
  const std::string share = prefix + "/share/aerocosim/scenarios";
  ASSERT_TRUE(fs::exists(share + "/rc_tracking.yaml"));
  writeText(share + "/zz_installed_only.yaml", "# Only in the share directory\n");
  const CommandResult list = runCommand("cd / && " + prefix + "/bin/aerocosim scenarios");
  ASSERT_EQ(list.exit_code, 0) << list.output;
  EXPECT_TRUE(std::regex_search(list.output, std::regex("\nzz_installed_only +Only in the share directory\n")))
      << list.output;
  const CommandResult missing = runCommand("cd / && " + prefix + "/bin/aerocosim run no_such_scenario");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find(share), std::string::npos) << "says where it looked: " << missing.output;
  fs::remove_all(prefix);  // a copy of every executable
}

TEST(Cli, UsageErrorsExitTwoWithAHint) {
  const struct {
    std::string args, hint;
  } cases[] = {
      {"rn rc_tracking", "'rn' is not a command (did you mean 'run'?)"},
      {"infos x", "(did you mean 'info'?)"},
      {"model pvtol_arm accell --case RC", "'accell' is not a command (did you mean 'accel'?)"},
      // Only the PVTOL has an energy probe; the omni MAV's help does not offer one.
      {"model omni_mav energy --design PJD2",
       "'energy' is not a command; `aerocosim model omni_mav --help` lists them"},
      {"run rc_tracking --sed 3", "--sed is not an option of `aerocosim run` (did you mean '--seed'?)"},
      {"sweep rc_tracking --vary seed=1,2 --out /nonexistent/x --no-progres", "(did you mean '--no-progress'?)"},
      {"info", "dir is required"},
      {"run rc_tracking --pace nan", "--pace"},
      {"run rc_tracking --lcm-url udpm://10.1.2.3:7667 --out /tmp/aerocosim-bad-url-run",
       "'10.1.2.3' is not a multicast IPv4 address"},
      {"run rc_tracking --lcm-url 'udpm://239.255.76.67:7667?ttl=0&rcvbuf=9' --out /tmp/aerocosim-bad-url-run",
       "unknown option 'rcvbuf'"},
      {"AEROCOSIM_SPIN_US=soon run rc_tracking --out /tmp/aerocosim-bad-url-run", "AEROCOSIM_SPIN_US='soon'"},
      {"", "A subcommand is required"},
  };
  for (const auto& c : cases) {
    // "VAR=value args": the variable in the command's environment.
    const bool env = c.args.rfind("AEROCOSIM_", 0) == 0;
    const std::string cmd =
        env ? c.args.substr(0, c.args.find(' ')) + " " + aerocosim() + c.args.substr(c.args.find(' '))
            : aerocosim() + " " + c.args;
    const CommandResult r = runCommand(cmd);
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.output;
    EXPECT_NE(r.output.find(c.hint), std::string::npos) << c.args << ": " << r.output;
  }
  EXPECT_NE(runCommand("test -e /tmp/aerocosim-bad-url-run").exit_code, 0) << "a refused bus wrote a run directory";
  for (const std::string cmd : {"info", "scenarios", "run", "sweep", "export", "report"}) {
    const CommandResult help = runCommand(aerocosim() + " " + cmd + " --help");
    EXPECT_EQ(help.exit_code, 0) << help.output;
    EXPECT_NE(help.output.find("Usage:"), std::string::npos) << help.output;
  }
  // The process executables too: a bad option is a usage error (2), --help a success.
  for (const char* exe : {"aerocosim-plant", "aerocosim-sensor", "aerocosim-controller", "aerocosim-logger"}) {
    const std::string bin = std::string(AEROCOSIM_BIN_DIR) + "/" + exe;
    EXPECT_EQ(runCommand(bin + " --scenario x.yaml --no-such-option").exit_code, 2) << exe;
    EXPECT_EQ(runCommand(bin).exit_code, 2) << exe;  // --scenario is required
    EXPECT_EQ(runCommand(bin + " --help").exit_code, 0) << exe;
  }
  EXPECT_NE(runCommand(aerocosim() + " run --help").output.find("--set"), std::string::npos);
  EXPECT_NE(runCommand(aerocosim() + " sweep --help").output.find("--no-progress"), std::string::npos);
  EXPECT_NE(runCommand(aerocosim() + " info --help").output.find("--json"), std::string::npos);
}

TEST(Cli, SweepProgressOnATerminalUnlessNoProgress) {
  if (runCommand("command -v script").exit_code != 0) GTEST_SKIP() << "no script(1) to give the sweep a terminal";
  const std::string dir = freshDir("sweep-progress");
  const std::string sweep = aerocosim() + " sweep rc_tracking --vary duration_s=0.1 --jobs 1 --out " + dir;
  const CommandResult shown = runCommand("script -qec '" + sweep + "/a' /dev/null");
  ASSERT_EQ(shown.exit_code, 0) << shown.output;
  EXPECT_NE(shown.output.find("1 / 1 points done"), std::string::npos) << shown.output;
  const CommandResult quiet = runCommand("script -qec '" + sweep + "/b --no-progress' /dev/null");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find("points done"), std::string::npos) << quiet.output;
}

TEST(Cli, ExportWritesShortestNumbersAndNoFileForABadRunDirectory) {
  const std::string dir = freshDir("export");
  const CommandResult bad = runCommand(aerocosim() + " export " + dir + "/nonexistent --out " + dir + "/x.csv");
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  EXPECT_FALSE(fs::exists(dir + "/x.csv")) << "no empty file left behind";
  std::vector<std::string> left;
  for (const auto& f : fs::directory_iterator(dir)) left.push_back(f.path().string());
  EXPECT_TRUE(left.empty()) << left[0];
  const std::string run = shortRun(dir, "rc_tracking");
  const CommandResult good = runCommand(aerocosim() + " export " + run + " --out " + dir + "/a.csv");
  ASSERT_EQ(good.exit_code, 0) << good.output;
  std::ifstream in(dir + "/a.csv");
  std::string line;
  for (int i = 0; i < 4; ++i) std::getline(in, line);  // the header, ticks 0, 1, 2
  EXPECT_EQ(line.rfind("0.002,2,", 0), 0u) << line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("0.003,3,", 0), 0u) << "not 0.0030000000000000001: " << line;
}

}  // namespace
}  // namespace aerocosim::testing
