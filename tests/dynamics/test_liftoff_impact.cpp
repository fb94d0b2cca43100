// Regression test for a bug found during verification (FAILS on the current code; see the
// report): a vehicle that starts on a pad at the ground altitude (initial alt_m ==
// ground_alt_m, as ascent_nominal does: both 0) can be "impacted" at lift-off. The impact root
// g = altitude - ground_alt_m starts at exactly 0, and the round trip geodetic -> ECEF ->
// geodetic (GeographicLib) carries ~1e-9 m of rounding noise at 6.4e6 m, so in the first
// microsecond, while the vehicle has risen by only 0.5 a t^2 ~ 1e-12 m, g can dip below zero
// and CVODE reports a falling root: the flight ends with "impact" at t ~ 1e-9 .. 3e-6 s although
// the vehicle is moving up. Whether it happens depends on the pad coordinates and on the
// integrator's first step (e.g. ascent_nominal with integrator.abs_tol_attitude=1e-12 ends at
// t = 2.46e-7 s with alt -1.4e-9 m, v_down -9.5e-7 m/s). With the default tolerances 12 to 17 of
// the 495 pads of the grid below (depending on the last bits of the coordinates) impact at
// lift-off (e.g. lat 2.9, lon -53.5, near Kourou;
// the "initial.lat_deg=2.9" / "initial.lon_deg=-53.5" overrides of ascent_nominal reproduce it).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "scenarios/loader.h"

namespace rocketsim::scenarios {
using namespace rocketsim::input;
using namespace rocketsim::flight;
namespace {

TEST(DynamicsEvents, NoSpuriousImpactAtLiftOffFromAPadAtGroundAltitude) {
  int impacts = 0, pads = 0;
  Scenario s = LoadScenarioFile("ascent_nominal");
  ASSERT_EQ(s.truth.initial.alt_m, s.truth.ground_alt_m);
  for (double lat = -60.0; lat <= 60.0; lat += 3.7) {
    for (double lon = -170.0; lon <= 170.0; lon += 23.3) {
      s.truth.initial.lat_rad = lat * dynamics::kDegToRad;
      s.truth.initial.lon_rad = lon * dynamics::kDegToRad;
      dynamics::TruthSimulation sim(s.truth);
      std::vector<dynamics::SimEvent> events;
      // 0.2 s of lift-off with the engine at full thrust (thrust-to-weight 1.4: the vehicle
      // rises 0.08 m); the autopilot is irrelevant here, the command is zero.
      for (int k = 1; k <= 20 && !sim.terminated(); ++k) sim.Advance(0.01 * k, {}, &events);
      ++pads;
      if (sim.terminated()) {
        ++impacts;
        ADD_FAILURE() << "impact at lift-off, pad lat " << lat << " lon " << lon
                      << ", t = " << sim.t() << " s";
      }
    }
  }
  std::printf("  %d of %d pads impact at lift-off\n", impacts, pads);
  EXPECT_EQ(impacts, 0);
}

}  // namespace
}  // namespace rocketsim::scenarios
