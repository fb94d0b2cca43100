// A fault injected between ticks (ClosedLoop::InjectFault, the Python Flight.inject_fault)
// acts and is scored exactly like the same fault written into the scenario; one that would
// start in the past or on a sensor the IMU does not have is refused.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "flight/closed_loop.h"
#include "flight/fdi_monitor.h"
#include "scenarios/loader.h"

namespace {

using rocketsim::flight::ClosedLoop;
using rocketsim::scenarios::LoadFault;
using rocketsim::scenarios::LoadScenarioFile;

nlohmann::json FlyAndScore(ClosedLoop& loop, double inject_at_s,
                           const rocketsim::sensors::FaultSpec* inject) {
  std::vector<rocketsim::dynamics::SimEvent> events;
  std::vector<std::string> fault_events;
  while (!loop.finished()) {
    if (inject && loop.next_tick_time() > inject_at_s - 1e-9) {
      loop.InjectFault(*inject);
      inject = nullptr;
    }
    loop.Step(&events);
  }
  for (const auto& e : events) {
    if (e.type.rfind("fault_", 0) == 0)
      fault_events.push_back(std::to_string(e.t_s) + " " + e.type + " " + e.detail);
  }
  return {{"faults", loop.fdi_accel()->scorer().FaultResults()},
          {"events", fault_events},
          {"end_alt_m", loop.outputs().geodetic.alt_m}};
}

TEST(InjectFault, EqualsTheSameFaultInTheScenario) {
  const std::string fault =
      "{channel: accel, sensor: 2, type: step, onset_s: 30, end_s: 36, bias_mg: 0.5}";
  const auto with =
      LoadScenarioFile("paper_accel_step", {"duration_s=40", "imu.faults=[" + fault + "]"});
  const auto without = LoadScenarioFile("paper_accel_step", {"duration_s=40", "imu.faults=[]"});
  ClosedLoop a(with);
  const auto ref = FlyAndScore(a, 0.0, nullptr);
  ClosedLoop b(without);
  const auto spec = LoadFault(fault, *without.imu, "test");
  const auto got = FlyAndScore(b, 25.0, &spec);
  ASSERT_EQ(ref["faults"].size(), 1u);
  EXPECT_EQ(got, ref);
  EXPECT_EQ(ref["faults"][0]["isolation"]["sensor"], 2);
}

TEST(InjectFault, RefusesAFaultInThePastOrOnAMissingSensor) {
  const auto s = LoadScenarioFile("paper_no_fault", {"duration_s=5"});
  ClosedLoop loop(s);
  std::vector<rocketsim::dynamics::SimEvent> events;
  for (int i = 0; i < 100; ++i) loop.Step(&events);  // t = 1 s
  auto f = LoadFault("{channel: gyro, sensor: 1, type: zero, onset_s: 0.5}", *s.imu, "test");
  EXPECT_THROW(loop.InjectFault(f), std::invalid_argument);
  f.sensor_index = 6;  // a seventh gyro
  f.onset_s = 2.0;
  EXPECT_THROW(loop.InjectFault(f), std::invalid_argument);
  f.sensor_index = 0;
  EXPECT_NO_THROW(loop.InjectFault(f));
  EXPECT_EQ(loop.imu()->config().faults.size(), 1u);
}

}  // namespace
