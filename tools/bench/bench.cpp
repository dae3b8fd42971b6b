#include "tools/bench/bench.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "aerocosim/actuator_cmd_t.hpp"

#include "controller/controller_component.h"
#include "cosim/channels.h"
#include "cosim/direct_transport.h"
#include "cosim/run_identity.h"
#include "integrators/ode_integrator.h"
#include "sensors/sensor_component.h"
#include "tools/run/launcher.h"
#include "tools/run/scenario_catalog.h"
#include "tools/run/scenario_overrides.h"

namespace aerocosim {
namespace {

namespace fs = std::filesystem;

struct RunFigures {
  double rtf = 0.0;
  double peak_rss_mb = 0.0;
  nlohmann::json wakeups;  ///< multi-process: each component's wake-ups (summary.json "processes")
  std::string stderr_text;
};

/// Runs `aerocosim run ...` as a child (extra environment entries first); its real-time factor
/// from summary.json and its peak RSS (the largest of its processes, from wait4).
RunFigures runChild(const std::vector<std::string>& args, const std::string& dir,
                    const std::vector<std::string>& env = {}) {
  const std::string err_path = dir + ".stderr";
  const pid_t pid = fork();
  if (pid == 0) {
    for (const auto& e : env) putenv(const_cast<char*>(e.c_str()));
    std::FILE* f = std::freopen(err_path.c_str(), "w", stderr);
    if (!f) _exit(127);
    std::freopen("/dev/null", "w", stdout);
    std::vector<char*> a;
    for (const auto& s : args) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    execv(a[0], a.data());
    _exit(127);
  }
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  int status = 0;
  struct rusage ru {};
  while (wait4(pid, &status, 0, &ru) < 0 && errno == EINTR) {
  }
  RunFigures r;
  std::ifstream err(err_path);
  std::stringstream ss;
  ss << err.rdbuf();
  r.stderr_text = ss.str();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("a benchmark run failed (" + dir + "): " + r.stderr_text);
  std::ifstream in(dir + "/summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  r.rtf = j.at("real_time_factor").get<double>();
  if (j.contains("processes"))
    for (const auto& [name, usage] : j.at("processes").items()) r.wakeups[name] = usage.at("wakeups");
  // ru_maxrss [kB] from wait4: the largest of the child and the descendants it waited for
  // (the launcher waits for its components).
  r.peak_rss_mb = std::max(ru.ru_maxrss, 0L) / 1024.0;
  return r;
}

/// The compute floor: the plant model integrated every tick, the sensors sampled and the
/// controller stepped at their periods, commands applied with the scenario's delay; no
/// lockstep, no barrier, no logger, no history. The vehicle's interfaces speak messages, so
/// a sample or command is handed over as one encode and one decode on a direct transport.
double computeFloorRtf(const Scenario& s) {
  const Vehicle& pkg = s.vehiclePackage();
  auto model = pkg.makePlant(s);
  auto sensors = pkg.makeSensors(s);
  auto core = pkg.makeController(s);
  DirectTransport bus;
  const int64_t run = runIdOf(s);
  Publisher sensor_out(bus, "sensor", run), controller_out(bus, "controller", run);
  Inbox controller_in(bus), plant_in(bus);
  controller_in.expectRun(run);
  plant_in.expectRun(run);
  core->subscribe(controller_in);
  const int nx = model->stateSize(), nu = model->inputSize();
  std::vector<double> x(nx), u_cmd(nu), u_applied(nu), next_u(nu);
  std::vector<int8_t> saturated(nu, 0);
  int64_t next_apply = -1;
  plant_in.on<actuator_cmd_t>(channels::kActuatorCmd, [&](const actuator_cmd_t& c) {
    if (c.nu != nu) return;
    next_u.assign(c.u.begin(), c.u.end());
    next_apply = c.header.tick + s.controller_delay_ticks;
  });
  model->initialState(x.data(), u_cmd.data());
  u_applied = u_cmd;
  struct Rhs {
    PlantModel* model;
    const double* u;
    static void f(double t, const double* x, double* xdot, void* self) {
      auto* r = static_cast<Rhs*>(self);
      r->model->derivatives(t, x, r->u, xdot);
    }
  } rhs{model.get(), u_applied.data()};
  OdeIntegrator integrator(nx, &Rhs::f, &rhs, s.integrator.method, s.stepSeconds(), s.integrator.rtol,
                           s.integrator.atol);
  integrator.reset(0.0, x.data());
  const int64_t sensor_period = SensorComponent::scheduleFor(s, *sensors).period;
  const int64_t controller_period = ControllerComponent::scheduleFor(s).period;
  ControllerContext ctx{controller_out, [](const std::string&, const std::string&, double) {}};
  plant_state_t truth;
  tick_t tick{};
  const auto drain = [&] {
    while (bus.handleTimeout(0) > 0) {
    }
  };
  const int64_t n = s.numTicks();
  const auto t0 = std::chrono::steady_clock::now();
  for (int64_t k = 0; k < n; ++k) {
    const int64_t t_ns = k * s.stepNanoseconds();
    if (k % sensor_period == 0) {
      truth.u_cmd = u_cmd;
      truth.u_applied = u_applied;
      truth.saturated = saturated;
      truth.nu = nu;
      model->fillState(x.data(), u_applied.data(), truth);
      truth.header.tick = k;
      truth.header.sim_time_ns = t_ns;
      sensors->sample(truth, k, t_ns, sensor_out);
      drain();
    }
    if (k % controller_period == 0) {
      tick.header.tick = k;
      tick.header.sim_time_ns = t_ns;
      core->act(tick, ctx);
      drain();
    }
    if (next_apply >= 0 && next_apply <= k) {
      u_cmd = next_u;
      next_apply = -1;
      model->applyLimits(u_cmd.data(), u_applied.data(), saturated.data());
      integrator.reset(k * s.stepSeconds(), x.data());
    }
    const double t = (k + 1) * s.stepSeconds();
    integrator.advanceTo(t, x.data());
    if (model->afterStep(t, x.data())) integrator.reset(t, x.data());
    model->takeEvents();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return wall > 0 ? n * s.stepSeconds() / wall : 0.0;
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), v >= 100 ? "%.0f" : "%.1f", v);
  return b;
}

}  // namespace

int benchCommand(const BenchOptions& o) {
  std::vector<std::string> names = o.scenarios;
  if (names.empty()) names = {"rc_tracking", "ec_tracking", "eg_tracking", "omni_pjd2"};
  if (o.repeats < 1) {
    std::cerr << "aerocosim bench: --repeat must be at least 1\n";
    return 2;
  }
  std::vector<std::pair<std::string, Scenario>> scenarios;
  std::vector<Override> overrides;
  if (o.duration_s > 0) overrides.push_back(Override{"duration_s", std::to_string(o.duration_s)});
  try {
    for (const auto& n : names) {
      const std::string path = findScenario(n);
      scenarios.emplace_back(path, loadScenarioWithOverrides(path, overrides));
    }
  } catch (const std::exception& e) {
    std::cerr << "aerocosim bench: " << e.what() << std::endl;
    return 2;
  }
  const std::string exe = executableDir() + "/aerocosim";
  const fs::path work = fs::temp_directory_path() / ("aerocosim-bench-" + std::to_string(getpid()));
  struct Remove {
    fs::path p;
    ~Remove() {
      std::error_code ec;
      fs::remove_all(p, ec);
    }
  } remove{work};
  fs::create_directories(work);
  nlohmann::json out = nlohmann::json::object();
  nlohmann::json machine;
  machine["cpus"] = static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) > 0) machine["load_average_1min"] = load[0];
  machine["repeats"] = o.repeats;
  try {
    for (const auto& [path, scenario] : scenarios) {
      const std::string name = scenario.name;
      std::vector<std::string> common = {"--no-progress", "--seed", std::to_string(scenario.seed)};
      if (o.duration_s > 0) common.insert(common.end(), {"--set", "duration_s=" + std::to_string(o.duration_s)});
      auto argsFor = [&](const std::string& mode, const std::string& dir) {
        std::vector<std::string> a = {exe, "run", path, mode, "--out", dir};
        a.insert(a.end(), common.begin(), common.end());
        return a;
      };
      double in_rtf = 0, multi_rtf = 0, floor_rtf = 0, compute_rtf = 0, rss = 0;
      nlohmann::json multi_wakeups, floor_wakeups;  // those of the fastest run
      std::string transport = "netns", inproc_log;
      for (int r = 0; r < o.repeats; ++r) {
        const std::string tag = name + "-" + std::to_string(r);
        const std::string in_dir = (work / ("in-" + tag)).string();
        const RunFigures in = runChild(argsFor("--inprocess", in_dir), in_dir);
        in_rtf = std::max(in_rtf, in.rtf);
        rss = std::max(rss, in.peak_rss_mb);
        if (inproc_log.empty()) inproc_log = in_dir + "/log.lcm";
        const std::string multi_dir = (work / ("multi-" + tag)).string();
        const RunFigures multi = runChild(argsFor("--netns", multi_dir), multi_dir);
        if (multi.rtf > multi_rtf) multi_wakeups = multi.wakeups;
        multi_rtf = std::max(multi_rtf, multi.rtf);
        rss = std::max(rss, multi.peak_rss_mb);
        if (multi.stderr_text.find("no private network namespace") != std::string::npos) transport = "host loopback";
        const std::string floor_dir = (work / ("floor-" + tag)).string();
        const RunFigures floor =
            runChild(argsFor("--netns", floor_dir), floor_dir, {"AEROCOSIM_PROTOCOL_FLOOR=" + inproc_log});
        if (floor.rtf > floor_rtf) floor_wakeups = floor.wakeups;
        floor_rtf = std::max(floor_rtf, floor.rtf);
        compute_rtf = std::max(compute_rtf, computeFloorRtf(scenario));
      }
      nlohmann::json j;
      j["inprocess_rtf"] = in_rtf;
      j["multiprocess_rtf"] = multi_rtf;
      j["floor_rtf"] = floor_rtf;
      j["compute_rtf"] = compute_rtf;
      j["peak_rss_mb"] = rss;
      j["multiprocess_transport"] = transport;
      const double duration = o.duration_s > 0 ? o.duration_s : scenario.duration_s;
      j["duration_s"] = duration;
      // How often the processes slept and were woken, per simulated second (what a barrier costs
      // across processes is mostly these): in all, and each one's.
      const auto perSimSecond = [&](const nlohmann::json& wakeups, const char* key) {
        double total = 0;
        for (const auto& [process, n] : wakeups.items()) {
          j[std::string(key) + "_by_process"][process] = n.get<double>() / duration;
          total += n.get<double>();
        }
        j[key] = total / duration;
      };
      perSimSecond(multi_wakeups, "multiprocess_wakeups_per_sim_s");
      perSimSecond(floor_wakeups, "floor_wakeups_per_sim_s");
      out[name] = j;
      if (!o.json)
        std::cout << name << " (" << scenario.duration_s << " s): in-process " << fmt(in_rtf) << "x, multi-process "
                  << fmt(multi_rtf) << "x (" << transport << "), protocol floor " << fmt(floor_rtf)
                  << "x, compute floor " << fmt(compute_rtf) << "x, peak RSS " << fmt(rss) << " MB; wake-ups per sim s "
                  << fmt(j["multiprocess_wakeups_per_sim_s"].get<double>()) << " (floor "
                  << fmt(j["floor_wakeups_per_sim_s"].get<double>()) << ")" << std::endl;
    }
  } catch (const std::exception& e) {
    std::cerr << "aerocosim bench: " << e.what() << std::endl;
    return 1;
  }
  if (o.json) {
    out["machine"] = machine;
    std::cout << out.dump(2) << std::endl;
  } else {
    std::cout << "(best of " << o.repeats << "; " << machine["cpus"] << " CPUs, load " << fmt(load[0])
              << "; real-time factors are sim s / wall s from tick 0)" << std::endl;
  }
  return 0;
}

}  // namespace aerocosim
