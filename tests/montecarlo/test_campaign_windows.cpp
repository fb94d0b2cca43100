// Per-sample counting windows of Monte Carlo campaigns (per_sample_windows): validation,
// what the monitor counts (fault-free and faulty samples, the trusted-sensor rule), the
// runs.csv columns against the run's own fdi_<channel>.csv, the summary's rates, and the
// raw statistic's per-sample false-alarm rate against its configured pfa.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "flight/fdi_monitor.h"
#include "input/yaml_reader.h"
#include "montecarlo/campaign.h"
#include "montecarlo/campaign_draw.h"
#include "montecarlo/campaign_file.h"
#include "montecarlo/campaign_run.h"
#include "montecarlo/campaign_summary.h"
#include "montecarlo/campaign_windows.h"
#include "montecarlo/stats.h"
#include "sensors/geometry.h"

namespace {

namespace fs = std::filesystem;
using rocketsim::flight::FdiMonitor;
using rocketsim::input::InputError;
using rocketsim::montecarlo::Campaign;
using rocketsim::montecarlo::LoadCampaign;

const std::string kSmall = std::string(ROCKETSIM_SOURCE_DIR) + "/tests/montecarlo/data/small.yaml";
const std::string kWindows =
    "per_sample_windows:\n"
    "  - {name: before_onset, from_onset_s: -10, to_onset_s: 0}\n"
    "  - {name: first_2s, from_onset_s: 0, to_onset_s: 2}\n"
    "  - {name: from_2s_to_10s, from_onset_s: 2, to_onset_s: 10}\n";

std::string Tmp(const std::string& tag) {
  const fs::path p = fs::path(::testing::TempDir()) /
                     ("rocketsim_windows_" + std::to_string(::getpid()) + "_" + tag);
  fs::remove_all(p);
  return p.string();
}

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string p = Tmp(name) + ".yaml";
  std::ofstream(p) << text;
  return p;
}

int RunCli(const std::string& args, const std::string& log = "/dev/null") {
  const std::string cmd = std::string(ROCKETSIM_BINARY) + " " + args + " > " + log + " 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::vector<std::string> Split(const std::string& line) {
  return rocketsim::montecarlo::SplitCsvLine(line);
}

// A CSV (comment lines skipped) as rows of column name -> text.
std::vector<std::map<std::string, std::string>> ReadCsv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> head;
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (head.empty()) {
      head = Split(line);
      continue;
    }
    const auto v = Split(line);
    std::map<std::string, std::string> r;
    for (std::size_t i = 0; i < head.size() && i < v.size(); ++i) r[head[i]] = v[i];
    rows.push_back(std::move(r));
  }
  return rows;
}

