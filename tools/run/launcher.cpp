#include "tools/run/launcher.h"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <thread>

#include <lcm/lcm-cpp.hpp>

#include "controller/controller_component.h"
#include "cosim/output_file.h"
#include "cosim/process_loop.h"
#include "cosim/process_main.h"
#include "cosim/progress.h"
#include "cosim/provenance.h"
#include "cosim/run_identity.h"
#include "cosim/scenario.h"
#include "cosim/udpm_transport.h"
#include "cosim/verbosity.h"
#include "logger/logger_component.h"
#include "plant/plant_component.h"
#include "sensors/sensor_component.h"
#include "tools/analysis/log_analysis.h"
#include "tools/analysis/run_info.h"
#include "tools/cli/cli_util.h"  // shortestNumber
#include "tools/live/foxglove_bridge.h"

namespace aerocosim {
namespace {

class RunError : public std::runtime_error {
 public:
  RunError(const std::string& what, int code) : std::runtime_error(what), code(code) {}
  int code;
};

void makeDirectories(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw RunError("cannot create directory " + dir + ": " + ec.message(), 2);
}

/// The run directory, claimed by this launch alone: a lock file made with O_EXCL before
/// anything is written, so of two launches into one new --out at the same moment one gets it
/// and the other stops without touching it. Removed when the launch ends.
class RunDirectoryClaim {
 public:
  static constexpr const char* kName = ".aerocosim-launch";
  explicit RunDirectoryClaim(const std::string& dir) : path_(dir + "/" + kName) {
    makeDirectories(dir);
    const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) {
      if (errno == EEXIST)
        throw RunError(dir + " is being written by another launch (" + path_ +
                           " exists); choose another --out directory (nothing was overwritten)",
                       2);
      throw RunError("cannot claim " + dir + ": " + std::strerror(errno), 2);
    }
    const std::string pid = std::to_string(getpid()) + "\n";
    [[maybe_unused]] const ssize_t written = ::write(fd, pid.data(), pid.size());  // the file is the claim
    ::close(fd);
    // Files that came before the claim (another launch that has finished) are not ours to overwrite.
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec))
      if (e.path().filename() != kName) {
        std::remove(path_.c_str());
        path_.clear();
        throw RunError(dir + " already holds files; choose another --out directory (nothing was overwritten)", 2);
      }
  }
  ~RunDirectoryClaim() {
    if (!path_.empty()) std::remove(path_.c_str());
  }
  RunDirectoryClaim(const RunDirectoryClaim&) = delete;
  RunDirectoryClaim& operator=(const RunDirectoryClaim&) = delete;

 private:
  std::string path_;
};

void writeFile(const std::string& path, const std::string& text) {
  // Whole or not at all: a full disk leaves no empty summary.json behind.
  try {
    OutputFile out(path);
    out.stream() << text;
    out.commit();
  } catch (const std::runtime_error& e) {
    throw RunError(e.what(), 1);
  }
}

/// In a child just forked: it gets SIGTERM when the launcher dies, even by SIGKILL, so no
/// component outlives the run that started it.
void dieWithTheLauncher() { prctl(PR_SET_PDEATHSIG, SIGTERM); }

/// Exit code of a run stopped by SIGINT / SIGTERM: 130 / 143, as shells report it.
int stoppedBySignalCode() { return 128 + (g_stop_signal ? g_stop_signal.load() : SIGTERM); }

/// Runs a command to completion (in the network namespace `netns_fd` names, if >= 0); returns
/// its exit status (or -1 if it could not start). A SIGINT / SIGTERM to the launcher meanwhile
/// is passed on to the command (the inner launcher of a --netns run), which is killed if it has
/// not ended 5 s later.
int runAndWait(const std::vector<std::string>& args, int netns_fd = -1) {
  const pid_t pid = fork();
  if (pid == 0) {
    dieWithTheLauncher();
    if (netns_fd >= 0 && setns(netns_fd, CLONE_NEWNET) != 0) {
      std::fprintf(stderr, "aerocosim: cannot enter the network namespace: %s\n", std::strerror(errno));
      _exit(127);
    }
    std::vector<char*> a;
    for (const auto& s : args) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    execvp(a[0], a.data());
    std::fprintf(stderr, "aerocosim: cannot run %s: %s\n", a[0], std::strerror(errno));
    _exit(127);
  }
  if (pid < 0) return -1;
  int status = 0;
  bool forwarded = false;
  WallClock::time_point forwarded_at;
  // Short commands (ip) end within milliseconds: look often at first, then every 5 ms.
  auto pause = std::chrono::microseconds(100);
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) return -1;
    if (g_stop_requested && !forwarded) {
      kill(pid, g_stop_signal ? g_stop_signal.load() : SIGTERM);
      forwarded = true;
      forwarded_at = WallClock::now();
    }
    if (forwarded && WallClock::now() - forwarded_at > std::chrono::seconds(5)) kill(pid, SIGKILL);
    std::this_thread::sleep_for(pause);
    pause = std::min<std::chrono::microseconds>(pause * 2, std::chrono::milliseconds(5));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string describeExit(int status) {
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("was killed by signal ") + strsignal(WTERMSIG(status));
  return "stopped";
}

