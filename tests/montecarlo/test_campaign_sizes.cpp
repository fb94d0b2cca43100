// Fault sizes of campaigns in units of the layout's detectability (faults.size): the min_step
// yardstick against the closed form of a symmetric layout, the log-uniform draws against
// their distribution (Kolmogorov-Smirnov), steps, ramps and stuck outputs in runs.csv's
// fault_size_min_step, physical ranges drawn log-uniformly, the validation of the keys, and
// the per-sample detection rates of ideal sensors by size bin against the analytic P_D.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/non_central_chi_squared.hpp>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "input/yaml_reader.h"
#include "montecarlo/campaign.h"
#include "montecarlo/campaign_draw.h"
#include "montecarlo/campaign_file.h"
#include "montecarlo/campaign_report.h"
#include "montecarlo/campaign_run.h"
#include "montecarlo/campaign_summary.h"
#include "montecarlo/stats.h"
#include "sensors/imu.h"

namespace {

using rocketsim::input::InputError;
using rocketsim::montecarlo::Campaign;
using rocketsim::montecarlo::DrawRun;
using rocketsim::montecarlo::ParseCampaign;
using rocketsim::montecarlo::RunDraw;
namespace sensors = rocketsim::sensors;

const std::string kHead = R"(name: sizes
scenario: paper_no_fault
set: ["duration_s=40", "navigation.csv=false", "fdi.csv=false"]
runs: 4000
seed: 11
)";
const std::string kFaults = R"(faults:
  probability: 1.0
  channels: [gyro, accel]
  sensors: [1, 6]
  types: [step, ramp, stuck]
  onset_s: [8, 30]
  size: {unit: min_step, distribution: log_uniform, range: [0.3, 30], pfa: 1.0e-6, pd: 0.5, ramp_time_s: 5}
)";
const std::string kTail = R"(configurations:
  - {name: raw, decide: raw}
fly: raw
)";

Campaign Parse(const std::string& faults) {
  return ParseCampaign(kHead + faults + kTail, "sizes.yaml", 0, {});
}

// The per-sample min_step of a 6-sensor layout with H^T H = 2 I (the dodecahedron's):
// Q_jj = 1 - 3/6, lambda with P(chi'^2(3, lambda) > T) = pd, T = chi^2(3) quantile 1 - pfa.
double SymmetricMinStep(double sigma, double pfa, double pd) {
  namespace bm = boost::math;
  const double t = bm::quantile(bm::complement(bm::chi_squared(3), pfa));
  auto f = [&](double lambda) {
    return bm::cdf(bm::complement(bm::non_central_chi_squared(3, lambda), t)) - pd;
  };
  boost::math::tools::eps_tolerance<double> tol(40);
  const auto r = boost::math::tools::bisect(f, 1e-6, 1e4, tol);
  return sigma * std::sqrt(0.5 * (r.first + r.second) / 0.5);
}

TEST(CampaignSizes, MinStepIsTheLayoutsDetectabilityAtTheNoiseSigma) {
  const Campaign c = Parse(kFaults);
  ASSERT_EQ(c.faults.min_step.gyro.size(), 6u);
  ASSERT_EQ(c.faults.min_step.accel.size(), 6u);
  const sensors::SensorErrorParams g = sensors::PaperTable1Gyro(), a = sensors::PaperTable1Accel();
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(c.faults.min_step.gyro[i], SymmetricMinStep(g.noise_sigma, 1e-6, 0.5),
                1e-6 * c.faults.min_step.gyro[i]);
    EXPECT_NEAR(c.faults.min_step.accel[i], SymmetricMinStep(a.noise_sigma, 1e-6, 0.5),
                1e-6 * c.faults.min_step.accel[i]);
  }
}