TEST(CampaignWindowsLoad, ParsedAndWithoutThemTheHeaderIsUnchanged) {
  const Campaign plain = LoadCampaign(kSmall);
  EXPECT_TRUE(plain.sample_windows.empty());
  // The runs.csv header of a campaign without windows (nor a mission).
  EXPECT_EQ(
      rocketsim::montecarlo::CampaignRunsHeader(plain),
      "run,config,sweep_value,seed,flown,fault,fault_channel,fault_sensor,fault_type,fault_size,"
      "fault_unit,"
      "onset_s,detected,detected_s,delay_s,isolated_sensor,isolation_correct,fa_samples,samples,"
      "mission_false_alarm,peak_fault_free,peak_after_fault,nav_error_end_m,status,"
      "fa_samples_gyro,samples_gyro,fa_samples_accel,samples_accel,excluded_at_onset,"
      "ff_alarm_samples_gyro,ff_alarm_samples_accel,fault_size_min_step");
  const Campaign c = LoadCampaign(WriteFile("ok", Read(kSmall) + kWindows));
  ASSERT_EQ(c.sample_windows.size(), 3u);
  EXPECT_EQ(c.sample_windows[0].name, "before_onset");
  EXPECT_DOUBLE_EQ(c.sample_windows[0].from_onset_s, -10.0);
  EXPECT_FALSE(c.sample_windows[0].after_onset());
  EXPECT_TRUE(c.sample_windows[1].after_onset());
  EXPECT_DOUBLE_EQ(c.sample_windows[2].to_onset_s, 10.0);
  const std::string h = rocketsim::montecarlo::CampaignRunsHeader(c);
  EXPECT_EQ(
      h,
      rocketsim::montecarlo::CampaignRunsHeader(plain) +
          ",w_before_onset_n_raw,w_before_onset_k_raw,w_before_onset_n_comp,w_before_onset_k_comp"
          ",w_first_2s_n_raw,w_first_2s_k_raw,w_first_2s_n_comp,w_first_2s_k_comp"
          ",w_from_2s_to_10s_n_raw,w_from_2s_to_10s_k_raw,w_from_2s_to_10s_n_comp,w_from_2s_to_10s_"
          "k_comp");
  // The windows sit on the drawn onset, in fault-free runs too.
  for (long i = 0; i < c.runs; ++i) {
    const auto d = rocketsim::montecarlo::DrawRun(c, i);
    EXPECT_DOUBLE_EQ(d.drawn_onset_s, d.fault ? d.spec.onset_s : d.reference_start_s);
    const auto t = rocketsim::montecarlo::SampleWindowTimes(c, d);
    ASSERT_EQ(t.size(), 3u);
    EXPECT_DOUBLE_EQ(t[0].t0_s, d.drawn_onset_s - 10.0);
    EXPECT_DOUBLE_EQ(t[2].t1_s, d.drawn_onset_s + 10.0);
  }
}

TEST(CampaignWindowsLoad, BadWindowsNameFileLineKeyRule) {
  struct Case {
    std::string windows, key, rule;
  };
  std::string nine = "per_sample_windows:\n";
  for (int i = 0; i < 9; ++i)
    nine += "  - {name: w" + std::to_string(i) + ", from_onset_s: 0, to_onset_s: 1}\n";
  const std::vector<Case> cases = {
      {"per_sample_windows: []\n", "per_sample_windows", "non-empty list"},
      {"per_sample_windows: {name: a}\n", "per_sample_windows", "non-empty list"},
      {nine, "per_sample_windows", "at most 8 windows"},
      {"per_sample_windows:\n  - [0, 1]\n", "per_sample_windows[0]", "must be a map"},
      {"per_sample_windows:\n  - {name: First-2s, from_onset_s: 0, to_onset_s: 2}\n",
       "per_sample_windows[0].name", "a-z, 0-9 and _"},
      {"per_sample_windows:\n  - {name: a, from_onset_s: 0, to_onset_s: 2}\n  - {name: a, "
       "from_onset_s: 2, to_onset_s: 3}\n",
       "per_sample_windows[1].name", "unique"},
      {"per_sample_windows:\n  - {name: a, from_onset_s: 2, to_onset_s: 2}\n",
       "per_sample_windows[0].to_onset_s", "greater than from_onset_s"},
      {"per_sample_windows:\n  - {name: a, from_onset_s: -1, to_onset_s: 1}\n",
       "per_sample_windows[0]", "wholly before the onset"},
      {"per_sample_windows:\n  - {name: a, from_onset_s: .inf, to_onset_s: 1}\n",
       "per_sample_windows[0].from_onset_s", ""},
      {"per_sample_windows:\n  - {name: a, from_onset_s: 0, to_onset_s: .nan}\n",
       "per_sample_windows[0].to_onset_s", ""},
      {"per_sample_windows:\n  - {name: a, to_onset_s: 1}\n", "per_sample_windows[0].from_onset_s",
       ""},
      {"per_sample_windows:\n  - {name: a, from_s: 0, from_onset_s: 0, to_onset_s: 1}\n",
       "per_sample_windows[0].from_s", "unknown key"},
  };
  for (const auto& k : cases) {
    SCOPED_TRACE(k.windows);
    const std::string path = WriteFile("bad", Read(kSmall) + k.windows);
    try {
      LoadCampaign(path);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path) << e.what();
      EXPECT_GT(e.line(), 0) << e.what();
      EXPECT_EQ(e.key(), k.key) << e.what();
      EXPECT_NE(e.rule().find(k.rule), std::string::npos) << e.rule();
    }
  }
  // The command line: exit 2, nothing written.
  const std::string out = Tmp("bad_out");
  EXPECT_EQ(
      RunCli("montecarlo " + WriteFile("bad", Read(kSmall) + cases[7].windows) + " --out " + out),
      2);
  EXPECT_FALSE(fs::exists(out));
}