void printProgress(const PlantReport& r, int64_t n_ticks, double step_s) {
  std::fprintf(stderr, "\r  t = %7.3f / %.3f s   %6.1fx real time ", r.ticks_done * step_s, n_ticks * step_s,
               r.real_time_factor);
}

// ------------------------------------------------------------------ in one process

void runInProcess(const Scenario& s, const std::string& dir, bool progress, double pace, RunMode mode,
                  double named_hz) {
  DirectTransport bus;  // delivery by function call, memq's order: the same payloads as memq://
  PlantComponent plant(bus, s, s.participants());
  plant.setPace(pace);
  plant.setRealtime(mode.realtime_speed);
  plant.setNamedRate(named_hz);
  SensorComponent sensor(bus, s, mode);
  ControllerComponent controller(bus, s, mode);
  std::optional<ControllerComponent> stage;  // a split controller's first stage
  if (s.splitController()) stage.emplace(bus, s, mode, ControllerPart::Stage);
  LoggerComponent logger(bus, s, logPathOf(dir), mode);
  auto last_print = WallClock::now();
  auto plantPoll = [&] {
    plant.poll();
    if (progress && WallClock::now() - last_print > std::chrono::milliseconds(250)) {
      printProgress(plant.report(), s.numTicks(), s.stepSeconds());
      last_print = WallClock::now();
    }
  };
  std::vector<Driven> all = {
      {"plant", plantPoll, [&] { return plant.finished(); }},
      {"sensor", [&] { sensor.poll(); }, [&] { return sensor.finished(); }},
      {"controller", [&] { controller.poll(); }, [&] { return controller.finished(); }},
      {"logger", [&] { logger.poll(); }, [&] { return logger.finished(); }},
  };
  if (stage)  // polled before the law, as the sensor is: the order memq would deliver in
    all.insert(all.begin() + 2, Driven{stage->name(), [&] { stage->poll(); }, [&] { return stage->finished(); }});
  const bool completed =
      mode.realtime() ? runPacedInProcessLoop(bus, all, [&] { return plant.nextDue(); }) : runInProcessLoop(bus, all);
  if (progress) std::fprintf(stderr, "\n");
  if (!completed) throw RunError("run stopped by a signal", stoppedBySignalCode());
  if (!plant.failure().empty()) throw RunError("the run failed: " + plant.failure(), 1);
}

// ------------------------------------------------------------------ one process each

struct Child {
  std::string name;
  pid_t pid = -1;
  bool running = false;
  HeartbeatFile heartbeat;  ///< its loop's rounds and tick (cosim/progress.h)
  int64_t rounds = 0;       ///< rounds seen at last_round (0: its loop has not started)
  WallClock::time_point last_round;
};

/// Notes whether a child's loop has come round since the last look.
void readHeartbeat(Child& c) {
  const int64_t rounds = c.heartbeat.beat->rounds.load(std::memory_order_relaxed);
  if (rounds == c.rounds) return;
  c.rounds = rounds;
  c.last_round = WallClock::now();
}
int64_t tickOf(const Child& c) { return c.heartbeat.beat->tick.load(std::memory_order_relaxed); }

/// Whether a process is stopped (state T or t in /proc/PID/stat).
bool isStopped(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(in, line);
  const auto close = line.rfind(')');
  return close != std::string::npos && close + 2 < line.size() && (line[close + 2] == 'T' || line[close + 2] == 't');
}

/// beat_fd: the child's heartbeat file, the one descriptor it inherits.
/// component: what the child is told it is (AEROCOSIM_COMPONENT: an external command in a
/// component's place learns which).
pid_t spawn(const std::string& exe, const std::vector<std::string>& args, int beat_fd, const std::string& component) {
  const pid_t pid = fork();
  if (pid == 0) {
    ::setenv("AEROCOSIM_COMPONENT", component.c_str(), 1);
    // A process group of its own, so stopping it reaches what it started (an external
    // controller's shell and its JVM, or anything it forked), not only the child itself.
    ::setpgid(0, 0);
    dieWithTheLauncher();
    ::fcntl(beat_fd, F_SETFD, 0);
    std::vector<char*> a;
    a.push_back(const_cast<char*>(exe.c_str()));
    for (const auto& s : args) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    execv(exe.c_str(), a.data());
    std::fprintf(stderr, "aerocosim: cannot start %s: %s\n", exe.c_str(), std::strerror(errno));
    _exit(127);
  }
  if (pid < 0) throw RunError(std::string("fork failed: ") + std::strerror(errno), 1);
  ::setpgid(pid, pid);  // also here: whichever of the two runs first makes the group
  return pid;
}

