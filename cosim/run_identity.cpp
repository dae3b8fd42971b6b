#include "cosim/run_identity.h"

namespace aerocosim {

uint64_t hash64(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

int64_t runIdOf(const std::string& resolved_scenario_yaml) {
  return static_cast<int64_t>(hash64(resolved_scenario_yaml) >> 1);
}

int64_t runIdOf(const Scenario& scenario) { return runIdOf(dumpScenario(scenario)); }

uint64_t streamSeed(uint64_t scenario_seed, const std::string& stream) {
  // splitmix64 of the mixed value: well-spread seeds even for seeds 1, 2, 3...
  uint64_t z = scenario_seed ^ hash64(stream);
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace aerocosim
