// Monte Carlo campaigns: validation, per-run reproducibility, independence of the
// job count, resume after a kill, and the statistics on a file with known answers.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "flight/fdi_monitor.h"
#include "input/yaml_reader.h"
#include "montecarlo/campaign.h"
#include "montecarlo/campaign_draw.h"
#include "montecarlo/campaign_file.h"
#include "montecarlo/campaign_run.h"
#include "montecarlo/campaign_summary.h"
#include "montecarlo/executor.h"
#include "montecarlo/stats.h"
#include "sensors/geometry.h"

namespace {

namespace fs = std::filesystem;
using rocketsim::input::InputError;
using rocketsim::montecarlo::Campaign;
using rocketsim::montecarlo::LoadCampaign;

const std::string kSmall = std::string(ROCKETSIM_SOURCE_DIR) + "/tests/montecarlo/data/small.yaml";

std::string Tmp(const std::string& tag) {
  const fs::path p = fs::path(::testing::TempDir()) /
                     ("rocketsim_campaign_" + std::to_string(::getpid()) + "_" + tag);
  fs::remove_all(p);
  return p.string();
}

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Header plus the data rows sorted (by run, then configuration: the row text starts with
// "run,config").
std::string Sorted(const std::string& csv) {
  std::istringstream in(csv);
  std::string header, line;
  std::getline(in, header);
  std::vector<std::pair<long, std::string>> rows;
  while (std::getline(in, line)) rows.emplace_back(std::stol(line.substr(0, line.find(','))), line);
  std::stable_sort(rows.begin(), rows.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string out = header + "\n";
  for (const auto& r : rows) out += r.second + "\n";
  return out;
}

int RunCli(const std::string& args) {
  const std::string cmd = std::string(ROCKETSIM_BINARY) + " " + args + " > /dev/null 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string p = Tmp(name) + ".yaml";
  std::ofstream(p) << text;
  return p;
}

TEST(CampaignLoad, ShippedAndSmallCampaignsLoad) {
  for (const char* name :
       {"fdi_rates", "noise_ratio_sweep", "mission_outcome", "mission_noise_ratio"}) {
    SCOPED_TRACE(name);
    const Campaign c = LoadCampaign(name);
    EXPECT_GE(c.configs.size(), 2u);
    EXPECT_GT(c.runs, 0);
  }
  const Campaign c = LoadCampaign(kSmall);
  ASSERT_EQ(c.configs.size(), 3u);
  EXPECT_EQ(c.configs[static_cast<std::size_t>(c.fly)].name, "ls");
  EXPECT_EQ(c.configs[0].scenarios[0].fdi_gyro.config.decide,
            rocketsim::fdi::ChannelConfig::Decide::Raw);
  EXPECT_EQ(c.configs[2].scenarios[0].fdi_accel.config.regressor,
            rocketsim::fdi::ChannelConfig::RegressorSource::Truth);
  EXPECT_DOUBLE_EQ(c.configs[1].scenarios[0].duration_s, 40.0);
}

TEST(CampaignLoad, BadInputNamesFileLineKeyRule) {
  const std::string base = Read(kSmall);
  struct Case {
    std::string from, to, key, rule;
  };
  const std::vector<Case> cases = {
      {"runs: 8", "runs: 0", "runs", "must be in [1, "},
      {"fly: ls", "fly: model", "fly", "must name one of the configurations"},
      {"sensors: [1, 6]", "sensors: [1, 7]", "faults.sensors", "the IMU has only 6"},
      {"onset_s: [8, 30]", "onset_s: [8, 50]", "faults.onset_s",
       "onsets must fall inside the flight"},
      {"types: [step, ramp]", "types: [step, wobble]", "faults.types[1]",
       "must be one of step, ramp"},
      {"seed: 3", "seed: 3\nrunz: 4", "runz", "unknown key"},
      // A configuration's value: named where it is written, the campaign file's line and key.
      {"{name: truth, regressor: truth}", "{name: truth, regressor: oracle}",
       "configurations[2].regressor", "must be one of"},
      {"{name: truth, regressor: truth}", "{name: ls, regressor: truth}", "configurations[2].name",
       "unique"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.to);
    std::string text = base;
    const auto pos = text.find(c.from);
    ASSERT_NE(pos, std::string::npos);
    text.replace(pos, c.from.size(), c.to);
    const std::string path = WriteFile("bad", text);
    try {
      LoadCampaign(path);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path) << e.what();
      EXPECT_GT(e.line(), 0) << e.what();
      EXPECT_EQ(e.key(), c.key) << e.what();
      EXPECT_NE(e.rule().find(c.rule), std::string::npos) << e.rule();
    }
    // The command line: exit 2, nothing written.
    const std::string out = Tmp("bad_out");
    EXPECT_EQ(RunCli("montecarlo " + path + " --out " + out), 2);
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(CampaignRuns, IndependentOfJobCountAndReproducibleAlone) {
  const Campaign c = LoadCampaign(kSmall);
  std::vector<long> idx;
  for (long i = 0; i < c.runs; ++i) idx.push_back(i);
  std::vector<std::string> by1(static_cast<std::size_t>(c.runs)),
      by2(static_cast<std::size_t>(c.runs));
  rocketsim::montecarlo::RunIndices(
      idx, 1, [&](long i) { return rocketsim::montecarlo::FlyCampaignRun(c, i); },
      [&](long i, const std::string& r) { by1[static_cast<std::size_t>(i)] = r; });
  rocketsim::montecarlo::RunIndices(
      idx, 2, [&](long i) { return rocketsim::montecarlo::FlyCampaignRun(c, i); },
      [&](long i, const std::string& r) { by2[static_cast<std::size_t>(i)] = r; });
  EXPECT_EQ(by1, by2);
  // The draws differ between runs (seeds, faults) and the campaign has faults and fault-free runs.
  int faulty = 0;
  for (long i = 0; i < c.runs; ++i) faulty += rocketsim::montecarlo::DrawRun(c, i).fault ? 1 : 0;
  EXPECT_GT(faulty, 0);
  EXPECT_LT(faulty, c.runs);
  EXPECT_NE(rocketsim::montecarlo::DrawRun(c, 0).seed, rocketsim::montecarlo::DrawRun(c, 1).seed);

  // The command line with 1 and 2 jobs: byte-identical runs.csv after sorting, same summary.
  const std::string o1 = Tmp("j1"), o2 = Tmp("j2");
  ASSERT_EQ(RunCli("montecarlo " + kSmall + " --jobs 1 --out " + o1), 0);
  ASSERT_EQ(RunCli("montecarlo " + kSmall + " --jobs 2 --out " + o2), 0);
  EXPECT_EQ(Sorted(Read(o1 + "/runs.csv")), Sorted(Read(o2 + "/runs.csv")));
  EXPECT_EQ(Read(o1 + "/summary.json"), Read(o2 + "/summary.json"));
  // Existing runs.csv without --resume: refused, file untouched.
  const std::string before = Read(o1 + "/runs.csv");
  EXPECT_EQ(RunCli("montecarlo " + kSmall + " --out " + o1), 2);
  EXPECT_EQ(Read(o1 + "/runs.csv"), before);

  // Run i alone (`rocketsim run --campaign C --index i`) flies what row i says.
  long i_fault = -1;
  for (long i = 0; i < c.runs && i_fault < 0; ++i) {
    if (rocketsim::montecarlo::DrawRun(c, i).fault) i_fault = i;
  }
  ASSERT_GE(i_fault, 0);
  const std::string single = Tmp("single");
  ASSERT_EQ(RunCli("run --campaign " + kSmall + " --index " + std::to_string(i_fault) + " --out " +
                   single),
            0);
  std::ifstream sj(single + "/summary.json");
  const nlohmann::json s = nlohmann::json::parse(sj);
  const std::string rows = by1[static_cast<std::size_t>(i_fault)];
  std::string ls_row;
  for (std::istringstream in(rows); std::getline(in, ls_row);) {
    if (ls_row.find(",ls,") != std::string::npos) break;
  }
  ASSERT_FALSE(ls_row.empty());
  std::string seed_cell(",");
  seed_cell.append(std::to_string(s["seed"].get<long>()))
      .append(",");  // (not "," + ...: GCC 12 -Wrestrict false positive)
  EXPECT_NE(ls_row.find(seed_cell), std::string::npos) << ls_row;
  ASSERT_EQ(s["faults"].size(), 1u);
  const auto& det = s["faults"][0]["compensated"]["detected_s"];
  if (det.is_null()) {
    EXPECT_NE(ls_row.find(",0,,,"), std::string::npos) << ls_row;  // detected 0, no time, no delay
  } else {
    char buf[32];
    const auto r =
        std::to_chars(buf, buf + sizeof buf, det.get<double>());  // shortest, as runs.csv
    const std::string t(buf, r.ptr);
    std::string cell(",1,");
    cell.append(t).append(",");
    EXPECT_NE(ls_row.find(cell), std::string::npos) << ls_row << " vs " << t;
  }
}

TEST(CampaignRuns, ResumeAfterKillGivesTheUninterruptedResult) {
  const std::string full = Tmp("full"), cut = Tmp("cut");
  ASSERT_EQ(RunCli("montecarlo " + kSmall + " --jobs 2 --runs 12 --out " + full), 0);
  // Start the same campaign and kill it once some runs are in its runs.csv.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execl(ROCKETSIM_BINARY, ROCKETSIM_BINARY, "montecarlo", kSmall.c_str(), "--jobs", "2", "--runs",
          "12", "--out", cut.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  long lines = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    const std::string t = Read(cut + "/runs.csv");
    lines = static_cast<long>(std::count(t.begin(), t.end(), '\n'));
    if (lines >= 1 + 3 * 4) break;  // header + 4 runs of 3 configurations
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the campaign finished before it could be killed";
  const std::string partial = Read(cut + "/runs.csv");
  const long partial_lines = static_cast<long>(std::count(partial.begin(), partial.end(), '\n'));
  EXPECT_LT(partial_lines, 1 + 3 * 12);
  ASSERT_EQ(RunCli("montecarlo " + kSmall + " --jobs 2 --runs 12 --resume --out " + cut), 0);
  EXPECT_EQ(Sorted(Read(cut + "/runs.csv")), Sorted(Read(full + "/runs.csv")));
  EXPECT_EQ(Read(cut + "/summary.json"), Read(full + "/summary.json"));
}

// The statistics from a runs.csv with known counts: 5 runs per configuration, 4 faulty, of
// which one is on a sensor already excluded at its onset (not scored for detection).
TEST(CampaignSummary, KnownCountsGiveTheirRatesAndIntervals) {
  const Campaign c = LoadCampaign(kSmall);
  const std::string path = Tmp("known") + ".csv";
  std::ofstream f(path);
  f << rocketsim::montecarlo::CampaignRunsHeader(c) << "\n";
  // run,config,sweep_value,seed,flown,fault,fault_channel,fault_sensor,fault_type,fault_size,fault_unit,
  // onset_s,detected,detected_s,delay_s,isolated_sensor,isolation_correct,fa_samples,samples,
  // mission_false_alarm,peak_fault_free,peak_after_fault,nav_error_end_m,status,
  // fa_samples_gyro,samples_gyro,fa_samples_accel,samples_accel,excluded_at_onset,
  // ff_alarm_samples_gyro,ff_alarm_samples_accel,fault_size_min_step
  for (const char* cfg : {"raw", "ls", "truth"}) {
    const std::string k(cfg);
    f << "0," << k
      << ",,1,0,1,gyro,1,step,0.5,deg_h,10,1,11,1,1,1,0,100,0,0.5,20,1,ok,0,50,0,50,0,0,0,2\n";
    f << "1," << k
      << ",,2,0,1,accel,2,ramp,0.01,mg_per_s,10,1,13,3,2,1,2,100,1,1.5,8,1,ok,1,50,1,50,0,0,0,1."
         "5\n";
    f << "2," << k
      << ",,3,0,1,gyro,3,step,0.1,deg_h,10,0,,,4,0,0,100,0,0.7,0.9,1,ok,0,50,0,50,0,0,0,0.4\n";
    f << "3," << k << ",,4,0,0,,0,,0,,,0,,,0,0,0,100,0,0.8,,1,ok,0,50,0,50,0,0,0,\n";
    f << "4," << k
      << ",,5,0,1,gyro,5,step,0.3,deg_h,10,0,,,0,0,0,100,0,0.6,0.4,1,ok,0,50,0,50,1,0,0,1.2\n";
  }
  f.close();
  const nlohmann::json s =
      rocketsim::montecarlo::ReportJson(rocketsim::montecarlo::SummarizeCampaign(c, path));
  ASSERT_EQ(s["configurations"].size(), 3u);
  const auto& ls = s["configurations"][1];
  EXPECT_EQ(ls["name"], "ls");
  EXPECT_EQ(ls["faulty_runs"], 4);
  EXPECT_EQ(ls["faulty_runs_scored"], 3);
  auto expect_rate = [](const nlohmann::json& r, long k, long n) {
    const auto w = rocketsim::montecarlo::WilsonInterval(k, n);
    EXPECT_EQ(r["k"], k);
    EXPECT_EQ(r["n"], n);
    EXPECT_DOUBLE_EQ(r["rate"].get<double>(), static_cast<double>(k) / n);
    EXPECT_DOUBLE_EQ(r["ci95"][0].get<double>(), w.lo);
    EXPECT_DOUBLE_EQ(r["ci95"][1].get<double>(), w.hi);
  };
  expect_rate(ls["excluded_at_onset"], 1, 4);
  expect_rate(ls["missed_detection"], 1, 3);
  expect_rate(ls["correct_isolation"], 2, 3);
  expect_rate(ls["wrong_isolation"], 1, 3);
  expect_rate(ls["per_mission_false_alarm"], 1, 5);
  expect_rate(ls["per_sample_false_alarm"], 2, 500);
  expect_rate(ls["per_sample_false_alarm_gyro"], 1, 250);
  EXPECT_DOUBLE_EQ(ls["detection_delay_s"]["median"].get<double>(), 2.0);  // delays 1 and 3
  // ROC at threshold scale 1: fault-free peaks {0.5, 1.5, 0.7, 0.8, 0.6} -> 1/5 alarm;
  // after-fault peaks of the scored faults {20, 8, 0.9} -> 2/3 detected.
  bool found = false;
  for (const auto& p : ls["roc"]) {
    if (std::abs(p["threshold_scale"].get<double>() - 1.0) < 1e-12) {
      found = true;
      EXPECT_DOUBLE_EQ(p["false_alarm_rate"].get<double>(), 0.2);
      EXPECT_DOUBLE_EQ(p["detection_rate"].get<double>(), 2.0 / 3.0);
    }
  }
  EXPECT_TRUE(found);
}

// A fault on a sensor that an earlier (false) alarm already isolated cannot be detected:
// the monitor flags it instead of letting it count as missed. Sensor 2 carries a large
// error from t = 1 s that is not declared as a fault (so it looks like a false alarm and is
// isolated at once); the declared fault on sensor 2 starts at 5 s.
TEST(FdiMonitorScoring, FaultOnASensorIsolatedBeforeItsOnsetIsExcludedAtOnset) {
  rocketsim::fdi::ChannelConfig cfg;
  cfg.H = rocketsim::sensors::DodecahedronAxes();
  cfg.noise_sigma = 1.0;
  cfg.decide = rocketsim::fdi::ChannelConfig::Decide::Raw;
  cfg.compensate = false;
  for (const int pre_error_sensor : {1, 3}) {  // 0-based: the faulty sensor itself, another one
    rocketsim::sensors::FaultSpec fault;
    fault.kind = rocketsim::sensors::SensorKind::Gyro;
    fault.sensor_index = 1;
    fault.type = rocketsim::sensors::FaultType::Step;
    fault.onset_s = 5.0;
    fault.magnitude = 100.0;
    rocketsim::flight::FdiMonitor m(rocketsim::sensors::SensorKind::Gyro, cfg, {fault}, "");
    std::vector<rocketsim::dynamics::SimEvent> events;
    for (int k = 1; k <= 1000; ++k) {  // 100 Hz, noise-free sensors at rest
      const double t = 0.01 * k;
      rocketsim::sensors::VecN z = rocketsim::sensors::VecN::Zero(6);
      if (t >= 1.0) z(pre_error_sensor) += 100.0;
      if (t >= fault.onset_s - 1e-9) z(fault.sensor_index) += fault.magnitude;
      m.Update(t, z, nullptr, &events);
    }
    const auto f = m.scorer().Figures();
    if (pre_error_sensor == fault.sensor_index) {
      EXPECT_TRUE(f.excluded_at_onset);
      EXPECT_LT(f.detected_s, 0.0);  // nothing left to see
    } else {
      EXPECT_FALSE(f.excluded_at_onset);
      EXPECT_NEAR(f.detected_s, 5.0, 1e-9);
      EXPECT_EQ(f.isolated_sensor, 2);
    }
    EXPECT_EQ(m.scorer().FaultResults()[0]["excluded_at_onset"],
              pre_error_sensor == fault.sensor_index);
  }
}

}  // namespace

namespace {

// A campaign whose every flight fails (the compensation filter loses positivity with a
// gyro noise eleven decades below the gyro bias; only a flight can tell): the failures are
// counted in the table and the command exits 3, with every run kept in runs.csv.
TEST(CampaignRuns, FailedFlightsAreReportedAndTheExitStatusSaysSo) {
  std::string text = Read(kSmall);
  text.replace(text.find("\"fdi.accel.settle_s=2\""),
               std::string("\"fdi.accel.settle_s=2\"").size(),
               "\"fdi.accel.settle_s=2\", \"imu.gyro.noise_1sigma_deg_h=1e-6\", "
               "\"imu.gyro.bias_1sigma_deg_h=1e4\"");
  text.replace(text.find("runs: 8"), 7, "runs: 3");
  const std::string file = WriteFile("all_fail", text);
  const std::string out = Tmp("all_fail_out");
  const std::string log = Tmp("all_fail_log");
  const std::string cmd = std::string(ROCKETSIM_BINARY) + " montecarlo " + file + " --out " + out +
                          " > " + log + " 2>&1";
  const int st = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 3);
  const std::string printed = Read(log);
  EXPECT_NE(printed.find("3 of 3 flights failed"), std::string::npos) << printed;
  EXPECT_NE(printed.find("failed"), std::string::npos);
  const nlohmann::json s = nlohmann::json::parse(Read(out + "/summary.json"));
  for (const auto& c : s["configurations"]) EXPECT_EQ(c["failed_runs"].get<long>(), 3) << c["name"];
  const std::string runs = Read(out + "/runs.csv");
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'),
            1 + 3 * 3);  // header + 3 runs x 3 configurations
}

}  // namespace

namespace {

// A configuration's keys and the campaign's set: entries travel as the campaign file's own
// nodes: an error in one names the campaign file, the line where the value is written and
// the key there.
TEST(CampaignLoad, ConfigurationValuesKeepTheirFileAndLine) {
  const std::string base = Read(kSmall);
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string t = base;
    t.replace(t.find(from), from.size(), to);
    return WriteFile("cfg_line", t);
  };
  const auto line_of = [](const std::string& text, const std::string& needle) {
    const auto pos = text.find(needle);
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
  };
  {
    const std::string multi = "  - name: truth\n    regressor: truth\n    gyro:\n      pfa: 7\n";
    const std::string path = with("  - {name: truth, regressor: truth}\n", multi);
    try {
      LoadCampaign(path);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path) << e.what();
      EXPECT_EQ(e.line(), line_of(Read(path), "pfa: 7")) << e.what();
      EXPECT_EQ(e.key(), "configurations[2].gyro.pfa") << e.what();
      EXPECT_NE(e.rule().find("must be in (0, 1)"), std::string::npos) << e.what();
    }
  }
  {
    const std::string path = with("\"fdi.gyro.settle_s=2\"", "\"fdi.gyro.settle_s=-2\"");
    try {
      LoadCampaign(path);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path) << e.what();
      EXPECT_EQ(e.line(), line_of(Read(path), "set: [")) << e.what();
      EXPECT_EQ(e.key(), "set[3] (fdi.gyro.settle_s)") << e.what();
    }
  }
  // run --campaign --set: the error names --set.
  try {
    LoadCampaign(kSmall, 0, {"fdi.accel.pfa=3"});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "--set") << e.what();
    EXPECT_EQ(e.key(), "fdi.accel.pfa") << e.what();
  }
}

