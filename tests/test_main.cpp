// The tests' main: the vehicles of this build are registered, as in every executable.
#include <gtest/gtest.h>

#include "vehicles/builtin_vehicles.h"

int main(int argc, char** argv) {
  aerocosim::registerBuiltinVehicles();
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
