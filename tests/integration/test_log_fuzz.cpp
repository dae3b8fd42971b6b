// Every log reader on 10,000 damaged copies of real logs (a PVTOL and an omni run; see
// log_mutations.h for the damages): none crashes or hangs (the sanitizer build runs this too),
// each reads what is whole and says what it skipped, and the commands exit as documented.
// AEROCOSIM_FUZZ_COPIES=N changes how many copies (the sanitizer build makes fewer).
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cosim/lcm_log_reader.h"
#include "cosim/run_log.h"
#include "integration/log_mutations.h"
#include "integration/run_helpers.h"
#include "tools/analysis/log_analysis.h"
#include "tools/analysis/log_compare.h"
#include "tools/analysis/log_export.h"
#include "tools/analysis/mcap_export.h"
#include "tools/analysis/run_info.h"
#include "tools/analysis/run_series.h"

namespace aerocosim::testing {
namespace {

namespace fs = std::filesystem;

int copies() {
  const char* n = std::getenv("AEROCOSIM_FUZZ_COPIES");
  return n ? std::atoi(n) : 10000;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A reader's words for damage: bytes that are no whole event, or a last event cut short.
bool saysDamage(const std::string& text) {
  return text.find("damaged") != std::string::npos || text.find("truncated") != std::string::npos;
}

/// What the file reader made of a log: the events' offsets and what it skipped.
struct FileReading {
  std::vector<int64_t> offsets;
  int64_t event_bytes = 0, skipped = 0, truncated = 0;
  bool damaged() const { return skipped > 0 || truncated > 0; }
};

/// Two short real runs, copied into one run directory per reader test (summary.json and all),
/// whose log.lcm each damaged copy overwrites.
class LogFuzz : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = freshDir("log-fuzz");
    originals_ = {shortInProcessRun(dir_, "rc_tracking", "0.1"), shortInProcessRun(dir_, "omni_pjd2", "0.05")};
  }

  /// Calls check(copy, damaged_dir, original_dir) for each damaged copy, alternating the two runs.
  void forEachCopy(
      const std::string& name,
      const std::function<void(const LogMutations::Mutation&, const std::string&, const std::string&)>& check) {
    std::vector<LogMutations> mutations;
    std::vector<std::string> dirs;
    for (std::size_t i = 0; i < originals_.size(); ++i) {
      mutations.emplace_back(readFile(originals_[i] + "/log.lcm"), 20261224 + i);
      dirs.push_back(dir_ + "/" + name + "-" + std::to_string(i));
      fs::remove_all(dirs.back());
      fs::copy(originals_[i], dirs.back());
    }
    const int n = copies();
    for (int k = 0; k < n && !HasFatalFailure(); ++k) {
      const std::size_t i = static_cast<std::size_t>(k) % originals_.size();
      const LogMutations::Mutation m = mutations[i].next();
      std::ofstream(dirs[i] + "/log.lcm", std::ios::binary | std::ios::trunc) << m.bytes;
      SCOPED_TRACE("copy " + std::to_string(k) + " of " + originals_[i] + ": " + m.what);
      check(m, dirs[i], originals_[i]);
      if (HasFailure()) {  // keep the copy that failed, for a person to read
        std::ofstream(dir_ + "/" + name + "-failed.lcm", std::ios::binary) << m.bytes;
        return;
      }
    }
  }

  static FileReading readWithTheFileReader(const std::string& path, const std::string& bytes) {
    FileReading r;
    LcmLogReader log(path);
    int64_t end = 0;
    const std::size_t most = bytes.size() / LcmLogReader::kEventHeaderBytes + 1;
    while (const LcmLogReader::Event* e = log.next()) {
      EXPECT_LE(r.offsets.size(), most) << "more events than the file has room for";
      if (r.offsets.size() > most) break;
      const auto at = static_cast<std::size_t>(e->offset);
      EXPECT_GE(e->offset, end) << "events overlap";
      EXPECT_GE(e->channel.size(), 1u);
      EXPECT_LE(e->channel.size(), static_cast<std::size_t>(LcmLogReader::kMaxChannelLength));
      const std::size_t whole =
          LcmLogReader::kEventHeaderBytes + e->channel.size() + static_cast<std::size_t>(e->datalen);
      EXPECT_LE(at + whole, bytes.size()) << "an event past the end of the file";
      if (at + whole > bytes.size()) break;
      // What it hands out is what the file holds there.
      EXPECT_EQ(static_cast<uint8_t>(bytes[at]), 0xED);
      EXPECT_EQ(bytes.substr(at + LcmLogReader::kEventHeaderBytes, e->channel.size()), e->channel);
      EXPECT_EQ(0, std::memcmp(e->data, bytes.data() + at + LcmLogReader::kEventHeaderBytes + e->channel.size(),
                               static_cast<std::size_t>(e->datalen)));
      r.offsets.push_back(e->offset);
      r.event_bytes += static_cast<int64_t>(whole);
      end = e->offset + static_cast<int64_t>(whole);
    }
    r.skipped = log.skippedBytes();
    r.truncated = log.truncatedBytes();
    return r;
  }

