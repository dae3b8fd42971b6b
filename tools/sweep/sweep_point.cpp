#include "tools/sweep/sweep_point.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/cli/cli_util.h"
#include "tools/run/launcher.h"

namespace aerocosim {

pid_t startPoint(const SweepPlan& plan, std::size_t i) {
  const PlannedPoint& p = plan.points[i];
  const std::string dir = plan.pointDir(i);
  std::vector<std::string> args = {
      executableDir() + "/aerocosim",
      "run",
      dir + "/scenario-in.yaml",
      "--out",
      dir + "/run",
      "--no-progress",
      "--expect-lost",  // a lost vehicle is a result of a sweep (an unstable point), not its failure
      "--named-hz",
      "0"};  // nobody watches a sweep's runs: no named state for lcm-spy
  if (!plan.spec.multiprocess) args.push_back("--inprocess");
  if (!p.lcm_url.empty()) args.insert(args.end(), {"--lcm-url", p.lcm_url});
  if (plan.spec.multiprocess && plan.spec.netns) args.push_back("--netns");
  if (plan.spec.realtime > 0) args.insert(args.end(), {"--realtime", "--speed", shortestNumber(plan.spec.realtime)});
  if (!plan.spec.controller_cmd.empty()) args.insert(args.end(), {"--controller-cmd", plan.spec.controller_cmd});
  return startLogged(args, dir + "/run.txt", "aerocosim sweep");  // a run never outlives its sweep
}

int finishPoint(const SweepPlan& plan, std::size_t i, int wait_status, double wall_s) {
  const std::string dir = plan.pointDir(i);
  const int code = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : 128 + WTERMSIG(wait_status);
  nlohmann::json j = {{"exit_code", code}, {"wall_s", wall_s}};
  if (WIFSIGNALED(wait_status)) j["signal"] = strsignal(WTERMSIG(wait_status));
  char host[256] = "";
  gethostname(host, sizeof(host) - 1);
  j["host"] = host;
  OutputFile out(dir + "/point.json");  // appears whole: collect never reads half a result
  out.stream() << j.dump(2) << "\n";
  out.commit();
  if (!plan.spec.keep_logs) std::remove((dir + "/run/log.lcm").c_str());
  return code;
}

}  // namespace aerocosim