/// Stops what is left of each child's process group once the child itself has ended (the
/// grandchildren of an external command): SIGTERM, up to a second, then SIGKILL.
void endProcessGroups(const std::vector<Child>& children) {
  auto alive = [&] {
    for (const auto& c : children)
      if (c.pid > 0 && ::kill(-c.pid, 0) == 0) return true;
    return false;
  };
  if (!alive()) return;
  for (const auto& c : children)
    if (c.pid > 0) {
      ::kill(-c.pid, SIGTERM);
      ::kill(-c.pid, SIGCONT);
    }
  const auto deadline = WallClock::now() + std::chrono::seconds(1);
  while (alive() && WallClock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  for (const auto& c : children)
    if (c.pid > 0) ::kill(-c.pid, SIGKILL);
}

void stopAll(std::vector<Child>& children) {
  for (auto& c : children)
    if (c.running) {
      kill(-c.pid, SIGTERM);
      kill(-c.pid, SIGCONT);  // a stopped process takes its SIGTERM only once it runs again
    }
  const auto deadline = WallClock::now() + std::chrono::seconds(3);
  for (auto& c : children) {
    while (c.running) {
      int status = 0;
      const pid_t r = waitpid(c.pid, &status, WNOHANG);
      if (r == c.pid || r < 0) {
        c.running = false;
      } else if (WallClock::now() > deadline) {
        kill(-c.pid, SIGKILL);
        waitpid(c.pid, &status, 0);
        c.running = false;
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
  }
  endProcessGroups(children);
}

/// An external controller (--controller-cmd) learns the run from its environment: what it
/// needs to say hello, stamp its messages and keep to its schedule (docs/messages.md).
void exportRunEnvironment(const Scenario& s, const std::string& scenario_file, const std::string& url, RunMode mode) {
  const std::map<std::string, std::string> env = {
      {"AEROCOSIM_LCM_URL", url},
      {"AEROCOSIM_RUN_ID", std::to_string(s.run_id)},
      {"AEROCOSIM_SCENARIO", scenario_file},
      {"AEROCOSIM_MODE", mode.realtime() ? "realtime" : "lockstep"},
      {"AEROCOSIM_REALTIME", shortestNumber(mode.realtime_speed)},  // the speed (0: lockstep), as --realtime
      {"AEROCOSIM_PLANT_HZ", shortestNumber(s.rates.plant_hz)},
      {"AEROCOSIM_CONTROLLER_HZ", shortestNumber(s.rates.controller_hz)},
      {"AEROCOSIM_DELAY_TICKS", std::to_string(s.controller_delay_ticks)},
      {"AEROCOSIM_N_TICKS", std::to_string(s.numTicks())},
      {"AEROCOSIM_STAGE", s.stageName()},  // a split controller's first stage ("": single)
      {"AEROCOSIM_STAGE_HZ", shortestNumber(s.stageRateHz())},
      {"AEROCOSIM_STAGE_FIRST_TICK", std::to_string(s.stageFirstTick())},  // its hello's offset_ticks
      {"AEROCOSIM_SCENARIO_HASH", std::to_string(scenarioHash(s))},
      {"AEROCOSIM_SCENARIO_LABEL", scenarioLabel(s)},
  };
  for (const auto& [key, value] : env) ::setenv(key.c_str(), value.c_str(), 1);
}

/// What a component process cost, from the kernel (wait4): its CPU time and how often it slept
/// (voluntary context switches: its wake-ups) or was preempted.
nlohmann::json processUsage(const struct rusage& ru) {
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6; };
  return {{"cpu_user_s", seconds(ru.ru_utime)},
          {"cpu_system_s", seconds(ru.ru_stime)},
          {"wakeups", ru.ru_nvcsw},
          {"preemptions", ru.ru_nivcsw},
          {"peak_rss_mb", std::max(ru.ru_maxrss, 0L) / 1024.0}};
}

/// Runs the component processes until they end; returns each one's processUsage by name.
nlohmann::json runMultiProcess(const Scenario& s, const std::string& scenario_file, const std::string& dir,
                               const std::string& url, bool progress, double pace, RunMode mode,
                               const std::map<std::string, std::string>& replaced, int rt_priority,
                               const std::vector<std::string>& components, double named_hz) {
  const double hang_after_s = s.lockstep.hang_after_s;
  const std::string bin = executableDir();
  const std::vector<std::string> common = {"--scenario", scenario_file, "--lcm-url", url};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = common;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  struct Spec {
    std::string name;
    std::vector<std::string> args;
  };
  std::string participants;
  for (const auto& p : s.participants()) participants += (participants.empty() ? "" : ",") + p;
  std::vector<Spec> specs = {
      {"logger", with({"--log", logPathOf(dir)})},
      {"sensor", common},
      {"controller", common},
      {"plant", with({"--participants", participants})},
  };
  if (s.splitController()) specs.insert(specs.begin() + 2, Spec{s.stageName(), common});
  // --components: this host's share of the run (the plant still waits for every participant).
  if (!components.empty())
    specs.erase(std::remove_if(specs.begin(), specs.end(),
                               [&](const Spec& sp) {
                                 return std::find(components.begin(), components.end(), sp.name) == components.end();
                               }),
                specs.end());
  auto external = [&](const Spec& sp) { return replaced.count(sp.name) > 0; };
  for (const auto& sp : specs) {
    const std::string exe = bin + "/aerocosim-" + sp.name;
    if (!external(sp) && ::access(exe.c_str(), X_OK) != 0)
      throw RunError(exe + " not found: build all targets (cmake --build build)", 1);
  }
  std::vector<Child> children;
  children.reserve(specs.size());
  struct CloseHeartbeats {
    std::vector<Child>& children;
    ~CloseHeartbeats() {
      for (auto& c : children) closeHeartbeatFile(c.heartbeat);
    }
  } close_heartbeats{children};
  for (const auto& sp : specs) {
    Child c;
    c.name = sp.name;
    try {
      c.heartbeat = makeHeartbeatFile();
    } catch (const std::runtime_error& e) {
      throw RunError(e.what(), 1);
    }
    children.push_back(c);
    if (external(sp)) {  // the user's process: no heartbeat of ours (never taken for hung)
      children.back().name = sp.name + " (--controller-cmd)";
      children.back().pid = spawn("/bin/sh", {"-c", replaced.at(sp.name)}, c.heartbeat.fd, sp.name);
      children.back().running = true;
      continue;
    }
    std::vector<std::string> args = sp.args;
    if (sp.name == "plant" && progress) args.push_back("--progress");
    if (sp.name == "plant" && pace > 0) args.insert(args.end(), {"--pace", std::to_string(pace)});
    if (sp.name == "plant" && named_hz > 0) args.insert(args.end(), {"--named-hz", shortestNumber(named_hz)});
    if (mode.realtime()) args.insert(args.end(), {"--realtime", shortestNumber(mode.realtime_speed)});
    // The plant's clock above the sensor and controller; the logger (disk) under the default scheduler.
    if (rt_priority > 0 && sp.name != "logger")
      args.insert(args.end(),
                  {"--rt-priority", std::to_string(sp.name == "plant" ? rt_priority : std::max(1, rt_priority - 1))});
    args.insert(args.end(), {"--heartbeat-fd", std::to_string(c.heartbeat.fd)});
    const auto verbosity = verbosityFlags();  // every process says as much as aerocosim was told to
    args.insert(args.end(), verbosity.begin(), verbosity.end());
    children.back().pid = spawn(bin + "/aerocosim-" + sp.name, args, c.heartbeat.fd, sp.name);
    children.back().running = true;
  }
  const auto hang_after = std::chrono::duration<double>(hang_after_s);
  auto plantTick = [&] {
    for (const auto& c : children)
      if (c.name == "plant") return tickOf(c);
    return int64_t{-1};
  };
  std::size_t left = children.size();
  nlohmann::json usage = nlohmann::json::object();
  auto last_check = WallClock::now();
  std::map<pid_t, WallClock::time_point> stopped_since;
  while (left > 0) {
    if (g_stop_requested) {
      stopAll(children);
      throw RunError("run stopped by a signal; every component was stopped", stoppedBySignalCode());
    }
    // A component that is stopped (SIGSTOP, a debugger) or hung (busy, blocked) stalls the
    // lockstep silently: after a second of the one, or lockstep.hang_after_s of the other,
    // stop the run and say which one.
    for (auto& c : children)
      if (c.running) readHeartbeat(c);
    if (WallClock::now() - last_check > std::chrono::milliseconds(100)) {
      last_check = WallClock::now();
      for (const auto& c : children) {
        if (c.running && c.rounds > 0 && last_check - c.last_round > hang_after && !isStopped(c.pid)) {
          // Alive, not stopped, but its loop has not come round for hang_after_s: a busy loop
          // or a call that blocks. The others still beat while they wait for it.
          char what[512];
          std::snprintf(what, sizeof(what),
                        "the %s process (pid %d) has made no progress for %.1f s at tick %lld (the plant at tick "
                        "%lld): it is busy or blocked (lockstep.hang_after_s: %g s); the run was stopped and the "
                        "others shut down",
                        c.name.c_str(), static_cast<int>(c.pid),
                        std::chrono::duration<double>(last_check - c.last_round).count(),
                        static_cast<long long>(tickOf(c)), static_cast<long long>(plantTick()), hang_after_s);
          stopAll(children);
          throw RunError(what, 1);
        }
        if (!c.running || !isStopped(c.pid)) {
          stopped_since.erase(c.pid);
          continue;
        }
        const auto since = stopped_since.try_emplace(c.pid, last_check).first->second;
        if (last_check - since > std::chrono::seconds(1)) {
          const std::string what = "the " + c.name + " process (pid " + std::to_string(c.pid) +
                                   ") is stopped (SIGSTOP?) and holds up the lockstep; the run was stopped and the "
                                   "others shut down";
          stopAll(children);
          throw RunError(what, 1);
        }
      }
    }
    int status = 0;
    struct rusage ru {};
    const pid_t pid = wait4(-1, &status, WNOHANG, &ru);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    for (auto& c : children) {
      if (c.pid != pid || !c.running) continue;
      c.running = false;
      --left;
      usage[c.name] = processUsage(ru);
      if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
        // Its own last word: the plant names a participant that never said hello, for one.
        const std::string said = c.heartbeat.beat ? std::string(c.heartbeat.beat->error) : std::string();
        stopAll(children);
        throw RunError("the " + c.name + " process (pid " + std::to_string(pid) + ") " + describeExit(status) +
                           (said.empty() ? "" : " (" + said + ")") + "; the run was stopped and the others shut down",
                       1);
      }
    }
  }
  if (progress) std::fprintf(stderr, "\n");
  endProcessGroups(children);
  return usage;
}

// ------------------------------------------------------------------ network namespace

/// `--foxglove PORT`: the bridge beside the run (RunError, exit 2, when it cannot serve the port).
void startFoxglove(std::optional<FoxgloveCompanion>& bridge, int port, const std::string& url,
                   const std::string& netns_path = "") {
  try {
    bridge.emplace(port, url, netns_path);
  } catch (const std::runtime_error& e) {
    throw RunError(std::string(e.what()) + " (nothing was run)", 2);
  }
}

/// The command line again, without --netns (and without --foxglove PORT when `keep_foxglove`
/// is false: the outer launcher serves the namespace's bus), plus `extra`.
std::vector<std::string> relaunchArgs(const RunOptions& o, const std::vector<std::string>& extra,
                                      bool keep_foxglove = true) {
  std::vector<std::string> args = {executableDir() + "/aerocosim"};
  for (std::size_t i = 1; i < o.argv.size(); ++i) {
    if (o.argv[i] == "--netns") continue;
    if (!keep_foxglove && o.argv[i] == "--foxglove") {
      ++i;  // and its port
      continue;
    }
    if (!keep_foxglove && o.argv[i].rfind("--foxglove=", 0) == 0) continue;
    args.push_back(o.argv[i]);
  }
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

/// Where no private namespace can be made (an unprivileged container, a chroot): the host's
/// loopback multicast, on a group and port of this launch alone, never leaving the host.
int runOnHostLoopbackInstead(const RunOptions& o, const std::string& why) {
  const uint64_t r = static_cast<uint64_t>(newRunId());
  const std::string url = "udpm://239.255." + std::to_string(1 + r % 254) + "." + std::to_string(1 + (r >> 8) % 254) +
                          ":" + std::to_string(20000 + (r >> 16) % 40000) + "?ttl=0&recv_buf_size=4194304";
  logWarning("aerocosim: no private network namespace (%s); running on this host's loopback multicast at %s",
             why.c_str(), url.c_str());
  return runAndWait(relaunchArgs(o, {"--lcm-url", url}));
}

/// Namespaces "aerocosim-<pid>" of launchers that died without removing theirs (SIGKILL): the
/// pid is gone, or is no aerocosim any more. Removed before a new one is made.
void removeStaleNamespaces() {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/run/netns", ec)) {
    const std::string name = e.path().filename().string();
    const std::string prefix = "aerocosim-";
    if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size() ||
        name.find_first_not_of("0123456789", prefix.size()) != std::string::npos)
      continue;
    const std::string pid = name.substr(prefix.size());
    std::error_code exe_ec;
    const auto exe = std::filesystem::read_symlink("/proc/" + pid + "/exe", exe_ec);
    if (!exe_ec && exe.filename().string().rfind("aerocosim", 0) == 0) continue;  // its launcher still runs
    logInfo("aerocosim: removing the network namespace %s of a launcher that is gone", name.c_str());
    runAndWait({"ip", "netns", "del", name});
  }
}

