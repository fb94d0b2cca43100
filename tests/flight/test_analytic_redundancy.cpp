// Analytic redundancy in flight (fdi/model_residuals.h, flight/fdi_loop.h): the normalised
// model residuals of a fault-free dispersed flight against their stated distribution and
// design false-alarm rate, isolation by the model at 4 trusted sensors and detection and
// isolation at 3 on scripted gyro faults, and the switch off leaving every file unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../dynamics/nesc_csv.h"
#include "flight/runner.h"
#include "scenarios/loader.h"

namespace {

using rocketsim::flight::Scenario;
using rocketsim::scenarios::LoadScenarioFile;
namespace fs = std::filesystem;

std::string Fly(const Scenario& s, const std::string& tag) {
  rocketsim::flight::RunOptions opt;
  opt.out_dir = (fs::temp_directory_path() / ("rocketsim_test_ar_" + tag)).string();
  fs::remove_all(opt.out_dir);
  const auto r = rocketsim::flight::RunScenario(s, opt);
  EXPECT_TRUE(r.ok) << r.reason;
  return opt.out_dir;
}

// The file without its comment line (run id, start time, scenario hash).
std::string Body(const std::string& path) {
  std::ifstream in(path);
  std::string body;
  for (std::string l; std::getline(in, l);) {
    if (l.find("run_id=") == std::string::npos) body += l + "\n";
  }
  return body;
}

std::vector<std::string> EventLines(const std::string& dir) {
  std::ifstream in(dir + "/events.csv");
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) {
    if (l.find("fdi_") != std::string::npos) v.push_back(l);
  }
  return v;
}

// Wilson score interval at 99.9 % for k of n.
std::pair<double, double> Wilson(double k, double n) {
  const double z = 3.2905, p = k / n, d = 1 + z * z / n;
  const double c = (p + z * z / (2 * n)) / d;
  const double h = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d;
  return {c - h, c + h};
}

TEST(AnalyticRedundancy, SwitchOffLeavesEveryFileUnchanged) {
  Scenario a = LoadScenarioFile("paper_gyro_step");
  Scenario b =
      LoadScenarioFile("paper_gyro_step", {"fdi.gyro.analytic=off", "fdi.accel.analytic=off"});
  a.duration_s = b.duration_s = 60.0;
  const std::string da = Fly(a, "nokey"), db = Fly(b, "off");
  int compared = 0;
  for (const auto& e : fs::directory_iterator(da)) {
    const std::string name = e.path().filename().string();
    if (name == "summary.json") continue;  // run id and wall time differ
    ASSERT_TRUE(fs::exists(db + "/" + name)) << name;
    EXPECT_TRUE(Body(da + "/" + name) == Body(db + "/" + name)) << name;
    ++compared;
  }
  EXPECT_GE(compared, 3);
  std::ifstream sa(da + "/summary.json"), sb(db + "/summary.json");
  nlohmann::json ja, jb;
  sa >> ja;
  sb >> jb;
  EXPECT_EQ(ja.at("fdi"), jb.at("fdi"));
  EXPECT_FALSE(ja.at("fdi").dump().find("analytic") != std::string::npos);
  fs::remove_all(da);
  fs::remove_all(db);
}

