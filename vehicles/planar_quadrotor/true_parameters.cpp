#include "vehicles/planar_quadrotor/true_parameters.h"

#include <random>

#include "cosim/run_identity.h"

namespace aerocosim::planar_quadrotor {

Params trueParameters(const Config& vehicle, uint64_t seed) {
  Params p = vehicle.params;
  const Deviations& d = vehicle.deviations;
  if (!d.enabled) return p;
  std::mt19937_64 rng(streamSeed(seed, "plant.deviations"));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  p.m *= 1.0 + d.mass_pct / 100.0 * unit(rng);
  p.J *= 1.0 + d.inertia_pct / 100.0 * unit(rng);
  return p;
}

}  // namespace aerocosim::planar_quadrotor
