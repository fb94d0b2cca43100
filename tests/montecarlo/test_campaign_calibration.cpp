// Thresholds calibrated to a false-alarm budget (campaign_calibration.h), on campaigns whose
// statistics are known: on ideal sensors (white noise only) the raw parity statistic FD of
// the 6-sensor set is chi-square with 3 degrees of freedom, independently from sample to
// sample, so the share of samples above T is 1 - F(T) and a flight of n samples has any
// sample above T with probability 1 - F(T)^n (F the chi-square(3) CDF). The file's budget
// keys, their rules, and a calibration independent of the job count.
#include <gtest/gtest.h>

#include <boost/math/distributions/beta.hpp>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "campaign_test_util.h"
#include "input/yaml_reader.h"
#include "montecarlo/campaign_file.h"
#include "montecarlo/stats.h"

namespace {

using rocketsim::input::InputError;
using rocketsim::montecarlo::WilsonInterval;
using namespace rocketsim::testing_util;

// Ideal sensors, raw GLT decisions with 1-of-1 persistence, no faults.
std::string IdealCampaign(const std::string& name, double duration_s, long runs,
                          const std::string& calibration,
                          const std::string& config = "{name: raw, decide: raw}") {
  return "name: " + name +
         "\n"
         "scenario: paper_no_fault\n"
         "set: [\"duration_s=" +
         std::to_string(duration_s) +
         "\", \"navigation.csv=false\", \"fdi.csv=false\", \"imu.gyro.model=ideal\",\n"
         "      \"imu.gyro.noise_1sigma_deg_h=0.01\", \"imu.accel.model=ideal\",\n"
         "      \"imu.accel.noise_1sigma_g=5e-6\"]\n"
         "runs: " +
         std::to_string(runs) +
         "\n"
         "seed: 21\n"
         "configurations:\n"
         "  - " +
         config + "\nfly: raw\n" + calibration;
}

double ChiTail(double t) {
  return boost::math::cdf(boost::math::complement(boost::math::chi_squared(3.0), t));
}

nlohmann::json RunCampaign(const std::string& tag, const std::string& text, int jobs = 2) {
  const std::string out = ScratchPath(tag + "_out");
  const std::string log = ScratchPath(tag + "_log");
  EXPECT_EQ(RunRocketsim("montecarlo " + WriteYaml(tag, text) + " --jobs " + std::to_string(jobs) +
                             " --out " + out,
                         log),
            0)
      << ReadText(log);
  return nlohmann::json::parse(ReadText(out + "/summary.json"));
}

// Per sample: the calibrated threshold's true exceedance probability lies where the
// calibration counts put it (99.9 % Wilson bounds: at most floor(a n) of n samples at or
// above T, more than that at or above the grid edge below T, T / 10^(1/50)), and the runs
// flown at it exceed it at that probability (99.9 % Wilson interval of their samples). The
// runs do not isolate: after an isolation the 5-sensor statistic has 2 degrees of freedom
// and exceeds the same threshold less often (the budget is then met with room to spare).
TEST(CampaignCalibration, PerSampleBudgetMatchesTheChiSquareTail) {
  const double a = 0.01;
  const nlohmann::json s = RunCampaign(
      "per_sample",
      IdealCampaign("cal_sample", 20.0, 4, "calibration: {runs: 4, false_alarm_per_sample: 0.01}\n",
                    "{name: raw, decide: raw, isolation: false}"));
  const nlohmann::json& cal = s["configurations"][0]["calibration"];
  ASSERT_TRUE(cal.is_object());
  EXPECT_EQ(cal["budget"], "per_sample");
  ASSERT_EQ(cal["thresholds"].size(), 2u);
  for (const auto& t : cal["thresholds"]) {
    SCOPED_TRACE(t["channel"].get<std::string>());
    const double T = t["threshold"].get<double>();
    const long n = t["calibration_samples"].get<long>();
    EXPECT_EQ(n, 4 * 2000);
    const long k = static_cast<long>(std::floor(a * static_cast<double>(n)));
    EXPECT_LE(t["calibration_exceed"].get<long>(), k);
    EXPECT_LE(ChiTail(T), WilsonInterval(k, n, 0.999).hi) << "T " << T;
    EXPECT_GE(ChiTail(T / std::pow(10.0, 1.0 / 50.0)), WilsonInterval(k + 1, n, 0.999).lo)
        << "T " << T;
    const auto& got =
        cal[t["channel"] == "gyro" ? "achieved_per_sample_gyro" : "achieved_per_sample_accel"];
    const auto w = WilsonInterval(got["k"].get<long>(), got["n"].get<long>(), 0.999);
    EXPECT_EQ(got["n"].get<long>(), 4 * 2000);
    EXPECT_GE(ChiTail(T), w.lo) << got;
    EXPECT_LE(ChiTail(T), w.hi) << got;
  }
}

// Per mission: budget 0.1 over two channels, 0.05 each; with N = 59 flights the threshold is
// the r = 57th smallest of the flights' peaks, so its coverage u = F(T)^n (the probability
// that a flight's peak stays at or below T) is Beta(r, N + 1 - r) distributed (order
// statistics of a continuous law): it must lie within that law's central 99.9 %. The runs
// flown at both thresholds then have any alarm with probability 1 - u_gyro u_accel, which
// their 99.9 % Wilson interval must contain.
TEST(CampaignCalibration, PerMissionBudgetIsAnOrderStatisticOfThePeaks) {
  const nlohmann::json s = RunCampaign(
      "per_mission", IdealCampaign("cal_mission", 10.0, 80,
                                   "calibration: {runs: 59, false_alarm_per_mission: 0.1}\n"));
  const nlohmann::json& cal = s["configurations"][0]["calibration"];
  ASSERT_TRUE(cal.is_object());
  const boost::math::beta_distribution<double> coverage(57.0, 3.0);
  double u_all = 1.0;
  for (const auto& t : cal["thresholds"]) {
    SCOPED_TRACE(t["channel"].get<std::string>());
    EXPECT_EQ(t["calibration_flights"].get<long>(), 59);
    const double n = static_cast<double>(t["calibration_samples"].get<long>()) / 59.0;
    EXPECT_EQ(n, 1000.0);
    const double u = std::pow(1.0 - ChiTail(t["threshold"].get<double>()), n);
    EXPECT_GE(u, boost::math::quantile(coverage, 0.0005));
    EXPECT_LE(u, boost::math::quantile(coverage, 0.9995));
    // At most 2 of the 59 peaks above the threshold (59 - 57).
    EXPECT_LE(t["calibration_exceed"].get<long>(), 2);
    u_all *= u;
  }
  const auto& got = cal["achieved_per_mission"];
  EXPECT_EQ(got["n"].get<long>(), 80);
  const auto w = WilsonInterval(got["k"].get<long>(), got["n"].get<long>(), 0.999);
  EXPECT_GE(1.0 - u_all, w.lo) << got;
  EXPECT_LE(1.0 - u_all, w.hi) << got;
}

// The calibration flights and the thresholds are a pure function of the campaign: one job
// and two give the same calibration.csv (rows sorted) and summary.json; --resume of a
// finished campaign flies no calibration flight again.
TEST(CampaignCalibration, IndependentOfJobsAndKeptOnResume) {
  const std::string text =
      IdealCampaign("cal_jobs", 5.0, 3, "calibration: {runs: 5, false_alarm_per_sample: 0.02}\n");
  const std::string file = WriteYaml("jobs", text);
  const std::string one = ScratchPath("jobs_1"), two = ScratchPath("jobs_2");
  ASSERT_EQ(RunRocketsim("montecarlo " + file + " --jobs 1 --out " + one), 0);
  ASSERT_EQ(RunRocketsim("montecarlo " + file + " --jobs 2 --out " + two), 0);
  auto sorted = [](const std::string& path) {
    std::vector<std::string> lines;
    std::istringstream in(ReadText(path));
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    std::sort(lines.begin(), lines.end());
    return lines;
  };
  EXPECT_EQ(sorted(one + "/calibration.csv"), sorted(two + "/calibration.csv"));
  EXPECT_EQ(sorted(one + "/calibration.csv").size(), 6u);
  EXPECT_EQ(ReadText(one + "/summary.json"), ReadText(two + "/summary.json"));
  const std::string before = ReadText(one + "/calibration.csv");
  const std::string log = ScratchPath("jobs_log");
  ASSERT_EQ(RunRocketsim("montecarlo " + file + " --resume --out " + one, log), 0);
  EXPECT_NE(ReadText(log).find("5 already done"), std::string::npos) << ReadText(log);
  EXPECT_EQ(ReadText(one + "/calibration.csv"), before);
  EXPECT_EQ(ReadText(one + "/summary.json"), ReadText(two + "/summary.json"));
}

// `run --campaign C --index i --calibration DIR/calibration.csv` flies run i at the thresholds
// the campaign calibrated: its detection and isolation are the campaign's row's.
TEST(CampaignCalibration, RunAloneFliesTheCalibratedThresholds) {
  const std::string campaign =
      std::string(ROCKETSIM_SOURCE_DIR) + "/tests/montecarlo/data/small_calibrated.yaml";
  const std::string dir = ScratchPath("alone");
  ASSERT_EQ(RunRocketsim("montecarlo " + campaign + " --jobs 2 --out " + dir), 0);
  long checked = 0;
  for (const auto& row : CsvRows(ReadText(dir + "/runs.csv"))) {
    if (row.at("config") != "ls" || row.at("fault") != "1" || row.at("detected") != "1") continue;
    SCOPED_TRACE("run " + row.at("run"));
    const std::string out = ScratchPath("alone_" + row.at("run"));
    ASSERT_EQ(RunRocketsim("run --campaign " + campaign + " --index " + row.at("run") +
                           " --calibration " + dir + "/calibration.csv --out " + out),
              0);
    const nlohmann::json s = nlohmann::json::parse(ReadText(out + "/summary.json"));
    const nlohmann::json& f = s["faults"][0]["compensated"];
    EXPECT_DOUBLE_EQ(f["detected_s"].get<double>(), std::stod(row.at("detected_s")));
    const nlohmann::json& iso = s["faults"][0]["isolation"];
    EXPECT_EQ(iso.is_null() ? 0 : iso["sensor"].get<int>(), std::stoi(row.at("isolated_sensor")));
    ++checked;
  }
  EXPECT_GE(checked, 3);
  // A campaign that calibrates nothing has no calibration to give.
  EXPECT_EQ(RunRocketsim("run --campaign fdi_rates --index 0 --calibration " + dir +
                         "/calibration.csv --out " + ScratchPath("alone_none")),
            2);
}

// Budget keys: where they may be given and what they need, each error at its file and line.
TEST(CampaignCalibration, BudgetRulesNameTheirKey) {
  struct Case {
    std::string tail, key, rule;
  };
  const std::string base = IdealCampaign("cal_bad", 5.0, 2, "");
  const std::vector<Case> cases = {
      {"calibration: {runs: 10, false_alarm_per_mission: 0.1}\n", "calibration.runs",
       "needs at least 19 calibration flights"},
      {"calibration: {runs: 10, false_alarm_per_mission: 0.1, false_alarm_per_sample: 0.1}\n",
       "calibration.false_alarm_per_sample", "give one budget"},
      {"calibration: {runs: 10}\n", "calibration", "states no budget"},
      {"calibration: {runs: 10, false_alarm_per_sample: 0.7}\n",
       "calibration.false_alarm_per_sample", "(0, 0.5]"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.tail);
    try {
      rocketsim::montecarlo::LoadCampaign(WriteYaml("bad", base + c.tail));
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(e.key().find(c.key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.rule), std::string::npos) << e.what();
      EXPECT_GT(e.line(), 0);
    }
  }
  // A configuration's own budget needs the campaign's calibration flights.
  std::string own = base;
  own.replace(own.find("{name: raw, decide: raw}"), 24,
              "{name: raw, decide: raw, false_alarm_per_mission: 0.1}");
  try {
    rocketsim::montecarlo::LoadCampaign(WriteYaml("own", own));
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs the campaign's calibration section"),
              std::string::npos)
        << e.what();
    EXPECT_EQ(e.line(), 9);
  }
}

}  // namespace
