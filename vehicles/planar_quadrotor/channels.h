#pragma once
/// @file
/// The planar quadrotor's own channels (the runtime's are in cosim/channels.h). Its messages
/// are the PVTOL's types, whose fields mean the same for a body without an arm.

#include <string>

namespace aerocosim::planar_quadrotor::vehicle_channels {

/// sensor_position_t: p, v of the body CoM (NED plane x-z), sensor, 30 Hz.
inline const std::string kPosition = "PQ_POSITION";
/// sensor_attitude_t: theta1 = theta, theta1_dot = theta', sensor, 500 Hz.
inline const std::string kAttitude = "PQ_ATTITUDE";
/// reference_t: y = [x_ref, z_ref, theta_ref] (theta_ref from the flatness map), y_d1..y_d4
/// their derivatives; center_of_mass = 1 (the body CoM); controller, every action.
inline const std::string kReference = "PQ_REFERENCE";
inline const std::string kNamedState = "PQ_STATE";  ///< planar_quadrotor_state_t, plant, at --named-hz (lcm-spy)

}  // namespace aerocosim::planar_quadrotor::vehicle_channels