// ln(size) of the log-uniform draws is uniform on [ln 0.3, ln 30]: the Kolmogorov-Smirnov
// distance of the step and ramp draws stays under its 0.1 % critical value 1.949 / sqrt(n).
// Magnitudes are size x min_step (steps) and size x min_step / ramp_time_s (ramps).
TEST(CampaignSizes, LogUniformDrawsAreUniformInLogAndScaleTheMagnitude) {
  const Campaign c = Parse(kFaults);
  std::vector<double> u;
  long stuck = 0;
  for (long i = 0; i < c.runs; ++i) {
    const RunDraw d = DrawRun(c, i);
    ASSERT_TRUE(d.fault);
    if (d.spec.type == sensors::FaultType::Stuck) {
      EXPECT_TRUE(std::isnan(d.size_min_step));
      ++stuck;
      continue;
    }
    const double m =
        c.faults.min_step.Of(d.spec.kind)[static_cast<std::size_t>(d.spec.sensor_index)];
    const double per = d.spec.type == sensors::FaultType::Ramp ? 5.0 : 1.0;
    EXPECT_NEAR(d.spec.magnitude, d.size_min_step * m / per, 1e-12 * d.spec.magnitude);
    u.push_back(std::log(d.size_min_step / 0.3) / std::log(100.0));
  }
  EXPECT_GT(stuck, 0);
  std::sort(u.begin(), u.end());
  const double n = static_cast<double>(u.size());
  double ks = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    ks = std::max({ks, std::abs(u[i] - i / n), std::abs((i + 1) / n - u[i])});
  }
  EXPECT_LT(ks, 1.949 / std::sqrt(n)) << "n " << n;
  EXPECT_GE(u.front(), 0.0);
  EXPECT_LT(u.back(), 1.0);
}

// Physical ranges may be drawn log-uniformly; their size in min_step is the magnitude over
// min_step (a ramp's rate times ramp_time_s, default 10 s).
TEST(CampaignSizes, PhysicalLogUniformDrawsAndTheirSizeInMinStep) {
  const Campaign c = Parse(R"(faults:
  probability: 1.0
  channels: [gyro]
  sensors: [1, 6]
  types: [step, ramp]
  onset_s: [8, 30]
  step: {gyro_deg_h: [0.01, 1], distribution: log_uniform}
  ramp: {gyro_deg_h_per_s: [0.001, 0.02]}
)");
  std::vector<double> u;
  for (long i = 0; i < 2000; ++i) {
    const RunDraw d = DrawRun(c, i);
    const double m = c.faults.min_step.gyro[static_cast<std::size_t>(d.spec.sensor_index)];
    const bool step = d.spec.type == sensors::FaultType::Step;
    EXPECT_NEAR(d.size_min_step, d.spec.magnitude * (step ? 1.0 : 10.0) / m,
                1e-12 * d.size_min_step);
    EXPECT_EQ(d.unit, step ? "deg_h" : "deg_h_per_s");
    if (step) u.push_back(std::log(d.size / 0.01) / std::log(100.0));
  }
  std::sort(u.begin(), u.end());
  const double n = static_cast<double>(u.size());
  double ks = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i)
    ks = std::max({ks, std::abs(u[i] - i / n), std::abs((i + 1) / n - u[i])});
  EXPECT_LT(ks, 1.949 / std::sqrt(n));
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

TEST(CampaignSizes, BadSizesNameFileLineKeyAndRule) {
  const std::string size_line =
      "  size: {unit: min_step, distribution: log_uniform, range: [0.3, 30], pfa: 1.0e-6, pd: "
      "0.5, ramp_time_s: 5}";
  struct Case {
    std::string faults, key, rule;
    int line;
  };
  const std::vector<Case> cases = {
      {Replace(kFaults, "range: [0.3, 30]", "range: [30, 0.3]"), "faults.size.range[1]",
       "increasing", 12},
      {Replace(kFaults, "range: [0.3, 30]", "range: [0, 30]"), "faults.size.range[0]", "> 0", 12},
      {Replace(kFaults, "range: [0.3, 30]", "range: [0.3]"), "faults.size.range", "", 12},
      {Replace(kFaults, "pd: 0.5", "pd: 1"), "faults.size.pd", "", 12},
      {Replace(kFaults, "unit: min_step", "unit: furlong"), "faults.size.unit", "min_step", 12},
      {kFaults + "  step: {gyro_deg_h: [0.01, 1], accel_mg: [0.01, 1]}\n", "faults.step",
       "not with size.unit min_step", 13},
      {Replace(kFaults, size_line, "  size: {unit: physical, range: [1, 2]}"), "faults.size.range",
       "only with unit min_step", 12},
      {kFaults + "  size_bins_min_step: [1, 0.5, 3]\n", "faults.size_bins_min_step[1]",
       "increasing", 13},
      {Replace(Replace(kFaults, size_line,
                       "  step: {gyro_deg_h: [0, 1], accel_mg: [0.1, 1], distribution: "
                       "log_uniform}"),
               "[step, ramp, stuck]", "[step]"),
       "faults.step.gyro_deg_h", "log_uniform needs low > 0", 12},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.faults);
    try {
      Parse(k.faults);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "sizes.yaml");
      EXPECT_EQ(e.line(), k.line);
      EXPECT_EQ(e.key(), k.key);
      EXPECT_NE(e.rule().find(k.rule), std::string::npos) << e.what();
    }
  }
}

}  // namespace

