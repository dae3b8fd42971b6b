#pragma once
/// @file
/// The runtime's channel names, in one place (each vehicle names its own sensor and
/// reference channels in its package). Every channel has exactly one publisher, so a
/// channel's sequence numbers tell a lost message from a late one.

#include <string>

namespace aerocosim::channels {

inline const std::string kTick = "TICK";               ///< tick_t, plant
inline const std::string kPlantState = "PLANT_STATE";  ///< plant_state_t, plant, every step
inline const std::string kRunMeta = "RUN_META";        ///< run_meta_t, plant, once before tick 0
inline const std::string kHealth = "HEALTH";           ///< health_t, plant, wall-clock progress and bus counts
inline const std::string kRealtime = "REALTIME";       ///< realtime_t, plant, real-time runs only: pacing and deadlines
inline const std::string kHealthPrefix = "HEALTH_";    ///< health_t, HEALTH_<PARTICIPANT>: its bus counts
inline const std::string kActuatorCmd = "ACTUATOR_CMD";  ///< actuator_cmd_t, controller
/// reference_age_t, controller, split controllers only: the age of the stage's message the law used
inline const std::string kReferenceAge = "REFERENCE_AGE";
inline const std::string kEventPrefix = "EVENT_";         ///< event_t, EVENT_<PARTICIPANT>
inline const std::string kDonePrefix = "DONE_";           ///< done_t, DONE_<PARTICIPANT>
inline const std::string kHelloPrefix = "HELLO_";         ///< hello_t, HELLO_<PARTICIPANT> (start-up only, not logged)
inline const std::string kResendPrefix = "RESEND_";       ///< resend_t, RESEND_<REQUESTER> (repairs, not logged)
inline const std::string kLcmSelfTest = "LCM_SELF_TEST";  ///< udpm's own start-up probe, not ours

/// "sensor" -> "DONE_SENSOR" etc.
std::string forParticipant(const std::string& prefix, const std::string& participant);
bool startsWith(const std::string& s, const std::string& prefix);
/// Control chatter whose count depends on wall-clock timing (hellos, resend requests, LCM's
/// self test): never sequence-checked, never logged.
bool isTimingDependent(const std::string& channel);
/// HEALTH, HEALTH_<PARTICIPANT> (and REALTIME): logged (at deterministic ticks, so every barrier stays the
/// same) but carrying wall-clock facts and repair counts, so payload comparisons leave them out.
bool isWallClock(const std::string& channel);

}  // namespace aerocosim::channels
