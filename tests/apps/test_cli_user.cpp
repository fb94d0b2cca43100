// What the command line tells its user beyond pass/fail: warnings on likely mistakes,
// `check --print`, output selection, the removal of an earlier run's files, single campaign
// runs with --set, and the key reference that must match docs/scenario_reference.md.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "input/yaml_reader.h"
#include "scenarios/key_reference.h"
#include "scenarios/loader.h"
#include "scenarios/warnings.h"
#include "tests/apps/cli_support.h"

namespace {

using rocketsim::test::Cli;
using rocketsim::test::Describe;
using rocketsim::test::ReadFile;
using rocketsim::test::Result;
namespace fs = std::filesystem;

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto k = text.find(what); k != std::string::npos; k = text.find(what, k + 1)) ++n;
  return n;
}

TEST_F(Cli, CheckWarnsOnLikelyMistakesAndStillSucceeds) {
  const Result r =
      Run("check paper_accel_step --set duration_s=100 --set imu.faults[0].onset_s=600 --set "
          "fdi.accel.pfa=1e-3 "
          "--set output.trajectory_rate_hz=0.05");
  EXPECT_EQ(r.status, 0) << Describe(r);
  EXPECT_NE(r.out.find("ok"), std::string::npos) << Describe(r);
  // The fault never acts.
  EXPECT_NE(r.err.find("warning: embedded:paper_accel_step.yaml: key 'imu.faults[0].onset_s': the "
                       "fault starts at 600 s"),
            std::string::npos)
      << Describe(r);
  // pfa 1e-3 over (100 - 5 s settling) x 100 Hz = 9,500 samples: 9.5 expected false alarms.
  EXPECT_NE(
      r.err.find("key 'fdi.accel.pfa': pfa 0.001 per sample predicts 9.5 false alarms per flight"),
      std::string::npos)
      << Describe(r);
  EXPECT_NE(r.err.find("key 'output.trajectory_rate_hz': 0.05 Hz gives 6 trajectory rows"),
            std::string::npos)
      << Describe(r);
  // The first stage burns until ~147 s.
  EXPECT_NE(r.err.find("key 'vehicle.stages[0]': stage 'stage1' burns until about 147"),
            std::string::npos)
      << Describe(r);
  EXPECT_EQ(Count(r.err, "warning:"), 4u) << Describe(r);
  // The gyro channel's pfa 1e-6 predicts 0.0095: no warning.
  EXPECT_EQ(r.err.find("fdi.gyro"), std::string::npos) << Describe(r);
}

TEST_F(Cli, ShippedScenariosAndCampaignsGiveNoWarnings) {
  std::vector<std::string> names = rocketsim::scenarios::EmbeddedScenarioNames();
  names.push_back("campaigns/fdi_rates");
  names.push_back("campaigns/mission_noise_ratio");
  names.push_back("campaigns/mission_outcome");
  names.push_back("campaigns/noise_ratio_sweep");
  for (const auto& n : names) {
    SCOPED_TRACE(n);
    const Result r = Run("check " + n);
    EXPECT_EQ(r.status, 0) << Describe(r);
    EXPECT_EQ(r.err, "") << Describe(r);
  }
}

TEST_F(Cli, RunPrintsTheWarningsToo) {
  const Result r = Run(
      "run ascent_nominal --set duration_s=2 --set output.trajectory_rate_hz=1 --out w --quiet");
  EXPECT_EQ(r.status, 0) << Describe(r);
  EXPECT_NE(r.err.find("warning:"), std::string::npos) << Describe(r);
  EXPECT_NE(r.err.find("'output.trajectory_rate_hz': 1 Hz gives 3 trajectory rows"),
            std::string::npos)
      << Describe(r);
}

