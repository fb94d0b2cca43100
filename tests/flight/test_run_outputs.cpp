// What a run reports about its own flight: tick times as entered (0.1 s, not the sum of ten
// 0.01 s steps), summary extremes that bound every logged value and sit on a tick, and the
// Flight-detail outputs equal to the full evaluation in every field they fill.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "../dynamics/nesc_csv.h"
#include "flight/closed_loop.h"
#include "flight/runner.h"
#include "scenarios/loader.h"

namespace {

using rocketsim::dynamics::ModelOutputs;
using rocketsim::dynamics::OutputDetail;
using rocketsim::flight::Scenario;
using rocketsim::scenarios::LoadScenarioFile;

struct RunFiles {
  rocketsim::test::CsvColumns traj;
  nlohmann::json summary;
};

RunFiles Fly(Scenario s, const std::string& tag) {
  rocketsim::flight::RunOptions opt;
  opt.out_dir = (std::filesystem::temp_directory_path() / ("rocketsim_test_run_" + tag)).string();
  const auto r = rocketsim::flight::RunScenario(s, opt);
  EXPECT_TRUE(r.ok) << r.reason;
  RunFiles run;
  run.traj = rocketsim::test::ReadCsv(opt.out_dir + "/trajectory.csv");
  std::ifstream in(opt.out_dir + "/summary.json");
  in >> run.summary;
  std::filesystem::remove_all(opt.out_dir);
  return run;
}

// ascent_nominal without its IMU for 90 s (through max-q), trajectory at 10 Hz.
TEST(RunOutputs, TickTimesPrintAsEnteredAndExtremesBoundTheRows) {
  Scenario s = LoadScenarioFile("ascent_nominal");
  s.imu.reset();
  s.duration_s = 90.0;
  const RunFiles run = Fly(s, "ascent");
  const auto& t = run.traj.Col("t_s");
  ASSERT_EQ(t.size(), 901u);
  for (std::size_t k = 0; k < t.size(); ++k) {
    ASSERT_EQ(t[k], static_cast<double>(k) / 10.0) << "row " << k;  // exactly: 0.1, 0.2, ...
  }
  const nlohmann::json& x = run.summary.at("extremes");
  const auto check = [&](const std::string& col, const std::string& key, const std::string& t_key) {
    const auto& v = run.traj.Col(col);
    double row_max = -INFINITY;
    for (double a : v) row_max = std::max(row_max, a);
    const double m = x.at(key).get<double>(), tm = x.at(t_key).get<double>();
    // Sampled at every tick, the extreme is at least the largest 10 Hz row ...
    EXPECT_GE(m, row_max) << key;
    // ... and, for these smooth quantities, exceeds it by at most what 0.05 s can add.
    EXPECT_LE(m - row_max, 1e-3 * std::abs(row_max)) << key;
    // Its time is a tick time.
    EXPECT_NEAR(tm * 100.0, std::round(tm * 100.0), 1e-6) << t_key;
  };
  check("qbar_Pa", "max_qbar_Pa", "t_max_qbar_s");
  check("mach", "max_mach", "t_max_mach_s");
  check("alt_m", "max_alt_m", "t_max_alt_s");
  // Max-q of this ascent lies inside the flight, not at its end.
  EXPECT_GT(x.at("t_max_qbar_s").get<double>(), 30.0);
  EXPECT_LT(x.at("t_max_qbar_s").get<double>(), 85.0);
  // The altitude rises throughout: its maximum is the last row.
  EXPECT_EQ(x.at("t_max_alt_s").get<double>(), 90.0);
  EXPECT_EQ(x.at("max_alt_m").get<double>(), run.traj.Col("alt_m").back());
  // The specific force (tick averages at the IMU) peaks within a tick of the row maximum.
  const auto& fg = run.traj.Col("f_imu_g");
  double f_max = 0.0;
  for (double a : fg) f_max = std::max(f_max, a);
  EXPECT_NEAR(x.at("max_specific_force_g").get<double>(), f_max, 0.01 * f_max);
}

TEST(RunOutputs, FlightDetailEqualsFullWhereItIsFilled) {
  Scenario s = LoadScenarioFile("paper_accel_step");
  rocketsim::flight::ClosedLoop loop(s);
  std::vector<rocketsim::dynamics::SimEvent> ev;
  for (int k = 0; k < 6000; ++k) loop.Step(&ev);  // to 60 s: transonic, stage 1 burning
  ModelOutputs flight, full;
  loop.truth().Outputs(&flight, OutputDetail::Flight);
  loop.truth().Outputs(&full, OutputDetail::Full);
  EXPECT_EQ(flight.t_s, full.t_s);
  EXPECT_EQ(flight.p_IB_I, full.p_IB_I);
  EXPECT_EQ(flight.v_IB_I, full.v_IB_I);
  EXPECT_EQ(flight.q_IB.coeffs(), full.q_IB.coeffs());
  EXPECT_EQ(flight.omega_IB_B, full.omega_IB_B);
  EXPECT_EQ(flight.p_IB_E, full.p_IB_E);
  EXPECT_EQ(flight.v_IB_E, full.v_IB_E);
  EXPECT_EQ(flight.geodetic.alt_m, full.geodetic.alt_m);
  EXPECT_EQ(flight.geodetic.lat_rad, full.geodetic.lat_rad);
  EXPECT_EQ(flight.v_ned_m_s, full.v_ned_m_s);
  EXPECT_EQ(flight.R_NB, full.R_NB);
  EXPECT_EQ(flight.mass.mass_kg, full.mass.mass_kg);
  EXPECT_EQ(flight.mass.inertia_kg_m2, full.mass.inertia_kg_m2);
  EXPECT_EQ(flight.mass.cg_m, full.mass.cg_m);
  EXPECT_EQ(flight.atmosphere.density_kg_m3, full.atmosphere.density_kg_m3);
  EXPECT_EQ(flight.air.qbar_Pa, full.air.qbar_Pa);
  EXPECT_EQ(flight.air.mach, full.air.mach);
  EXPECT_EQ(flight.thrust.thrust_N, full.thrust.thrust_N);
  EXPECT_EQ(flight.thrust.force_B_N, full.thrust.force_B_N);
  EXPECT_EQ(flight.gimballed_thrust_N, full.gimballed_thrust_N);
  EXPECT_EQ(flight.gimbal_rad, full.gimbal_rad);
  EXPECT_GT(full.air.qbar_Pa, 1e4);
  // What Flight leaves out is marked, not stale.
  EXPECT_TRUE(std::isnan(flight.euler.yaw_rad));
  EXPECT_TRUE(flight.specific_force_imu_B.array().isNaN().all());
  EXPECT_TRUE(flight.gravity_I.array().isNaN().all());
  EXPECT_TRUE(full.specific_force_imu_B.allFinite());
}

// A run into a directory that holds an earlier run's files removes those (whatever this run
// writes or not) and leaves other files alone; the KML name is XML-escaped.
TEST(RunOutputs, ReusedDirectoryHoldsOnlyThisRunsFiles) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "rocketsim_test_run_reused";
  fs::remove_all(dir);
  fs::create_directories(dir / "plots");
  for (const char* f : {"imu.csv", "fdi_gyro.csv", "plots/trajectory.png", "notes.txt"}) {
    std::ofstream(dir / f) << "old\n";
  }
  Scenario s = LoadScenarioFile("ascent_nominal", {"name=a<b&\"c"});
  s.imu.reset();
  s.duration_s = 1.0;
  rocketsim::flight::RunOptions opt;
  opt.out_dir = dir.string();
  ASSERT_TRUE(rocketsim::flight::RunScenario(s, opt).ok);
  EXPECT_FALSE(fs::exists(dir / "imu.csv"));
  EXPECT_FALSE(fs::exists(dir / "fdi_gyro.csv"));
  EXPECT_FALSE(fs::exists(dir / "plots/trajectory.png"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
  EXPECT_TRUE(fs::exists(dir / "trajectory.csv"));
  std::ifstream kml(dir / "trajectory.kml");
  const std::string text((std::istreambuf_iterator<char>(kml)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<name>a&lt;b&amp;&quot;c</name>"), std::string::npos);
  EXPECT_EQ(text.find("a<b"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