namespace {

// runs.csv rows of the campaign's runs as maps column -> cell.
std::vector<std::map<std::string, std::string>> FlyAll(const Campaign& c) {
  const std::vector<std::string> head =
      rocketsim::montecarlo::SplitCsvLine(rocketsim::montecarlo::CampaignRunsHeader(c));
  std::vector<std::map<std::string, std::string>> rows;
  for (long i = 0; i < c.runs; ++i) {
    std::istringstream in(rocketsim::montecarlo::FlyCampaignRun(c, i));
    std::string line;
    while (std::getline(in, line)) {
      const std::vector<std::string> cells = rocketsim::montecarlo::SplitCsvLine(line);
      EXPECT_EQ(cells.size(), head.size());
      std::map<std::string, std::string> m;
      for (std::size_t k = 0; k < head.size() && k < cells.size(); ++k) m[head[k]] = cells[k];
      rows.push_back(std::move(m));
    }
  }
  return rows;
}

}  // namespace

// On ideal sensors a step of s min_step on sensor j makes FD = |V z|^2 / sigma^2 a
// non-central chi-square with 3 degrees of freedom and lambda = (s min_step_j)^2 Q_jj / sigma^2,
// so each raw sample after the onset detects with P_D(s) = P(chi'^2(3, lambda) > T), T the
// chi^2(3) quantile of 1 - pfa: at s = 1 that is the yardstick's pd = 0.5 by construction.
// Each size bin's pooled per-sample rate sum k / sum n (the window's 2 s, 200 samples a run,
// independent white noise) must hold the mean analytic P_D of its samples, sum n_i P_D(s_i) /
// sum n_i, inside its 99.9 % Wilson interval (the three bins together: 99.7 %, Bonferroni;
// the sum of k is Poisson-binomial, whose variance is at most the binomial one, so the
// interval is conservative). The runs are fixed by the seed: the outcome is the same on every
// run of the test.
TEST(CampaignSizes, IdealSensorsDetectPerSampleWithTheAnalyticProbability) {
  namespace bm = boost::math;
  const Campaign c = rocketsim::montecarlo::LoadCampaign(std::string(ROCKETSIM_SOURCE_DIR) +
                                                         "/tests/montecarlo/data/sizes_ideal.yaml");
  const sensors::ImuConfig& imu = *c.configs[0].scenarios[0].imu;
  const double t = bm::quantile(bm::complement(bm::chi_squared(3), 1e-6));
  auto q_jj = [](const sensors::MatN3& h, int j) {
    const Eigen::MatrixXd H = h;
    const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(H.rows(), H.rows()) -
                              H * (H.transpose() * H).inverse() * H.transpose();
    return Q(j, j);
  };
  auto p_detect = [&](sensors::SensorKind k, int j, double s) {
    const bool g = k == sensors::SensorKind::Gyro;
    const double sigma = g ? 0.01 * sensors::kDegPerHourToRadPerS : 5e-6 * sensors::kG0;
    const double m = c.faults.min_step.Of(k)[static_cast<std::size_t>(j)];
    const double lambda =
        s * m * s * m * q_jj(g ? imu.gyro_axes : imu.accel_axes, j) / (sigma * sigma);
    return bm::cdf(bm::complement(bm::non_central_chi_squared(3, lambda), t));
  };
  for (const auto k : {sensors::SensorKind::Gyro, sensors::SensorKind::Accel}) {
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(p_detect(k, j, 1.0), 0.5, 1e-9);
  }
  const std::vector<double>& e = c.faults.size_bins_min_step;
  std::vector<double> k(e.size() - 1), n(e.size() - 1), expected(e.size() - 1);
  for (const auto& row : FlyAll(c)) {
    ASSERT_EQ(row.at("status"), "ok");
    ASSERT_EQ(row.at("fault"), "1");
    const double s = std::stod(row.at("fault_size_min_step"));
    const std::size_t b = std::min<std::size_t>(
        e.size() - 2,
        static_cast<std::size_t>(std::upper_bound(e.begin(), e.end(), s) - e.begin() - 1));
    const double ni = std::stod(row.at("w_after_n_raw"));
    EXPECT_GE(ni, 199);  // every tick of the window, the fault acting and its sensor trusted
    n[b] += ni;
    k[b] += std::stod(row.at("w_after_k_raw"));
    const auto kind =
        row.at("fault_channel") == "gyro" ? sensors::SensorKind::Gyro : sensors::SensorKind::Accel;
    expected[b] += ni * p_detect(kind, std::stoi(row.at("fault_sensor")) - 1, s);
  }
  for (std::size_t b = 0; b + 1 < e.size(); ++b) {
    SCOPED_TRACE("bin " + std::to_string(e[b]) + " - " + std::to_string(e[b + 1]));
    ASSERT_GT(n[b], 1000);
    const auto w = rocketsim::montecarlo::WilsonInterval(static_cast<long>(k[b]),
                                                         static_cast<long>(n[b]), 0.999);
    const double p = expected[b] / n[b];
    EXPECT_LE(w.lo, p) << k[b] << " of " << n[b] << ", analytic " << p;
    EXPECT_GE(w.hi, p) << k[b] << " of " << n[b] << ", analytic " << p;
  }
}

