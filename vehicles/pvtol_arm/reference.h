#pragma once
/// @file
/// The PVTOL controller's reference of the flat outputs: the scenario's composite trajectory,
/// or, for a throw, the plan's spline (vehicle.throw.plan). Both are exact on jets.

#include <array>
#include <memory>
#include <optional>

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

}  // namespace aerocosim::pvtol_arm
