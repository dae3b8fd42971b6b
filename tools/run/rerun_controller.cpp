#include "tools/run/rerun_controller.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include <lcm/lcm-cpp.hpp>

#include "aerocosim/actuator_cmd_t.hpp"
#include "aerocosim/done_t.hpp"
#include "aerocosim/run_meta_t.hpp"

#include "controller/controller_component.h"
#include "cosim/bus.h"
#include "cosim/channels.h"
#include "cosim/number_text.h"
#include "cosim/run_identity.h"
#include "tools/analysis/log_analysis.h"

namespace aerocosim {
namespace {

const std::string kController = "controller";

struct LoggedEvent {
  std::string channel;
  std::string bytes;
  int64_t tick = 0;
};

/// Header tick of an encoded message (`fallback` for bytes without a header).
int64_t tickOf(const std::string& bytes, int64_t fallback) {
  RawHeader h;
  return peekHeader(bytes.data(), bytes.size(), h) ? h.tick : fallback;
}

/// Channels the controller itself publishes and that say what it decided (not its bus
/// bookkeeping: DONE_, HEALTH_ and HELLO_ are left out).
bool isDecision(const std::string& channel) {
  return channel.rfind(channels::kDonePrefix, 0) != 0 && channel.rfind(channels::kHealthPrefix, 0) != 0 &&
         channel.rfind(channels::kHelloPrefix, 0) != 0 && channel.rfind(channels::kResendPrefix, 0) != 0;
}

ChannelComparison compareChannel(const std::string& channel, const std::vector<std::string>& logged,
                                 const std::vector<std::string>& rerun) {
  ChannelComparison c;
  c.channel = channel;
  c.logged = static_cast<int64_t>(logged.size());
  c.rerun = static_cast<int64_t>(rerun.size());
  const std::size_t n = std::max(logged.size(), rerun.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (i < logged.size() && i < rerun.size() && logged[i] == rerun[i]) continue;
    c.first_differing_tick = tickOf(i < logged.size() ? logged[i] : rerun[i], -1);
    break;
  }
  return c;
}

}  // namespace

bool RerunComparison::identical() const {
  if (!commands.identical()) return false;
  for (const auto& o : other_outputs)
    if (!o.identical()) return false;
  return true;
}

RerunComparison rerunController(const std::string& run_dir, const std::vector<Override>& overrides) {
  std::error_code ec;
  if (!std::filesystem::is_directory(run_dir, ec)) throw std::invalid_argument(run_dir + " is no run directory");
  const std::string scenario_path = run_dir + "/scenario.yaml";
  if (!std::filesystem::is_regular_file(scenario_path, ec))
    throw std::invalid_argument(scenario_path + ": missing (the resolved scenario `aerocosim run` writes)");
  const std::string log_path = logPathOf(run_dir);
  std::unique_ptr<RunLog> opened;
  try {
    opened = std::make_unique<RunLog>(log_path);  // the log's first run, each message once
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
  RunLog& log = *opened;

  // The log: what the controller heard (everything but its own messages), and what it said.
  const std::string done_channel = channels::forParticipant(channels::kDonePrefix, kController);
  std::vector<LoggedEvent> events;
  std::set<std::string> controller_channels = {done_channel,
                                               channels::forParticipant(channels::kHealthPrefix, kController)};
  run_meta_t meta;
  bool have_meta = false;
  int64_t tick = -1;
  while (const RunLog::Event* ev = log.next()) {
    LoggedEvent e{ev->channel, std::string(reinterpret_cast<const char*>(ev->data), ev->datalen), 0};
    e.tick = tick = tickOf(e.bytes, tick);
    if (e.channel == channels::kRunMeta) have_meta = decodeChecked(ev->data, ev->datalen, meta);
    if (e.channel == done_channel) {
      done_t d;
      if (!decodeChecked(ev->data, ev->datalen, d))
        throw std::invalid_argument(log_path + ": a " + done_channel + " that does not decode");
      controller_channels.insert(d.channel.begin(), d.channel.end());
    }
    events.push_back(std::move(e));
  }
  if (!have_meta) throw std::invalid_argument(log_path + ": no RUN_META message (not an aerocosim log, or truncated)");

  Scenario scenario;
  try {
    scenario = loadScenarioWithOverrides(scenario_path, overrides);
  } catch (const std::exception& e) {
    throw std::invalid_argument(e.what());
  }
  if (runIdOf(scenario) != meta.header.run_id)
    throw std::invalid_argument(scenario_path + ": its run id " + std::to_string(runIdOf(scenario)) +
                                " is not the log's (" + std::to_string(meta.header.run_id) +
                                "): the scenario of another launch");

  // Fed in tick order (a multi-process log can hold a sensor's message after the next TICK);
  // within a tick, as logged.
  std::stable_sort(events.begin(), events.end(),
                   [](const LoggedEvent& a, const LoggedEvent& b) { return a.tick < b.tick; });

  lcm::LCM bus("memq://");
  if (!bus.good()) throw std::runtime_error("cannot open LCM memq://");
  std::map<std::string, std::vector<std::string>> logged, rerun;
  for (const auto& e : events)
    if (controller_channels.count(e.channel) && isDecision(e.channel)) logged[e.channel].push_back(e.bytes);
  struct Capture {
    const std::set<std::string>* keep;
    std::map<std::string, std::vector<std::string>>* into;
    void handle(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
      if (keep->count(channel) && isDecision(channel))
        (*into)[channel].emplace_back(static_cast<const char*>(rbuf->data), rbuf->data_size);
    }
  } capture{&controller_channels, &rerun};
  // Every channel, kept if it is one of the controller's (those are never fed, so what is
  // kept is what the controller published).
  bus.subscribe(".*", &Capture::handle, &capture);

  ControllerComponent controller(bus, scenario);
  auto drain = [&] {
    while (bus.handleTimeout(0) > 0) {
    }
    controller.poll();
  };
  for (const auto& e : events) {
    if (controller_channels.count(e.channel)) continue;
    if (e.channel == channels::kRunMeta) {
      // RUN_META names the logged scenario; a rerun may change it on purpose (--set): the
      // controller is told the one it runs, so its check that the plant's is its own holds.
      run_meta_t m = meta;
      m.scenario_yaml = dumpScenario(scenario, false);
      m.scenario_hash = scenarioHash(scenario);
      std::string bytes(static_cast<std::size_t>(m.getEncodedSize()), '\0');
      m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
      bus.publish(e.channel, bytes.data(), static_cast<unsigned>(bytes.size()));
    } else {
      bus.publish(e.channel, e.bytes.data(), static_cast<unsigned>(e.bytes.size()));
    }
    try {
      drain();
    } catch (const std::exception& ex) {
      throw std::runtime_error(std::string("the rerun controller stopped at tick ") + std::to_string(e.tick) + ": " +
                               ex.what());
    }
  }
  // What the controller says in answer to the log's last tick is never in the log (the logger
  // closes on the final tick; a truncated log ends anywhere): both sides up to the tick before.
  int64_t last_logged_tick = -1;
  for (const auto& e : events)
    if (e.channel == channels::kTick) last_logged_tick = std::max(last_logged_tick, e.tick);
  for (auto* side : {&logged, &rerun})
    for (auto& [ch, messages] : *side)
      messages.erase(std::remove_if(messages.begin(), messages.end(),
                                    [&](const std::string& m) { return tickOf(m, -1) >= last_logged_tick; }),
                     messages.end());

  RerunComparison c;
  c.compared_below_tick = last_logged_tick;
  c.input_names = meta.input_names;
  std::set<std::string> outputs;
  for (const auto& [ch, _] : logged) outputs.insert(ch);
  for (const auto& [ch, _] : rerun) outputs.insert(ch);
  for (const auto& ch : outputs) {
    auto cmp = compareChannel(ch, logged[ch], rerun[ch]);
    if (ch == channels::kActuatorCmd)
      c.commands = cmp;
    else
      c.other_outputs.push_back(cmp);
  }
  if (logged[channels::kActuatorCmd].empty())
    throw std::invalid_argument(
        log_path + ": no " + channels::kActuatorCmd + " in the " + std::to_string(last_logged_tick + 1) +
        " ticks it holds: nothing to compare (a log cut before the controller's first command?)");
  const auto& a = logged[channels::kActuatorCmd];
  const auto& b = rerun[channels::kActuatorCmd];
  c.max_abs_difference.assign(meta.input_names.size(), 0.0);
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    actuator_cmd_t x, y;
    if (!decodeChecked(a[i].data(), static_cast<int32_t>(a[i].size()), x) ||
        !decodeChecked(b[i].data(), static_cast<int32_t>(b[i].size()), y))
      continue;
    if (c.max_abs_difference.size() < static_cast<std::size_t>(std::max(x.nu, y.nu)))
      c.max_abs_difference.resize(std::max(x.nu, y.nu), 0.0);
    for (int j = 0; j < std::min(x.nu, y.nu); ++j) {
      const double d = std::fabs(x.u[j] - y.u[j]);
      // A NaN on one side only is a difference as large as any.
      const bool nan_mismatch = std::isnan(x.u[j]) != std::isnan(y.u[j]);
      c.max_abs_difference[j] = std::max(c.max_abs_difference[j], nan_mismatch ? INFINITY : (std::isnan(d) ? 0.0 : d));
    }
  }
  return c;
}

std::string describe(const RerunComparison& c) {
  std::ostringstream out;
  const auto& k = c.commands;
  out << "compared: the outputs of ticks before " << c.compared_below_tick
      << " (the log's last tick; the answer to it is never logged)\n";
  out << k.channel << ": " << k.logged << " logged, " << k.rerun << " rerun\n";
  for (std::size_t j = 0; j < c.max_abs_difference.size(); ++j)
    out << "  max |difference| " << (j < c.input_names.size() ? c.input_names[j] : "u[" + std::to_string(j) + "]")
        << ": " << shortestNumber(c.max_abs_difference[j]) << "\n";
  if (k.first_differing_tick >= 0) out << "  first differing tick: " << k.first_differing_tick << "\n";
  for (const auto& o : c.other_outputs) {
    out << o.channel << ": " << o.logged << " logged, " << o.rerun << " rerun, "
        << (o.identical() ? "identical" : "first differing tick " + std::to_string(o.first_differing_tick)) << "\n";
  }
  out << (c.identical() ? "identical: the controller's outputs are byte for byte the logged ones"
                        : "different: the controller's outputs are not the logged ones")
      << "\n";
  return out.str();
}

int rerunControllerCommand(const std::string& run_dir, const std::vector<Override>& overrides) {
  try {
    const RerunComparison c = rerunController(run_dir, overrides);
    std::cout << describe(c);
    return c.identical() ? 0 : 1;
  } catch (const std::exception& e) {  // bad input, or a rerun that could not be completed
    std::cerr << "aerocosim rerun-controller: " << e.what() << std::endl;
    return 2;
  }
}

}  // namespace aerocosim
