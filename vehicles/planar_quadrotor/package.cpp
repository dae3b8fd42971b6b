#include "vehicles/planar_quadrotor/package.h"

#include "aerocosim/planar_quadrotor_state_t.hpp"
#include "aerocosim/reference_t.hpp"
#include "aerocosim/sensor_attitude_t.hpp"
#include "aerocosim/sensor_position_t.hpp"

#include "cosim/bus.h"
#include "cosim/named_state.h"
#include "vehicles/planar_quadrotor/channels.h"

namespace aerocosim::planar_quadrotor {

std::string Package::description() const {
  return "planar quadrotor (a PVTOL without the arm), flatness-based DFL tracking of its position";
}

void Package::declareChannels() const {
  registerChannel<sensor_position_t>(vehicle_channels::kPosition);
  registerChannel<sensor_attitude_t>(vehicle_channels::kAttitude);
  registerChannel<reference_t>(vehicle_channels::kReference);
  registerChannel<planar_quadrotor_state_t>(vehicle_channels::kNamedState);
}

std::unique_ptr<NamedState> Package::makeNamedState(const Scenario& s, Inbox& inbox) const {
  return namedStateHearing<reference_t>(s, inbox, vehicle_channels::kNamedState, "planar_quadrotor_state_t",
                                        vehicle_channels::kReference);
}

}  // namespace aerocosim::planar_quadrotor
