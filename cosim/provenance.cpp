#include "cosim/provenance.h"

#include <unistd.h>

#include <cstdlib>
#include <ctime>

#include "cosim/build_info.h"

namespace aerocosim {
namespace {

constexpr const char* kLaunchVariable = "AEROCOSIM_LAUNCH";

std::string hostName() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "unknown";
  return buf;
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

std::string shellQuoted(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                              "_-+=/.,:@%[]") == std::string::npos)
    return word;
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

Provenance currentProvenance(const std::string& command_line) {
  Provenance p;
  p.version = build_info::kVersion;
  p.revision = build_info::kRevision;
  p.dirty = build_info::kDirty;
  p.build_type = build_info::kBuildType;
  p.build_date = build_info::kBuildDate;
  p.host = hostName();
  p.command_line = command_line;
  p.started_utc = utcNow();
  return p;
}

std::string versionLine() {
  return std::string(build_info::kVersion) + " (revision " + build_info::kRevision +
         (build_info::kDirty ? "-dirty" : "") + ", " + build_info::kBuildType + " build of " + build_info::kBuildDate +
         ")";
}

std::string joinCommandLine(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : " ") + shellQuoted(w);
  return s;
}

std::string launchCommandLine(const std::vector<std::string>& own_words) {
  const char* recorded = std::getenv(kLaunchVariable);
  return recorded && *recorded ? recorded : joinCommandLine(own_words);
}

void recordLaunchCommandLine(const std::vector<std::string>& words) {
  setenv(kLaunchVariable, joinCommandLine(words).c_str(), 0);
}

}  // namespace aerocosim
