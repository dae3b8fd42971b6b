#include "tools/live/replay.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <regex>
#include <stdexcept>
#include <thread>

#include "cosim/lcm_log_reader.h"
#include "cosim/process_loop.h"
#include "cosim/process_main.h"  // kDefaultLcmUrl
#include "tools/analysis/log_analysis.h"
#include "tools/live/foxglove_bridge.h"

namespace aerocosim {
namespace {

/// The value of `key` in the query of an LCM URL (provider://network?k=v&k2=v2), or "".
std::string urlOption(const std::string& url, const std::string& key) {
  const auto q = url.find('?');
  if (q == std::string::npos) return "";
  std::size_t pos = q + 1;
  while (pos <= url.size()) {
    const auto amp = url.find('&', pos);
    const std::string kv = url.substr(pos, amp == std::string::npos ? std::string::npos : amp - pos);
    const auto eq = kv.find('=');
    if (kv.substr(0, eq) == key) return eq == std::string::npos ? "" : kv.substr(eq + 1);
    if (amp == std::string::npos) break;
    pos = amp + 1;
  }
  return "";
}

bool isLoopbackHost(const std::string& host) {
  return host == "localhost" || host.rfind("127.", 0) == 0 || host == "[::1]" || host == "::1";
}

}  // namespace

std::string replaySourceLog(const std::string& run_dir_or_log) {
  std::error_code ec;
  const std::string path =
      std::filesystem::is_regular_file(run_dir_or_log, ec) ? run_dir_or_log : logPathOf(run_dir_or_log);
  return std::filesystem::is_regular_file(path, ec) ? path : "";
}

std::string replayUrlProblem(const std::string& url, bool allow_routed) {
  const auto sep = url.find("://");
  if (sep == std::string::npos)
    return "'" + url + "' is no LCM URL (provider://network?options, e.g. " + kDefaultLcmUrl + ")";
  const std::string provider = url.substr(0, sep);
  const std::string network =
      url.substr(sep + 3, url.find('?') == std::string::npos ? std::string::npos : url.find('?') - sep - 3);
  if (provider == "memq") return "memq:// is one process's own bus: no other process would hear the replay; use udpm";
  if (provider == "file") return "";
  if (provider == "tcpq") {
    const std::string host = network.substr(0, network.rfind(':'));
    if (host.empty() || isLoopbackHost(host)) return "";
    return "tcpq to " + host + " would send the log off this host; use a loopback address (127.0.0.1)";
  }
  if (provider != "udpm")
    return "provider '" + provider + "' is not one replay knows to keep on this host (udpm, tcpq to loopback, file)";
  const std::string ttl_text = urlOption(url, "ttl");
  if (ttl_text.empty()) return "";  // liblcm's udpm default: ttl 0
  char* end = nullptr;
  const long ttl = std::strtol(ttl_text.c_str(), &end, 10);
  if (*end != '\0' || ttl < 0 || ttl > 255) return "ttl=" + ttl_text + " is no ttl (0..255)";
  if (ttl > 1 && !allow_routed)
    return "ttl=" + ttl_text +
           " lets routers forward the replay beyond this link; use ttl=0 (this host) or ttl=1 "
           "(this link), or pass --allow-routed if that is meant";
  return "";
}

ReplayCounts replayLog(const std::string& log_path, lcm::LCM& lcm, double speed, const std::string& channels) {
  if (!(speed >= 0.0) || !std::isfinite(speed)) throw std::invalid_argument("speed must be a finite number >= 0");
  const std::regex wanted(channels.empty() ? std::string(".*") : channels);  // throws std::regex_error
  LcmLogReader log(log_path);  // every event as it is on file (a replay repeats what was heard)
  ReplayCounts counts;
  using Clock = std::chrono::steady_clock;
  Clock::time_point start;
  int64_t first_us = 0;
  int64_t last_us = 0;
  while (const LcmLogReader::Event* ev = log.next()) {
    if (g_stop_requested) {
      counts.stopped = true;
      break;
    }
    if (!std::regex_match(ev->channel, wanted)) {
      ++counts.left_out;
      continue;
    }
    if (counts.published == 0) {
      start = Clock::now();
      first_us = ev->timestamp;
    } else if (speed > 0.0) {
      const auto due = start + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double, std::micro>((ev->timestamp - first_us) / speed));
      // In short sleeps, so a signal ends a slow replay promptly.
      while (Clock::now() < due && !g_stop_requested)
        std::this_thread::sleep_until(std::min(due, Clock::now() + std::chrono::milliseconds(50)));
    }
    if (lcm.publish(ev->channel, ev->data, static_cast<unsigned>(ev->datalen)) != 0)
      throw std::runtime_error("publishing " + ev->channel + " failed (event " + std::to_string(ev->eventnum) + " of " +
                               log_path + ")");
    last_us = ev->timestamp;
    ++counts.published;
  }
  counts.log_span_s = (last_us - first_us) * 1e-6;
  return counts;
}

int replayCommand(const ReplayOptions& o) {
  const std::string url = o.lcm_url.empty() ? kDefaultLcmUrl : o.lcm_url;
  if (const std::string why = replayUrlProblem(url, o.allow_routed); !why.empty()) {
    std::cerr << "aerocosim replay: --lcm-url " << url << ": " << why << std::endl;
    return 2;
  }
  try {
    (void)std::regex(o.channels.empty() ? std::string(".*") : o.channels);
  } catch (const std::regex_error& e) {
    std::cerr << "aerocosim replay: --channels '" << o.channels << "' is no regular expression: " << e.what()
              << std::endl;
    return 2;
  }
  const std::string path = replaySourceLog(o.run_dir);
  if (path.empty()) {
    std::cerr << "aerocosim replay: " << o.run_dir << ": no log here (give a run directory or a .lcm file)"
              << std::endl;
    return 2;
  }
  if (urlOption(url, "ttl") == "1")
    std::cerr << "aerocosim replay: ttl=1: the other hosts on this link hear the replay too" << std::endl;
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::cerr << "aerocosim replay: cannot open LCM at " << url << std::endl;
    return 1;
  }
  installStopSignalHandlers();
  std::optional<FoxgloveCompanion> foxglove;
  try {
    if (o.foxglove_port > 0) foxglove.emplace(o.foxglove_port, url);
  } catch (const std::exception& e) {
    std::cerr << "aerocosim replay: " << e.what() << std::endl;
    return 2;
  }
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const ReplayCounts c = replayLog(path, lcm, o.speed, o.channels);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "aerocosim replay: %lld messages (%.3f s of log in %.3f s) on %s%s\n",
                 static_cast<long long>(c.published), c.log_span_s, wall_s, url.c_str(),
                 c.left_out ? (", " + std::to_string(c.left_out) + " left out by --channels").c_str() : "");
    if (c.stopped) return 128 + (g_stop_signal ? g_stop_signal.load() : 15);
    if (c.published == 0) {
      std::cerr << "aerocosim replay: no event of " << path << " is on a channel matching --channels '" << o.channels
                << "' (`aerocosim info " << o.run_dir << "` lists the channels)" << std::endl;
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "aerocosim replay: " << e.what() << std::endl;
    return 1;
  }
}

}  // namespace aerocosim