  static std::string dir_;
  static std::vector<std::string> originals_;
};
std::string LogFuzz::dir_;
std::vector<std::string> LogFuzz::originals_;

/// Every byte of the file is in an event, skipped or the cut last event, exactly once.
TEST_F(LogFuzz, TheFileReaderAccountsForEveryByteOfEveryCopy) {
  forEachCopy("file-reader", [](const LogMutations::Mutation& m, const std::string& dir, const std::string&) {
    const FileReading r = readWithTheFileReader(dir + "/log.lcm", m.bytes);
    EXPECT_EQ(r.event_bytes + r.skipped + r.truncated, static_cast<int64_t>(m.bytes.size()));
    if (m.bodies_only) {
      EXPECT_FALSE(r.damaged()) << "a changed body byte is no damage to the file";
    }
  });
}

/// The run reader takes a subset of the file reader's events, in order, and its counts of
/// damage are the file reader's.
TEST_F(LogFuzz, TheRunReaderTakesOnlyWholeEventsAndCountsTheDamage) {
  forEachCopy("run-reader", [](const LogMutations::Mutation& m, const std::string& dir, const std::string&) {
    const FileReading file = readWithTheFileReader(dir + "/log.lcm", m.bytes);
    try {
      RunLog log(dir + "/log.lcm");
      std::size_t i = 0;
      while (const RunLog::Event* e = log.next()) {
        while (i < file.offsets.size() && file.offsets[i] != e->offset) ++i;
        ASSERT_LT(i, file.offsets.size()) << "an event the file reader did not hand out, at " << e->offset;
      }
      EXPECT_EQ(log.skipped().damaged_bytes, file.skipped);
      EXPECT_EQ(log.skipped().truncated_bytes, file.truncated);
      if (file.damaged()) {
        EXPECT_NE(log.skippedSummary(), "") << "damage skipped without a word";
      }
    } catch (const AmbiguousLog& e) {  // a damaged RUN_META copy can make two launches of one id
      EXPECT_NE(std::string(e.what()).find(dir), std::string::npos) << e.what();
    }
  });
}

/// The tools' readers (analyze, info, export, report's series) either read the copy or throw an
/// error naming the log; when the file was damaged they say so.
TEST_F(LogFuzz, AnalyzeSaysWhatItSkippedOrNamesTheLog) {
  forEachCopy("analyze", [](const LogMutations::Mutation& m, const std::string& dir, const std::string&) {
    const FileReading file = readWithTheFileReader(dir + "/log.lcm", m.bytes);
    try {
      const RunMetrics metrics = analyzeRun(dir);
      if (file.damaged()) {
        EXPECT_TRUE(saysDamage(metrics.log_note)) << metrics.log_note;
        EXPECT_TRUE(metrics.json["log"]["damaged"].get<bool>());
      }
      if (m.bodies_only) {
        EXPECT_FALSE(metrics.json["log"]["damaged"].get<bool>());
      }
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(dir), std::string::npos) << e.what();
    }
  });
}

TEST_F(LogFuzz, InfoCallsADamagedLogTruncatedAndListsTheProblem) {
  forEachCopy("info", [](const LogMutations::Mutation& m, const std::string& dir, const std::string&) {
    const FileReading file = readWithTheFileReader(dir + "/log.lcm", m.bytes);
    try {
      const nlohmann::json info = runInfo(dir);
      if (file.damaged()) {
        EXPECT_NE(info["status"], "complete") << info.dump();
        EXPECT_FALSE(info["problems"].empty());
      }
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(dir), std::string::npos) << e.what();
    }
  });
}

