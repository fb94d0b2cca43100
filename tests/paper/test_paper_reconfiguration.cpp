// Reconfiguration in flight (method.md "reconfiguration"): three sequential 0.5 mg step
// faults on different accelerometers (sensors 1, 4 and 2, at 30, 80 and 130 s) during the
// paper ascent with compensated decisions. With 6 sensors the first is detected and
// isolated, the channel reconfigures to 5 and isolates the second, and at 4 sensors
// (detect-only) the third is detected but cannot be isolated.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fdi/parity.h"
#include "paper_support.h"
#include "sensors/geometry.h"

namespace rocketsim::paper {
namespace {

TEST(PaperReconfiguration, TwoIsolatedThirdDetectedAtFourSensors) {
  // Precondition: in the 4-sensor set left after dropping 1 and 4 ({2, 3, 5, 6}) sensor 2
  // must enter the single parity relation, else a fault on it is undetectable by design.
  {
    const sensors::MatN3 H = sensors::DodecahedronAxes();
    const int idx[4] = {1, 2, 4, 5};
    const fdi::MatPN V = fdi::ParityMatrix(fdi::SelectRows(H, idx, 4));
    std::printf("[paper] reconfiguration: 4-sensor parity row |v_j|^2 = %.3f %.3f %.3f %.3f\n",
                V.col(0).squaredNorm(), V.col(1).squaredNorm(), V.col(2).squaredNorm(),
                V.col(3).squaredNorm());
    ASSERT_GT(V.col(0).squaredNorm(), 0.05);
  }
  const std::string faults =
      "imu.faults=[{channel: accel, sensor: 1, type: step, onset_s: 30.0, bias_mg: 0.5},"
      "{channel: accel, sensor: 4, type: step, onset_s: 80.0, bias_mg: 0.5},"
      "{channel: accel, sensor: 2, type: step, onset_s: 130.0, bias_mg: 0.5}]";
  for (int seed : {1, 2, 3}) {
    const Flight f = RunFlight("paper_accel_step", {"seed=" + std::to_string(seed), faults},
                               "reconf_" + std::to_string(seed));
    const auto& r = f.summary["faults"];
    ASSERT_EQ(r.size(), 3u);
    // Criteria, each fault 100 sigma (non-centrality 5000 at 6 sensors, 0.5 x ... at fewer):
    // faults 1 and 2 isolated as their own sensor within one tick of onset; fault 3 detected
    // (compensated alarm) within 1 s, not isolated; the channel ends detect-only with the 4
    // sensors {2, 3, 5, 6} (sensor 2 faulty but not identifiable).
    const int want[3] = {1, 4, 2};
    for (int i = 0; i < 2; ++i) {
      ASSERT_FALSE(r[i]["isolation"].is_null()) << "fault " << i << " seed " << seed;
      EXPECT_EQ(r[i]["isolation"]["sensor"], want[i]) << "fault " << i << " seed " << seed;
      EXPECT_LE(r[i]["isolation"]["t_s"].get<double>() - r[i]["onset_s"].get<double>(), 0.0101);
    }
    ASSERT_FALSE(r[2]["compensated"]["detected_s"].is_null()) << "seed " << seed;
    EXPECT_LE(r[2]["compensated"]["delay_s"].get<double>(), 1.0) << "seed " << seed;
    EXPECT_TRUE(r[2]["isolation"].is_null()) << "seed " << seed;
    EXPECT_EQ(f.summary["fdi"]["accel"]["state"], "detect_only") << "seed " << seed;
    EXPECT_EQ(f.summary["fdi"]["accel"]["n_trusted"], 4) << "seed " << seed;
    EXPECT_EQ(f.summary["fdi"]["accel"]["excluded_sensors"], nlohmann::json({1, 4}))
        << "seed " << seed;

    // From the CSV: trusted-set sizes over time, and the third alarm at 4 sensors.
    const auto t = f.accel.Col("t_s");
    const auto nt = f.accel.Col("n_trusted");
    const auto alarm = f.accel.Col("alarm");
    const auto fds = f.accel.Col("fd_star");
    const auto state = f.accel.Col("state");
    const auto iso = f.accel.Col("isolated_sensor");
    double t5 = -1, t4 = -1, alarm3_on = -1, alarm3_off = -1;
    long alarm3_samples = 0, alarms_between = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t5 < 0 && nt[i] == 5) t5 = t[i];
      if (t4 < 0 && nt[i] == 4) t4 = t[i];
      if (t[i] >= 130.0 - 1e-9) {
        if (alarm[i] > 0) {
          ++alarm3_samples;
          if (alarm3_on < 0) alarm3_on = t[i];
          alarm3_off = t[i];
        }
      } else if (t4 > 0 && alarm[i] > 0 && iso[i] == 0) {
        ++alarms_between;  // alarms at 4 sensors before the third fault (not the isolation
                           // tick itself, whose row already shows 4 sensors): false alarms
      }
    }
    const double fds_peak3 = Mean(Window(t, fds, 130.0, 130.1));
    std::printf(
        "[paper] reconfiguration seed %d: isolations %s@%.2f, %s@%.2f; 6->5 at %.2f s, 5->4 at "
        "%.2f s; third fault (sensor 2 at 130 s) compensated detection %s s, alarm %.2f..%.2f s "
        "(%ld samples, FD* peak %.0f, threshold at 4 sensors %.2f), state %d, isolation %s; "
        "alarms at 4 sensors before 130 s: %ld; final %s\n",
        seed, r[0]["isolation"]["sensor"].dump().c_str(), r[0]["isolation"]["t_s"].get<double>(),
        r[1]["isolation"]["sensor"].dump().c_str(), r[1]["isolation"]["t_s"].get<double>(), t5, t4,
        r[2]["compensated"]["detected_s"].dump().c_str(), alarm3_on, alarm3_off, alarm3_samples,
        fds_peak3, f.accel.Col("threshold").back(), static_cast<int>(state.back()),
        r[2]["isolation"].dump().c_str(), alarms_between, f.summary["fdi"]["accel"].dump().c_str());
    EXPECT_NEAR(t5, 30.0, 0.0101);
    EXPECT_NEAR(t4, 80.0, 0.0101);
    EXPECT_GT(alarm3_samples, 0);
    EXPECT_EQ(alarms_between, 0);
  }
}

}  // namespace
}  // namespace rocketsim::paper
