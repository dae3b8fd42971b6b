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
#include "cosim/number_text.h"
#include "cosim/run_identity.h"
#include "integrators/ode_integrator.h"
#include "sensors/sensor_component.h"
#include "tools/report/report_plots.h"
#include "tools/run/launcher.h"
#include "tools/run/scenario_catalog.h"
#include "tools/run/scenario_overrides.h"

namespace aerocosim {
namespace {

namespace fs = std::filesystem;

struct RunFigures {
  double rtf = 0.0;
  double wall_s = 0.0;            ///< the whole command, as a user waits for it
  double summary_fraction = 0.0;  ///< the summary's pass over the log / the run's loop (summary.json)
  double peak_rss_mb = 0.0;
  nlohmann::json wakeups;  ///< multi-process: each component's wake-ups (summary.json "processes")
  std::string stderr_text;
};

struct Child {
  int status = 0;
  double wall_s = 0.0;
  struct rusage usage {};
  std::string stderr_text;
};

/// Runs a command as a child (extra environment entries first), its stdout to `stdout_path`
/// (or /dev/null), its stderr to `stderr_path`; how it ended and its wall time.
Child runTimed(const std::vector<std::string>& args, const std::string& stderr_path,
               const std::vector<std::string>& env = {}, const std::string& stdout_path = "/dev/null") {
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    for (const auto& e : env) putenv(const_cast<char*>(e.c_str()));
    std::FILE* f = std::freopen(stderr_path.c_str(), "w", stderr);
    if (!f) _exit(127);
    if (!std::freopen(stdout_path.c_str(), "w", stdout)) _exit(127);
    std::vector<char*> a;
    for (const auto& s : args) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    execv(a[0], a.data());
    _exit(127);
  }
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  Child c;
  while (wait4(pid, &c.status, 0, &c.usage) < 0 && errno == EINTR) {
  }
  c.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ifstream err(stderr_path);
  std::stringstream ss;
  ss << err.rdbuf();
  c.stderr_text = ss.str();
  return c;
}

bool succeeded(const Child& c) { return WIFEXITED(c.status) && WEXITSTATUS(c.status) == 0; }

/// Runs `aerocosim run ...` as a child (extra environment entries first); its real-time factor
/// from summary.json, its wall time and its peak RSS (the largest of its processes, from wait4).
RunFigures runChild(const std::vector<std::string>& args, const std::string& dir,
                    const std::vector<std::string>& env = {}) {
  const Child c = runTimed(args, dir + ".stderr", env);
  RunFigures r;
  r.stderr_text = c.stderr_text;
  r.wall_s = c.wall_s;
  if (!succeeded(c)) throw std::runtime_error("a benchmark run failed (" + dir + "): " + r.stderr_text);
  std::ifstream in(dir + "/summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  r.rtf = j.at("real_time_factor").get<double>();
  r.summary_fraction = j.at("summary_wall_s").get<double>() / j.at("wall_s").get<double>();
  if (j.contains("processes"))
    for (const auto& [name, usage] : j.at("processes").items()) r.wakeups[name] = usage.at("wakeups");
  // ru_maxrss [kB] from wait4: the largest of the child and the descendants it waited for
  // (the launcher waits for its components).
  r.peak_rss_mb = std::max(c.usage.ru_maxrss, 0L) / 1024.0;
  return r;
}

/// `aerocosim analyze` of a run's log, from the page cache (the run just wrote it) [MB/s].
double analyzeMbPerS(const std::string& exe, const std::string& dir) {
  const Child c = runTimed({exe, "analyze", dir, "--json"}, dir + ".analyze.stderr");
  if (!succeeded(c)) throw std::runtime_error("aerocosim analyze " + dir + " failed: " + c.stderr_text);
  return static_cast<double>(fs::file_size(dir + "/log.lcm")) / 1e6 / c.wall_s;
}

/// The Python reader (aerocosim_log, beside the executables as built or installed) with numpy,
/// or "" when there is none.
std::string pythonReaderDir() {
  for (const std::string& d : {executableDir() + "/../python", executableDir() + "/../share/aerocosim/python"})
    if (fs::exists(d + "/aerocosim_log/__init__.py")) return d;
  return "";
}

/// `aerocosim_log.arrays(dir, "PLANT_STATE")` timed inside Python (the interpreter's start not
/// counted) [MB/s of log]; null without python3, numpy or the reader.
nlohmann::json pythonMbPerS(const std::string& dir) {
  const std::string reader = pythonReaderDir();
  std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : findOnPath("python3");
  if (reader.empty() || python.empty()) return nullptr;
  const std::string out = dir + ".python.txt";
  const Child c = runTimed({python, "-c",
                            "import sys, time\nsys.path.insert(0, sys.argv[1])\nimport aerocosim_log as al\n"
                            "t = time.perf_counter(); al.arrays(sys.argv[2], 'PLANT_STATE')\n"
                            "print(time.perf_counter() - t)",
                            reader, dir},
                           dir + ".python.stderr", {}, out);
  if (!succeeded(c)) return nullptr;  // no numpy: the reader says so on stderr
  std::ifstream in(out);
  double seconds = 0;
  if (!(in >> seconds) || seconds <= 0) return nullptr;
  return static_cast<double>(fs::file_size(dir + "/log.lcm")) / 1e6 / seconds;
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

/// `aerocosim sweep rc_tracking --seeds RUNS` with --jobs 1 and with --jobs 2: the second's
/// speed-up over the first (each run a process of its own; the machine's two cores).
nlohmann::json sweepSpeedup(const std::string& exe, const fs::path& work, int runs, double duration_s) {
  double wall[2] = {0, 0};
  for (int jobs : {1, 2}) {
    const std::string dir = (work / ("sweep-jobs" + std::to_string(jobs))).string();
    const Child c = runTimed({exe, "sweep", "rc_tracking", "--seeds", std::to_string(runs), "--set",
                              "duration_s=" + shortestNumber(duration_s), "--jobs", std::to_string(jobs), "--out", dir},
                             dir + ".stderr");
    if (!succeeded(c)) throw std::runtime_error("the benchmark sweep failed (" + dir + "): " + c.stderr_text);
    wall[jobs - 1] = c.wall_s;
  }
  return {{"sweep_runs", runs},
          {"sweep_duration_s", duration_s},
          {"sweep_jobs1_s", wall[0]},
          {"sweep_jobs2_s", wall[1]},
          {"sweep_speedup_2_jobs", wall[0] / wall[1]}};
}

/// `aerocosim plan throw --hold-altitude` for RC and for EC (k_e 8), each alone [s].
nlohmann::json planSeconds(const std::string& exe, const fs::path& work) {
  nlohmann::json out;
  for (const auto& [name, args] : {std::pair<std::string, std::vector<std::string>>{"RC", {"--case", "RC"}},
                                   {"EC_ke8", {"--case", "EC", "--ke", "8"}}}) {
    const std::string dir = (work / ("plan-" + name)).string();
    std::vector<std::string> a = {exe, "plan", "throw", "--hold-altitude", "--quiet", "--out", dir};
    a.insert(a.end(), args.begin(), args.end());
    const Child c = runTimed(a, dir + ".stderr");
    if (!succeeded(c)) throw std::runtime_error("the benchmark plan " + name + " failed: " + c.stderr_text);
    out[name] = c.wall_s;
  }
  return out;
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
      double in_command_s = 1e300, multi_command_s = 1e300, analyze_mb_s = 0, summary_fraction = 1e300;
      nlohmann::json python_mb_s;
      nlohmann::json multi_wakeups, floor_wakeups;  // those of the fastest run
      std::string transport = "netns", inproc_log;
      for (int r = 0; r < o.repeats; ++r) {
        const std::string tag = name + "-" + std::to_string(r);
        const std::string in_dir = (work / ("in-" + tag)).string();
        const RunFigures in = runChild(argsFor("--inprocess", in_dir), in_dir);
        in_rtf = std::max(in_rtf, in.rtf);
        in_command_s = std::min(in_command_s, in.wall_s);
        summary_fraction = std::min(summary_fraction, in.summary_fraction);
        rss = std::max(rss, in.peak_rss_mb);
        analyze_mb_s = std::max(analyze_mb_s, analyzeMbPerS(exe, in_dir));
        const nlohmann::json py = pythonMbPerS(in_dir);
        if (py.is_number() && (!python_mb_s.is_number() || py.get<double>() > python_mb_s.get<double>()))
          python_mb_s = py;
        if (inproc_log.empty()) inproc_log = in_dir + "/log.lcm";
        const std::string multi_dir = (work / ("multi-" + tag)).string();
        const RunFigures multi = runChild(argsFor("--netns", multi_dir), multi_dir);
        if (multi.rtf > multi_rtf) multi_wakeups = multi.wakeups;
        multi_rtf = std::max(multi_rtf, multi.rtf);
        multi_command_s = std::min(multi_command_s, multi.wall_s);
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
      // What a user waits for: the whole `aerocosim run` (start, run, summary, files written),
      // and reading its log back.
      j["command_inprocess_rtf"] = duration / in_command_s;
      j["command_multiprocess_rtf"] = duration / multi_command_s;
      j["summary_fraction"] = summary_fraction;  // the in-process run's summary pass / its loop
      j["analyze_mb_per_s"] = analyze_mb_s;
      j["python_mb_per_s"] = python_mb_s;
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
        std::cout << name << " (" << duration << " s): in-process " << fmt(in_rtf) << "x, multi-process "
                  << fmt(multi_rtf) << "x (" << transport << "), protocol floor " << fmt(floor_rtf)
                  << "x, compute floor " << fmt(compute_rtf) << "x, peak RSS " << fmt(rss) << " MB; wake-ups per sim s "
                  << fmt(j["multiprocess_wakeups_per_sim_s"].get<double>()) << " (floor "
                  << fmt(j["floor_wakeups_per_sim_s"].get<double>()) << ")\n  the whole command: in-process "
                  << fmt(j["command_inprocess_rtf"].get<double>()) << "x, multi-process "
                  << fmt(j["command_multiprocess_rtf"].get<double>()) << "x; the summary "
                  << fmt(100 * summary_fraction) << " % of the in-process loop; analyze " << fmt(analyze_mb_s)
                  << " MB/s, Python arrays(PLANT_STATE) "
                  << (python_mb_s.is_number() ? fmt(python_mb_s.get<double>()) + " MB/s" : std::string("(no numpy)"))
                  << std::endl;
    }
  } catch (const std::exception& e) {
    std::cerr << "aerocosim bench: " << e.what() << std::endl;
    return 1;
  }
  const double sweep_duration = o.duration_s > 0 ? o.duration_s : 10.0;
  try {
    out["workflow"] = sweepSpeedup(exe, work, 16, sweep_duration);
    if (o.plans) out["workflow"]["plan_s"] = planSeconds(exe, work);
  } catch (const std::exception& e) {
    std::cerr << "aerocosim bench: " << e.what() << std::endl;
    return 1;
  }
  if (!o.json) {
    const auto& w = out["workflow"];
    std::cout << "sweep rc_tracking, 16 runs of " << fmt(sweep_duration) << " s: --jobs 2 "
              << fmt(w["sweep_speedup_2_jobs"].get<double>()) << "x faster than --jobs 1 ("
              << fmt(w["sweep_jobs1_s"].get<double>()) << " s, " << fmt(w["sweep_jobs2_s"].get<double>()) << " s)";
    if (w.contains("plan_s"))
      std::cout << "; plan throw --hold-altitude: RC " << fmt(w["plan_s"]["RC"].get<double>()) << " s, EC k_e 8 "
                << fmt(w["plan_s"]["EC_ke8"].get<double>()) << " s";
    std::cout << std::endl;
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
