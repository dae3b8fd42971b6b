#include "vehicles/pvtol_arm/true_parameters.h"

#include <random>

#include "cosim/run_identity.h"

namespace aerocosim::pvtol_arm {

Params trueParameters(const Config& vehicle, uint64_t seed) {
  Params p = vehicle.params;
  const Deviations& d = vehicle.deviations;
  if (!d.enabled) return p;
  std::mt19937_64 rng(streamSeed(seed, "plant.deviations"));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto scale = [&](double& x, double pct) { x *= 1.0 + pct / 100.0 * unit(rng); };
  scale(p.m1, d.mass_pct);
  scale(p.mm, d.mass_pct);
  scale(p.m2, d.mass_pct);
  scale(p.J1, d.inertia_pct);
  scale(p.J2, d.inertia_pct);
  scale(p.Jm, d.inertia_pct);
  for (int i = 0; i < 2; ++i) p.d2[i] += d.d2_m[i] * unit(rng);
  for (int i = 0; i < 2; ++i) p.dG[i] += d.dG_m[i] * unit(rng);
  scale(p.ke, d.stiffness_pct);
  return p;
}

}  // namespace aerocosim::pvtol_arm
