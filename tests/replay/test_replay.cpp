// rocketsim fdi replay: a flight's imu.csv replayed with its scenario gives the flight's FDI
// exactly; a replay configuration of its own on synthetic white noise gives the analytic
// chi-square false-alarm rate and isolates a large step at once; bad data and
// configurations are refused with file, line, column and rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "fdi/design.h"
#include "flight/runner.h"
#include "input/yaml_reader.h"
#include "replay/replay.h"
#include "sensors/geometry.h"
#include "tests/apps/cli_support.h"

namespace rocketsim::replay {
namespace {

namespace fs = std::filesystem;
using test::ReadFile;

// The file without its '#' lines (the run id differs between a flight and its replay).
std::string Body(const fs::path& p) {
  std::istringstream in(ReadFile(p));
  std::string out, line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '#') continue;
    out += line + "\n";
  }
  return out;
}

// events.csv rows of the FDI (fdi_alarm, fdi_isolation, fdi_reconfiguration).
std::string FdiEvents(const fs::path& p) {
  std::istringstream in(Body(p));
  std::string out, line;
  while (std::getline(in, line)) {
    if (line.find(",fdi_") != std::string::npos) out += line + "\n";
  }
  return out;
}

class Replay : public test::Cli {};

// Flies `scenario` (shortened, imu.csv on) and replays its imu.csv with the same scenario.
void FlyAndReplay(const fs::path& dir, const std::string& scenario,
                  const std::vector<std::string>& sets) {
  std::vector<std::string> all = {"duration_s=45", "imu.csv=true", "fdi.csv=true"};
  all.insert(all.end(), sets.begin(), sets.end());
  const flight::Scenario s = scenarios::LoadScenarioFile(scenario, all);
  flight::RunOptions ro;
  ro.out_dir = (dir / "flight").string();
  ASSERT_TRUE(flight::RunScenario(s, ro).ok);
  const ReplayConfig c = LoadReplayConfig(scenario, all);
  const ReplayData d = ReadReplayData((dir / "flight" / "imu.csv").string(), c);
  ReplayOptions o;
  o.out_dir = (dir / "replay").string();
  ASSERT_TRUE(RunReplay(c, d, o).ok);
}

void ExpectSameFdi(const fs::path& dir, bool gyro, bool accel) {
  for (const auto& [name, on] :
       {std::pair{"fdi_gyro.csv", gyro}, std::pair{"fdi_accel.csv", accel}}) {
    ASSERT_EQ(fs::exists(dir / "flight" / name), on) << name;
    ASSERT_EQ(fs::exists(dir / "replay" / name), on) << name;
    if (!on) continue;
    const std::string a = Body(dir / "flight" / name), b = Body(dir / "replay" / name);
    EXPECT_GT(a.size(), 100000u) << name;
    EXPECT_TRUE(a == b) << name << " differs between the flight and its replay";
  }
  const std::string ev = FdiEvents(dir / "flight" / "events.csv");
  EXPECT_EQ(ev, FdiEvents(dir / "replay" / "events.csv"));
  const auto flight = nlohmann::json::parse(ReadFile(dir / "flight" / "summary.json"));
  const auto replay = nlohmann::json::parse(ReadFile(dir / "replay" / "summary.json"));
  nlohmann::json faults = flight["faults"];
  ASSERT_FALSE(faults.empty());
  for (auto& f : faults) {
    const auto& nav = f["navigation_error_at_detection"];
    EXPECT_FALSE(nav["raw"].is_null() && nav["compensated"].is_null())
        << "the flight detected the fault";
    f["navigation_error_at_detection"] = {{"raw", nullptr},
                                          {"compensated", nullptr}};  // no navigation in a replay
  }
  EXPECT_EQ(replay["faults"], faults);
  EXPECT_EQ(replay["false_alarms"], flight["false_alarms"]);
  EXPECT_EQ(replay["fdi"], flight["fdi"]);
}

