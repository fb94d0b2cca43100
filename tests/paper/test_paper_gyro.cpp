// Paper findings 1 and 4 (method.md "What the paper found"): the gyros. The paper says the
// gyros gain little from compensation because their random noise dominates the
// motion-dependent error term, that they gain with the noise cut 5-10x, and that
// compensation is not needed when the random error is more than about 5x the dynamic term.
//
// Which way this goes depends on what Table 1's "random noise 0.01 deg/h" means. rocketsim
// reads it as the per-sample 1-sigma at the 100 Hz FDI rate (4.85e-8 rad/s). Under that
// reading the motion-dependent term V H_e w of the shipped ascent is far LARGER than the
// noise (misalignment ~2.4e-5 rad x body rates of a few deg/s ~ 1e-6 rad/s, i.e. tens of
// sigma), so the gyros gain a lot from compensation at Table 1 noise, contradicting the
// paper's finding 1 / premise of 4. Read as an angle random walk of 0.01 deg/sqrt(h)
// (per-sample sigma 6 deg/h at 100 Hz, 600x larger) the noise dominates and the paper's
// finding holds. The paper's own 5x rule is confirmed as a relation: the measured gain of
// compensation is 1 + 1/r^2 (r = noise / error term, both as RMS norms in parity space),
// so it is negligible for r >= 5 and large for r << 1.
//
// Definitions used throughout:
//   gain     = mean FD / mean FD* over the flight after settling (no fault);
//   r_motion = sigma sqrt(n-3) / RMS_t |V H_e w_t|   (w: true inertial rate, Earth rate in);
//   r_bias   = sigma sqrt(n-3) / |V b|;
//   r_total  = sigma sqrt(n-3) / RMS_t |V H_e w_t + V b|.
// sigma sqrt(n-3) is the RMS norm of the noise V eps in parity space (V V^T = I).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "paper_support.h"
#include "scenarios/loader.h"
#include "sensors/imu.h"