TEST_F(Cli, CheckPrintGivesTheResolvedScenarioWhichLoadsBackTheSame) {
  const fs::path file = Write(
      "variant.yaml", "base: paper_accel_step\nfdi:\n  accel:\n    pfa: null\n    threshold: 40\n");
  const Result r = Run("check '" + file.string() + "' --print --set duration_s=50");
  ASSERT_EQ(r.status, 0) << Describe(r);
  EXPECT_NE(r.out.find("name: variant"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("duration_s: 50"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("threshold: 40"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("pfa: 1e-06\n    threshold"), std::string::npos)
      << "the accel pfa was removed by null";
  const auto a = rocketsim::scenarios::LoadScenarioFile(file.string(), {"duration_s=50"});
  const auto b = rocketsim::scenarios::LoadScenario(r.out, "printed.yaml");
  EXPECT_EQ(a.resolved_json, b.resolved_json);
  ASSERT_TRUE(b.fdi_accel.config.threshold.has_value());
  EXPECT_EQ(*b.fdi_accel.config.threshold, 40.0);
}

TEST_F(Cli, OutputsSelectsTheFilesWritten) {
  const Result r =
      Run("run paper_accel_step --set duration_s=2 --outputs trajectory,fdi --out sel --quiet");
  ASSERT_EQ(r.status, 0) << Describe(r);
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir_ / "sel"))
    files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"fdi_accel.csv", "fdi_gyro.csv", "summary.json",
                                             "trajectory.csv"}));
  const Result bad = Run("run paper_accel_step --outputs trajectory,plots --out bad");
  EXPECT_EQ(bad.status, 2) << Describe(bad);
  EXPECT_NE(bad.err.find("key 'output.files[1]': must be one of: trajectory, events, kml, "
                         "navigation, imu, fdi, found 'plots'"),
            std::string::npos)
      << Describe(bad);
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

