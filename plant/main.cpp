/// @file
/// aerocosim-plant: the plant process (SUNDIALS-integrated truth, lockstep time master; in real
/// time, paced to the wall clock).
#include <cstdio>
#include <stdexcept>

#include "cosim/process_loop.h"
#include "cosim/process_main.h"
#include "cosim/provenance.h"
#include "plant/plant_component.h"
#include "vehicles/builtin_vehicles.h"

int main(int argc, char** argv) {
  aerocosim::registerBuiltinVehicles();
  using namespace aerocosim;
  const std::string command_line = launchCommandLine(std::vector<std::string>(argv, argv + argc));
  return processMain(argc, argv, "aerocosim-plant", [&](Transport& bus, const Scenario& s, const ProcessOptions& o) {
    PlantComponent plant(bus, s, o.participants);
    plant.setPace(o.pace);
    plant.setRealtime(o.realtime);
    plant.setNamedRate(o.named_hz);
    plant.setCommandLine(command_line);
    auto last_print = WallClock::now();
    auto poll = [&] {
      plant.poll();
      if (o.progress && WallClock::now() - last_print > std::chrono::milliseconds(250)) {
        const PlantReport r = plant.report();
        std::fprintf(stderr, "\r  t = %7.3f / %.3f s   %6.1fx real time ", r.ticks_done * s.stepSeconds(), s.duration_s,
                     r.real_time_factor);
        last_print = WallClock::now();
      }
    };
    const Driven driven{"plant", poll, [&] { return plant.finished(); }};
    const bool completed = o.realtime > 0 ? runPacedProcessLoop(bus, driven, [&] { return plant.nextDue(); })
                                          : runProcessLoop(bus, driven);
    if (completed && !plant.failure().empty()) throw std::runtime_error("the run failed: " + plant.failure());
  });
}
