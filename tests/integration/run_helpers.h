#pragma once
// Helpers for tests that drive the real `aerocosim` command line.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace aerocosim::testing {

struct CommandResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr
};

inline CommandResult runCommand(const std::string& cmd) {
  CommandResult r;
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof(buf), pipe)) > 0) r.output.append(buf, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string aerocosim() { return AEROCOSIM_BIN_DIR "/aerocosim"; }
inline std::string scenarioPath(const std::string& name) { return AEROCOSIM_SOURCE_DIR "/scenarios/" + name; }

/// A fresh directory for one test's runs.
inline std::string freshDir(const std::string& name) {
  const std::string dir = std::string(AEROCOSIM_TEST_OUT_DIR) + "/" + name + "-" + std::to_string(getpid());
  runCommand("rm -rf '" + dir + "' && mkdir -p '" + dir + "'");
  return dir;
}

inline nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  nlohmann::json j;
  in >> j;
  return j;
}

inline void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

inline std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A shipped scenario with extra top-level YAML appended (later keys must be new keys).
inline std::string scenarioWith(const std::string& dir, const std::string& base, const std::string& replace_from,
                                const std::string& replace_to) {
  std::ifstream in(scenarioPath(base));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const auto pos = text.find(replace_from);
  if (pos != std::string::npos) text.replace(pos, replace_from.size(), replace_to);
  const std::string path = dir + "/custom-" + std::to_string(std::hash<std::string>{}(text)) + ".yaml";
  writeText(path, text);
  return path;
}

inline bool isRoot() { return geteuid() == 0; }

/// `aerocosim run SCENARIO --out OUT FLAGS` (expected to succeed), then its summary.json.
inline nlohmann::json runAndSummarize(const std::string& scenario, const std::string& out, const std::string& flags) {
  const CommandResult r =
      runCommand(aerocosim() + " run '" + scenario + "' --out '" + out + "' --no-progress " + flags);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return readJson(out + "/summary.json");
}

/// `aerocosim run NAME --inprocess --set duration_s=SECONDS` into DIR/NAME (expected to succeed); returns the run
/// directory.
inline std::string shortInProcessRun(const std::string& dir, const std::string& name, const std::string& seconds) {
  const std::string out = dir + "/" + name;
  const CommandResult r = runCommand(aerocosim() + " run " + name +
                                     " --inprocess --no-progress --set duration_s=" + seconds + " --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return out;
}

/// The scenario as four processes over udpm (--netns, or its loopback fallback) into DIR/multi
/// and in one process into DIR/in; expects identical payloads (`aerocosim diff`) and returns
/// the multi-process run's summary.
inline nlohmann::json runMultiProcessAndInProcessAlike(const std::string& scenario, const std::string& dir) {
  const auto multi = runAndSummarize(scenario, dir + "/multi", "--netns");
  runAndSummarize(scenario, dir + "/in", "--inprocess");
  EXPECT_EQ(multi["mode"], "multiprocess");
  const CommandResult d = runCommand(aerocosim() + " diff " + dir + "/multi " + dir + "/in");
  EXPECT_EQ(d.exit_code, 0) << d.output;
  return multi;
}

}  // namespace aerocosim::testing
