#pragma once
/// @file
/// The omnidirectional MAV as a first-order plant model for the plant host. The attitude is a
/// unit quaternion integrated with the world angular velocity (qdot = 1/2 (0, w) ⊗ q) and
/// renormalized after every step, so there is no Euler-angle singularity anywhere.
/// State x (40):
///   [0..2] p [m], [3..6] quat (w x y z), [7..9] v [m/s], [10..12] omega (world) [rad/s],
///   [13..18] q_t [rad], [19..24] q_t_dot [rad/s], [25..26] q5 [rad],
///   [27..32] work of each input [J], [33] internal work (friction, PJD2 springs) [J],
///   [34..39] actuator noise beta (27) (held over a step, advanced between steps).
/// Accelerations by the articulated-body algorithm of the true parameters (Sec. V: +5 %).

#include <random>

#include "cosim/vehicle.h"
#include "models/omni_mav/kinematics.h"
#include "models/omni_mav/model.h"
#include "vehicles/omni_mav/config.h"

namespace aerocosim::omni_mav {

class Plant : public PlantModel {
 public:
  static constexpr int kStateSize = 40;
  explicit Plant(const Scenario& s);

  int stateSize() const override { return kStateSize; }
  int inputSize() const override { return 6; }
  void initialState(double* x, double* u) const override;
  void derivatives(double t, const double* x, const double* u, double* xdot) const override;
  void applyLimits(const double* u_cmd, double* u_applied, int8_t* saturated) const override;
  bool afterStep(double t, double* x) override;
  void fillState(const double* x, const double* u_applied, plant_state_t& m) const override;
  std::vector<std::string> inputNames() const override;
  std::vector<std::string> configurationNames() const override;
  std::vector<std::string> velocityNames() const override;
  std::vector<std::string> extraNames() const override;

  const Params& trueParams() const { return truth_; }
  /// The model's state of x (rotation from the quaternion).
  static omni_mav::State stateOf(const double* x);
  /// x' of the mechanical part of x (the first kMechanicalSize entries) under the inputs u
  /// (noise included) with the parameters P: what the plant integrates, and what the
  /// controller's predictor integrates with the nominal parameters.
  static constexpr int kMechanicalSize = 27;
  static void mechanicalDerivative(const Params& P, const double* x, const double* u, double* xdot);
  /// Power of each input (the thrust and drag of each propeller on its link; the servos work
  /// against propeller 5's drag torque, B5 being massless in rotation) and of the internal
  /// forces (friction, PJD2's springs).
  void powers(const omni_mav::State& s, const double* u, double* input_power, double& internal_power) const;
  /// The same from the terms computed for (s, u) about the origin s.p (the derivative computes
  /// them once for the accelerations and the powers).
  static void powers(const omni_mav::State& s, const Terms<double>& t, const double* u, double* input_power,
                     double& internal_power);

 private:
  const Config& config_;
  Params truth_;
  double step_s_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
};

}  // namespace aerocosim::omni_mav
