// In steady state the runtime allocates nothing per message or per tick: a whole in-process
// run (plant, sensor, controller, logger on the direct transport) under a counting operator
// new, the allocations counted between two plant ticks well past start-up. The runtime alone
// is what the protocol floor runs (cosim/protocol_floor.h: the same messages, barriers, log
// and decodes, but no vehicle math, whose allocations are the vehicle's business). Also: the
// log writer writes the bytes lcm::LogFile writes.
#include <stdlib.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>

#include <gtest/gtest.h>

#include "controller/controller_component.h"
#include "cosim/direct_transport.h"
#include "cosim/process_loop.h"
#include "cosim/scenario.h"
#include "logger/log_writer.h"
#include "logger/logger_component.h"
#include "plant/plant_component.h"
#include "sensors/sensor_component.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace aerocosim {
namespace {

/// Allocations between plant ticks `from` and `to` of an in-process run of `s` logging to `log`.
long allocationsBetween(const Scenario& s, const std::string& log, int64_t from, int64_t to) {
  DirectTransport bus;
  PlantComponent plant(bus, s, {"sensor", "controller", "logger"});
  SensorComponent sensor(bus, s);
  ControllerComponent controller(bus, s);
  LoggerComponent logger(bus, s, log);
  long at_from = -1, at_to = -1;
  while (!(plant.finished() && sensor.finished() && controller.finished() && logger.finished())) {
    while (bus.handleTimeout(0) > 0) {
    }
    plant.poll();
    sensor.poll();
    controller.poll();
    logger.poll();
    const int64_t tick = plant.report().ticks_done;
    if (at_from < 0 && tick >= from) at_from = g_allocations.load();
    if (at_to < 0 && tick >= to) at_to = g_allocations.load();
  }
  EXPECT_GE(at_from, 0);
  EXPECT_GE(at_to, 0);
  return at_to - at_from;
}

TEST(SteadyState, TheRuntimeAllocatesNothingPerMessageOrTick) {
  const Scenario s = loadScenarioFile(std::string(AEROCOSIM_SOURCE_DIR) + "/scenarios/rc_tracking.yaml");
  const std::string dir = testing::TempDir() + "steady-state";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // 5 s..9 s of the 10 s run: well past start-up and the first command.
  const long whole_run = allocationsBetween(s, dir + "/real.lcm", 5000, 9000);
  RecordProperty("vehicle_and_runtime_allocations_5s_to_9s", static_cast<int>(whole_run));
  ::setenv("AEROCOSIM_PROTOCOL_FLOOR", (dir + "/real.lcm").c_str(), 1);
  const long runtime = allocationsBetween(s, dir + "/floor.lcm", 5000, 9000);
  ::unsetenv("AEROCOSIM_PROTOCOL_FLOOR");
  EXPECT_EQ(runtime, 0) << "the whole run (vehicle code included) allocated " << whole_run;
  std::filesystem::remove_all(dir);
}

TEST(LogWriter, WritesTheBytesLcmLogFileWrites) {
  const std::string ours = testing::TempDir() + "ours.lcm", lcms = testing::TempDir() + "lcms.lcm";
  std::filesystem::remove(ours);
  std::filesystem::remove(lcms);
  {
    LogWriter dut(ours);
    lcm::LogFile reference(lcms, "w");
    ASSERT_TRUE(reference.good());
    for (int i = 0; i < 300; ++i) {  // past the buffer: 300 x 5 kB
      const std::string channel = i % 2 ? "PLANT_STATE" : "TICK";
      const std::string data(static_cast<std::size_t>(5000 + i), static_cast<char>(i));
      dut.write(1000 * i, channel, data.data(), data.size());
      lcm::LogEvent ev;
      ev.eventnum = i;
      ev.timestamp = 1000 * i;
      ev.channel = channel;
      ev.datalen = static_cast<int32_t>(data.size());
      ev.data = const_cast<char*>(data.data());
      ASSERT_EQ(reference.writeEvent(&ev), 0);
    }
    dut.close();
  }
  std::ifstream a(ours, std::ios::binary), b(lcms, std::ios::binary);
  const std::string bytes_a((std::istreambuf_iterator<char>(a)), {}), bytes_b((std::istreambuf_iterator<char>(b)), {});
  EXPECT_GT(bytes_a.size(), 1500000u);
  EXPECT_TRUE(bytes_a == bytes_b);
  EXPECT_THROW(LogWriter again(ours), std::runtime_error);  // never overwrites
}

TEST(SteadyState, CountingAllocatorCounts) {  // the test above could not pass by counting nothing
  const long before = g_allocations.load();
  auto* p = new std::string(100, 'x');
  delete p;
  EXPECT_GT(g_allocations.load(), before);
}

}  // namespace
}  // namespace aerocosim
