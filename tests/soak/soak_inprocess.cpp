/// @file
/// soak_inprocess: many in-process runs (`aerocosim run --inprocess`, the launcher's own code:
/// components on the direct transport, log, analysis, summary) one after the other in ONE process, with the
/// resident memory printed after the first run, at the middle and at the end. Whatever a run
/// leaks (buses, components, integrators, logs, analysis) piles up here. Fails (exit 1) if the
/// memory grows by more than the bound between the first run and the last, or if a run fails.
/// Not part of ctest: scripts/soak.sh builds and runs it.
///   soak_inprocess SCENARIO RUNS OUT_DIR [MAX_GROWTH_KB]
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tools/run/launcher.h"
#include "vehicles/builtin_vehicles.h"

namespace {

long residentKb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: soak_inprocess SCENARIO RUNS OUT_DIR [MAX_GROWTH_KB]\n");
    return 2;
  }
  aerocosim::registerBuiltinVehicles();
  const std::string scenario = argv[1];
  const int runs = std::atoi(argv[2]);
  const std::string out = argv[3];
  const long max_growth_kb = argc > 4 ? std::atol(argv[4]) : 8192;
  if (runs < 2) {
    std::fprintf(stderr, "soak_inprocess: RUNS must be at least 2\n");
    return 2;
  }
  long first = 0, middle = 0, last = 0;
  for (int i = 1; i <= runs; ++i) {
    aerocosim::RunOptions o;
    o.scenario_path = scenario;
    o.out_dir = out + "/run";
    o.inprocess = true;
    o.progress = false;
    o.seed = static_cast<uint64_t>(i);  // a new draw of the true parameters and noise each run
    const int code = aerocosim::runCommand(o);
    std::filesystem::remove_all(o.out_dir);
    if (code != 0) {
      std::fprintf(stderr, "soak_inprocess: run %d failed with exit %d\n", i, code);
      return 1;
    }
    const long rss = residentKb();
    if (i == 1) first = rss;
    if (i == runs / 2) middle = rss;
    if (i == runs) last = rss;
    if (i == 1 || i == runs / 2 || i == runs)
      std::fprintf(stderr, "soak_inprocess: after run %d: RSS %ld kB\n", i, rss);
  }
  const long growth = last - first;
  std::fprintf(
      stderr,
      "soak_inprocess: %d in-process runs; RSS after the first %ld kB, at the middle %ld kB, at the end %ld kB "
      "(growth %ld kB, bound %ld kB): %s\n",
      runs, first, middle, last, growth, max_growth_kb, growth <= max_growth_kb ? "flat" : "GROWS");
  return growth <= max_growth_kb ? 0 : 1;
}
