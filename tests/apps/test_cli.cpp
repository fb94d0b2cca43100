// The rocketsim command line, run as a real process: exit statuses (0 ok, 2 bad input with
// nothing written, 3 runtime failure with outputs kept), error messages naming file:line, key
// and rule, and the run outputs (trajectory.csv, events.csv, summary.json, trajectory.kml).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/loader.h"
#include "tests/apps/cli_support.h"

namespace {

using rocketsim::test::Body;
using rocketsim::test::Cli;
using rocketsim::test::Describe;
using rocketsim::test::Lines;
using rocketsim::test::ReadFile;
using rocketsim::test::Result;
using rocketsim::test::Split;
namespace fs = std::filesystem;

// A single-stage scenario with a bad value on line 12 (the key is
// vehicle.stages[0].dry.mass_kg).
const char* kBadScenario =
    "name: bad_mass\n"                                         // 1
    "duration_s: 10\n"                                         // 2
    "initial:\n"                                               // 3
    "  lat_deg: 10\n"                                          // 4
    "  lon_deg: 20\n"                                          // 5
    "  alt_m: 100\n"                                           // 6
    "  euler_deg: {yaw: 0, pitch: 90, roll: 0}\n"              // 7
    "vehicle:\n"                                               // 8
    "  stages:\n"                                              // 9
    "    - name: s1\n"                                         // 10
    "      dry:\n"                                             // 11
    "        mass_kg: -3\n"                                    // 12
    "        cg_m: [1, 0, 0]\n"                                // 13
    "        inertia_kg_m2: {xx: 10, yy: 100, zz: 100}\n"      // 14
    "      propellant: {mass_kg: 50, cg_full_m: [1, 0, 0]}\n"  // 15
    "      engine:\n"                                          // 16
    "        thrust_vac_N: 5000\n"                             // 17
    "        isp_vac_s: 250\n"                                 // 18
    "        gimbal_point_m: [0, 0, 0]\n"                      // 19
    "        ignition: {time_s: 0}\n"                          // 20
    "      aero: {reference_area_m2: 0.1, CA: 0.3}\n";         // 21

// ---------------------------------------------------------------------------------------
// Bad input: exit 2, a message naming file:line, key and rule, nothing written

TEST_F(Cli, BadScenarioFileExits2AndWritesNothing) {
  const fs::path file = Write("bad.yaml", kBadScenario);
  const fs::path out = dir_ / "out_run";
  const Result r = Run("run '" + file.string() + "' --out '" + out.string() + "'");
  EXPECT_EQ(r.status, 2) << Describe(r);
  EXPECT_NE(r.err.find(file.string() + ":12:"), std::string::npos) << Describe(r);
  EXPECT_NE(r.err.find("vehicle.stages[0].dry.mass_kg"), std::string::npos) << Describe(r);
  EXPECT_NE(r.err.find("must be in (0, 10000000]"), std::string::npos) << Describe(r);
  EXPECT_NE(r.err.find("-3"), std::string::npos) << Describe(r);
  EXPECT_FALSE(fs::exists(out)) << "the --out directory was created for bad input";
  // check reports the same.
  const Result c = Run("check '" + file.string() + "'");
  EXPECT_EQ(c.status, 2) << Describe(c);
  EXPECT_NE(c.err.find(file.string() + ":12:"), std::string::npos) << Describe(c);
  EXPECT_NE(c.err.find("vehicle.stages[0].dry.mass_kg"), std::string::npos) << Describe(c);
}

TEST_F(Cli, RelativeScenarioPathIsNamedAsGiven) {
  Write("bad.yaml", kBadScenario);
  const Result r = Run("run bad.yaml --out out_rel");
  EXPECT_EQ(r.status, 2) << Describe(r);
  EXPECT_NE(r.err.find("bad.yaml:12:"), std::string::npos) << Describe(r);
  EXPECT_FALSE(fs::exists(dir_ / "out_rel"));
}

TEST_F(Cli, SyntaxErrorExits2) {
  std::string text = kBadScenario;
  text.replace(text.find("  alt_m: 100"), 12, "   alt_m: 100");  // bad indentation, line 6
  const fs::path file = Write("syntax.yaml", text);
  const Result r = Run("run '" + file.string() + "' --out out_syntax");
  EXPECT_EQ(r.status, 2) << Describe(r);
  EXPECT_NE(r.err.find("syntax.yaml:6:"), std::string::npos) << Describe(r);
  EXPECT_NE(r.err.find("YAML syntax error"), std::string::npos) << Describe(r);
  EXPECT_FALSE(fs::exists(dir_ / "out_syntax"));
}

TEST_F(Cli, BadSetExits2AndWritesNothing) {
  struct Case {
    std::string set, key, rule;
  };
  const std::vector<Case> cases = {
      {"duration_s=-5", "duration_s", "must be in (0, "},
      {"vehicle.stages[0].dry.bogus=1", "vehicle.stages[0].dry.bogus", "unknown key"},
      {"duration_s", "duration_s", "must have the form key.path=value"},
      {"duration_s.x=1", "duration_s.x", "runs through a scalar"},
      {"guidance.phases[9].end_s=1", "guidance.phases[9].end_s", "no list element [9]"},
      {"initial.euler_deg.pitch=.nan", "initial.euler_deg.pitch", "must be a finite number"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.set);
    const Result r = Run("run ascent_nominal --set '" + c.set + "' --out out_set");
    EXPECT_EQ(r.status, 2) << Describe(r);
    EXPECT_NE(r.err.find("'" + c.key + "'"), std::string::npos) << Describe(r);
    EXPECT_NE(r.err.find(c.rule), std::string::npos) << Describe(r);
    EXPECT_FALSE(fs::exists(dir_ / "out_set"));
    const Result k = Run("check ascent_nominal --set '" + c.set + "'");
    EXPECT_EQ(k.status, 2) << Describe(k);
  }
}

TEST_F(Cli, BadArgumentsExit2) {
  const std::vector<std::string> cases = {
      "run ascent_nominal --bogus-option --out out_args",
      "run ascent_nominal --seed -5 --out out_args",
      "run ascent_nominal --seed abc --out out_args",
      "run ascent_nominal --seed 3000000000 --out out_args",
      "run ascent_nominal --out",
      "run no_such_scenario --out out_args",
      "check",
      "check no_such_scenario",
      "fly ascent_nominal",
      "",
  };
  for (const auto& a : cases) {
    SCOPED_TRACE(a);
    const Result r = Run(a);
    EXPECT_EQ(r.status, 2) << Describe(r);
    EXPECT_FALSE(r.err.empty()) << "no message on stderr";
    EXPECT_FALSE(fs::exists(dir_ / "out_args"));
  }
  const Result r = Run("run no_such_scenario --out out_args");
  EXPECT_NE(r.err.find("no_such_scenario"), std::string::npos) << Describe(r);
  EXPECT_NE(r.err.find("no such file"), std::string::npos) << Describe(r);
}

// ---------------------------------------------------------------------------------------
// check, list, --version, --help

TEST_F(Cli, CheckEveryShippedScenario) {
  for (const auto& n : rocketsim::scenarios::EmbeddedScenarioNames()) {
    SCOPED_TRACE(n);
    const Result r = Run("check " + n);
    EXPECT_EQ(r.status, 0) << Describe(r);
    EXPECT_NE(r.out.find("ok"), std::string::npos) << Describe(r);
    const Result f =
        Run("check '" + std::string(ROCKETSIM_SOURCE_DIR) + "/scenarios/data/" + n + ".yaml'");
    EXPECT_EQ(f.status, 0) << Describe(f);
  }
  // check writes nothing.
  EXPECT_FALSE(fs::exists(dir_ / "runs"));
}

TEST_F(Cli, ListNamesTheShippedScenarios) {
  const Result r = Run("list");
  EXPECT_EQ(r.status, 0) << Describe(r);
  auto names = rocketsim::scenarios::EmbeddedScenarioNames();
  names.push_back("campaigns/fdi_rates");
  names.push_back("campaigns/mission_noise_ratio");
  names.push_back("campaigns/mission_outcome");
  names.push_back("campaigns/noise_ratio_sweep");
  EXPECT_EQ(Lines(r.out), names) << Describe(r);
}

TEST_F(Cli, VersionAndHelp) {
  const Result v = Run("--version");
  EXPECT_EQ(v.status, 0) << Describe(v);
  EXPECT_EQ(v.out.rfind("rocketsim ", 0), 0u) << Describe(v);
  // "rocketsim X.Y.Z (SUNDIALS A.B.C, optimised build in .deps/sundials | system package)"
  const std::string ver = v.out.substr(std::string("rocketsim ").size());
  ASSERT_FALSE(ver.empty());
  EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(ver[0]))) << Describe(v);
  EXPECT_NE(ver.find('.'), std::string::npos) << Describe(v);
  // ... "(SUNDIALS 6.x.y, <which build>)": the integrator library in use is named.
  EXPECT_NE(ver.find("(SUNDIALS 6."), std::string::npos) << Describe(v);

  const Result h = Run("--help");
  EXPECT_EQ(h.status, 0) << Describe(h);
  for (const char* word : {"run", "check", "list"}) {
    EXPECT_NE(h.out.find(word), std::string::npos) << word << "\n" << Describe(h);
  }
  const Result rh = Run("run --help");
  EXPECT_EQ(rh.status, 0) << Describe(rh);
  for (const char* word : {"--out", "--seed", "--set"}) {
    EXPECT_NE(rh.out.find(word), std::string::npos) << word << "\n" << Describe(rh);
  }
  EXPECT_FALSE(fs::exists(dir_ / "runs"));
}