TEST_F(Replay, FlightImuCsvGivesTheFlightsFdiExactly) {
  // The paper's 0.5 mg accelerometer step at 30 s: detected, isolated, reconfigured.
  FlyAndReplay(dir_, "paper_accel_step", {});
  ExpectSameFdi(dir_, true, true);
  const auto replay = nlohmann::json::parse(ReadFile(dir_ / "replay" / "summary.json"));
  ASSERT_EQ(replay["channels"]["accel"]["isolations"].size(), 1u);
  EXPECT_EQ(replay["channels"]["accel"]["isolations"][0]["sensor"], 1);
  EXPECT_EQ(replay["channels"]["accel"]["trusted_sets"].back()["trusted_mask"], 62);
  EXPECT_EQ(replay["data"]["rows"], 4500);
}

TEST_F(Replay, FlightWithRawDecisionPersistenceAndExclusionReplaysExactly) {
  // Other decision paths: the gyro step, raw GLT with 3-of-5 persistence, a sensor
  // excluded from the start on the accelerometers.
  FlyAndReplay(
      dir_, "paper_gyro_step",
      {"fdi.gyro.decide=raw", "fdi.gyro.persistence={m: 3, n: 5}", "fdi.accel.exclude=[4]"});
  ExpectSameFdi(dir_, true, true);
  const auto replay = nlohmann::json::parse(ReadFile(dir_ / "replay" / "summary.json"));
  EXPECT_EQ(replay["fdi"]["accel"]["excluded_sensors"], nlohmann::json::array({4}));
  EXPECT_GE(replay["channels"]["gyro"]["isolations"].size(), 1u);
}

// A replay configuration of its own: dodecahedron, ideal sensors but for white noise.
std::string ConfigText(double pfa, const std::string& samples = "rate") {
  std::ostringstream c;
  c << "name: synthetic\nsamples: " << samples << "\n"
    << "imu:\n  rate_hz: 100\n  gyro: {model: ideal, noise_1sigma_deg_h: 0.01}\n"
    << "  accel: {model: ideal, noise_1sigma_g: 5.0e-6}\n"
    << "fdi:\n  gyro: {enabled: false}\n  accel: {decide: raw, pfa: " << pfa << "}\n";
  return c.str();
}

// Accelerometer samples: a constant specific force, white noise of sigma, and a step of
// `step` on sensor `faulty` (1-based) from sample `onset` on.
std::string SyntheticData(long rows, double sigma, int faulty, long onset, double step,
                          double scale = 1.0) {
  const sensors::MatN3 H = sensors::DodecahedronAxes();
  const Eigen::Vector3d f(1.0, -0.5, 9.0);
  std::mt19937_64 rng(42);
  std::normal_distribution<double> n(0.0, sigma);
  std::ostringstream out;
  out.precision(17);
  out << "t_s";
  for (int i = 1; i <= 6; ++i) out << ",accel_" << i << (scale == 1.0 ? "_m_s2" : "_m_s");
  out << "\n";
  for (long k = 1; k <= rows; ++k) {
    out << k * 0.01;
    for (int i = 0; i < 6; ++i) {
      double z = H.row(i).dot(f) + n(rng);
      if (i + 1 == faulty && k >= onset) z += step;
      out << ',' << z * scale;
    }
    out << "\n";
  }
  return out.str();
}

TEST_F(Replay, WhiteNoiseFalseAlarmRateIsThePfa) {
  // Fault-free white noise: FD ~ chi^2(3), so the per-sample raw alarm rate is pfa. With
  // pfa 0.02 and 20000 samples the count is binomial, sigma = sqrt(n p (1-p)) = 19.8; the
  // bound of 4 sigma fails a correct implementation with probability 6e-5.
  const double pfa = 0.02;
  const long n = 20000;
  const double sigma = 5.0e-6 * sensors::kG0;
  const fs::path cfg = Write("replay.yaml", ConfigText(pfa));
  const fs::path data = Write("data.csv", SyntheticData(n, sigma, 0, 0, 0.0));
  const ReplayConfig c = LoadReplayConfig(cfg.string());
  const ReplayResult r = RunReplay(c, ReadReplayData(data.string(), c), {false, ""});
  ASSERT_TRUE(r.ok) << r.reason;
  const long alarms = r.summary["channels"]["accel"]["alarm_samples"]["raw"].get<long>();
  const double expected = pfa * n, sd = std::sqrt(n * pfa * (1 - pfa));
  EXPECT_NEAR(static_cast<double>(alarms), expected, 4.0 * sd);
  EXPECT_EQ(r.summary["channels"]["accel"]["samples"], n);
}

