#include "tools/run/scenario_catalog.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "cosim/scenario.h"
#include "tools/cli/cli_util.h"
#include "tools/run/launcher.h"

namespace aerocosim {
namespace {

namespace fs = std::filesystem;

bool isFile(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

std::string currentDirectory() {
  std::error_code ec;
  const fs::path p = fs::current_path(ec);
  return ec ? "." : p.string();
}

bool readsAsScenario(const std::string& path) {
  try {
    loadScenarioFile(path);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

std::vector<std::string> scenarioDirectories() {
  std::error_code ec;
  const fs::path installed = fs::weakly_canonical(executableDir() + "/../share/aerocosim/scenarios", ec);
  std::vector<std::string> candidates = {currentDirectory()};
  if (!ec) candidates.push_back(installed.string());
#ifdef AEROCOSIM_SOURCE_DIR
  candidates.push_back(AEROCOSIM_SOURCE_DIR "/scenarios");
#endif
  std::vector<std::string> dirs;
  for (const auto& d : candidates) {
    if (fs::is_directory(d, ec) && std::find(dirs.begin(), dirs.end(), d) == dirs.end()) dirs.push_back(d);
  }
  return dirs;
}

std::string findScenario(const std::string& arg) {
  if (isFile(arg)) return arg;
  std::error_code ec;
  if (fs::exists(arg, ec) && !fs::is_directory(arg, ec))
    throw ScenarioError(arg + ": not a regular file (a FIFO, a device?); a scenario is a YAML file");
  const bool looks_like_a_name = arg.find('/') == std::string::npos;
  if (looks_like_a_name) {
    const std::string file = arg.size() > 5 && arg.substr(arg.size() - 5) == ".yaml" ? arg : arg + ".yaml";
    for (const auto& d : scenarioDirectories())
      if (isFile(d + "/" + file)) return d + "/" + file;
  }
  std::vector<std::string> names;
  for (const auto& e : listScenarios()) names.push_back(e.name);
  std::string where;
  for (const auto& d : scenarioDirectories()) where += (where.empty() ? "" : ", ") + d;
  const std::string stem = fs::path(arg).stem().string();
  throw ScenarioError(arg + ": no such scenario file" +
                      (looks_like_a_name ? ", nor a scenario of that name in " + where : std::string()) +
                      didYouMean(stem, names) + "; `aerocosim scenarios` lists them");
}

std::vector<ScenarioEntry> listScenarios() {
  std::map<std::string, ScenarioEntry> by_name;
  const std::string cwd = currentDirectory();
  for (const auto& d : scenarioDirectories()) {
    std::error_code ec;
    for (const auto& f : fs::directory_iterator(d, ec)) {
      if (!f.is_regular_file(ec) || f.path().extension() != ".yaml") continue;
      const std::string name = f.path().stem().string();
      if (by_name.count(name)) continue;  // an earlier directory's wins, as in findScenario
      const std::string path = f.path().string();
      if (d == cwd && !readsAsScenario(path)) continue;
      by_name[name] = ScenarioEntry{name, path, leadingSentence(path)};
    }
  }
  std::vector<ScenarioEntry> out;
  for (auto& [name, e] : by_name) out.push_back(std::move(e));
  return out;
}

std::string leadingSentence(const std::string& path) {
  std::ifstream in(path);
  std::string line, text;
  while (std::getline(in, line)) {
    const auto start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line[start] != '#') {
      if (text.empty()) continue;  // blank lines before the first comment
      break;                       // the comment block ended
    }
    const auto words = line.find_first_not_of("# \t", start);
    if (words == std::string::npos) {
      if (text.empty()) continue;
      break;  // an empty comment line ends the paragraph
    }
    text += (text.empty() ? "" : " ") + line.substr(words, line.find_last_not_of(" \t") - words + 1);
    // The sentence ends at a full stop that ends the line or is followed by a space, and
    // does not end an abbreviation ("Sec. VIII", "Fig. 9", "e.g. ...").
    for (std::size_t dot = text.find('.'); dot != std::string::npos; dot = text.find('.', dot + 1)) {
      if (dot + 1 != text.size() && text[dot + 1] != ' ') continue;
      const auto word_start = text.find_last_of(" (", dot);
      const std::string word = text.substr(word_start == std::string::npos ? 0 : word_start + 1,
                                           dot - (word_start == std::string::npos ? 0 : word_start + 1));
      static const std::set<std::string> kAbbreviations = {"Sec", "Secs", "Fig", "Figs", "Eq",  "Eqs", "e.g",
                                                           "i.e", "vs",   "cf",  "al",   "Ref", "No",  "resp"};
      if (!kAbbreviations.count(word)) return text.substr(0, dot + 1);
    }
  }
  return text;
}

}  // namespace aerocosim