// ---------------------------------------------------------------------------------------
// Successful runs

TEST_F(Cli, ShortRunWritesAllOutputs) {
  const fs::path out = dir_ / "run5";
  const Result r =
      Run("run ascent_nominal --set duration_s=5 --seed 7 --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << Describe(r);

  // trajectory.csv: the required columns, one row per 0.1 s (10 Hz) including t = 0 and 5.
  const auto traj = Lines(Body(ReadFile(out / "trajectory.csv")));
  ASSERT_GE(traj.size(), 2u);
  const auto header = Split(traj[0], ',');
  for (const char* col :
       {"t_s", "lat_deg", "lon_deg", "alt_m", "v_north_m_s", "v_east_m_s", "v_down_m_s", "yaw_deg",
        "pitch_deg", "roll_deg", "omega_x_rad_s", "omega_y_rad_s", "omega_z_rad_s", "mass_kg",
        "mach", "qbar_Pa", "alpha_deg", "thrust_N"}) {
    EXPECT_NE(std::find(header.begin(), header.end(), col), header.end())
        << "missing column " << col;
  }
  EXPECT_EQ(header.front(), "t_s");
  EXPECT_EQ(traj.size(), 1u + 51u);
  for (std::size_t i = 1; i < traj.size(); ++i) {
    EXPECT_EQ(Split(traj[i], ',').size(), header.size()) << "row " << i;
  }
  EXPECT_DOUBLE_EQ(std::stod(Split(traj[1], ',')[0]), 0.0);
  EXPECT_NEAR(std::stod(Split(traj.back(), ',')[0]), 5.0, 1e-9);
  // It flew up.
  const auto alt_col = std::find(header.begin(), header.end(), "alt_m") - header.begin();
  EXPECT_GT(std::stod(Split(traj.back(), ',')[static_cast<std::size_t>(alt_col)]), 10.0);

  // events.csv: header, then first-stage ignition at t = 0.
  const auto events = Lines(Body(ReadFile(out / "events.csv")));
  ASSERT_GE(events.size(), 2u);
  EXPECT_EQ(events[0], "t_s,event,detail");
  EXPECT_NE(events[1].find("ignition"), std::string::npos);

  // summary.json.
  const auto j = nlohmann::json::parse(ReadFile(out / "summary.json"));
  EXPECT_EQ(j.at("status"), "ok");
  EXPECT_EQ(j.at("scenario"), "ascent_nominal");
  EXPECT_EQ(j.at("seed"), 7);
  EXPECT_NEAR(j.at("sim_time_s").get<double>(), 5.0, 1e-9);
  EXPECT_GE(j.at("wall_time_s").get<double>(), 0.0);
  ASSERT_TRUE(j.at("events").is_array());
  ASSERT_FALSE(j.at("events").empty());
  EXPECT_EQ(j.at("events")[0].at("event"), "ignition");
  EXPECT_TRUE(j.at("final_state").is_object());
  EXPECT_NEAR(j.at("final_state").at("t_s").get<double>(), 5.0, 1e-9);
  EXPECT_FALSE(j.contains("failure"));

  // trajectory.kml: a closed KML document.
  const std::string kml = ReadFile(out / "trajectory.kml");
  EXPECT_NE(kml.find("<kml"), std::string::npos);
  EXPECT_NE(kml.find("</kml>"), std::string::npos);
  EXPECT_NE(kml.find("<coordinates>"), std::string::npos);

  // Only the warning that a 5 s flight stops mid-burn.
  for (const auto& line : Lines(r.err)) {
    if (!line.empty()) EXPECT_EQ(line.rfind("rocketsim: warning:", 0), 0u) << Describe(r);
  }
  EXPECT_NE(r.out.find(out.string()), std::string::npos) << Describe(r);
}

TEST_F(Cli, RunWithoutScenarioFliesTheDefault) {
  const Result r = Run("run --set duration_s=2 --out dflt");
  ASSERT_EQ(r.status, 0) << Describe(r);
  const auto j = nlohmann::json::parse(ReadFile(dir_ / "dflt" / "summary.json"));
  EXPECT_EQ(j.at("scenario"), "paper_accel_step");
  EXPECT_EQ(j.at("source"), "embedded:paper_accel_step.yaml");
  EXPECT_NEAR(j.at("sim_time_s").get<double>(), 2.0, 1e-9);
  EXPECT_EQ(j.at("seed"), 1);  // the scenario's seed without --seed
}

TEST_F(Cli, DefaultOutputDirectoryIsRunsScenarioName) {
  const Result r = Run("run ascent_nominal --set duration_s=1");
  ASSERT_EQ(r.status, 0) << Describe(r);
  EXPECT_TRUE(fs::exists(dir_ / "runs" / "ascent_nominal" / "summary.json"));
}

TEST_F(Cli, SetMayFollowTheScenario) {
  // Repeated --set options, each with one assignment.
  const Result r = Run("run ascent_nominal --set duration_s=2 --set output.kml=false --out twoset");
  ASSERT_EQ(r.status, 0) << Describe(r);
  EXPECT_FALSE(fs::exists(dir_ / "twoset" / "trajectory.kml"));
  EXPECT_TRUE(fs::exists(dir_ / "twoset" / "trajectory.csv"));
}

TEST_F(Cli, SetBeforeTheScenarioDoesNotSwallowIt) {
  // Options may come before the positional scenario, as with --out and --seed. A --set that
  // takes every following word as another assignment turns the scenario name into a
  // malformed assignment ("--set: key 'nesc_01': must have the form key.path=value").
  const Result r = Run("run --set duration_s=1 nesc_01 --out before");
  ASSERT_EQ(r.status, 0) << Describe(r);
  const auto j = nlohmann::json::parse(ReadFile(dir_ / "before" / "summary.json"));
  EXPECT_EQ(j.at("scenario"), "nesc_01");
  const Result c = Run("check --set duration_s=1 nesc_01");
  EXPECT_EQ(c.status, 0) << Describe(c);
}

TEST_F(Cli, SameSeedGivesIdenticalOutputs) {
  const Result a = Run("run ascent_nominal --set duration_s=3 --seed 11 --out a");
  const Result b = Run("run ascent_nominal --set duration_s=3 --seed 11 --out b");
  ASSERT_EQ(a.status, 0) << Describe(a);
  ASSERT_EQ(b.status, 0) << Describe(b);
  const std::string ta = ReadFile(dir_ / "a" / "trajectory.csv");
  ASSERT_FALSE(ta.empty());
  // Identical but for the run id line, which names the same scenario (hash) and seed.
  EXPECT_TRUE(Body(ta) == Body(ReadFile(dir_ / "b" / "trajectory.csv")))
      << "trajectory.csv differs between runs";
  EXPECT_TRUE(Body(ReadFile(dir_ / "a" / "events.csv")) ==
              Body(ReadFile(dir_ / "b" / "events.csv")));
  EXPECT_TRUE(Body(ReadFile(dir_ / "a" / "trajectory.kml")) ==
              Body(ReadFile(dir_ / "b" / "trajectory.kml")));
  const auto ja = nlohmann::json::parse(ReadFile(dir_ / "a" / "summary.json"));
  const auto jb = nlohmann::json::parse(ReadFile(dir_ / "b" / "summary.json"));
  EXPECT_EQ(ja["run"]["scenario_hash"], jb["run"]["scenario_hash"]);
  EXPECT_EQ(ja["run"]["seed"], 11);
}

// Every file a run writes names the run: the same run id as summary.json's, with the
// scenario, seed, version, start time and scenario hash.
TEST_F(Cli, EveryFileCarriesTheRunId) {
  const Result r = Run("run paper_accel_step --set duration_s=2 --set imu.csv=true --out ids");
  ASSERT_EQ(r.status, 0) << Describe(r);
  const fs::path out = dir_ / "ids";
  const auto j = nlohmann::ordered_json::parse(ReadFile(out / "summary.json"));
  const std::string id = j["run"]["id"];
  ASSERT_EQ(id.size(), 16u);
  EXPECT_EQ(j.begin().key(), "run") << "run first in summary.json";
  EXPECT_EQ(std::next(j.begin()).key(), "status") << "then status";
  const std::string line = "# rocketsim run_id=" + id + " scenario=paper_accel_step seed=" +
                           std::to_string(j["run"]["seed"].get<int>()) + " version=";
  int files = 0;
  for (const char* f : {"trajectory.csv", "events.csv", "navigation.csv", "imu.csv", "fdi_gyro.csv",
                        "fdi_accel.csv"}) {
    const std::string text = ReadFile(out / f);
    EXPECT_EQ(text.rfind(line, 0), 0u) << f << " starts: " << text.substr(0, 120);
    EXPECT_NE(text.find("scenario_hash=" + j["run"]["scenario_hash"].get<std::string>()),
              std::string::npos)
        << f;
    ++files;
  }
  EXPECT_EQ(files, 6);
  EXPECT_NE(ReadFile(out / "trajectory.kml").find("<!-- rocketsim run_id=" + id + " "),
            std::string::npos);
  // A changed scenario changes the hash.
  const Result r2 = Run("run paper_accel_step --set duration_s=3 --out ids2 --quiet");
  ASSERT_EQ(r2.status, 0) << Describe(r2);
  const auto j2 = nlohmann::ordered_json::parse(ReadFile(dir_ / "ids2" / "summary.json"));
  EXPECT_NE(j2["run"]["scenario_hash"], j["run"]["scenario_hash"]);
}

// ---------------------------------------------------------------------------------------
// Runtime failure: exit 3, outputs kept, summary.json "failed"

TEST_F(Cli, RuntimeFailureExits3AndKeepsOutputs) {
  // A strongly anti-damping pitch/yaw aerodynamic derivative (Cmq > 0: legal input, the
  // schema accepts any real) makes the body rates grow without bound within half a second:
  // CVODE runs out of steps (CV_TOO_MUCH_WORK) mid-flight.
  const Result r = Run(
      "run ascent_nominal --set duration_s=5 --set vehicle.stages[0].aero.damping.Cmq_per_rad=1e7 "
      "--set vehicle.stages[0].aero.damping.Cnr_per_rad=1e7 --out fail");
  ASSERT_EQ(r.status, 3) << Describe(r);
  EXPECT_NE(r.err.find("run failed"), std::string::npos) << Describe(r);
  const fs::path out = dir_ / "fail";
  const auto j = nlohmann::json::parse(ReadFile(out / "summary.json"));
  EXPECT_EQ(j.at("status"), "failed");
  ASSERT_TRUE(j.contains("failure"));
  const double t_fail = j.at("failure").at("t_s").get<double>();
  EXPECT_GT(t_fail, 0.1);
  EXPECT_LT(t_fail, 5.0);
  EXPECT_NE(j.at("failure").at("reason").get<std::string>().find("CV"), std::string::npos)
      << j.dump(2);
  EXPECT_EQ(j.at("scenario"), "ascent_nominal");
  // The rows written before the failure are kept: 10 Hz rows from t = 0 up to the failure.
  const auto traj = Lines(Body(ReadFile(out / "trajectory.csv")));
  ASSERT_GE(traj.size(), 3u);
  EXPECT_EQ(Split(traj[0], ',').front(), "t_s");
  const double t_last = std::stod(Split(traj.back(), ',')[0]);
  EXPECT_LE(t_last, t_fail + 1e-9);
  EXPECT_GE(static_cast<double>(traj.size() - 1), std::floor(t_fail * 10.0));
  const auto events = Lines(Body(ReadFile(out / "events.csv")));
  ASSERT_GE(events.size(), 2u);
  EXPECT_NE(events[1].find("ignition"), std::string::npos);
  EXPECT_NE(ReadFile(out / "trajectory.kml").find("</kml>"), std::string::npos);
}

}  // namespace

