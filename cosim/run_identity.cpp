#include "cosim/run_identity.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <sstream>

#include "cosim/vehicle.h"

namespace aerocosim {
namespace {

uint64_t splitmix64(uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace

uint64_t hash64(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

int64_t scenarioHash(const Scenario& scenario) {
  return static_cast<int64_t>(hash64(dumpScenario(scenario, false)) >> 1);
}

std::string scenarioLabel(const Scenario& scenario) {
  return scenario.name + " (" + scenario.vehiclePackage().type() + ")";
}

std::string firstDifference(const std::string& here, const std::string& there) {
  std::istringstream a(here), b(there);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(a, la)), more_b = static_cast<bool>(std::getline(b, lb));
    if (!more_a && !more_b) return "";
    if (!more_a) la = "(end)";
    if (!more_b) lb = "(end)";
    if (la != lb) return "line " + std::to_string(line) + ": '" + la + "' here, '" + lb + "' there";
  }
}

int64_t runIdOf(const Scenario& scenario) { return scenario.run_id != 0 ? scenario.run_id : scenarioHash(scenario); }

int64_t newRunId() {
  // The kernel's randomness, mixed with time, pid and a counter (so even without
  // /dev/urandom two launches, or two runs of one sweep, never share an id).
  static std::atomic<uint64_t> counter{0};
  uint64_t entropy = 0;
  std::ifstream urandom("/dev/urandom", std::ios::binary);
  urandom.read(reinterpret_cast<char*>(&entropy), sizeof(entropy));
  const uint64_t now = static_cast<uint64_t>(std::chrono::high_resolution_clock::now().time_since_epoch().count());
  uint64_t id = splitmix64(entropy ^ splitmix64(now ^ (static_cast<uint64_t>(getpid()) << 32) ^ ++counter));
  id >>= 1;  // positive as int64
  return id == 0 ? 1 : static_cast<int64_t>(id);
}

uint64_t streamSeed(uint64_t scenario_seed, const std::string& stream) {
  // splitmix64 of the mixed value: well-spread seeds even for seeds 1, 2, 3...
  return splitmix64(scenario_seed ^ hash64(stream));
}

}  // namespace aerocosim
