#include "tools/sweep/sweep_slurm.h"

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "cosim/provenance.h"  // shellQuoted
#include "tools/cli/cli_util.h"
#include "tools/report/report_plots.h"  // findOnPath
#include "tools/run/launcher.h"

namespace aerocosim {

std::string writeSlurmArray(const SweepPlan& plan, const std::vector<std::string>& sbatch_args) {
  const std::string dir = plan.dir + "/slurm";
  // #SBATCH lines take a path in double quotes (spaces are fine); a quote or a line break in it
  // would end the directive.
  if (dir.find_first_of("\"\n\r") != std::string::npos)
    throw std::invalid_argument(plan.dir +
                                ": a sweep directory for --slurm must not hold a double quote or a line break");
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/sweep.sbatch";
  OutputFile out(path);
  std::ostream& s = out.stream();
  s << "#!/bin/bash\n"
    << "# The sweep in " << plan.dir << " as a Slurm job array: task i runs point i.\n"
    << "# Submit: sbatch " << shellQuoted(path) << "\n"
    << "# When every task has ended: aerocosim sweep collect " << shellQuoted(plan.dir) << "\n"
    << "#SBATCH --job-name=aerocosim-sweep\n"
    << "#SBATCH --array=0-" << plan.points.size() - 1 << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=\"" << dir << "/task-%a.out\"\n";
  for (const auto& a : sbatch_args) s << "#SBATCH " << a << "\n";
  s << "exec " << shellQuoted(executableDir() + "/aerocosim") << " sweep run-point " << shellQuoted(plan.dir)
    << " \"$SLURM_ARRAY_TASK_ID\"\n";
  out.commit();
  std::filesystem::permissions(path, std::filesystem::perms::owner_exec, std::filesystem::perm_options::add);
  return path;
}

std::string submitSlurmArray(const std::string& script, bool wait) {
  if (findOnPath("sbatch").empty())
    throw std::runtime_error(
        "sbatch not found: install Slurm's client (apt-get install slurm-client, or slurm-wlm "
        "for a one-node cluster), or use --no-submit and submit " +
        script + " where Slurm is");
  const std::string cmd = "sbatch --parsable " + std::string(wait ? "--wait " : "") + shellQuoted(script) + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run sbatch");
  std::string output;
  char buf[512];
  while (std::fgets(buf, sizeof(buf), p)) output += buf;
  const int status = pclose(p);
  while (!output.empty() && (output.back() == '\n' || output.back() == ' ')) output.pop_back();
  // --parsable: the job id first ("123" or "123;cluster"); --wait exits non-zero when a task failed.
  const std::string first = output.substr(0, output.find_first_of(";\n"));
  const bool has_id = !first.empty() && first.find_first_not_of("0123456789") == std::string::npos;
  if (!has_id)
    throw std::runtime_error("sbatch " + script + " refused the job array: " + output +
                             "\n(the script stays: submit it "
                             "with sbatch where Slurm is set up, then `aerocosim sweep collect` the sweep directory)");
  if (!wait && !(WIFEXITED(status) && WEXITSTATUS(status) == 0))
    throw std::runtime_error("sbatch " + script + " failed: " + output);
  return first;
}

}  // namespace aerocosim