int runInNetworkNamespace(const RunOptions& o) {
  if (geteuid() != 0) return runOnHostLoopbackInstead(o, "--netns needs root");
  removeStaleNamespaces();
  const std::string ns = "aerocosim-" + std::to_string(getpid());
  if (runAndWait({"ip", "netns", "add", ns}) != 0) return runOnHostLoopbackInstead(o, "ip netns add failed");
  struct Cleanup {
    std::string ns;
    int fd = -1;
    ~Cleanup() {
      if (fd >= 0) ::close(fd);
      runAndWait({"ip", "netns", "del", ns});
    }
  } cleanup{ns};
  // `ip -n` configures the namespace from outside (no `ip netns exec`, which sets up a mount
  // namespace and runs ip a second time for each command).
  for (const std::vector<std::string>& cmd :
       {std::vector<std::string>{"ip", "-n", ns, "link", "set", "lo", "up", "multicast", "on"},
        std::vector<std::string>{"ip", "-n", ns, "route", "add", "224.0.0.0/4", "dev", "lo"}})
    if (runAndWait(cmd) != 0) return runOnHostLoopbackInstead(o, "cannot set up loopback multicast in " + ns);
  // The inner launcher enters the namespace itself (setns) on its way to exec.
  cleanup.fd = ::open(("/run/netns/" + ns).c_str(), O_RDONLY | O_CLOEXEC);
  if (cleanup.fd < 0) return runOnHostLoopbackInstead(o, "cannot open /run/netns/" + ns);
  // The Foxglove bridge hears the namespace's bus but listens here, where a browser reaches it.
  std::optional<FoxgloveCompanion> foxglove;
  if (o.foxglove_port > 0)
    startFoxglove(foxglove, o.foxglove_port, o.lcm_url.empty() ? kDefaultLcmUrl : o.lcm_url, "/run/netns/" + ns);
  return runAndWait(relaunchArgs(o, {}, false), cleanup.fd);
}

}  // namespace