// The monitor on noise-free sensors at rest (FD = 0 without a fault), 100 Hz, a 100-sigma
// step on sensor 2 from t = 5 s: the fault-free samples before the onset, the faulty ones
// after it, and none once the faulty sensor has been isolated.
TEST(CampaignWindowsMonitor, CountsFaultFreeAndFaultySamplesWhileTheSensorIsTrusted) {
  rocketsim::fdi::ChannelConfig cfg;
  cfg.H = rocketsim::sensors::DodecahedronAxes();
  cfg.noise_sigma = 1.0;
  cfg.decide = rocketsim::fdi::ChannelConfig::Decide::Raw;
  cfg.compensate = false;
  rocketsim::sensors::FaultSpec fault;
  fault.kind = rocketsim::sensors::SensorKind::Gyro;
  fault.sensor_index = 1;
  fault.type = rocketsim::sensors::FaultType::Step;
  fault.onset_s = 5.0;
  fault.magnitude = 100.0;
  for (const bool isolation : {true, false}) {
    SCOPED_TRACE(isolation);
    cfg.isolation_enabled = isolation;
    FdiMonitor m(rocketsim::sensors::SensorKind::Gyro, cfg, {fault}, "");
    m.scorer().SetSampleWindows({{3.0, 5.0}, {5.0, 7.0}, {4.0, 6.0}});
    std::vector<rocketsim::dynamics::SimEvent> events;
    for (int k = 1; k <= 1000; ++k) {
      const double t = 0.01 * k;
      rocketsim::sensors::VecN z = rocketsim::sensors::VecN::Zero(6);
      const bool active = t >= fault.onset_s - 1e-9;
      if (active) z(fault.sensor_index) += fault.magnitude;
      m.Update(t, z, nullptr, &events, active ? 1u << fault.sensor_index : 0u);
    }
    const auto f = m.scorer().Figures();
    ASSERT_EQ(f.windows.size(), 3u);
    // [3, 5): 200 fault-free samples, no alarm; no faulty sample.
    EXPECT_EQ(f.windows[0].fault_free.n_raw, 200);
    EXPECT_EQ(f.windows[0].fault_free.k_raw, 0);
    EXPECT_EQ(f.windows[0].faulty.n_raw, 0);
    // Without compensation there is no compensated sample.
    EXPECT_EQ(f.windows[0].fault_free.n_comp, 0);
    // [5, 7): every tick detects; with isolation the first alarm excludes the sensor, so
    // only the onset tick is a faulty sample.
    const long n_after = isolation ? 1 : 200;
    EXPECT_EQ(f.windows[1].faulty.n_raw, n_after);
    EXPECT_EQ(f.windows[1].faulty.k_raw, n_after);
    EXPECT_EQ(f.windows[1].fault_free.n_raw, 0);
    // [4, 6) straddles the onset: split between the two kinds.
    EXPECT_EQ(f.windows[2].fault_free.n_raw, 100);
    EXPECT_EQ(f.windows[2].faulty.n_raw, isolation ? 1 : 100);
  }
}

