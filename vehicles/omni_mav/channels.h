#pragma once
/// @file
/// The omni MAV's own channels (the runtime's are in cosim/channels.h).

#include <string>

namespace aerocosim::omni_mav::vehicle_channels {

inline const std::string kPosition = "OMNI_POSITION";  ///< omni_position_t, sensor, 30 Hz
inline const std::string kAttitude = "OMNI_ATTITUDE";  ///< omni_attitude_t, sensor, 500 Hz
inline const std::string kJoints = "OMNI_JOINTS";      ///< omni_joints_t, sensor, 500 Hz
inline const std::string kSetpoint = "OMNI_SETPOINT";  ///< pose_setpoint_t, controller, every action
/// omni_twist_command_t, outer (controller.processes: split), every outer-loop action
inline const std::string kTwistCommand = "OMNI_TWIST_COMMAND";
inline const std::string kNamedState = "OMNI_STATE";  ///< omni_mav_state_t, plant, at --named-hz (lcm-spy)

}  // namespace aerocosim::omni_mav::vehicle_channels