TEST_F(LogFuzz, ExportAndTheReportsSeriesReadOrNameTheLog) {
  forEachCopy("series", [](const LogMutations::Mutation& m, const std::string& dir, const std::string&) {
    const FileReading file = readWithTheFileReader(dir + "/log.lcm", m.bytes);
    try {
      const RunSeries series = loadRunSeries(dir);
      if (file.damaged()) {
        EXPECT_FALSE(series.complete()) << "a damaged log read as a whole run";
        EXPECT_TRUE(saysDamage(series.log_note)) << series.log_note;
      }
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(dir), std::string::npos) << e.what();
    }
    std::ostringstream csv;
    try {
      exportRunCsv(dir, csv);
      EXPECT_FALSE(file.damaged()) << "export of a damaged log ended as if whole";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(dir), std::string::npos) << e.what();
    }
  });
}

/// The MCAP export (every message through the generic decode of cosim/lcm_type_catalog.h) on
/// one copy in 10: it writes the file and says a damaged log, or names the log; a message that
/// does not decode is left out, never a crash.
TEST_F(LogFuzz, McapExportWritesOrNamesTheLog) {
  int k = 0;
  forEachCopy("mcap", [&](const LogMutations::Mutation& m, const std::string& dir, const std::string&) {
    if (k++ % 10 != 0) return;
    const FileReading file = readWithTheFileReader(dir + "/log.lcm", m.bytes);
    const std::string out = dir + "/export.mcap";
    fs::remove(out);
    try {
      exportRunMcap(dir, out);
      EXPECT_FALSE(file.damaged()) << "MCAP export of a damaged log ended as if whole";
      EXPECT_TRUE(fs::exists(out));
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(dir), std::string::npos) << e.what();
    }
    fs::remove(out);
  });
}

/// `diff` against the original: a changed body byte is always a difference.
TEST_F(LogFuzz, DiffFindsEveryChangedBody) {
  forEachCopy("diff", [](const LogMutations::Mutation& m, const std::string& dir, const std::string& original) {
    try {
      const LogComparison c = compareLogs(original + "/log.lcm", dir + "/log.lcm", {"HEALTH"});
      if (m.bodies_only) {
        EXPECT_FALSE(c.identical) << "a changed body byte compared identical";
      }
      if (!c.identical) {
        EXPECT_FALSE(c.first_difference.empty());
      }
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(dir), std::string::npos) << e.what();
    }
  });
}

/// The commands themselves on 100 of the copies (report, which draws its figures, on 1 in 5): exit 0
/// only for a log read whole, 1 for a damaged or unreadable one, never a signal or another code.
TEST_F(LogFuzz, TheCommandsExitAsDocumented) {
  int runs = 0;
  // 100 copies of the 10,000; 40 of the sanitizers' 2,000 (each command a sanitized process).
  const int sampled = std::min(100, std::max(1, copies() / 50));
  const int every = std::max(1, copies() / sampled);
  int k = 0;
  forEachCopy("commands", [&](const LogMutations::Mutation& m, const std::string& dir, const std::string& original) {
    if (k++ % every != 0) return;
    const bool with_report = (k / every) % 5 == 0;
    const FileReading file = readWithTheFileReader(dir + "/log.lcm", m.bytes);
    const std::string csv = dir + "/export.csv", html = dir + "/report";
    fs::remove(csv);
    fs::remove(dir + "/export.mcap");
    fs::remove_all(html);
    std::vector<std::pair<std::string, std::string>> commands = {
        {"info", aerocosim() + " info " + dir},
        {"analyze", aerocosim() + " analyze " + dir},
        {"export", aerocosim() + " export " + dir + " --out " + csv},
        {"export mcap", aerocosim() + " export " + dir + " --format mcap --out " + dir + "/export.mcap"},
        {"diff", aerocosim() + " diff " + original + " " + dir},
    };
    if (with_report) commands.emplace_back("report", aerocosim() + " report " + dir + " --out " + html);
    for (const auto& [name, command] : commands) {
      const CommandResult r = runCommand("timeout 60 " + command);
      ++runs;
      EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << name << ": exit " << r.exit_code << "\n" << r.output;
      if (file.damaged() && name != "diff") {
        EXPECT_EQ(r.exit_code, 1) << name << " of a damaged log exited 0\n" << r.output;
        // It read and says what it skipped, or it stopped at a message it could not decode and names the log.
        EXPECT_TRUE(saysDamage(r.output) || r.output.find(dir + "/log.lcm") != std::string::npos) << name << "\n"
                                                                                                  << r.output;
      }
      if (m.bodies_only && name == "diff") {
        EXPECT_EQ(r.exit_code, 1) << r.output;
      }
    }
  });
  EXPECT_GE(runs, 5 * std::min(copies(), sampled));
}

}  // namespace
}  // namespace aerocosim::testing