// The runs.csv columns of a faulty and a fault-free run equal what the run's own
// fdi_<channel>.csv says (rocketsim run --campaign C --index i), for the flying
// configuration: window rows with fd (fd_star, settling = 0) finite; in a faulty run's
// windows after the onset only the faulty channel's rows with the fault acting on a sensor
// trusted at the tick's start (fault_active, trusted_mask_start), else both channels' rows
// before the onset.
TEST(CampaignWindowsRuns, ColumnsEqualTheCountsOfTheRunsFdiFiles) {
  const std::string file = WriteFile("csv", Read(kSmall) + kWindows);
  const Campaign c = LoadCampaign(file);
  const auto head = Split(rocketsim::montecarlo::CampaignRunsHeader(c));
  long faulty = -1, fault_free = -1;
  for (long i = 0; i < c.runs; ++i) {
    const auto d = rocketsim::montecarlo::DrawRun(c, i);
    if (d.fault && faulty < 0) faulty = i;
    if (!d.fault && fault_free < 0) fault_free = i;
  }
  ASSERT_GE(faulty, 0);
  ASSERT_GE(fault_free, 0);
  for (const long i : {faulty, fault_free}) {
    SCOPED_TRACE(i);
    const auto d = rocketsim::montecarlo::DrawRun(c, i);
    std::map<std::string, std::string> row;
    {
      std::istringstream in(rocketsim::montecarlo::FlyCampaignRun(c, i));
      for (std::string line; std::getline(in, line);) {
        const auto v = Split(line);
        ASSERT_EQ(v.size(), head.size()) << line;
        if (v[1] != c.configs[static_cast<std::size_t>(c.fly)].name) continue;
        for (std::size_t k = 0; k < v.size(); ++k) row[head[k]] = v[k];
      }
    }
    ASSERT_EQ(row["status"], "ok");
    const std::string out = Tmp("single");
    ASSERT_EQ(RunCli("run --campaign " + file + " --index " + std::to_string(i) +
                     " --set fdi.csv=true --out " + out),
              0);
    const auto gyro = ReadCsv(Read(out + "/fdi_gyro.csv"));
    const auto accel = ReadCsv(Read(out + "/fdi_accel.csv"));
    ASSERT_GT(gyro.size(), 1000u);
    ASSERT_EQ(gyro.size(), accel.size());
    const bool g = d.spec.kind == rocketsim::sensors::SensorKind::Gyro;
    const uint32_t bit = d.fault ? 1u << d.spec.sensor_index : 0u;
    long checked_faulty = 0;
    for (const auto& w : c.sample_windows) {
      SCOPED_TRACE(w.name);
      const double t0 = d.drawn_onset_s + w.from_onset_s, t1 = d.drawn_onset_s + w.to_onset_s;
      long n_raw = 0, k_raw = 0, n_comp = 0, k_comp = 0;
      for (const bool on_gyro : {true, false}) {
        const bool detection = d.fault && w.after_onset();
        if (detection && on_gyro != g) continue;  // only the faulty channel after the onset
        for (const auto& r : on_gyro ? gyro : accel) {
          const double t = std::stod(r.at("t_s"));
          if (t < t0 - 1e-9 || t >= t1 - 1e-9) continue;
          if (detection) {
            const auto active = static_cast<uint32_t>(std::stol(r.at("fault_active")));
            const auto trusted = static_cast<uint32_t>(std::stol(r.at("trusted_mask_start")));
            if (!(active & bit) || !(trusted & bit)) continue;
          } else if (d.fault && t >= d.spec.onset_s - 1e-9) {
            continue;  // (a window before the onset has none of these)
          }
          if (std::isfinite(std::stod(r.at("fd")))) {
            ++n_raw;
            k_raw += r.at("alarm_raw") == "1";
          }
          if (std::isfinite(std::stod(r.at("fd_star"))) && r.at("settling") == "0") {
            ++n_comp;
            k_comp += r.at("alarm_comp") == "1";
          }
        }
      }
      EXPECT_EQ(row.at("w_" + w.name + "_n_raw"), std::to_string(n_raw));
      EXPECT_EQ(row.at("w_" + w.name + "_k_raw"), std::to_string(k_raw));
      EXPECT_EQ(row.at("w_" + w.name + "_n_comp"), std::to_string(n_comp));
      EXPECT_EQ(row.at("w_" + w.name + "_k_comp"), std::to_string(k_comp));
      if (d.fault && w.after_onset()) {
        checked_faulty += n_raw;
      } else {
        EXPECT_GT(n_raw, 0);
      }
    }
    if (d.fault && row.at("excluded_at_onset") == "0") {
      EXPECT_GT(checked_faulty, 0);
    }
  }
}