TEST_F(Replay, LargeStepIsIsolatedOnItsFirstSampleFromIncrementsToo) {
  // A 40-sigma step on sensor 3 at sample 500: FD far above any threshold, FI points at 3.
  const double sigma = 5.0e-6 * sensors::kG0;
  for (const std::string form : {"rate", "increment"}) {
    const fs::path cfg = Write("replay_" + form + ".yaml", ConfigText(1e-6, form));
    const double scale = form == "rate" ? 1.0 : 0.01;  // increments: z * dt [m/s]
    const fs::path data =
        Write("data_" + form + ".csv", SyntheticData(1000, sigma, 3, 500, 40.0 * sigma, scale));
    const ReplayConfig c = LoadReplayConfig(cfg.string());
    const ReplayResult r = RunReplay(c, ReadReplayData(data.string(), c), {false, ""});
    ASSERT_TRUE(r.ok) << r.reason;
    const auto& iso = r.summary["channels"]["accel"]["isolations"];
    ASSERT_EQ(iso.size(), 1u) << form << ": " << iso.dump();
    EXPECT_EQ(iso[0]["sensor"], 3) << form;
    EXPECT_NEAR(iso[0]["t_s"].get<double>(), 5.0, 1e-9) << form;
    EXPECT_EQ(r.summary["fdi"]["accel"]["n_trusted"], 5) << form;
  }
}

TEST_F(Replay, DesignTablesSmallestStepIsDetectedAndIsolatedAsPredicted) {
  // rocketsim fdi design's numbers against the FDI itself: a step of the design table's
  // min_step (P_D 0.7 at pfa 1e-3, full dodecahedron) on sensor 4 of white-noise data,
  // isolation off so that every sample sees it. The per-sample raw detection rate must be
  // P_D and the per-sample argmax of FI_j (the fdi_accel.csv column argmax_fi) must be 4 as
  // often as the table's P(isolate) says. 20000 samples: binomial sigma <= 0.0035; the
  // bound of 4 sigma plus the table's own Monte Carlo error (20000 samples, <= 0.0035)
  // fails a correct implementation with probability below 1e-4.
  const double sigma = 5.0e-6 * sensors::kG0;
  fdi::DesignInput in;
  in.H = sensors::DodecahedronAxes();
  in.noise_sigma = sigma;
  in.pfa = 1e-3;
  in.pd = 0.7;
  in.max_isolations = 0;
  const fdi::SensorDesign row = fdi::DesignTable(in).front().rows[3];
  ASSERT_EQ(row.sensor, 4);
  const long n = 20000;
  const fs::path cfg = Write("replay.yaml", ConfigText(1e-3) + "");
  const fs::path data = Write("data.csv", SyntheticData(n, sigma, 4, 1, row.min_step));
  const ReplayConfig c = LoadReplayConfig(cfg.string(), {"fdi.accel.isolation=false"});
  ReplayOptions o;
  o.out_dir = (dir_ / "out").string();
  const ReplayResult r = RunReplay(c, ReadReplayData(data.string(), c), o);
  ASSERT_TRUE(r.ok) << r.reason;
  const double detected = r.summary["channels"]["accel"]["alarm_samples"]["raw"].get<double>() / n;
  const double tol = 4.0 * std::sqrt(0.25 / n) + 4.0 * std::sqrt(0.25 / in.mc_samples);
  EXPECT_NEAR(detected, 0.7, 4.0 * std::sqrt(0.21 / n));
  // argmax_fi from the CSV.
  std::istringstream csv(Body(dir_ / "out" / "fdi_accel.csv"));
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> header = test::Split(line, ',');
  const auto col = static_cast<std::size_t>(std::find(header.begin(), header.end(), "argmax_fi") -
                                            header.begin());
  ASSERT_LT(col, header.size());
  long rows = 0, on_4 = 0;
  while (std::getline(csv, line)) {
    ++rows;
    on_4 += test::Split(line, ',')[col] == "4";
  }
  ASSERT_EQ(rows, n);
  EXPECT_NEAR(static_cast<double>(on_4) / n, row.p_isolate, tol)
      << "table P(isolate) " << row.p_isolate;
  EXPECT_TRUE(r.summary["channels"]["accel"]["isolations"].empty());
}