namespace {

// One runs.csv line in the campaign's column order from the cells given (the others empty,
// status ok).
std::string Line(const Campaign& c, std::map<std::string, std::string> cells) {
  const std::vector<std::string> head =
      rocketsim::montecarlo::SplitCsvLine(rocketsim::montecarlo::CampaignRunsHeader(c));
  for (const char* k :
       {"fa_samples", "samples", "fa_samples_gyro", "samples_gyro", "fa_samples_accel",
        "samples_accel", "mission_false_alarm", "detected", "isolation_correct", "isolated_sensor",
        "excluded_at_onset", "flown", "ff_alarm_samples_gyro", "ff_alarm_samples_accel"})
    cells.emplace(k, "0");
  cells.emplace("peak_fault_free", "0.5");
  cells.emplace("nav_error_end_m", "1");
  cells.emplace("status", "ok");
  std::string line;
  for (std::size_t i = 0; i < head.size(); ++i) {
    const auto it = cells.find(head[i]);
    line += (i ? "," : "") + (it == cells.end() ? std::string() : it->second);
  }
  return line + "\n";
}

}  // namespace

// The size bins, POD fits and pairs of a runs.csv with known outcomes (three configurations,
// the default edges 0.1, 0.3, 1, 3, 10, 30, 100), counted by hand:
//   run  fault              size  raw ls truth (detected; ls and truth isolate what they detect)
//   0    gyro step          0.5    0   1   1
//   1    gyro step          0.6    0   1   0
//   2    gyro step          2      1   1   1
//   3    accel step         5      1   1   1
//   4    gyro ramp          0.5    1   0   0
//   5    gyro stuck         -      0   0   0
//   6    none (raw alarms)         -   -   -
//   7    none                      -   -   -
//   8    gyro step          0.4    excluded at onset for raw; 1 1
//   9    gyro step          200    1   1   1   (above the last edge)
TEST(CampaignSizes, SummaryBinsPodAndPairsOfKnownRows) {
  const Campaign c = rocketsim::montecarlo::LoadCampaign(std::string(ROCKETSIM_SOURCE_DIR) +
                                                         "/tests/montecarlo/data/small.yaml");
  struct Run {
    const char *channel, *type, *size;
    int raw, ls, truth;
  };
  const std::vector<Run> runs = {
      {"gyro", "step", "0.5", 0, 1, 1},     {"gyro", "step", "0.6", 0, 1, 0},
      {"gyro", "step", "2", 1, 1, 1},       {"accel", "step", "5", 1, 1, 1},
      {"gyro", "ramp", "0.5", 1, 0, 0},     {"gyro", "stuck", "", 0, 0, 0},
      {nullptr, nullptr, nullptr, 0, 0, 0}, {nullptr, nullptr, nullptr, 0, 0, 0},
      {"gyro", "step", "0.4", 0, 1, 1},     {"gyro", "step", "200", 1, 1, 1}};
  const std::string path = "/tmp/rocketsim_sizes_known_" + std::to_string(::getpid()) + ".csv";
  std::ofstream f(path);
  f << rocketsim::montecarlo::CampaignRunsHeader(c) << "\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Run& r = runs[i];
    const int det[3] = {r.raw, r.ls, r.truth};
    const char* names[3] = {"raw", "ls", "truth"};
    for (int k = 0; k < 3; ++k) {
      std::map<std::string, std::string> cells = {
          {"run", std::to_string(i)}, {"config", names[k]}, {"seed", "1"}};
      if (r.channel) {
        cells["fault"] = "1";
        cells["fault_channel"] = r.channel;
        cells["fault_sensor"] = "2";
        cells["fault_type"] = r.type;
        cells["onset_s"] = "10";
        cells["fault_size_min_step"] = r.size;
        cells["peak_after_fault"] = "2";
        cells["detected"] = det[k] ? "1" : "0";
        if (det[k]) cells["delay_s"] = std::to_string(0.1 * (k + 1) + 0.01 * i);
        if (det[k] && k > 0) cells["isolation_correct"] = "1", cells["isolated_sensor"] = "2";
        if (i == 8 && k == 0) cells["excluded_at_onset"] = "1";
      } else {
        cells["fault"] = "0";
        cells["mission_false_alarm"] = i == 6 && k == 0 ? "1" : "0";
      }
      f << Line(c, cells);
    }
  }
  f.close();
  const auto report = rocketsim::montecarlo::SummarizeCampaign(c, path);
  ASSERT_EQ(report.configurations.size(), 3u);
  const auto& raw = report.configurations[0].by_fault_size;
  // small.yaml draws steps and ramps on both channels: both channels' faults, then gyro's
  // and accel's apart.
  ASSERT_EQ(raw.size(), 6u);
  EXPECT_EQ(raw[0].channel, "all");
  EXPECT_EQ(raw[2].channel, "gyro");
  EXPECT_EQ(raw[2].fault_type, "step");
  EXPECT_EQ(raw[3].fault_type, "ramp");
  EXPECT_EQ(raw[4].channel, "accel");
  EXPECT_EQ(raw[2].bins[1].detected.n, 2);  // gyro steps 0, 1 (run 8 excluded)
  EXPECT_EQ(raw[2].bins[3].detected.n, 0);  // run 3 is an accelerometer step
  EXPECT_EQ(raw[4].bins[3].detected.n, 1);
  EXPECT_EQ(raw[4].bins[3].detected.k, 1);
  EXPECT_EQ(raw[5].bins[1].detected.n, 0);  // no accelerometer ramp
  EXPECT_EQ(raw[0].fault_type, "step");
  ASSERT_EQ(raw[0].bins.size(), 6u);
  // [0.3, 1): runs 0, 1 (run 8 excluded); [1, 3): run 2; [3, 10): run 3; run 9 above.
  EXPECT_EQ(raw[0].bins[1].detected.n, 2);
  EXPECT_EQ(raw[0].bins[1].detected.k, 0);
  EXPECT_EQ(raw[0].bins[2].detected.n, 1);
  EXPECT_EQ(raw[0].bins[2].detected.k, 1);
  EXPECT_EQ(raw[0].bins[3].detected.k, 1);
  EXPECT_EQ(raw[0].bins[0].detected.n, 0);
  EXPECT_EQ(raw[0].above, 1);
  EXPECT_EQ(raw[0].below, 0);
  EXPECT_FALSE(raw[0].bins[1].mission_success);  // no mission
  EXPECT_FALSE(raw[0].pod.defined);
  EXPECT_NE(raw[0].pod.why.find("separation"), std::string::npos);
  EXPECT_EQ(raw[1].fault_type, "ramp");
  EXPECT_EQ(raw[1].bins[1].detected.k, 1);
  const auto& ls = report.configurations[1].by_fault_size;
  EXPECT_EQ(ls[0].bins[1].detected.n, 3);  // runs 0, 1, 8
  EXPECT_EQ(ls[0].bins[1].correct_isolation.k, 3);
  EXPECT_EQ(ls[0].pod.why, "all hits");
  const auto w = rocketsim::montecarlo::WilsonInterval(3, 3);
  EXPECT_DOUBLE_EQ(ls[0].bins[1].detected.lo, w.lo);
  // ls delays 0.2 + 0.01 i of runs 0, 1, 8: median 0.21.
  ASSERT_TRUE(ls[0].bins[1].detection_delay_median_s);
  EXPECT_NEAR(*ls[0].bins[1].detection_delay_median_s, 0.21, 1e-12);
  // Pairs: (raw, ls), (raw, truth), (ls, truth).
  ASSERT_EQ(report.pairs.size(), 3u);
  auto outcome = [&](std::size_t p, const std::string& name) {
    for (const auto& o : report.pairs[p].outcomes)
      if (o.outcome == name) return o;
    ADD_FAILURE() << name;
    return rocketsim::montecarlo::PairedOutcome{};
  };
  EXPECT_EQ(report.pairs[0].a, "raw");
  EXPECT_EQ(report.pairs[0].b, "ls");
  // raw vs ls, detected: runs 0-5 and 9 (run 8 excluded for raw); raw only 4; ls only 0, 1.
  const auto d01 = outcome(0, "detected");
  EXPECT_EQ(d01.n, 7);
  EXPECT_EQ(d01.a_only, 1);
  EXPECT_EQ(d01.b_only, 2);
  EXPECT_DOUBLE_EQ(d01.p_value, 1.0);
  // raw never isolates correctly, ls does on runs 0, 1, 2, 3, 9: 0 vs 5, p = 2 / 2^5.
  const auto i01 = outcome(0, "correct_isolation");
  EXPECT_EQ(i01.a_only, 0);
  EXPECT_EQ(i01.b_only, 5);
  EXPECT_DOUBLE_EQ(i01.p_value, 0.0625);
  const auto fa01 = outcome(0, "mission_false_alarm");
  EXPECT_EQ(fa01.n, 2);
  EXPECT_EQ(fa01.a_only, 1);
  EXPECT_EQ(fa01.b_only, 0);
  // ls vs truth: runs 0-5, 8, 9; ls only on run 1.
  const auto d12 = outcome(2, "detected");
  EXPECT_EQ(d12.n, 8);
  EXPECT_EQ(d12.a_only, 1);
  EXPECT_EQ(d12.b_only, 0);
  for (const auto& p : report.pairs)
    for (const auto& o : p.outcomes) EXPECT_NE(o.outcome, "mission_success");  // no mission
  // summary.json carries them and reads back to the same figures.
  const nlohmann::json j = rocketsim::montecarlo::ReportJson(report);
  EXPECT_EQ(j["pairs"][0]["outcomes"][1]["mcnemar_p"], 0.0625);
  EXPECT_EQ(j["configurations"][0]["by_fault_size"][0]["pod"]["a50_min_step"], nullptr);
  EXPECT_EQ(j["min_step"]["size_unit"], "physical");
  EXPECT_EQ(rocketsim::montecarlo::ReportJson(rocketsim::montecarlo::ReportFromJson(j)), j);
  const std::string table = rocketsim::montecarlo::CampaignTable(report);
  EXPECT_NE(table.find("paired comparisons"), std::string::npos);
  EXPECT_NE(table.find("POD fit (n 5): none (perfect separation"), std::string::npos) << table;
  std::remove(path.c_str());
}

