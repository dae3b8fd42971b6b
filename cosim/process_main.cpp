#include "cosim/process_main.h"

#include <cmath>
#include <cstdlib>
#include <iostream>

#include <CLI/CLI.hpp>

#include "cosim/process_loop.h"
#include "cosim/progress.h"
#include "cosim/udpm_transport.h"
#include "cosim/verbosity.h"

namespace aerocosim {

namespace {

/// The scenario, URL and mode from AEROCOSIM_SCENARIO, AEROCOSIM_LCM_URL and AEROCOSIM_REALTIME;
/// false (and why) when the scenario is not there.
bool runFromEnvironment(ProcessOptions& o, std::string& why) {
  const char* scenario = std::getenv("AEROCOSIM_SCENARIO");
  if (!scenario || !*scenario) {
    why = "give --scenario FILE, or start it with `aerocosim run ... --controller-cmd` (which sets AEROCOSIM_SCENARIO)";
    return false;
  }
  o.scenario_path = scenario;
  if (const char* url = std::getenv("AEROCOSIM_LCM_URL"); url && *url) o.lcm_url = url;
  if (const char* speed = std::getenv("AEROCOSIM_REALTIME"); speed && *speed) {
    char* end = nullptr;
    const double v = std::strtod(speed, &end);
    if (*end != '\0' || !std::isfinite(v) || v < 0.0) {
      why = std::string("AEROCOSIM_REALTIME=") + speed + " is not a speed >= 0 (0: lockstep)";
      return false;
    }
    o.realtime = v;
  }
  return true;
}

}  // namespace

int processMain(int argc, char** argv, const std::string& process_name, const ProcessBody& body,
                const std::function<void(CLI::App&)>& options) {
  CLI::App app{process_name + ": one process of an aerocosim run (started by `aerocosim run`)"};
  ProcessOptions o;
  o.lcm_url = kDefaultLcmUrl;
  auto* scenario_opt = app.add_option("--scenario", o.scenario_path,
                                      "resolved scenario YAML (default: $AEROCOSIM_SCENARIO, with the URL and the "
                                      "mode from the environment `aerocosim run --controller-cmd` sets)");
  app.add_option("--lcm-url", o.lcm_url, "LCM provider URL");
  app.add_option("--log", o.log_path, "event log to write (logger)");
  app.add_option("--participants", o.participants, "participants the plant waits for")->delimiter(',');
  app.add_flag("--progress", o.progress, "print progress on stderr (plant)");
  app.add_option("--pace", o.pace, "at most this many times real time (plant; 0: as fast as possible)")
      ->check(finiteNonNegative());
  app.add_option("--realtime", o.realtime,
                 "real time at this speed (sim s per wall s): the plant paces to the wall clock, the others run free "
                 "(docs/realtime.md; 0: lockstep)")
      ->check(finiteNonNegative());
  app.add_option("--rt-priority", o.rt_priority,
                 "real time: run under SCHED_FIFO at this priority, memory locked (root)")
      ->check(CLI::Range(0, 99));
  app.add_option("--named-hz", o.named_hz,
                 "plant: publish the vehicle's state with named fields (for lcm-spy) at this rate (0: never)")
      ->check(finiteNonNegative());
  app.add_option("--heartbeat-fd", o.heartbeat_fd,
                 "the heartbeat file the launcher watches for progress (cosim/progress.h)");
  if (options) options(app);
  int verbose = 0;
  bool quiet = false;
  app.add_flag("-v,--verbose", verbose, "say more on stderr (twice: trace)");
  app.add_flag("-q,--quiet", quiet, "only errors and warnings on stderr");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is a success; any other refusal is a usage error, exit 2 as for `aerocosim`.
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (scenario_opt->count() == 0) {
    // Started by `aerocosim run --controller-cmd` in a component's place: the run is in the
    // environment (docs/messages.md, "Replacing a component").
    std::string why;
    if (!runFromEnvironment(o, why)) {
      std::cerr << process_name << ": " << why << std::endl;
      return 2;
    }
  }
  setVerbosity(verbose, quiet);
  installStopSignalHandlers();
  if (o.rt_priority > 0) {
    const std::string why = useRealtimeScheduling(o.rt_priority);
    if (!why.empty())
      logWarning("%s: no real-time scheduling (%s); going on without", process_name.c_str(), why.c_str());
  }
  logDebug("%s: scenario %s, LCM %s", process_name.c_str(), o.scenario_path.c_str(), o.lcm_url.c_str());
  try {
    setHeartbeatFd(o.heartbeat_fd);
    const Scenario scenario = loadScenarioFile(o.scenario_path);
    const char* udpm = std::getenv("AEROCOSIM_UDPM");
    if (isUdpmUrl(o.lcm_url) && !(udpm && std::string(udpm) == "liblcm")) {
      UdpmTransport bus(o.lcm_url, udpmSpinMicros());
      // What never reached a handler is still said (the bus counts the rest in HEALTH).
      struct Report {
        const UdpmTransport& bus;
        const std::string& name;
        ~Report() {
          if (bus.malformedDatagrams() > 0)
            logWarning(
                "%s: ignored %lld datagrams that were no whole LCM message (cut short, no channel name, "
                "a fragment out of place)",
                name.c_str(), static_cast<long long>(bus.malformedDatagrams()));
          if (bus.refusedNewChannels() > 0)
            logWarning("%s: ignored %lld messages on channel names beyond the first %zu", name.c_str(),
                       static_cast<long long>(bus.refusedNewChannels()), UdpmTransport::kMaxChannels);
        }
      } report{bus, process_name};
      body(bus, scenario, o);
    } else {
      lcm::LCM lcm(o.lcm_url);
      if (!lcm.good())
        throw std::runtime_error("cannot open LCM at " + o.lcm_url +
                                 " (no multicast route? run with --netns as root, or --inprocess)");
      LcmTransport bus(lcm);
      body(bus, scenario, o);
    }
  } catch (const std::exception& e) {
    logError(process_name + ": error: " + e.what());
    noteFatalError(e.what());
    return 1;
  }
  if (g_stop_requested) {
    logWarning("%s: stopped by a signal", process_name.c_str());
    return 3;
  }
  return 0;
}

}  // namespace aerocosim
