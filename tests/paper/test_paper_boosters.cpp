// The paper's accelerometer case on a vehicle with strap-on boosters (ascent_boosters,
// boosters_accel_step): the 0.5 mg step placed at the booster separation, where the specific
// force drops by about a third within one tick. Figures are printed ("[paper] ...") and
// summarised in docs/vehicle_data.md; every criterion is stated next to its assertion.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "paper_support.h"

namespace rocketsim::paper {
namespace {

constexpr double kSeparation = 89.25985;  // booster burnout 88.25985 s (15 t at 170 kg/s) + 1 s
constexpr double kOnset = 89.26;          // boosters_accel_step
constexpr double kThreshold3 = 30.6636;   // chi^2(3), pfa 1e-6 (6 sensors)

double MaxIn(const std::vector<double>& t, const std::vector<double>& v, double t0, double t1) {
  const auto w = Window(t, v, t0, t1);
  return w.empty() ? 0.0 : *std::max_element(w.begin(), w.end());
}

TEST(PaperBoosters, SeparationAloneRaisesNoCompensatedAlarm) {
  for (int seed : {1, 2, 3}) {
    const Flight f = RunFlight("ascent_boosters", {"seed=" + std::to_string(seed)},
                               "boosters_nofault_" + std::to_string(seed));
    const auto t = f.accel.Col("t_s");
    const double peak = MaxIn(t, f.accel.Col("fd_star"), kSeparation - 0.5, kSeparation + 3.0);
    const long alarms = f.summary["false_alarms"]["accel"]["compensated"].get<long>();
    std::printf(
        "[paper] boosters seed %d: FD* peak at separation %.1f (threshold %.2f), "
        "compensated accel alarms %ld\n",
        seed, peak, kThreshold3, alarms);
    // Criterion: the separation is a manoeuvre, not a fault: the compensated statistic stays
    // under the pfa = 1e-6 threshold through it and no compensated alarm is raised in the flight
    // (37,500 samples at pfa 1e-6: P(any alarm) ~ 4 %, so 0 alarms is the expected outcome,
    // and a separation the filter could not follow would alarm for many ticks).
    EXPECT_LT(peak, kThreshold3) << "seed " << seed;
    EXPECT_EQ(alarms, 0) << "seed " << seed;
  }
}

TEST(PaperBoosters, StepAtSeparationIsDetectedAndIsolatedAtOnce) {
  for (int seed : {1, 2, 3}) {
    const Flight f = RunFlight("boosters_accel_step", {"seed=" + std::to_string(seed)},
                               "boosters_step_" + std::to_string(seed));
    const auto& fault = f.summary["faults"][0];
    const double detected = fault["compensated"]["detected_s"].get<double>();
    const int isolated = fault["isolation"]["sensor"].get<int>();
    const auto t = f.accel.Col("t_s");
    const double peak = MaxIn(t, f.accel.Col("fd_star"), kOnset, kOnset + 1.0);
    std::printf(
        "[paper] boosters step seed %d: detected %.2f s (onset %.2f), isolated %d, "
        "FD* peak %.0f\n",
        seed, detected, kOnset, isolated, peak);
    // Criterion: as in paper_accel_step, the 0.5 mg step (5,000x the per-sample noise
    // variance on the parity vector) is seen on the onset tick and isolated as sensor 1,
    // although the specific force changes at the same tick.
    EXPECT_NEAR(detected, kOnset, 0.011) << "seed " << seed;
    EXPECT_EQ(isolated, 1) << "seed " << seed;
    EXPECT_GT(peak, 100.0 * kThreshold3) << "seed " << seed;
  }
}

}  // namespace
}  // namespace rocketsim::paper