// With `mission` and `fly: each`, the bins' mission success counts each configuration's own
// flown faulty runs, and the pairs compare mission success over the runs both flew:
//   run  fault        size  ls  off (mission_success; both detect nothing here)
//   0-3  accel step   0.5, 0.6, 2, 5   1 1 1 1 / 0 1 0 0
//   4-5  none                          1 1 / 1 1
TEST(CampaignSizes, MissionSuccessBySizeAndPaired) {
  const Campaign c = ParseCampaign(R"(name: mission_sizes
scenario: orbit_insertion
set: ["duration_s=380", "navigation.csv=false", "fdi.csv=false"]
runs: 6
seed: 5
faults:
  probability: 1.0
  channels: [accel]
  sensors: [3, 3]
  types: [step]
  onset_s: [250, 250]
  size: {unit: min_step, range: [0.3, 30]}
  size_bins_min_step: [0.3, 1, 3, 10]
configurations:
  - {name: ls, decide: compensated, regressor: ls}
  - {name: off, enabled: false}
fly: each
mission: {perigee_alt_km: 5, apogee_alt_km: 5, inclination_deg: 0.05}
)",
                                   "mission_sizes.yaml", 0, {});
  const std::string path = "/tmp/rocketsim_sizes_mission_" + std::to_string(::getpid()) + ".csv";
  std::ofstream f(path);
  f << rocketsim::montecarlo::CampaignRunsHeader(c) << "\n";
  const char* sizes[4] = {"0.5", "0.6", "2", "5"};
  const int off_success[4] = {0, 1, 0, 0};
  for (int i = 0; i < 6; ++i) {
    for (const char* cfg : {"ls", "off"}) {
      std::map<std::string, std::string> cells = {
          {"run", std::to_string(i)}, {"config", cfg}, {"seed", "1"}, {"flown", "1"}};
      const bool ls = std::string(cfg) == "ls";
      cells["mission_success"] = i >= 4 || ls || off_success[i] ? "1" : "0";
      cells["inserted"] = "1";
      cells["insertion_by"] = "guidance";
      cells["orbit_status"] = "reached";
      for (const char* k : {"perigee_err_m", "apogee_err_m", "inclination_err_deg",
                            "plane_angle_deg", "raan_err_deg", "margin_dv_m_s"})
        cells[k] = "0";
      if (i < 4) {
        cells["fault"] = "1";
        cells["fault_channel"] = "accel";
        cells["fault_sensor"] = "3";
        cells["fault_type"] = "step";
        cells["onset_s"] = "250";
        cells["fault_size_min_step"] = sizes[i];
      } else {
        cells["fault"] = "0";
      }
      f << Line(c, cells);
    }
  }
  f.close();
  const auto report = rocketsim::montecarlo::SummarizeCampaign(c, path);
  const auto& ls = report.configurations[0].by_fault_size.at(0);
  const auto& off = report.configurations[1].by_fault_size.at(0);
  ASSERT_TRUE(ls.bins[0].mission_success);
  EXPECT_EQ(ls.bins[0].mission_success->k, 2);
  EXPECT_EQ(ls.bins[0].mission_success->n, 2);
  EXPECT_EQ(off.bins[0].mission_success->k, 1);
  EXPECT_EQ(off.bins[1].mission_success->k, 0);
  EXPECT_EQ(off.bins[2].mission_success->n, 1);
  ASSERT_EQ(report.pairs.size(), 1u);
  const auto& outcomes = report.pairs[0].outcomes;
  auto outcome = [&](const std::string& name) {
    for (const auto& o : outcomes)
      if (o.outcome == name) return o;
    ADD_FAILURE() << name;
    return rocketsim::montecarlo::PairedOutcome{};
  };
  const auto all = outcome("mission_success");
  EXPECT_EQ(all.n, 6);
  EXPECT_EQ(all.a_only, 3);
  EXPECT_EQ(all.b_only, 0);
  EXPECT_DOUBLE_EQ(all.p_value, 0.25);
  // The same over each channel drawn (here accelerometer faults only) and fault-free.
  const auto accel = outcome("mission_success_accel_faults");
  EXPECT_EQ(accel.n, 4);
  EXPECT_EQ(accel.a_only, 3);
  EXPECT_DOUBLE_EQ(accel.p_value, 0.25);
  const auto free = outcome("mission_success_fault_free");
  EXPECT_EQ(free.n, 2);
  EXPECT_EQ(free.a_only + free.b_only, 0);
  std::remove(path.c_str());
}