// The message of the InputError that reading `data` with the configuration gives.
std::string DataError(const fs::path& cfg, const fs::path& data) {
  try {
    const ReplayConfig c = LoadReplayConfig(cfg.string());
    (void)ReadReplayData(data.string(), c);
  } catch (const input::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST_F(Replay, BadDataIsRefusedWithLineColumnAndRule) {
  const fs::path cfg = Write("replay.yaml", ConfigText(1e-6));
  const std::string good = SyntheticData(5, 1e-4, 0, 0, 0.0);
  std::vector<std::string> lines = test::Lines(good);
  auto with_row = [&](int row, const std::string& text) {  // row 1 = first sample (line 2)
    std::vector<std::string> l = lines;
    l[static_cast<std::size_t>(row)] = text;
    std::string s;
    for (const auto& x : l) s += x + "\n";
    return s;
  };
  struct Case {
    std::string name, text, expect;
  };
  const std::vector<Case> cases = {
      {"nonmonotone", with_row(3, "0.01,1,2,3,4,5,6"),
       "data.csv:4: column 't_s': time must increase"},
      {"gap", with_row(3, "0.05,1,2,3,4,5,6"), "data.csv:4: column 't_s': time step 0.03 s"},
      {"nan", with_row(2, "0.02,1,2,nan,4,5,6"),
       "data.csv:3: column 'accel_3_m_s2': non-finite sample 'nan'"},
      {"empty", with_row(2, "0.02,1,2,,4,5,6"),
       "data.csv:3: column 'accel_3_m_s2': missing sample (empty field)"},
      {"text", with_row(2, "0.02,1,2,x,4,5,6"),
       "data.csv:3: column 'accel_3_m_s2': 'x' is not a number"},
      {"fields", with_row(2, "0.02,1,2,3,4,5"),
       "data.csv:3: document: the row has 6 fields, the header (line 1) 7"},
      {"missing",
       "t_s,accel_1_m_s2,accel_2_m_s2,accel_3_m_s2,accel_4_m_s2,accel_5_m_s2\n0.01,1,2,3,4,5\n",
       "data.csv:1: column 'accel_6_m_s2': missing: the configuration has 6 accel axes "
       "(imu.accel_axes), the data 5"},
      {"extra",
       "t_s,accel_1_m_s2,accel_2_m_s2,accel_3_m_s2,accel_4_m_s2,accel_5_m_s2,accel_6_m_s2,accel_7_"
       "m_s2\n",
       "data.csv:1: column 'accel_7_m_s2': the configuration has 6 accel axes"},
      {"form", "t_s,accel_1_m_s,accel_2_m_s\n",
       "column 'accel_1_m_s': the data gives increments but the configuration "
       "says samples: rate"},
      {"no_time", "accel_1_m_s2\n", "data.csv:1: column 't_s': missing"},
      {"huge_index",
       "t_s,accel_1_m_s2,accel_2_m_s2,accel_3_m_s2,accel_4_m_s2,accel_5_m_s2,accel_6_m_s2,accel_"
       "99999999999999_m_s2\n",
       "data.csv:1: column 'accel_99999999999999_m_s2': the configuration has 6 accel axes"},
      {"binary",
       std::string(
           "t_s,accel_1_m_s2,accel_2_m_s2,accel_3_m_s2,accel_4_m_s2,accel_5_m_s2,accel_6_m_s2\n") +
           "0.01,1,2,\x01\xff,4,5,6\n",
       "data.csv:2: column 'accel_3_m_s2': '\\x01\\xff' is not a number"},
      {"flag",
       "t_s,accel_1_m_s2,accel_2_m_s2,accel_3_m_s2,accel_4_m_s2,accel_5_m_s2,accel_6_m_s2,accel_1_"
       "fault,"
       "accel_2_fault,accel_3_fault,accel_4_fault,accel_5_fault,accel_6_fault\n0.01,1,2,3,4,5,6,0,"
       "0,2,0,0,0\n",
       "data.csv:2: column 'accel_3_fault': must be 0 or 1, not '2'"},
      {"no_rows",
       "# a "
       "comment\nt_s,accel_1_m_s2,accel_2_m_s2,accel_3_m_s2,accel_4_m_s2,accel_5_m_s2,accel_6_m_"
       "s2\n",
       "data.csv:2: document: no samples after the header"},
  };
  for (const Case& c : cases) {
    const fs::path data = Write("data.csv", c.text);
    const std::string err = DataError(cfg, data);
    EXPECT_NE(err.find(c.expect), std::string::npos) << c.name << ": " << err;
  }
}

TEST_F(Replay, RegressorsThatNeedAFlightAreRefused) {
  const fs::path cfg = Write("replay.yaml", ConfigText(1e-6) + "");
  try {
    (void)LoadReplayConfig(cfg.string(), {"fdi.accel.regressor=model"});
    ADD_FAILURE() << "model accepted";
  } catch (const input::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'fdi.accel.regressor': 'model' needs a flight"),
              std::string::npos)
        << e.what();
  }
  // In a file the line is named.
  const fs::path cfg2 =
      Write("truth.yaml", "name: t\nimu: {rate_hz: 100}\nfdi:\n  accel:\n    regressor: truth\n");
  try {
    (void)LoadReplayConfig(cfg2.string());
    ADD_FAILURE() << "truth accepted";
  } catch (const input::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "truth.yaml:5: key 'fdi.accel.regressor': 'truth' needs a flight"),
              std::string::npos)
        << e.what();
  }
  // A scenario's keys are not a replay configuration's: an unknown key names the valid ones.
  const fs::path cfg3 =
      Write("bad.yaml", "name: t\nimu: {rate_hz: 100, position_m: [0, 0, 0]}\nfdi: {accel: {}}\n");
  try {
    (void)LoadReplayConfig(cfg3.string());
    ADD_FAILURE() << "position_m accepted";
  } catch (const input::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:2: key 'imu.position_m': unknown key"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(Replay, CommandLineWritesNothingOnBadInputAndReplaysGoodInput) {
  Write("replay.yaml", ConfigText(1e-6));
  Write("bad.csv", "t_s,accel_1_m_s2\n0.01,1\n");
  const test::Result bad = Run("fdi replay bad.csv --config replay.yaml --out out");
  EXPECT_EQ(bad.status, 2) << test::Describe(bad);
  EXPECT_NE(bad.err.find("rocketsim: error: bad.csv:1: column 'accel_2_m_s2': missing"),
            std::string::npos)
      << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  Write("data.csv", SyntheticData(300, 5.0e-6 * sensors::kG0, 2, 100, 1e-2));
  const test::Result ok =
      Run("fdi replay data.csv --config replay.yaml --out out --set fdi.accel.pfa=1e-4");
  ASSERT_EQ(ok.status, 0) << test::Describe(ok);
  EXPECT_NE(ok.out.find("replayed 300 samples"), std::string::npos) << ok.out;
  EXPECT_NE(ok.out.find("1 isolations"), std::string::npos) << ok.out;
  const auto s = nlohmann::json::parse(ReadFile(dir_ / "out" / "summary.json"));
  EXPECT_EQ(s["status"], "ok");
  EXPECT_EQ(s["channels"]["accel"]["isolations"][0]["sensor"], 2);
  EXPECT_TRUE(fs::exists(dir_ / "out" / "fdi_accel.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "fdi_gyro.csv"));
}

}  // namespace
}  // namespace rocketsim::replay
