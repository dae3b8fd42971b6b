#pragma once
/// @file
/// The PVTOL's own channels (the runtime's are in cosim/channels.h).

#include <string>

namespace aerocosim::pvtol_arm::vehicle_channels {

inline const std::string kSensorPosition = "SENSOR_POSITION";  ///< sensor_position_t, sensor, 30 Hz
inline const std::string kSensorAttitude = "SENSOR_ATTITUDE";  ///< sensor_attitude_t, sensor, 500 Hz
inline const std::string kSensorJoint = "SENSOR_JOINT";        ///< sensor_joint_t, sensor, 500 Hz
inline const std::string kReference = "REFERENCE";             ///< reference_t, controller
inline const std::string kNamedState = "PVTOL_STATE";          ///< pvtol_arm_state_t, plant, at --named-hz (lcm-spy)

}  // namespace aerocosim::pvtol_arm::vehicle_channels
