#include "tools/sweep/sweep.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <stdexcept>
#include <thread>

#include "cosim/process_loop.h"
#include "cosim/scenario.h"
#include "tools/sweep/sweep_collect.h"
#include "tools/sweep/sweep_plan.h"
#include "tools/sweep/sweep_point.h"
#include "tools/sweep/sweep_progress.h"
#include "tools/sweep/sweep_slurm.h"

namespace aerocosim {
namespace {

using Clock = std::chrono::steady_clock;

std::vector<std::string> splitTopLevel(const std::string& s) {
  // Commas split values, except inside [...] (flow sequences such as [0.04, 0.02]).
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  for (char c : s) {
    if (c == '[') ++depth;
    if (c == ']') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

/// Runs the points here, `jobs` at a time, with a progress bar; every point started gets its
/// result. On SIGINT / SIGTERM no more start, the running ones are passed the signal (they stop
/// and say so) and waited for; returns false then.
bool runHere(const SweepPlan& plan, int jobs, bool progress) {
  installStopSignalHandlers();
  SweepProgress bar(plan.points.size(), progress);
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;
  std::size_t next = 0;
  bool forwarded = false;
  const auto t0 = Clock::now();
  while ((next < plan.points.size() && !g_stop_requested) || !running.empty()) {
    if (g_stop_requested && !forwarded) {
      for (const auto& r : running) kill(r.first, g_stop_signal ? g_stop_signal.load() : SIGTERM);
      forwarded = true;
    }
    while (!g_stop_requested && running.size() < static_cast<std::size_t>(std::max(1, jobs)) &&
           next < plan.points.size()) {
      running[startPoint(plan, next)] = {next, Clock::now()};
      ++next;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid == 0) {  // none ended yet: the bar's clock goes on
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      bar.redraw();
      continue;
    }
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("waiting for the runs failed");
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const double wall = std::chrono::duration<double>(Clock::now() - it->second.second).count();
    const int code = finishPoint(plan, it->second.first, status, wall);
    running.erase(it);
    bar.runEnded(code != 0);
  }
  bar.finish();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  if (g_stop_requested) {
    std::fprintf(stderr,
                 "aerocosim sweep: stopped by a signal after %.2f s: %zu of %zu runs started, the running ones "
                 "stopped; the tables follow\n",
                 wall, next, plan.points.size());
    return false;
  }
  std::printf("%zu runs in %.2f s wall, %d at a time (%s)\n", plan.points.size(), wall, std::max(1, jobs),
              plan.spec.multiprocess ? "multi-process, an LCM URL each" : "in-process");
  return true;
}

}  // namespace

SweepAxis parseSweepAxis(const std::string& text) {
  const Override o = parseOverride(text, "--vary");
  SweepAxis a;
  a.key = o.key;
  a.values = splitTopLevel(o.value);
  for (const auto& v : a.values)
    if (v.empty()) throw std::invalid_argument("--vary " + a.key + ": empty value in '" + text + "'");
  return a;
}

std::vector<uint64_t> consecutiveSeeds(uint64_t base, int n) {
  std::vector<uint64_t> seeds;
  for (int i = 0; i < n; ++i) seeds.push_back(base + static_cast<uint64_t>(i));
  return seeds;
}

int sweepCommand(const SweepOptions& o) {
  SweepPlan plan;
  try {
    for (const auto& a : o.spec.axes)
      if (a.key == "seed" && !o.spec.seeds.empty())
        throw std::invalid_argument("seed is both an axis and the Monte-Carlo's seeds; give one of them");
    plan = planSweep(o.spec, o.out_dir);
  } catch (const std::exception& e) {  // ScenarioError, bad options: nothing was written
    std::cerr << "aerocosim sweep: " << e.what() << std::endl;
    return 2;
  }
  try {
    if (o.slurm) {
      const std::string script = writeSlurmArray(plan, o.sbatch_args);
      if (o.no_submit) {
        std::printf("wrote %s (%zu tasks); submit it with `sbatch %s`, then `aerocosim sweep collect %s`\n",
                    script.c_str(), plan.points.size(), script.c_str(), plan.dir.c_str());
        return 0;
      }
      const auto t0 = Clock::now();
      const std::string job = submitSlurmArray(script, o.wait);
      if (!o.wait) {
        std::printf("submitted Slurm job array %s (%zu tasks, %s); when it has ended: aerocosim sweep collect %s\n",
                    job.c_str(), plan.points.size(), script.c_str(), plan.dir.c_str());
        return 0;
      }
      std::printf("Slurm job array %s: %zu tasks in %.2f s wall\n", job.c_str(), plan.points.size(),
                  std::chrono::duration<double>(Clock::now() - t0).count());
    } else if (!runHere(plan, o.jobs, o.progress)) {
      collectSweep(plan);
      return 128 + (g_stop_signal ? g_stop_signal.load() : SIGTERM);  // 130 / 143, as shells report it
    }
  } catch (const std::exception& e) {
    std::cerr << "aerocosim sweep: " << e.what() << std::endl;
    return 1;
  }
  return collectSweep(plan);
}

int sweepRunPointCommand(const std::string& dir, long index) {
  SweepPlan plan;
  try {
    plan = loadSweepPlan(dir);
    if (index < 0 || index >= static_cast<long>(plan.points.size()))
      throw std::invalid_argument("point " + std::to_string(index) + " is not in " + dir + " (it has points 0 to " +
                                  std::to_string(plan.points.size() - 1) + ")");
  } catch (const std::exception& e) {
    std::cerr << "aerocosim sweep run-point: " << e.what() << std::endl;
    return 2;
  }
  try {
    installStopSignalHandlers();  // a cancelled task: the run is passed the signal, stops, and says so
    const auto t0 = Clock::now();
    const pid_t pid = startPoint(plan, static_cast<std::size_t>(index));
    int status = 0;
    bool forwarded = false;
    while (waitpid(pid, &status, 0) < 0) {
      if (errno != EINTR) throw std::runtime_error("waiting for the run failed");
      if (g_stop_requested && !forwarded) kill(pid, g_stop_signal ? g_stop_signal.load() : SIGTERM), forwarded = true;
    }
    const int code = finishPoint(plan, static_cast<std::size_t>(index), status,
                                 std::chrono::duration<double>(Clock::now() - t0).count());
    std::printf("%s: exit code %d (its output: %s/run.txt)\n", plan.pointDir(index).c_str(), code,
                plan.pointDir(index).c_str());
    return code;
  } catch (const std::exception& e) {
    std::cerr << "aerocosim sweep run-point: " << e.what() << std::endl;
    return 1;
  }
}

int sweepCollectCommand(const std::string& dir) {
  try {
    return collectSweep(loadSweepPlan(dir));
  } catch (const std::exception& e) {
    std::cerr << "aerocosim sweep collect: " << e.what() << std::endl;
    return 2;
  }
}

}  // namespace aerocosim