// A campaign directory has an identity (campaign.json): --resume refuses another campaign
// or changed settings with exit 2, says what differs, and leaves runs.csv as it was.
TEST(CampaignResume, RefusesAnotherCampaignOrChangedSettings) {
  const std::string out = Tmp("identity");
  ASSERT_EQ(RunCli("montecarlo " + kSmall + " --runs 4 --out " + out), 0);
  ASSERT_TRUE(fs::exists(out + "/campaign.json"));
  const std::string before = Read(out + "/runs.csv");
  const std::string text = Read(kSmall);
  const auto variant = [&](const std::string& from, const std::string& to, const std::string& tag) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return WriteFile(tag, t);
  };
  struct Case {
    std::string file, differs_at;
  };
  const std::vector<Case> cases = {
      {variant("seed: 3", "seed: 4", "seed"), "campaign.seed: 3 -> 4"},
      {variant("\"duration_s=40\"", "\"duration_s=41\"", "set"), "scenario.duration_s: 40 -> 41"},
      {variant("  - {name: truth, regressor: truth}",
               "  - {name: truth, regressor: truth}\n  - {name: model, regressor: model}",
               "more_configs"),
       "campaign.configurations"},
      {variant("onset_s: [8, 30]", "onset_s: [8, 31]", "onsets"),
       "campaign.faults.onset_s[1]: 30 -> 31"},
  };
  for (const auto& c : cases) {
    const std::string log = Tmp("identity_log");
    const std::string cmd = std::string(ROCKETSIM_BINARY) + " montecarlo " + c.file +
                            " --runs 4 --resume --out " + out + " > " + log + " 2>&1";
    const int st = std::system(cmd.c_str());
    EXPECT_EQ(WIFEXITED(st) ? WEXITSTATUS(st) : -1, 2) << c.differs_at;
    const std::string msg = Read(log);
    EXPECT_NE(msg.find("holds another campaign"), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.differs_at), std::string::npos) << msg;
    EXPECT_EQ(Read(out + "/runs.csv"), before) << c.differs_at;
  }
  // Fewer runs than the directory holds: refused, nothing changed.
  EXPECT_EQ(RunCli("montecarlo " + kSmall + " --runs 2 --resume --out " + out), 2);
  EXPECT_EQ(Read(out + "/runs.csv"), before);
  // The same values spelt otherwise (numbers, set: values): the same campaign, accepted.
  std::string respelt = text;
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"onset_s: [8, 30]", "onset_s: [8.0, 3.0e1]"},
           {"thrust_scale: 0.01", "thrust_scale: 1e-2"},
           {"\"duration_s=40\"", "\"duration_s=40.0\""}}) {
    respelt.replace(respelt.find(from), from.size(), to);
  }
  EXPECT_EQ(
      RunCli("montecarlo " + WriteFile("respelt", respelt) + " --runs 4 --resume --out " + out), 0);
  EXPECT_EQ(Read(out + "/runs.csv"), before);
  // The same campaign extended: accepted.
  EXPECT_EQ(RunCli("montecarlo " + kSmall + " --runs 5 --resume --out " + out), 0);
  EXPECT_EQ(Read(out + "/runs.csv").substr(0, before.size()), before);
  // A directory without its identity (an older rocketsim's): refused.
  fs::remove(out + "/campaign.json");
  EXPECT_EQ(RunCli("montecarlo " + kSmall + " --runs 5 --resume --out " + out), 2);
}

// --runs beyond a million is refused before anything is planned or written (it once built a
// 1.7 GB to-do list before the first flight).
TEST(CampaignLoad, RunCountHasAnUpperBound) {
  const std::string out = Tmp("too_many");
  EXPECT_EQ(RunCli("montecarlo " + kSmall + " --runs 100000000 --out " + out), 2);
  EXPECT_FALSE(fs::exists(out));
  try {
    LoadCampaign(kSmall, 100000000);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "runs");
    EXPECT_NE(e.rule().find("[1, 1000000]"), std::string::npos) << e.rule();
  }
}

}  // namespace