namespace {

// The run digest: how the flight ended, its events, the faults and FDI decisions with times
// and sensors, the navigation error; --quiet leaves only the one-line result.
TEST_F(Cli, RunPrintsADigestUnlessQuiet) {
  const Result r = Run("run paper_accel_step --set duration_s=40 --set fdi.csv=false --out d");
  ASSERT_EQ(r.status, 0) << Describe(r);
  EXPECT_NE(r.out.find("  ended: end of the flight time at t = 40.00 s"), std::string::npos)
      << Describe(r);
  EXPECT_NE(r.out.find("  events: ignition stage1 at 0.00 s"), std::string::npos) << Describe(r);
  EXPECT_NE(r.out.find("fault_start accel 1 step at 30.00 s"), std::string::npos) << Describe(r);
  EXPECT_NE(r.out.find("fdi_isolation accel sensor 1 at 30.00 s"), std::string::npos)
      << Describe(r);
  EXPECT_NE(r.out.find("  navigation error at the end: "), std::string::npos) << Describe(r);
  EXPECT_EQ(r.out.find("  orbit"), std::string::npos) << Describe(r);  // no orbit guidance
  const Result q =
      Run("run paper_accel_step --set duration_s=2 --set fdi.csv=false --out q --quiet");
  ASSERT_EQ(q.status, 0) << Describe(q);
  EXPECT_EQ(Lines(q.out).size(), 1u) << Describe(q);
  // With orbit guidance: the cut-off among the events, and the orbit at the end of thrust.
  const Result o = Run("run orbit_insertion --set duration_s=370 --outputs events --out o");
  ASSERT_EQ(o.status, 0) << Describe(o);
  EXPECT_NE(o.out.find(", cutoff stage2 at "), std::string::npos) << Describe(o);
  EXPECT_NE(o.out.find("  orbit at the end of thrust ("), std::string::npos) << Describe(o);
  EXPECT_NE(o.out.find(" s, guidance): perigee "), std::string::npos) << Describe(o);
  const Result early = Run("run orbit_insertion --set duration_s=200 --outputs events --out e");
  ASSERT_EQ(early.status, 0) << Describe(early);
  EXPECT_NE(early.out.find("  orbit: the guided stage's thrust had not ended"), std::string::npos)
      << Describe(early);
}

// A file with base: and no name of its own is named after itself, so it does not write into
// the base's runs/<name>/; a name given by --set still wins.
TEST_F(Cli, BaseFileWithoutNameTakesItsStem) {
  Write("my_variant.yaml", "base: nesc_01\nduration_s: 1\n");
  const Result r = Run("run my_variant.yaml");
  ASSERT_EQ(r.status, 0) << Describe(r);
  EXPECT_TRUE(fs::exists(dir_ / "runs" / "my_variant" / "summary.json")) << Describe(r);
  EXPECT_FALSE(fs::exists(dir_ / "runs" / "nesc_01"));
  const Result c = Run("check my_variant.yaml --set name=other");
  EXPECT_NE(c.out.find("scenario 'other'"), std::string::npos) << Describe(c);
}

TEST_F(Cli, RunCountOutOfRangeSaysTheRange) {
  const Result r = Run("montecarlo fdi_rates --runs 0");
  EXPECT_EQ(r.status, 2) << Describe(r);
  EXPECT_NE(r.err.find("not in range 1 to 1000000"), std::string::npos) << Describe(r);
}

}  // namespace
