#include "tools/analysis/log_export.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <regex>
#include <stdexcept>
#include <vector>

#include "tools/cli/cli_util.h"

namespace aerocosim {
namespace {

/// The columns a regex selects; t and tick always come first.
std::vector<int> selectColumns(const SeriesTable& t, const std::regex* re) {
  std::vector<int> out;
  for (std::size_t i = 0; i < t.columns().size(); ++i) {
    const std::string& n = t.columns()[i].name;
    if (n == "t" || n == "tick" || !re || std::regex_search(n, *re)) out.push_back(static_cast<int>(i));
  }
  return out;
}

std::string columnList(const SeriesTable& t) {
  std::string s;
  for (const auto& c : t.columns()) s += (s.empty() ? "" : ", ") + c.name;
  return s;
}

/// Header `name[unit]`, then the rows; NaN is an empty field, every number in its shortest
/// round-trip form (exact, and no 0.20000000000000001).
long writeTable(const SeriesTable& t, const std::vector<int>& cols, int every, std::ostream& out) {
  for (std::size_t k = 0; k < cols.size(); ++k) out << (k ? "," : "") << t.columns()[cols[k]].header();
  out << "\n";
  long rows = 0;
  for (std::size_t r = 0; r < t.rows(); r += static_cast<std::size_t>(every)) {
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const double v = t.columns()[cols[k]].values[r];
      if (k) out << ",";
      if (!std::isnan(v)) out << shortestNumber(v);
    }
    out << "\n";
    ++rows;
  }
  return rows;
}

std::string csvText(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void writeEvents(const std::vector<RunEvent>& events, std::ostream& out) {
  out << "t[s],tick[-],channel,source,kind,detail,value[-]\n";
  for (const auto& e : events)
    out << shortestNumber(e.t_s) << "," << e.tick << "," << csvText(e.channel) << "," << csvText(e.source) << ","
        << csvText(e.kind) << "," << csvText(e.detail) << "," << shortestNumber(e.value) << "\n";
}

std::unique_ptr<std::regex> compile(const ExportOptions& o) {
  if (o.every < 1)
    throw std::invalid_argument("--every " + std::to_string(o.every) + ": give N >= 1 (every N-th tick)");
  if (o.columns_regex.empty()) return nullptr;
  try {
    return std::make_unique<std::regex>(o.columns_regex, std::regex::ECMAScript);
  } catch (const std::regex_error& e) {
    throw std::invalid_argument("--channels '" + o.columns_regex + "': not a regular expression (" + e.what() + ")");
  }
}

}  // namespace

long exportRunCsv(const std::string& run_dir, std::ostream& out, const ExportOptions& options) {
  const auto re = compile(options);
  const RunSeries r = loadRunSeries(run_dir, options.run_id);
  if (!r.log_note.empty()) std::cerr << "aerocosim export: " << r.log_note << std::endl;
  const std::vector<int> cols = selectColumns(r.ticks, re.get());
  if (re && cols.size() <= 2)
    throw std::invalid_argument("--channels '" + options.columns_regex +
                                "' matches no column; the columns are: " + columnList(r.ticks));
  const long rows = writeTable(r.ticks, cols, options.every, out);
  // Written in full; a log that ends before RUN_META's tick count is said to be incomplete.
  if (!r.complete()) throw IncompleteLog(r.incompleteness() + "; " + std::to_string(rows) + " rows were written");
  return rows;
}

int exportRunCsvDirectory(const std::string& run_dir, const std::string& out_dir, const ExportOptions& options) {
  const auto re = compile(options);
  const RunSeries r = loadRunSeries(run_dir, options.run_id);
  if (!r.log_note.empty()) std::cerr << "aerocosim export: " << r.log_note << std::endl;
  struct File {
    std::string name;
    const SeriesTable* table;
    std::vector<int> cols;
    int every;
  };
  std::vector<File> files;
  std::vector<int> tick_cols = selectColumns(r.ticks, re.get());
  if (tick_cols.size() > 2 || !re) files.push_back({"ticks.csv", &r.ticks, tick_cols, options.every});
  for (const auto& s : r.sensors) {
    const bool whole = !re || std::regex_search(s.channel.channel, *re);
    std::vector<int> cols = selectColumns(s.table, whole ? nullptr : re.get());
    if (whole || cols.size() > 2) files.push_back({s.channel.channel + ".csv", &s.table, cols, 1});
  }
  if (re && files.empty())
    throw std::invalid_argument(
        "--channels '" + options.columns_regex +
        "' matches no column and no sensor channel; the plant-tick columns are: " + columnList(r.ticks));
  std::filesystem::create_directories(out_dir);  // throws filesystem_error naming the path
  for (const auto& f : files)
    if (std::filesystem::exists(out_dir + "/" + f.name))
      throw std::invalid_argument(out_dir + "/" + f.name +
                                  " exists; choose another --csv directory (nothing was overwritten)");
  if (std::filesystem::exists(out_dir + "/events.csv"))
    throw std::invalid_argument(out_dir +
                                "/events.csv exists; choose another --csv directory (nothing was overwritten)");
  for (const auto& f : files) {
    OutputFile out(out_dir + "/" + f.name);
    writeTable(*f.table, f.cols, f.every, out.stream());
    out.commit();
  }
  OutputFile events(out_dir + "/events.csv");
  writeEvents(r.events, events.stream());
  events.commit();
  const int written = static_cast<int>(files.size()) + 1;
  if (!r.complete()) throw IncompleteLog(r.incompleteness() + "; " + std::to_string(written) + " files were written");
  return written;
}

}  // namespace aerocosim
