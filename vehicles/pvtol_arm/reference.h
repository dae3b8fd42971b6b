#pragma once
/// @file
/// The PVTOL controller's reference of the flat outputs: the scenario's composite trajectory,
/// or, for a throw, the plan's spline (vehicle.throw.plan). Both are exact on jets.

#include <array>
#include <memory>
#include <optional>

#include "aerocosim/reference_t.hpp"

#include "controller/pvtol_arm/composite_trajectory.h"
#include "controller/pvtol_arm/flat_output_plan.h"
#include "vehicles/pvtol_arm/config.h"

namespace aerocosim::pvtol_arm {

class Reference {
 public:
  explicit Reference(const Config& c) {
    if (c.throwing.enabled)
      plan_ = c.throwing.loaded;
    else
      composite_.emplace(c.trajectory);
  }
  FlatOutputReference at(double t) const { return plan_ ? plan_->spline.at(t) : composite_->at(t); }
  std::array<TrajectoryJet, 3> jets(double t) const { return plan_ ? plan_->spline.jets(t) : composite_->jets(t); }

 private:
  std::optional<CompositeTrajectory> composite_;
  std::shared_ptr<const FlatOutputPlan> plan_;
};

/// The REFERENCE message of the reference r at one time: y and its first four derivatives, of
/// the joint P_M or (com) of the system's CoM.
inline reference_t referenceMessage(const FlatOutputReference& r, bool com) {
  reference_t m;
  m.center_of_mass = com ? 1 : 0;
  for (int i = 0; i < 3; ++i) {
    m.y[i] = r.d[0][i];
    m.y_d1[i] = r.d[1][i];
    m.y_d2[i] = r.d[2][i];
    m.y_d3[i] = r.d[3][i];
    m.y_d4[i] = r.d[4][i];
  }
  return m;
}

}  // namespace aerocosim::pvtol_arm