std::string executableDir() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return ".";
  std::string path(buf, static_cast<std::size_t>(n));
  return path.substr(0, path.find_last_of('/'));
}

namespace {

/// This build, host and launch, for summary.json.
nlohmann::json launchProvenance() { return toJson(currentProvenance(launchCommandLine({}))); }

/// summary.json of a run that did not complete: its status, why, and what the log holds up
/// to the failure (analysed as far as it can be).
void writeFailureSummary(const std::string& dir, const std::string& reason, int code, const std::string& mode,
                         const std::string& clock) {
  nlohmann::json j;
  try {
    j = analyzeRun(dir).json;
    j["log_analysed"] = true;
  } catch (const std::exception& e) {
    j["log_analysed"] = false;
    j["log_error"] = e.what();
  }
  j["status"] = code >= 128 ? "stopped" : "failed";
  // The plant's last word in the log says why it ended a run itself (plant.on_bad_command).
  const std::string plant_status = j.value("plant_status", "");
  j["reason"] = plant_status.rfind("failed: ", 0) == 0 && reason.find(plant_status.substr(8)) == std::string::npos
                    ? reason + " (plant: " + plant_status + ")"
                    : reason;
  // A state that runs away is the end of the vehicle, if its watch did not see it lost before
  // (the log does not hold the plant's error): say when that was.
  if (j.value("log_analysed", false)) judgeRunaway(j, reason);
  const std::string lost = verdictText(j);
  if (!lost.empty()) {
    j["reason"] = j["reason"].get<std::string>() + "; " + lost;
    std::cerr << "aerocosim run: " << lost << std::endl;
  }
  j["exit_code"] = code;
  j["mode"] = mode;
  j["clock"] = clock;
  j["provenance"] = launchProvenance();
  try {
    writeFile(dir + "/summary.json", j.dump(2) + "\n");
  } catch (const RunError& e) {  // the run failed already: say this too, and keep its own exit code
    std::cerr << "aerocosim run: " << e.what() << std::endl;
  }
}

/// The components of a run: plant, sensor, a split controller's stage, controller, logger.
std::vector<std::string> componentsOf(const Scenario& s) {
  std::vector<std::string> c = {"plant"};
  const auto p = s.participants();
  c.insert(c.end(), p.begin(), p.end());
  return c;
}

/// --controller-cmd's texts by the component each replaces: "CMD" and "law=CMD" the controller,
/// "<stage>=CMD" a split controller's stage. Only these words before a '=' name a part (a
/// command may hold '=' itself: `env X=1 python3 ...`).
std::map<std::string, std::string> replacedComponents(const std::vector<std::string>& cmds, const Scenario& s) {
  static const std::vector<std::string> kParts = {"law", "controller", "reference", "outer"};
  std::map<std::string, std::string> replaced;
  for (const auto& text : cmds) {
    std::string part = "controller", cmd = text;
    const auto eq = text.find('=');
    if (eq != std::string::npos && std::find(kParts.begin(), kParts.end(), text.substr(0, eq)) != kParts.end()) {
      part = text.substr(0, eq) == "law" ? "controller" : text.substr(0, eq);
      cmd = text.substr(eq + 1);
      if (part != "controller" && part != s.stageName())
        throw RunError(
            "--controller-cmd " + text.substr(0, eq) + "=...: " + s.name +
                (s.splitController() ? " splits its controller into " + s.stageName() + " and law"
                                     : " runs its controller in one process (controller.processes: single)") +
                "; replace " + (s.splitController() ? s.stageName() + "= or law=" : "the controller (no prefix)"),
            2);
    }
    if (cmd.find_first_not_of(" \t") == std::string::npos)
      throw RunError("--controller-cmd " + text + ": the command is empty", 2);
    if (!replaced.emplace(part, cmd).second)
      throw RunError("--controller-cmd: the " + part + " is replaced twice; give one command per part", 2);
  }
  return replaced;
}

bool hasLogger(const RunOptions& o) {
  return o.components.empty() || std::find(o.components.begin(), o.components.end(), "logger") != o.components.end();
}

/// --components and --run-id: known names, each once, multi-process, and a run id shared by the hosts.
void checkComponents(const RunOptions& o, const Scenario& s) {
  const std::vector<std::string> kComponents = componentsOf(s);
  for (std::size_t i = 0; i < o.components.size(); ++i) {
    const std::string& c = o.components[i];
    if (std::find(kComponents.begin(), kComponents.end(), c) == kComponents.end())
      throw RunError("--components: unknown component '" + c + "'" + didYouMean(c, kComponents) +
                         "; the components of " + s.name + " are " + joinWords(kComponents),
                     2);
    if (std::find(o.components.begin(), o.components.begin() + i, c) != o.components.begin() + i)
      throw RunError("--components: " + c + " is named twice", 2);
  }
  if (!o.components.empty() && o.inprocess)
    throw RunError("--components splits a multi-process run over hosts; it does not go with --inprocess", 2);
  if (!o.components.empty() && o.components.size() < kComponents.size() && o.run_id == 0)
    throw RunError("--components " + o.components.front() +
                       ",...: every host of a split run needs the same --run-id N "
                       "(any integer > 0, e.g. $(date +%s%N)), or the components would drop each other's messages as "
                       "another run's",
                   2);
  if (o.run_id != 0 && o.components.empty())
    throw RunError("--run-id is for a run split over hosts (--components); a whole run gets a fresh id", 2);
}

/// The bus of a multi-process run, before anything is written: a udpm URL the processes can
/// parse, and a spin time they can read (cosim/udpm_transport.h).
void checkTransport(const std::string& url) {
  try {
    if (isUdpmUrl(url)) parseUdpmUrl(url);
    udpmSpinMicros();
  } catch (const std::invalid_argument& e) {
    throw RunError(std::string(e.what()) + " (nothing was written)", 2);
  }
}

/// summary.json of a host's share of a split run without the logger: the log (and its
/// analysis) is on the host that runs the logger.
int writePartSummary(const RunOptions& o, const std::string& dir, const std::string& url, double wall_s) {
  std::string names;
  for (const auto& c : o.components) names += (names.empty() ? "" : ",") + c;
  nlohmann::json j;
  j["status"] = "complete";
  j["mode"] = "multiprocess";
  j["components"] = o.components;
  j["run_id"] = o.run_id;
  j["lcm_url"] = url;
  j["launcher_wall_s"] = wall_s;
  j["scenario"] = o.scenario_path;
  j["provenance"] = launchProvenance();
  writeFile(dir + "/summary.json", j.dump(2) + "\n");
  std::cout << "components " << names << " of run " << o.run_id << " finished; the log is where the logger ran; "
            << "scenario and summary.json in " << dir << "\n";
  return 0;
}

}  // namespace