// Summary rates from a runs.csv with known counts: fault-free and faulty runs apart, raw and
// compensated apart, failed flights left out; the table shows the windows.
TEST(CampaignWindowsSummary, KnownCountsGiveTheirRatesAndIntervals) {
  const Campaign c = LoadCampaign(WriteFile("known", Read(kSmall) + kWindows));
  const std::string path = Tmp("known") + ".csv";
  std::ofstream f(path);
  f << rocketsim::montecarlo::CampaignRunsHeader(c) << "\n";
  const std::string base_faulty = ",,1,0,1,gyro,1,step,0.5,deg_h,10,1,11,1,1,1,0,100,0,0.5,20,1,";
  const std::string base_free = ",,4,0,0,,0,,0,,,0,,,0,0,0,100,0,0.8,,1,";
  for (const char* cfg : {"raw", "ls", "truth"}) {
    const std::string k(cfg);
    // windows: before_onset (n_raw,k_raw,n_comp,k_comp), first_2s, from_2s_to_10s
    f << "0," << k << base_faulty
      << "ok,0,50,0,50,0,0,0,,2000,3,1800,1,200,190,200,150,800,700,800,400\n";
    f << "1," << k << base_faulty << "ok,0,50,0,50,0,0,0,,2000,1,1800,0,1,1,1,1,0,0,0,0\n";
    f << "2," << k << base_free << "ok,0,50,0,50,0,0,0,,2000,4,1800,2,400,1,400,0,1600,5,1600,1\n";
    f << "3," << k << base_free
      << "failed,0,50,0,50,0,0,0,,2000,2000,1800,1800,400,400,400,400,1600,1600,1600,1600\n";
  }
  f.close();
  const auto report = rocketsim::montecarlo::SummarizeCampaign(c, path);
  const nlohmann::json s = rocketsim::montecarlo::ReportJson(report);
  const auto& ls = s["configurations"][1];
  ASSERT_EQ(ls["name"], "ls");
  ASSERT_EQ(ls["per_sample_windows"].size(), 3u);
  auto expect_rate = [](const nlohmann::json& r, long k, long n) {
    const auto w = rocketsim::montecarlo::WilsonInterval(k, n);
    EXPECT_EQ(r["k"], k);
    EXPECT_EQ(r["n"], n);
    EXPECT_DOUBLE_EQ(r["rate"].get<double>(), static_cast<double>(k) / n);
    EXPECT_DOUBLE_EQ(r["ci95"][0].get<double>(), w.lo);
    EXPECT_DOUBLE_EQ(r["ci95"][1].get<double>(), w.hi);
  };
  const auto& before = ls["per_sample_windows"][0];
  EXPECT_EQ(before["name"], "before_onset");
  EXPECT_EQ(before["faulty_runs_measure"], "false_alarm");
  EXPECT_DOUBLE_EQ(before["from_onset_s"].get<double>(), -10.0);
  expect_rate(before["faulty_runs"]["raw"], 4, 4000);
  expect_rate(before["faulty_runs"]["compensated"], 1, 3600);
  expect_rate(before["fault_free_runs"]["raw"], 4, 2000);
  expect_rate(before["fault_free_runs"]["compensated"], 2, 1800);
  const auto& first = ls["per_sample_windows"][1];
  EXPECT_EQ(first["faulty_runs_measure"], "detection");
  expect_rate(first["faulty_runs"]["raw"], 191, 201);
  expect_rate(first["faulty_runs"]["compensated"], 151, 201);
  expect_rate(first["fault_free_runs"]["raw"], 1, 400);
  expect_rate(first["fault_free_runs"]["compensated"], 0, 400);
  const auto& later = ls["per_sample_windows"][2];
  expect_rate(later["faulty_runs"]["raw"], 700, 800);
  expect_rate(later["faulty_runs"]["compensated"], 400, 800);
  expect_rate(later["fault_free_runs"]["raw"], 5, 1600);
  expect_rate(later["fault_free_runs"]["compensated"], 1, 1600);
  EXPECT_NE(s["notes"].get<std::string>().find("per_sample_windows"), std::string::npos);
  const std::string table = rocketsim::montecarlo::CampaignTable(report);
  EXPECT_NE(table.find("from_2s_to_10s"), std::string::npos) << table;
  EXPECT_NE(table.find("0.875"), std::string::npos)
      << table;  // ls faulty raw rate in from_2s_to_10s
  // summary.json reads back to the same report.
  const auto again = rocketsim::montecarlo::ReportFromJson(nlohmann::json::parse(s.dump()));
  EXPECT_EQ(rocketsim::montecarlo::ReportJson(again), s);
  EXPECT_EQ(rocketsim::montecarlo::CampaignTable(again), table);

  // A count that is not one is refused, naming the file.
  std::ofstream bad(path);
  bad << rocketsim::montecarlo::CampaignRunsHeader(c) << "\n";
  bad << "0,ls" << base_faulty
      << "ok,0,50,0,50,0,0,0,,2000,3,1800,x,200,190,200,150,800,700,800,400\n";
  bad.close();
  EXPECT_THROW(rocketsim::montecarlo::SummarizeCampaign(c, path), std::runtime_error);
  // Without windows: no such key, and the notes as before.
  const Campaign plain = LoadCampaign(kSmall);
  std::ofstream p(path);
  p << rocketsim::montecarlo::CampaignRunsHeader(plain) << "\n";
  p << "0,ls" << base_faulty << "ok,0,50,0,50,0,0,0,\n";
  p.close();
  const auto plain_report = rocketsim::montecarlo::SummarizeCampaign(plain, path);
  const nlohmann::json sp = rocketsim::montecarlo::ReportJson(plain_report);
  EXPECT_FALSE(sp["configurations"][1].contains("per_sample_windows"));
  EXPECT_EQ(sp["notes"].get<std::string>().find("per_sample_windows"), std::string::npos);
  EXPECT_EQ(
      rocketsim::montecarlo::CampaignTable(plain_report).find("per-sample rates in the windows"),
      std::string::npos);
}

