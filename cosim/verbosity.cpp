#include "cosim/verbosity.h"

#include <cstdarg>
#include <cstdio>

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

namespace aerocosim {

namespace {

int g_verbose = 0;
bool g_quiet = false;

/// One plain stderr logger for the whole process: the text as written, no decoration.
spdlog::logger& logger() {
  static std::shared_ptr<spdlog::logger> log = [] {
    auto l = std::make_shared<spdlog::logger>("aerocosim", std::make_shared<spdlog::sinks::stderr_sink_st>());
    l->set_pattern("%v");
    l->set_level(spdlog::level::info);
    l->flush_on(spdlog::level::trace);  // stderr is read line by line by the launcher and the tests
    return l;
  }();
  return *log;
}

void logAt(spdlog::level::level_enum level, const char* format, va_list args) {
  if (!logger().should_log(level)) return;
  char buf[2048];
  std::vsnprintf(buf, sizeof(buf), format, args);
  std::string text(buf);
  while (!text.empty() && text.back() == '\n') text.pop_back();
  logger().log(level, "{}", text);
}

}  // namespace

bool quietVerbosity() { return g_quiet; }

void setVerbosity(int verbose, bool quiet) {
  g_verbose = verbose;
  g_quiet = quiet;
  logger().set_level(quiet          ? spdlog::level::warn
                     : verbose >= 2 ? spdlog::level::trace
                     : verbose == 1 ? spdlog::level::debug
                                    : spdlog::level::info);
}

std::vector<std::string> verbosityFlags() {
  if (g_quiet) return {"-q"};
  return std::vector<std::string>(static_cast<std::size_t>(g_verbose), "-v");
}

void logWarning(const char* format, ...) {
  va_list args;
  va_start(args, format);
  logAt(spdlog::level::warn, format, args);
  va_end(args);
}
void logInfo(const char* format, ...) {
  va_list args;
  va_start(args, format);
  logAt(spdlog::level::info, format, args);
  va_end(args);
}
void logDebug(const char* format, ...) {
  va_list args;
  va_start(args, format);
  logAt(spdlog::level::debug, format, args);
  va_end(args);
}
void logError(const std::string& message) { logger().error("{}", message); }

}  // namespace aerocosim