int runCommand(const RunOptions& o) {
  installStopSignalHandlers();
  recordLaunchCommandLine(o.argv);  // RUN_META and summary.json say how the run was launched
  std::string dir;                  // set once the run directory exists
  const std::string mode = o.inprocess ? "inprocess" : "multiprocess";
  const std::string clock = o.realtime ? "realtime" : "lockstep";
  const RunMode run_mode{o.realtime ? o.speed : 0.0};
  try {
    try {
      requireUtf8Arguments(o.argv);
    } catch (const std::invalid_argument& e) {
      throw RunError(std::string(e.what()) + " (nothing was written)", 2);
    }
    Scenario s = loadScenarioWithOverrides(o.scenario_path, o.overrides);
    if (o.realtime && !(std::isfinite(o.speed) && o.speed >= 1e-3 && o.speed <= 1e3))
      throw RunError("--speed " + shortestNumber(o.speed) + ": give 0.001 to 1000 (sim seconds per wall second)", 2);
    if (!o.controller_cmds.empty() && o.inprocess)
      throw RunError("--controller-cmd starts a process of its own: it needs a multi-process run (drop --inprocess)",
                     2);
    const std::map<std::string, std::string> replaced = replacedComponents(o.controller_cmds, s);
    if (o.foxglove_port > 0 && o.inprocess)
      throw RunError("--foxglove serves the run's bus: a multi-process run has one (drop --inprocess)", 2);
    checkComponents(o, s);
    if (!o.inprocess) checkTransport(o.lcm_url.empty() ? kDefaultLcmUrl : o.lcm_url);
    try {
      plantOverlapFromEnvironment();
    } catch (const std::invalid_argument& e) {
      throw RunError(std::string(e.what()) + " (nothing was written)", 2);
    }
    if (o.netns) return runInNetworkNamespace(o);
    // The Foxglove bridge listens before anything is written: a port that is taken is bad input.
    std::optional<FoxgloveCompanion> foxglove;
    if (o.foxglove_port > 0) startFoxglove(foxglove, o.foxglove_port, o.lcm_url.empty() ? kDefaultLcmUrl : o.lcm_url);
    const std::string out = o.out_dir.empty() ? "runs/" + s.name + "-seed" + std::to_string(s.seed) : o.out_dir;
    const RunDirectoryClaim claim(out);  // refuses a directory that holds files, or that another launch writes
    dir = out;
    // Every launch is told apart from every other on the bus (twin launches, a replayed log
    // of the same scenario): the run id is fresh; the scenario hash says which experiment.
    s.run_id = o.run_id != 0 ? o.run_id : newRunId();  // --run-id: the hosts of a split run share one
    const std::string scenario_file = dir + "/scenario.yaml";
    writeFile(scenario_file, dumpScenario(s));
    const Scenario resolved = loadScenarioFile(scenario_file);  // exactly what the processes read
    const bool progress = o.progress && isatty(STDERR_FILENO);
    const std::string url = o.lcm_url.empty() ? kDefaultLcmUrl : o.lcm_url;
    logInfo("aerocosim: %s, %s %s, %.3f s, seed %llu, %s -> %s", resolved.name.c_str(),
            resolved.vehicle->type().c_str(), resolved.vehicle->variant().c_str(), resolved.duration_s,
            static_cast<unsigned long long>(resolved.seed), o.inprocess ? "in-process (direct transport)" : url.c_str(),
            dir.c_str());
    const auto t0 = WallClock::now();
    if (!replaced.empty()) exportRunEnvironment(resolved, scenario_file, url, run_mode);
    if (o.inprocess && o.rt_priority > 0) {
      const std::string why = useRealtimeScheduling(o.rt_priority);
      if (!why.empty()) logWarning("aerocosim: no real-time scheduling (%s); going on without", why.c_str());
    }
    nlohmann::json processes;
    if (o.inprocess)
      runInProcess(resolved, dir, progress, o.pace, run_mode, o.named_hz);
    else
      processes = runMultiProcess(resolved, scenario_file, dir, url, progress, o.pace, run_mode, replaced,
                                  o.rt_priority, o.components, o.named_hz);
    const double wall = std::chrono::duration<double>(WallClock::now() - t0).count();
    if (!hasLogger(o)) return writePartSummary(o, dir, url, wall);
    VerdictLimits limits;
    limits.position_error_m = o.lost_error_m;
    const auto summary_t0 = WallClock::now();
    const RunMetrics m = analyzeRun(dir, std::nullopt, limits);
    nlohmann::json j = toJson(m);
    // The summary's pass over the log, against the run it sums up (wall_s): what the summary
    // costs a user beyond the run.
    j["summary_wall_s"] = std::chrono::duration<double>(WallClock::now() - summary_t0).count();
    j["status"] = "complete";
    j["mode"] = mode;
    j["clock"] = clock;  // lockstep, or realtime (then "realtime" holds the pacing and deadline figures)
    j["lcm_url"] = o.inprocess ? "in-process (direct transport, no LCM)" : url;
    if (!o.components.empty()) j["components"] = o.components;
    j["launcher_wall_s"] = wall;
    if (!processes.is_null()) j["processes"] = processes;  // each one's CPU time, wake-ups, preemptions
    if (replaced.size() == 1 && replaced.count("controller") && o.controller_cmds.size() == 1 &&
        o.controller_cmds[0] == replaced.at("controller"))
      j["controller_cmd"] = o.controller_cmds[0];  // as before: one command in the controller's place
    else if (!replaced.empty())
      j["controller_cmd"] = replaced;  // by the part each replaces
    j["scenario"] = o.scenario_path;
    j["provenance"] = launchProvenance();
    // A metric that could not be measured (a controller that published no reference) fails the
    // run: its numbers are not results.
    const std::string failed = failedMetricsText(j);
    // A lost vehicle (cosim/verdict.h) did not do the experiment: not complete, exit 3, unless
    // the launch said that is what it is for (--expect-lost).
    const std::string lost = o.expect_lost ? std::string() : verdictText(j);
    if (!failed.empty() || !lost.empty()) {
      j["status"] = failed.empty() ? "lost" : "failed";
      j["reason"] = failed.empty() ? lost : failed;
      j["exit_code"] = failed.empty() ? 3 : 1;
    }
    if (o.expect_lost) j["expect_lost"] = true;
    writeFile(dir + "/summary.json", j.dump(2) + "\n");
    if (!quietVerbosity())  // -q: errors and warnings only; the summary is in summary.json
      std::cout << humanSummary(m) << "  log, scenario and summary.json in " << dir << "\n";
    if (j.contains("exit_code")) {
      std::cerr << "aerocosim run: " << j["reason"].get<std::string>() << std::endl;
      return j["exit_code"].get<int>();
    }
    return 0;
  } catch (const ScenarioError& e) {
    std::cerr << "aerocosim run: " << e.what() << std::endl;
    return 2;
  } catch (const RunError& e) {
    std::cerr << "aerocosim run: " << e.what() << std::endl;
    if (!dir.empty() && e.code != 2) writeFailureSummary(dir, e.what(), e.code, mode, clock);
    return e.code;
  } catch (const std::exception& e) {
    std::cerr << "aerocosim run: error: " << e.what() << std::endl;
    if (!dir.empty()) writeFailureSummary(dir, e.what(), 1, mode, clock);
    return 1;
  }
}

}  // namespace aerocosim