// On ideal sensors (white noise only: no bias, scale-factor or misalignment error) the raw
// parity vector is white Gaussian noise, so FD is chi-square and each raw sample exceeds
// the threshold with probability pfa, independently of the others: the per-sample raw
// false-alarm rate of the fault-free samples is binomial(n, pfa). pfa = 0.05 and isolation
// off (every sensor stays trusted), so that a few short flights give tens of thousands of
// samples. A 200-sigma step is detected on every raw sample after its onset.
TEST(CampaignWindowsRuns, RawFalseAlarmRateMatchesPfaAndLargeStepsAreDetected) {
  const std::string text =
      "name: windows_pfa\n"
      "scenario: paper_no_fault\n"
      "set: [\"duration_s=30\", \"navigation.csv=false\", \"fdi.csv=false\", "
      "\"imu.gyro.model=ideal\",\n"
      "      \"imu.gyro.noise_1sigma_deg_h=0.01\", \"imu.accel.model=ideal\", "
      "\"imu.accel.noise_1sigma_g=5e-6\",\n"
      "      \"fdi.gyro.settle_s=2\", \"fdi.accel.settle_s=2\"]\n"
      "runs: 6\n"
      "seed: 11\n"
      "faults:\n"
      "  probability: 0.5\n"
      "  channels: [gyro, accel]\n"
      "  sensors: [1, 6]\n"
      "  types: [step]\n"
      "  onset_s: [12, 18]\n"
      "  step: {gyro_deg_h: [2, 3], accel_mg: [1, 1.5]}\n"
      "configurations:\n"
      "  - {name: raw, decide: raw, pfa: 0.05, isolation: false}\n"
      "  - {name: ls, regressor: ls, pfa: 0.05, isolation: false}\n"
      "fly: ls\n" +
      kWindows;
  const std::string file = WriteFile("pfa", text);
  const std::string out = Tmp("pfa_out");
  ASSERT_EQ(RunCli("montecarlo " + file + " --jobs 2 --out " + out), 0);
  const nlohmann::json s = nlohmann::json::parse(Read(out + "/summary.json"));
  long faulty_runs = 0;
  for (const auto& r : ReadCsv(Read(out + "/runs.csv")))
    faulty_runs += r.at("config") == "ls" && r.at("fault") == "1";
  ASSERT_GT(faulty_runs, 0);
  ASSERT_LT(faulty_runs, 6);
  const double pfa = 0.05;
  for (const auto& cfg : s["configurations"]) {
    SCOPED_TRACE(cfg["name"].get<std::string>());
    long k = 0, n = 0;
    for (const auto& w : cfg["per_sample_windows"]) {
      for (const char* runs : {"fault_free_runs", "faulty_runs"}) {
        if (std::string(runs) == "faulty_runs" && w["faulty_runs_measure"] == "detection") continue;
        k += w[runs]["raw"]["k"].get<long>();
        n += w[runs]["raw"]["n"].get<long>();
      }
      if (w["faulty_runs_measure"] == "detection") {
        // 200 and more sigma: every raw sample detects, on every faulty run (none excluded:
        // no isolation).
        const auto& d = w["faulty_runs"]["raw"];
        EXPECT_GE(d["n"].get<long>(),
                  faulty_runs * 100 * (w["name"] == "first_2s" ? 2 : 8) - faulty_runs);
        EXPECT_EQ(d["k"], d["n"]);
      }
    }
    ASSERT_GT(n, 15000);
    // Binomial deviation within 4 sigma (two-sided, a 6e-5 chance of failing by bad luck; the
    // draws are fixed by the seeds, so the outcome is the same on every run of the test).
    const double sigma = std::sqrt(pfa * (1.0 - pfa) / static_cast<double>(n));
    EXPECT_NEAR(static_cast<double>(k) / static_cast<double>(n), pfa, 4.0 * sigma)
        << k << " of " << n;
  }
}