TEST_F(Cli, RunSaysWhichEarlierFilesItRemoved) {
  ASSERT_EQ(Run("run paper_accel_step --set duration_s=2 --out d --quiet").status, 0);
  fs::create_directories(dir_ / "d" / "plots");
  Write("d/plots/fdi_accel_fault1_zoom.png", "old");
  Write("d/notes.txt", "mine");
  const Result r = Run("run ascent_nominal --set duration_s=2 --out d");
  ASSERT_EQ(r.status, 0) << Describe(r);
  EXPECT_NE(r.out.find("replaced an earlier run's files in d: 8 removed before this run"),
            std::string::npos)
      << Describe(r);
  EXPECT_FALSE(fs::exists(dir_ / "d" / "fdi_accel.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "d" / "plots" / "fdi_accel_fault1_zoom.png"));
  EXPECT_EQ(ReadFile(dir_ / "d" / "notes.txt"), "mine");
  // Into an empty directory: nothing to say.
  const Result e = Run("run ascent_nominal --set duration_s=2 --out e");
  EXPECT_EQ(e.out.find("replaced"), std::string::npos) << Describe(e);
}

TEST_F(Cli, CampaignRunAloneTakesSetAndWritesItsFdiFiles) {
  const Result r = Run("run --campaign fdi_rates --index 3 --set duration_s=260 --out c --quiet");
  ASSERT_EQ(r.status, 0) << Describe(r);
  EXPECT_TRUE(fs::exists(dir_ / "c" / "fdi_gyro.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "c" / "fdi_accel.csv"));
  const auto j = nlohmann::json::parse(ReadFile(dir_ / "c" / "summary.json"));
  EXPECT_EQ(j["duration_s"], 260.0);
  EXPECT_EQ(j["scenario"], "fdi_rates_run3");
  const Result seed = Run("run --campaign fdi_rates --index 3 --seed 4 --out s");
  EXPECT_EQ(seed.status, 2) << Describe(seed);
  const Result c = Run("check campaigns/fdi_rates --set duration_s=260");
  EXPECT_EQ(c.status, 0) << Describe(c);
  EXPECT_NE(c.out.find("campaign 'fdi_rates'"), std::string::npos) << Describe(c);
}

TEST_F(Cli, FdiDesignPrintsTheTableAndRefusesBadAxes) {
  const Result r =
      Run("fdi design --noise-sigma 1 --pfa 1e-6 --pd 0.5 --samples 2000 --json d.json");
  ASSERT_EQ(r.status, 0) << Describe(r);
  EXPECT_NE(r.out.find("sensors {1,2,3,4,5,6}: dof 3, threshold 30.66"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("     1  0.5000  7.57"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(ReadFile(dir_ / "d.json"));
  EXPECT_EQ(j["sets"].size(), 22u);
  EXPECT_TRUE(j["sets"][21]["rows"][0]["p_isolate"].is_null());  // 4 sensors: detection only
  Write("axes.txt", "# x y z\n1 0 0\n0 1 0\n0 0 1\n1, 1, 1\n");
  EXPECT_EQ(Run("fdi design --axes axes.txt --noise-sigma 1").status, 0);
  Write("bad.txt", "1 0 0\n0 1 0\n0 0 1\n1 1\n");
  const Result b = Run("fdi design --axes bad.txt --noise-sigma 1");
  EXPECT_EQ(b.status, 2) << Describe(b);
  EXPECT_NE(b.err.find("bad.txt:4: an axis needs 3 numbers, found 2"), std::string::npos)
      << Describe(b);
  EXPECT_EQ(Run("fdi design --sensors 7 --noise-sigma 1").status, 2);
  EXPECT_EQ(Run("fdi design --noise-sigma 0").status, 2);
}

TEST(KeyReference, DocsPageIsTheLoadersOwnTable) {
  const std::string doc =
      ReadFile(std::string(ROCKETSIM_SOURCE_DIR) + "/docs/scenario_reference.md");
  const std::string now = rocketsim::scenarios::ScenarioKeyReference();
  EXPECT_TRUE(doc == now)
      << "docs/scenario_reference.md is not what the declarations say: regenerate it with "
         "`build/apps/rocketsim reference > docs/scenario_reference.md` and review the diff";
  // Keys that apply only with some choice are in it, with type, unit, default and rule.
  for (const char* row :
       {"| `guidance.phases[].angle_deg` | number | deg | required (where it applies) | must be in "
        "(0, 90); only with type: kick |",
        "| `imu.faults[].rate_mg_per_s` | number | mg/s | optional |",
        "| `environment.earth.radius_m` | number | m | 6371008.8 | must be in [100000, 100000000]; "
        "only with shape: sphere |",
        "| `fdi.accel.pfa` | number |  | 1e-06 | must be in (0, 1); at most one of pfa or "
        "threshold |",
        "| `output.files` | list of: trajectory, events, kml, navigation, imu, fdi |"}) {
    EXPECT_NE(now.find(row), std::string::npos) << row;
  }
}

TEST(NullValue, RemovesAKeyInheritedFromTheBase) {
  using rocketsim::scenarios::LoadScenario;
  // paper_accel_step gives fdi.accel.pfa; a threshold beside it is refused...
  try {
    LoadScenario("base: paper_accel_step\nfdi: {accel: {threshold: 40}}\n", "t.yaml");
    ADD_FAILURE() << "pfa and threshold together were accepted";
  } catch (const rocketsim::input::InputError& e) {
    EXPECT_NE(e.rule().find("at most one of pfa and threshold"), std::string::npos) << e.what();
  }
  // ...unless the file takes pfa back with null (or ~, or an empty value), or --set does.
  for (const char* text :
       {"base: paper_accel_step\nfdi: {accel: {pfa: null, threshold: 40}}\n",
        "base: paper_accel_step\nfdi:\n  accel:\n    pfa: ~\n    threshold: 40\n",
        "base: paper_accel_step\nfdi:\n  accel:\n    pfa:\n    threshold: 40\n"}) {
    const auto s = LoadScenario(text, "t.yaml");
    ASSERT_TRUE(s.fdi_accel.config.threshold.has_value()) << text;
    EXPECT_EQ(*s.fdi_accel.config.threshold, 40.0);
  }
  const auto s = LoadScenario("base: paper_accel_step\n", "t.yaml",
                              {"fdi.accel.pfa=null", "fdi.accel.threshold=35"});
  EXPECT_EQ(*s.fdi_accel.config.threshold, 35.0);
  // A null required key is a missing key.
  try {
    LoadScenario("base: paper_accel_step\nduration_s: null\n", "t.yaml");
    ADD_FAILURE() << "a null duration_s was accepted";
  } catch (const rocketsim::input::InputError& e) {
    EXPECT_EQ(e.key(), "duration_s");
    EXPECT_NE(e.rule().find("required key is missing"), std::string::npos) << e.what();
  }
}

TEST(UnknownKey, ListsTheValidKeysAndSuggestsTheNearest) {
  using rocketsim::scenarios::LoadScenario;
  try {
    LoadScenario("base: paper_accel_step\nfdi: {accel: {pfa_per_sample: 1e-6}}\n", "t.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const rocketsim::input::InputError& e) {
    EXPECT_EQ(e.key(), "fdi.accel.pfa_per_sample");
    EXPECT_NE(e.rule().find("unknown key: did you mean 'pfa'?"), std::string::npos) << e.what();
    // The valid keys, present or not (threshold is absent from the file and its base).
    EXPECT_NE(e.rule().find("valid keys here: "), std::string::npos) << e.what();
    EXPECT_NE(e.rule().find("threshold"), std::string::npos) << e.what();
    EXPECT_NE(e.rule().find("settle_s"), std::string::npos) << e.what();
  }
  try {
    LoadScenario("base: ascent_nominal\nduraton_s: 10\n", "t.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const rocketsim::input::InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(e.rule().find("did you mean 'duration_s'?"), std::string::npos) << e.what();
  }
  // Nothing near: no suggestion, but still the list.
  try {
    LoadScenario("base: ascent_nominal\nzzzz: 1\n", "t.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const rocketsim::input::InputError& e) {
    EXPECT_EQ(e.rule().find("did you mean"), std::string::npos) << e.what();
    EXPECT_NE(e.rule().find("duration_s"), std::string::npos) << e.what();
  }
  EXPECT_EQ(rocketsim::input::EditDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(rocketsim::input::EditDistance("", "abc"), 3u);
}

TEST(Warnings, ExpectedFalseAlarmsIsTheBinomialTail) {
  using rocketsim::scenarios::ExpectedFalseAlarms;
  // chi^2(3) exceeds 30.664850 with probability 1e-6 (the pfa the threshold was made from).
  EXPECT_NEAR(ExpectedFalseAlarms(30.664850, 3, 1, 1, 37500.0), 0.0375, 1e-6);
  // 2 of 3: 3 p^2 (1 - p) + p^3.
  const double p = 0.01, thr = 11.344867;  // chi^2(3) upper 1 % point
  EXPECT_NEAR(ExpectedFalseAlarms(thr, 3, 2, 3, 1000.0), 1000.0 * (3 * p * p * (1 - p) + p * p * p),
              1e-4);
  // 3 of 3: p^3.
  EXPECT_NEAR(ExpectedFalseAlarms(thr, 3, 3, 3, 1e6), 1e6 * p * p * p, 1e-3);
}

TEST(KeyReference, UnitsFollowTheSuffix) {
  using rocketsim::input::UnitOfKey;
  EXPECT_EQ(UnitOfKey("imu.gyro.bias_1sigma_deg_h"), "deg/h");
  EXPECT_EQ(UnitOfKey("imu.faults[i].rate_deg_h_per_s"), "deg/h/s");
  EXPECT_EQ(UnitOfKey("vehicle.stages[i].dry.inertia_kg_m2.xx"), "kg m^2");
  EXPECT_EQ(UnitOfKey("initial.velocity_ned_m_s"), "m/s");
  EXPECT_EQ(UnitOfKey("fdi.gyro.pfa"), "");
}

}  // namespace