// A dispersed fault-free flight with another seed than the calibration's (1-3): the
// normalised residuals are centred, within the unit sd the calibration gives at most, and
// exceed the threshold at the design rate 1e-3 (on non-overlapping windows, the test's
// independent samples).
TEST(AnalyticRedundancy, FaultFreeResidualsHaveTheirDesignFalseAlarmRate) {
  Scenario s = LoadScenarioFile(
      "analysis_base", {"fdi.gyro.analytic=isolate", "fdi.accel.analytic=isolate", "seed=4"});
  const std::string d = Fly(s, "faultfree");
  for (const char* ch : {"gyro", "accel"}) {
    const auto csv = rocketsim::test::ReadCsv(d + "/fdi_" + ch + ".csv");
    const double thr = csv.Col("model_threshold")[0];
    EXPECT_NEAR(thr, 10.8276, 1e-3);  // chi^2(1), 1 - 1e-3
    double sum = 0, sum2 = 0, n = 0, k = 0, nw = 0;
    for (int j = 1; j <= 6; ++j) {
      const auto& nu = csv.Col("model_nu_" + std::to_string(j));
      for (std::size_t i = 0; i < nu.size(); ++i) {
        sum += nu[i];
        sum2 += nu[i] * nu[i];
        ++n;
        if (i % 10 == 9) {  // the last tick of each 0.1 s window
          k += nu[i] * nu[i] > thr;
          ++nw;
        }
      }
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    EXPECT_LT(std::abs(mean), 0.2) << ch;
    EXPECT_GT(sd, 0.2) << ch;
    EXPECT_LT(sd, 1.2) << ch;
    const auto [lo, hi] = Wilson(k, nw);
    EXPECT_LE(lo, 1e-3) << ch << ": " << k << " of " << nw;
    EXPECT_GE(hi, 1e-3) << ch << ": " << k << " of " << nw;
  }
  fs::remove_all(d);
}

// Two early gyro steps (isolated by parity) leave 4 sensors; a 1 deg/s step on gyro 3 at
// 200 s is isolated by the model, a 1 deg/s step on gyro 4 at 250 s is detected and
// isolated by the model at 3 sensors (navigation then coasts on the onboard model).
Scenario ScriptedGyroFaults(double step_rad_s, const char* mode) {
  Scenario s = LoadScenarioFile("analysis_base", {std::string("fdi.gyro.analytic=") + mode});
  const double deg_h = 4.84813681109536e-6;
  auto step = [](int sensor, double onset, double mag) {
    rocketsim::sensors::FaultSpec f;
    f.kind = rocketsim::sensors::SensorKind::Gyro;
    f.sensor_index = sensor;
    f.onset_s = onset;
    f.magnitude = mag;
    return f;
  };
  s.imu->faults = {step(0, 10.0, 50 * deg_h), step(1, 12.0, 50 * deg_h), step(2, 200.0, step_rad_s),
                   step(3, 250.0, step_rad_s)};
  s.duration_s = 260.0;
  return s;
}

TEST(AnalyticRedundancy, ModelIsolatesAtFourAndDetectsAtThree) {
  const double deg = 0.017453292519943295;
  const std::string d = Fly(ScriptedGyroFaults(1.0 * deg, "detect_and_isolate"), "scripted");
  const std::vector<std::string> ev = EventLines(d);
  auto find = [&](const std::string& s) {
    for (const auto& l : ev) {
      if (l.find(s) != std::string::npos) return std::stod(l.substr(0, l.find(',')));
    }
    return -1.0;
  };
  const double iso3 = find("fdi_isolation,gyro sensor 3 by model");
  EXPECT_GE(iso3, 200.0);
  EXPECT_LT(iso3, 200.5);
  const double det4 = find("fdi_alarm,gyro model");
  EXPECT_GE(det4, 250.0);
  EXPECT_LT(det4, 250.5);
  EXPECT_GE(find("fdi_isolation,gyro sensor 4 by model"), det4);
  EXPECT_LT(find("fdi_isolation,gyro sensor 2,"), 0.0);  // parity's has no " by model"
  std::ifstream in(d + "/summary.json");
  nlohmann::json j;
  in >> j;
  const nlohmann::json& st = j.at("fdi").at("gyro");
  EXPECT_EQ(st.at("analytic"), "detect_and_isolate");
  EXPECT_EQ(st.at("isolations_by_model"), 2);
  EXPECT_EQ(st.at("n_trusted"), 2);
  EXPECT_EQ(st.at("excluded_sensors"), nlohmann::json({1, 2, 3, 4}));
  EXPECT_FALSE(j.at("fdi").at("accel").contains("analytic"));  // off on that channel
  const auto csv = rocketsim::test::ReadCsv(d + "/fdi_gyro.csv");
  int by_model = 0;
  for (double v : csv.Col("decided_by")) by_model += v == 2.0;
  EXPECT_EQ(by_model, 2);
  fs::remove_all(d);
}

// isolate: at 3 sensors the model does not decide; a 0.5 deg/s step at 4 sensors stays
// undecided (it does not stand out within the hold) and nothing good is excluded.
TEST(AnalyticRedundancy, IsolateModeStopsAtThreeAndSmallFaultsStayUndecided) {
  const double deg = 0.017453292519943295;
  const std::string d = Fly(ScriptedGyroFaults(0.5 * deg, "isolate"), "undecided");
  const std::vector<std::string> ev = EventLines(d);
  int by_model = 0, undecided = 0;
  for (const auto& l : ev) {
    by_model += l.find("by model") != std::string::npos;
    undecided += l.find("fdi_undecided") != std::string::npos;
  }
  EXPECT_EQ(by_model, 0);
  EXPECT_GE(undecided, 1);
  fs::remove_all(d);
}

}  // namespace