// The windows are part of the campaign's identity: --resume with other windows is refused
// (the runs.csv header differs too) and says where.
TEST(CampaignWindowsRuns, ResumeWithOtherWindowsIsRefused) {
  const std::string file = WriteFile("resume", Read(kSmall) + kWindows);
  const std::string out = Tmp("resume_out");
  ASSERT_EQ(RunCli("montecarlo " + file + " --runs 2 --out " + out), 0);
  const std::string before = Read(out + "/runs.csv");
  EXPECT_EQ(before.substr(0, before.find('\n')),
            rocketsim::montecarlo::CampaignRunsHeader(LoadCampaign(file)));
  std::string other = Read(kSmall) + kWindows;
  other.replace(other.find("to_onset_s: 10"), 14, "to_onset_s: 20");
  const std::string log = Tmp("resume_log");
  EXPECT_EQ(
      RunCli("montecarlo " + WriteFile("resume_other", other) + " --runs 3 --resume --out " + out,
             log),
      2);
  EXPECT_NE(Read(log).find("campaign.per_sample_windows[2].to_onset_s: 10 -> 20"),
            std::string::npos)
      << Read(log);
  EXPECT_EQ(Read(out + "/runs.csv"), before);
  // Without the windows: refused as well.
  EXPECT_EQ(RunCli("montecarlo " + kSmall + " --runs 3 --resume --out " + out), 2);
  EXPECT_EQ(Read(out + "/runs.csv"), before);
  // The same windows: continued.
  EXPECT_EQ(RunCli("montecarlo " + file + " --runs 3 --resume --out " + out), 0);
}

}  // namespace