namespace rocketsim::paper {
namespace {

constexpr double kSettle = 5.0;

struct Gain {
  double mean_fd, mean_fds, gain;
};

Gain GainAfterSettle(const Csv& c) {
  const auto t = c.Col("t_s");
  const auto fd = Window(t, c.Col("fd"), kSettle, 1e9);
  const auto fds = Window(t, c.Col("fd_star"), kSettle, 1e9);
  return {Mean(fd), Mean(fds), Mean(fd) / Mean(fds)};
}

// The gain of compensation on the shipped flights: paper_no_fault (Table 1 gyro noise) and
// paper_gyro_low_noise without its fault (noise cut 10x); and the gyro steps of
// paper_gyro_step / paper_gyro_low_noise.
TEST(PaperGyro, GainOfCompensationOnShippedFlights) {
  const Flight table1 = RunFlight("paper_no_fault", {}, "gyro_nf");
  const Flight low = RunFlight("paper_gyro_low_noise", {"imu.faults=[]"}, "gyro_low_nf");
  const Gain g1 = GainAfterSettle(table1.gyro), g01 = GainAfterSettle(low.gyro);
  std::printf(
      "[paper] gyro no-fault seed 1, Table 1 noise: mean FD %.1f, mean FD* %.3f, gain %.1f | "
      "noise /10: mean FD %.0f, mean FD* %.3f, gain %.0f | FD* alarms %ld and %ld in %ld "
      "samples each; FD alarm rate %.4f and %.4f\n",
      g1.mean_fd, g1.mean_fds, g1.gain, g01.mean_fd, g01.mean_fds, g01.gain,
      table1.summary["false_alarms"]["gyro"]["compensated"].get<long>(),
      low.summary["false_alarms"]["gyro"]["compensated"].get<long>(),
      low.summary["false_alarms"]["gyro"]["samples_compensated"].get<long>(),
      table1.summary["false_alarms"]["gyro"]["rate_raw"].get<double>(),
      low.summary["false_alarms"]["gyro"]["rate_raw"].get<double>());
  // Criterion: FD* at the chi^2(3) level at both noise levels (mean 3, +-0.1 as for the
  // accelerometers), and the measured gain at Table 1 noise well above 1 (> 10: under the
  // per-sample reading the error term is tens of sigma, see the file comment), i.e. the
  // paper's "gyros barely change with compensation" is NOT reproduced; with the noise cut
  // 10x the gain grows by about 100 (the error term in sigma units grows 10x, FD ~ its
  // square): criterion > 30x the Table 1 gain.
  EXPECT_NEAR(g1.mean_fds, 3.0, 0.1);
  EXPECT_NEAR(g01.mean_fds, 3.0, 0.1);
  EXPECT_GT(g1.gain, 10.0);
  EXPECT_GT(g01.gain, 30.0 * g1.gain);

  // The 0.5 deg/h gyro step (50 sigma at Table 1 noise, 500 sigma at noise/10): detected and
  // isolated as gyro 1 with compensation at both noise levels.
  for (const char* name : {"paper_gyro_step", "paper_gyro_low_noise"}) {
    const Flight f = RunFlight(name, {}, std::string("gs_") + name);
    const auto& r = f.summary["faults"][0];
    std::printf(
        "[paper] %s seed 1: compensated detection %s s (delay %s s, FI* -> %s), isolation %s; raw "
        "pre-fault FD alarm rate %.4f\n",
        name, r["compensated"]["detected_s"].dump().c_str(),
        r["compensated"]["delay_s"].dump().c_str(),
        r["compensated"]["isolated_sensor"].dump().c_str(), r["isolation"].dump().c_str(),
        f.summary["false_alarms"]["gyro"]["rate_raw"].get<double>());
    // Criterion: non-centrality 50^2 * 0.5 = 1250 (Table 1) against 30.7: detection on the
    // onset tick.
    ASSERT_FALSE(r["compensated"]["detected_s"].is_null()) << name;
    EXPECT_LE(r["compensated"]["delay_s"].get<double>(), 0.0101) << name;
    ASSERT_FALSE(r["isolation"].is_null()) << name;
    EXPECT_EQ(r["isolation"]["sensor"], 1) << name;
  }
}

// White-box: the noise-to-error-term ratios along the flight, and the gain, for the gyros at
// several noise levels on the same truth and the same drawn errors (the IMU's error draws are
// on streams independent of the noise sigma), three seeds.
TEST(PaperGyro, NoiseToMotionRatioAndGain) {
  const double s1 = sensors::PaperTable1Gyro().noise_sigma;  // 0.01 deg/h in rad/s
  const double s_arw =
      sensors::NoiseSigmaFromDensity(sensors::ArwDegPerSqrtHourToRadPerSqrtS(0.01), 100.0);
  struct Level {
    std::string label;
    double sigma;
  };
  const std::vector<Level> levels = {{"noise/10 (paper_gyro_low_noise)", 0.1 * s1},
                                     {"Table 1 per-sample (rocketsim)", s1},
                                     {"Table 1 x10", 10 * s1},
                                     {"Table 1 x100", 100 * s1},
                                     {"0.01 deg/sqrt(h) ARW at 100 Hz", s_arw}};
  for (int seed : {1, 2, 3}) {
    const flight::Scenario s = scenarios::LoadScenarioFile(
        "paper_no_fault", {"seed=" + std::to_string(seed), "output.kml=false"});
    ASSERT_TRUE(s.imu.has_value());
    std::vector<ProbeImu> probes;
    for (const Level& l : levels) {
      ProbeImu p;
      p.config = *s.imu;
      p.config.gyro.noise_sigma = l.sigma;
      p.label = l.label;
      ProbeChannel c;
      c.kind = sensors::SensorKind::Gyro;
      c.config = s.fdi_gyro.config;
      c.label = "gyro ls";
      p.channels.push_back(std::move(c));
      if (l.sigma == s1) {  // the accelerometers for comparison
        ProbeChannel a;
        a.kind = sensors::SensorKind::Accel;
        a.config = s.fdi_accel.config;
        a.label = "accel ls";
        p.channels.push_back(std::move(a));
      }
      probes.push_back(std::move(p));
    }
    FlyWhiteBox(s, &probes);
    for (const ProbeImu& p : probes) {
      for (const ProbeChannel& c : p.channels) {
        ASSERT_GT(c.samples, 30000) << p.label;
        const double sig = c.config.noise_sigma;
        const double noise_rms = sig * std::sqrt(3.0);
        const double r_motion = noise_rms / std::sqrt(Mean(c.motion2));
        const double r_bias = noise_rms / std::sqrt(Mean(c.bias2));
        const double r_total = noise_rms / std::sqrt(Mean(c.total2));
        const double gain = Mean(c.fd) / Mean(c.fd_star);
        // E[FD] = (n-3) + E|V H_e w + V b|^2 / sigma^2 (the noise is independent of the
        // error terms), E[FD*] = n-3 once converged, hence the predicted gain
        // 1 + 1/r_total^2.
        const double predicted = 1.0 + 1.0 / (r_total * r_total);
        std::printf(
            "[paper] seed %d %-34s %-8s sigma %.3e: RMS|VHe w| %.3e |Vb| %.3e  r_motion %.4g "
            "r_bias %.4g r_total %.4g | mean FD %.4g mean FD* %.4f gain %.4g (predicted %.4g)\n",
            seed, p.label.c_str(), c.label.c_str(), sig, std::sqrt(Mean(c.motion2)),
            std::sqrt(Mean(c.bias2)), r_motion, r_bias, r_total, Mean(c.fd), Mean(c.fd_star), gain,
            predicted);
        // Criterion: FD* at the chi^2(3) level (+-0.1), the gain as predicted within 5 %.
        EXPECT_NEAR(Mean(c.fd_star), 3.0, 0.1) << p.label;
        EXPECT_NEAR(gain / predicted, 1.0, 0.05) << p.label << " " << c.label;
        // The paper's rule: noise > 5x the error term -> compensation not needed (gain < 5 %);
        // noise below the error term -> compensation pays (gain > 2).
        if (r_total >= 5.0) {
          EXPECT_LT(gain, 1.05) << p.label;
        }
        if (r_total <= 1.0) {
          EXPECT_GT(gain, 2.0) << p.label;
        }
        if (c.kind == sensors::SensorKind::Gyro && sig == s1) {
          // rocketsim's reading of Table 1: the motion term dominates the noise (r < 1),
          // contrary to the paper's premise.
          EXPECT_LT(r_motion, 1.0);
        }
        if (c.kind == sensors::SensorKind::Gyro && sig == s_arw) {
          // The ARW reading: the noise dominates beyond the paper's 5x.
          EXPECT_GT(r_total, 5.0);
        }
      }
    }
  }
}

}  // namespace
}  // namespace rocketsim::paper
