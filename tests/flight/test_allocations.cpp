// Nothing is allocated per tick: counted with the replaced global operator new of
// tests/support/alloc_counter, over whole flights and over stretches of single ticks.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "alloc_counter.h"
#include "flight/closed_loop.h"
#include "flight/runner.h"
#include "scenarios/loader.h"

namespace {

using rocketsim::flight::ClosedLoop;
using rocketsim::flight::Scenario;
using rocketsim::scenarios::LoadScenarioFile;
using rocketsim::support::AllocationCount;
using rocketsim::support::CountsAllocations;

// Allocations made by `ticks` closed-loop steps after `warmup` steps (events collected into
// a vector reserved beforehand, as the runner does).
long StepAllocations(const Scenario& s, long warmup, long ticks) {
  ClosedLoop loop(s);
  std::vector<rocketsim::dynamics::SimEvent> events;
  events.reserve(16);
  for (long k = 0; k < warmup; ++k) {
    loop.Step(&events);
    events.clear();
  }
  const long before = AllocationCount();
  for (long k = 0; k < ticks && !loop.finished(); ++k) {
    loop.Step(&events);
    // What the runner reads every tick.
    (void)loop.outputs(rocketsim::dynamics::OutputDetail::Flight);
    events.clear();
  }
  return AllocationCount() - before;
}

TEST(Allocations, CounterWorks) { ASSERT_TRUE(CountsAllocations()); }

// The paper scenario's flight software (IMU, FDI on both channels, navigation and its shadow,
// onboard model, guidance and autopilot on estimates) from 1 s to 25 s: before the fault,
// so no event is raised. 2,400 ticks.
TEST(Allocations, ClosedLoopTickAllocatesNothing) {
  ASSERT_TRUE(CountsAllocations());
  const Scenario s = LoadScenarioFile("paper_accel_step");
  EXPECT_EQ(StepAllocations(s, 100, 2400), 0);
}

// The truth alone (no IMU: guidance on the truth's outputs) across the first-stage burnout,
// separation and second-stage ignition (140-160 s), where CVODE restarts.
TEST(Allocations, TruthTickAllocatesNothingAcrossStaging) {
  ASSERT_TRUE(CountsAllocations());
  Scenario s = LoadScenarioFile("ascent_nominal");
  s.imu.reset();
  EXPECT_EQ(StepAllocations(s, 14000, 2000), 0);
}

// A whole run with its files (trajectory at 10 Hz, navigation, both FDI files every tick,
// events, summary): a flight twice as long allocates as much, up to the growth steps of the
// texts of summary.json and the digest (whose lengths depend on figures such as the wall
// time, a few steps either way). The longer flight has 1,200 more ticks and 120 more
// trajectory rows: one allocation per tick would add 1,200, one per trajectory row 120, so a
// bound of 10 catches anything allocated as often as every 120 ticks. The two durations end
// before the fault, so both raise the same events.
long RunAllocations(double duration_s) {
  Scenario s = LoadScenarioFile("paper_accel_step");
  s.duration_s = duration_s;
  rocketsim::flight::RunOptions opt;
  opt.out_dir = (std::filesystem::temp_directory_path() / "rocketsim_test_allocations").string();
  const long before = AllocationCount();
  const auto r = rocketsim::flight::RunScenario(s, opt);
  const long n = AllocationCount() - before;
  EXPECT_TRUE(r.ok) << r.reason;
  std::filesystem::remove_all(opt.out_dir);
  return n;
}

TEST(Allocations, RunAllocationsDoNotGrowWithFlightLength) {
  ASSERT_TRUE(CountsAllocations());
  RunAllocations(12.0);  // first use of function-local statics (the embedded scenarios, ...)
  const long short_run = RunAllocations(12.0);
  const long long_run = RunAllocations(24.0);
  EXPECT_GT(short_run, 0);  // set-up and summary do allocate
  EXPECT_LE(std::labs(long_run - short_run), 10) << short_run << " against " << long_run;
}

}  // namespace
