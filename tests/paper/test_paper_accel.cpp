// Paper findings 2 and 3 (method.md "What the paper found") on the shipped scenarios
// paper_no_fault and paper_accel_step: the accelerometer channel with and without Kalman
// compensation. Figures are printed ("[paper] ...") and summarised in
// docs/verification/paper_reproduction.md; every criterion is stated next to its assertion.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "paper_support.h"

namespace rocketsim::paper {
namespace {

constexpr double kOnset = 30.0;          // paper_accel_step: 0.5 mg on accelerometer 1 at 30 s
constexpr double kSettle = 5.0;          // paper_no_fault settle_s
constexpr double kThreshold3 = 30.6636;  // chi^2(3) quantile for pfa = 1e-6 (n = 6 sensors)
const std::vector<int> kSeeds = {1, 2, 3};

std::string SeedSet(int seed) { return "seed=" + std::to_string(seed); }

double Pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const double ma = Mean(a), mb = Mean(b);
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

// Finding 2: with no fault, FD* stays at the chi^2(3) level through the manoeuvres while FD
// follows them, far above.
TEST(PaperAccel, NoFaultCompensatedFlatAndFarBelowRaw) {
  long comp_alarms = 0, comp_samples = 0;
  for (int seed : kSeeds) {
    const Flight f =
        RunFlight("paper_no_fault", {SeedSet(seed)}, "nofault_" + std::to_string(seed));
    const auto t = f.accel.Col("t_s");
    const auto fd_all = f.accel.Col("fd");
    const auto fds_all = f.accel.Col("fd_star");
    const auto fx = f.accel.Col("w_ls_x"), fy = f.accel.Col("w_ls_y"), fz = f.accel.Col("w_ls_z");
    std::vector<double> f2_all(t.size());
    for (std::size_t i = 0; i < t.size(); ++i)
      f2_all[i] = fx[i] * fx[i] + fy[i] * fy[i] + fz[i] * fz[i];
    const double t_end = t.back() + 1.0;
    const auto fd = Window(t, fd_all, kSettle, t_end);
    const auto fds = Window(t, fds_all, kSettle, t_end);
    const auto f2 = Window(t, f2_all, kSettle, t_end);
    ASSERT_GT(fds.size(), 30000u);
    const double n = static_cast<double>(fds.size());

    // (a) Level. Criterion: FD* is chi^2(3) once the filter has converged, mean 3 and
    // variance 6, so the mean of N ~ 37500 samples has sd sqrt(6/N) = 0.013; the filter's
    // own estimation error adds about tr(M P M^T)/sigma^2 ~ 12/k at tick k, i.e. ~0.004 on the
    // flight average. Accept |mean - 3| < 0.1 (> 7 sd).
    const double mean_fds = Mean(fds);
    EXPECT_NEAR(mean_fds, 3.0, 0.1) << "seed " << seed;
    // (b) Flatness through the manoeuvres: every 10 s block mean (1000 samples, sd 0.077)
    // within 3 +- 0.5 (6.5 sd; ~110 blocks over the three seeds).
    const auto blocks_s = BlockMeans(fds, 1000), blocks_r = BlockMeans(fd, 1000);
    const auto blocks_f2 = BlockMeans(f2, 1000);
    double bmin_s = 1e300, bmax_s = 0, bmin_r = 1e300, bmax_r = 0;
    for (double b : blocks_s) bmin_s = std::min(bmin_s, b), bmax_s = std::max(bmax_s, b);
    for (double b : blocks_r) bmin_r = std::min(bmin_r, b), bmax_r = std::max(bmax_r, b);
    EXPECT_GT(bmin_s, 2.5) << "seed " << seed;
    EXPECT_LT(bmax_s, 3.5) << "seed " << seed;
    // (c) FD far above FD*. Criterion: median ratio > 10 (at least an order of magnitude;
    // measured 24-75, see the doc) and FD above the pfa = 1e-6 threshold most of the time
    // (> 50 % of samples): the raw decision at the chi-square threshold is unusable.
    long raw_alarms = 0;
    for (double v : fd) raw_alarms += v > kThreshold3;
    const double ratio = Median(fd) / Median(fds);
    EXPECT_GT(ratio, 10.0) << "seed " << seed;
    EXPECT_GT(raw_alarms / n, 0.5) << "seed " << seed;
    // (d) FD follows the manoeuvres (the specific force |f|^2, from the channel's LS
    // estimate): correlation of the 10 s block means with |f|^2 > 0.7, while FD*'s block
    // means are uncorrelated with it (|r| < 0.5; with ~37 blocks the sd of r under no
    // correlation is ~0.17).
    const double r_raw = Pearson(blocks_r, blocks_f2), r_comp = Pearson(blocks_s, blocks_f2);
    EXPECT_GT(r_raw, 0.7) << "seed " << seed;
    EXPECT_LT(std::abs(r_comp), 0.5) << "seed " << seed;

    const auto& fa = f.summary["false_alarms"]["accel"];
    comp_alarms += fa["compensated"].get<long>();
    comp_samples += fa["samples_compensated"].get<long>();
    std::printf(
        "[paper] accel no-fault seed %d: N=%.0f mean FD*=%.4f median FD*=%.3f  10s-block FD* "
        "[%.3f, %.3f]  | mean FD=%.1f median FD=%.1f 10s-block FD [%.1f, %.1f] (max/min %.1f)  "
        "median ratio FD/FD*=%.1f  FD alarm rate=%.4f  corr(FD,|f|^2)=%.3f corr(FD*,|f|^2)=%.3f  "
        "FD* alarms=%ld/%ld  FD alarms (summary)=%ld/%ld\n",
        seed, n, mean_fds, Median(fds), bmin_s, bmax_s, Mean(fd), Median(fd), bmin_r, bmax_r,
        bmax_r / bmin_r, ratio, raw_alarms / n, r_raw, r_comp, fa["compensated"].get<long>(),
        fa["samples_compensated"].get<long>(), fa["raw"].get<long>(),
        fa["samples_raw"].get<long>());
  }
  // (e) FD* per-sample false alarms consistent with pfa = 1e-6: expected
  // lambda = 1e-6 * samples ~ 0.11 over the three flights; P(X >= 4 | Poisson 0.11) ~ 6e-6.
  std::printf("[paper] accel no-fault: FD* alarms %ld in %ld samples (expected %.3f at pfa 1e-6)\n",
              comp_alarms, comp_samples, 1e-6 * comp_samples);
  EXPECT_LE(comp_alarms, 3);
}

// Finding 3, compensated: the 0.5 mg step on accelerometer 1 is detected and isolated as
// sensor 1 at once, and the reconfigured 5-sensor channel stays quiet afterwards.
TEST(PaperAccel, StepDetectedAndIsolatedAsSensor1WithCompensation) {
  for (int seed : kSeeds) {
    const Flight f = RunFlight("paper_accel_step", {SeedSet(seed)}, "step_" + std::to_string(seed));
    ASSERT_EQ(f.summary["faults"].size(), 1u);
    const auto& r = f.summary["faults"][0];
    ASSERT_EQ(r["channel"], "accel");
    // Criterion: the step is 100 sigma on one sensor; its non-centrality in FD* is
    // f^2 v_1^T v_1 / sigma^2 = 100^2 * 0.5 = 5000 against a threshold of 30.7, so the miss
    // probability on the first faulty sample is nil: detection on the onset tick (delay <=
    // one tick, 0.01 s, allowing for the tick boundary), FI*_1 the largest (5000 against
    // 1000 expected for any other sensor: |cos(v_i, v_j)| = 1/sqrt(5)).
    ASSERT_FALSE(r["compensated"]["detected_s"].is_null()) << "seed " << seed;
    const double delay = r["compensated"]["delay_s"].get<double>();
    EXPECT_LE(delay, 0.0101) << "seed " << seed;
    EXPECT_EQ(r["compensated"]["isolated_sensor"], 1) << "seed " << seed;
    ASSERT_FALSE(r["isolation"].is_null()) << "seed " << seed;
    EXPECT_EQ(r["isolation"]["sensor"], 1) << "seed " << seed;
    EXPECT_LE(r["isolation"]["t_s"].get<double>() - kOnset, 0.0101) << "seed " << seed;
    // No false alarm before the fault (expected 1e-6 * 2500 samples), and none after the
    // reconfiguration (the channel ends with the 5 healthy sensors).
    const auto& fa = f.summary["false_alarms"]["accel"];
    EXPECT_EQ(fa["compensated"].get<long>(), 0) << "seed " << seed;
    EXPECT_EQ(f.summary["fdi"]["accel"]["n_trusted"], 5) << "seed " << seed;
    EXPECT_EQ(f.summary["fdi"]["accel"]["state"], "reconfigured") << "seed " << seed;
    // Raw statistic, scored on its own by the monitor: it is above threshold before the
    // fault (per-sample rate reported), so its "detection" at onset is meaningless.
    const double raw_rate = fa["rate_raw"].get<double>();
    EXPECT_GT(raw_rate, 0.5) << "seed " << seed;
    std::printf(
        "[paper] accel step seed %d: compensated detected %.2f s (delay %.2f s) FI* -> sensor %d, "
        "isolated sensor %d at %.2f s; final %s with %d sensors | raw: pre-fault FD alarm rate "
        "%.4f, raw 'detection' at %s s pointing at sensor %s\n",
        seed, r["compensated"]["detected_s"].get<double>(), delay,
        r["compensated"]["isolated_sensor"].get<int>(), r["isolation"]["sensor"].get<int>(),
        r["isolation"]["t_s"].get<double>(),
        f.summary["fdi"]["accel"]["state"].get<std::string>().c_str(),
        f.summary["fdi"]["accel"]["n_trusted"].get<int>(), raw_rate,
        r["raw"]["detected_s"].dump().c_str(), r["raw"]["isolated_sensor"].dump().c_str());
  }
}

// Finding 3, uncompensated decisions (decide: raw): the raw statistic alarms from the first
// tick, so the channel isolates healthy sensors before the fault and is left detect-only.
TEST(PaperAccel, StepWithRawDecisionsIsUnusable) {
  const Flight f = RunFlight("paper_accel_step", {"fdi.accel.decide=raw"}, "step_raw");
  std::vector<std::pair<double, int>> isolations;
  for (const auto& e : f.summary["events"]) {
    if (e["event"] == "fdi_isolation" && e["detail"].get<std::string>().rfind("accel", 0) == 0) {
      const std::string d = e["detail"];
      isolations.emplace_back(e["t_s"].get<double>(), std::stoi(d.substr(d.rfind(' ') + 1)));
    }
  }
  std::string list;
  for (const auto& [t, s] : isolations) {
    char buf[32];
    std::snprintf(buf, sizeof buf, " %d@%.2f", s, t);
    list += buf;
  }
  const auto& r = f.summary["faults"][0];
  // Note: the summary's pre-fault raw alarm rate here is over the whole pre-fault period,
  // mostly spent at 4 sensors (1 parity dof, where the error term projects much less).
  std::printf(
      "[paper] accel step, decide raw (seed 1): pre-fault FD alarm rate %.4f (%ld of %ld); "
      "isolations (sensor@t):%s; final %s with %d sensors; the 0.5 mg fault on sensor 1: raw "
      "detection %s, channel isolation %s\n",
      f.summary["false_alarms"]["accel"]["rate_raw"].get<double>(),
      f.summary["false_alarms"]["accel"]["raw"].get<long>(),
      f.summary["false_alarms"]["accel"]["samples_raw"].get<long>(), list.c_str(),
      f.summary["fdi"]["accel"]["state"].get<std::string>().c_str(),
      f.summary["fdi"]["accel"]["n_trusted"].get<int>(), r["raw"].dump().c_str(),
      r["isolation"].dump().c_str());
  // Criterion for "unusable": a healthy sensor is isolated before the fault onset, and the
  // channel has lost its isolation capability (detect-only, 4 sensors) before the fault.
  ASSERT_FALSE(isolations.empty());
  EXPECT_LT(isolations.front().first, kOnset);
  EXPECT_NE(isolations.front().second, 1);
  EXPECT_GE(isolations.size(), 2u);
  EXPECT_LT(isolations[1].first, kOnset);
  EXPECT_EQ(f.summary["fdi"]["accel"]["n_trusted"], 4);
}

// Finding 3, the step in FD* with isolation disabled: its size relative to the no-fault
// level (paper: about two orders of magnitude) and its decay as the filter absorbs the fault
// into its bias states; and what the best fixed raw threshold could have done.
TEST(PaperAccel, StepSizeAbsorptionAndBestRawThreshold) {
  for (int seed : kSeeds) {
    const Flight nf = RunFlight("paper_no_fault", {SeedSet(seed)}, "nf_" + std::to_string(seed));
    const Flight st = RunFlight("paper_accel_step", {SeedSet(seed), "fdi.accel.isolation=false"},
                                "stepnoiso_" + std::to_string(seed));
    const auto t = st.accel.Col("t_s");
    const auto fds = st.accel.Col("fd_star");
    const auto fd = st.accel.Col("fd");
    const auto fd_nf = nf.accel.Col("fd");
    ASSERT_EQ(fd_nf.size(), fd.size());
    // Same seed, same trajectory, same noise: before the fault the two flights are identical.
    const std::size_t i_on = static_cast<std::size_t>(std::lround(kOnset * 100.0)) - 1;
    ASSERT_NEAR(t[i_on], kOnset, 1e-9);
    EXPECT_EQ(fd[i_on - 1], fd_nf[i_on - 1]);

    const double level = Mean(Window(t, fds, kSettle, kOnset));
    const double peak = Mean(Window(t, fds, kOnset, kOnset + 0.1));
    const double step_ratio = peak / level;
    // Criterion (paper: "about two orders of magnitude"): ratio >= 100. Expected from the
    // model: (5000 + 3) / 3 ~ 1700, i.e. ~3.2 orders.
    EXPECT_GT(step_ratio, 100.0) << "seed " << seed;

    // Decay: 1 s running mean of FD* after the onset; time to fall to half the peak, and
    // time until it is back under the detection threshold (the fault is then masked).
    double t_half = std::numeric_limits<double>::quiet_NaN();
    double t_masked = std::numeric_limits<double>::quiet_NaN();
    double fds_10s = 0, fds_end = 0;
    {
      std::vector<double> run;
      double acc = 0;
      for (std::size_t i = i_on; i < fds.size(); ++i) {
        acc += fds[i];
        if (i >= i_on + 100) acc -= fds[i - 100];
        if (i < i_on + 99) continue;
        const double m = acc / 100.0;
        const double tc = t[i] - 0.5;  // centre of the window
        if (std::isnan(t_half) && m < 0.5 * peak) t_half = tc - kOnset;
        if (std::isnan(t_masked) && m < kThreshold3) t_masked = tc - kOnset;
      }
      fds_10s = Mean(Window(t, fds, kOnset + 9.5, kOnset + 10.5));
      std::string prof;
      for (double tp : {31.0, 32.0, 35.0, 37.5, 40.0, 50.0, 80.0, 120.0, 146.0, 147.5, 149.0, 150.0,
                        160.0, 200.0, 250.0, 300.0, 350.0, 375.0}) {
        char buf[48];
        std::snprintf(buf, sizeof buf, " %.1f:%.1f", tp, Mean(Window(t, fds, tp - 0.5, tp + 0.5)));
        prof += buf;
      }
      std::printf("[paper] accel step (isolation off) seed %d: 1 s-mean FD* profile (t:FD*)%s\n",
                  seed, prof.c_str());
      fds_end = Mean(Window(t, fds, t.back() - 10.0, t.back() + 1.0));
    }
    // Criterion "decays": falls to half within the flight, and the last 10 s mean is below
    // a tenth of the peak.
    EXPECT_FALSE(std::isnan(t_half)) << "seed " << seed;
    EXPECT_LT(fds_end, 0.1 * peak) << "seed " << seed;

    // Best fixed raw threshold: the largest FD of the same-seed no-fault flight (an oracle
    // threshold with zero false alarms on this flight). When would the raw statistic of the
    // faulty flight first exceed it?
    double fd_nf_max = 0;
    for (double v : fd_nf) fd_nf_max = std::max(fd_nf_max, v);
    double raw_det = std::numeric_limits<double>::quiet_NaN();
    long raw_over = 0, after = 0;
    for (std::size_t i = i_on; i < fd.size(); ++i) {
      ++after;
      if (fd[i] > fd_nf_max) {
        ++raw_over;
        if (std::isnan(raw_det)) raw_det = t[i] - kOnset;
      }
    }
    const double raw_jump =
        Mean(Window(t, fd, kOnset, kOnset + 0.1)) / Mean(Window(t, fd, kOnset - 0.1, kOnset));
    std::printf(
        "[paper] accel step (isolation off) seed %d: FD* level %.3f, peak (first 0.1 s) %.1f, "
        "ratio %.0f (%.2f decades); 1 s-mean FD* halves after %.1f s, under threshold %.1f after "
        "%.1f s; FD* at +10 s %.1f, last 10 s %.2f | raw FD: jump x%.2f at onset, oracle "
        "threshold (max no-fault FD) %.0f, first exceeded %.2f s after onset, %.2f %% of "
        "post-fault samples above it\n",
        seed, level, peak, step_ratio, std::log10(step_ratio), t_half, kThreshold3, t_masked,
        fds_10s, fds_end, raw_jump, fd_nf_max, raw_det, 100.0 * raw_over / after);
  }
}

}  // namespace
}  // namespace rocketsim::paper
