// Integrator convergence on the shipped closed-loop flight ascent_nominal (380 s, two stages,
// autopilot on truth feedback): the whole flight with the scenario's tolerances (rel_tol 1e-8,
// the IntegrationParams defaults otherwise), then with rel_tol and every abs_tol 10x, 100x and
// 1000x tighter (scenario overrides). The flight is deterministic, so the differences are
// integrator error only.
//
// What was measured (Release, x86-64; the 1000x run taken as the reference, itself 5e-3 m from
// a 3000x run):
//                       |dp| [m]  |dv| [m/s]  attitude [rad]  mass [kg]  events [s]
//   default vs 10x      3.7e-2    2.4e-4      3.4e-8          0          1.5e-11
//   default vs 1000x    0.87      5.5e-3      7.8e-7          0          2e-11
//   10x vs 1000x        0.91      5.7e-3      8.1e-7
//   100x vs 1000x       6.1e-2    3.8e-4      5.5e-8
// So the default-vs-10x change UNDER-estimates the default run's error ~25x: the error sits on
// a plateau from 1x to 10x and only then falls about linearly with the tolerance (30x: 0.16 m,
// 100x: 0.066 m, 300x: 0.015 m vs 3000x). Tightening one tolerance at a time shows the plateau
// is abs_tol_rate_rad_s (1e-9 rad/s default): body-rate errors of ~1e-9 rad/s integrate to
// attitude errors of ~4e-7 rad, turning the 7.5 km/s velocity by ~3e-3 m/s. The test bounds
// both the requested default-vs-10x change and the default run's error against the 1000x
// reference, each ~3-4x the measured value. Physically the default error (0.9 m, 5.5 mm/s,
// 0.16 arcsec after 380 s) is far below what the IMU errors produce over the same flight
// (0.01 deg/h gyro bias: 1.8e-5 rad; 50 ug accelerometer bias: 0.19 m/s).
// Run time: ~5 s in Release (the 1000x run is 2.2 s of it).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dynamics/math.h"
#include "flight/runner.h"
#include "nesc_csv.h"
#include "scenarios/loader.h"

namespace rocketsim::scenarios {
using namespace rocketsim::input;
using namespace rocketsim::flight;
namespace {

using nlohmann::json;

struct Flight {
  json summary;
  dynamics::Vec3 p_I, v_I;
  dynamics::Quat q_IB;
  double mass = 0.0, t_end = 0.0;
};

// Runs ascent_nominal with all integrator tolerances divided by `tighten` and reads the final
// state (summary.json) and attitude (last trajectory.csv row).
Flight Fly(double tighten) {
  const Scenario base = LoadScenarioFile("ascent_nominal");
  const dynamics::IntegrationParams& ip = base.truth.integration;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "integrator.rel_tol=%.17g|integrator.abs_tol_position_m=%.17g|"
                "integrator.abs_tol_velocity_m_s=%.17g|integrator.abs_tol_attitude=%.17g|"
                "integrator.abs_tol_rate_rad_s=%.17g|integrator.abs_tol_mass_kg=%.17g",
                ip.rel_tol / tighten, ip.abs_tol_position_m / tighten,
                ip.abs_tol_velocity_m_s / tighten, ip.abs_tol_attitude / tighten,
                ip.abs_tol_rate_rad_s / tighten, ip.abs_tol_mass_kg / tighten);
  // On truth feedback: flown on navigation, the IMU's noise enters the control loop and
  // the flights at different tolerances differ by more than the integration error (the
  // closed loop amplifies round-off-sized increments differences; this test is about CVODE).
  std::vector<std::string> overrides{"output.kml=false", "navigation.feedback=truth"};
  std::string all(buf);
  for (std::size_t a = 0, b; a < all.size(); a = b + 1) {
    b = all.find('|', a);
    if (b == std::string::npos) b = all.size();
    overrides.push_back(all.substr(a, b - a));
  }
  const Scenario s = LoadScenarioFile("ascent_nominal", overrides);
  EXPECT_DOUBLE_EQ(s.truth.integration.rel_tol, ip.rel_tol / tighten);
  EXPECT_DOUBLE_EQ(s.truth.integration.abs_tol_rate_rad_s, ip.abs_tol_rate_rad_s / tighten);

  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                    ("rocketsim_convergence_" + std::to_string(::getpid()) + "_" +
                                     std::to_string(static_cast<long>(tighten)));
  RunOptions opt;
  opt.out_dir = dir.string();
  const RunResult r = RunScenario(s, opt);
  EXPECT_TRUE(r.ok) << r.reason;
  Flight f;
  std::ifstream in(dir / "summary.json");
  f.summary = json::parse(in);
  const json& fs = f.summary.at("final_state");
  const auto vec = [](const json& j) { return dynamics::Vec3(j[0], j[1], j[2]); };
  f.p_I = vec(fs.at("p_I_m"));
  f.v_I = vec(fs.at("v_I_m_s"));
  f.mass = fs.at("mass_kg");
  f.t_end = fs.at("t_s");
  const test::CsvColumns traj = test::ReadCsv((dir / "trajectory.csv").string());
  const std::size_t last = traj.rows - 1;
  f.q_IB = dynamics::Quat(traj.Col("q_IB_w")[last], traj.Col("q_IB_x")[last],
                          traj.Col("q_IB_y")[last], traj.Col("q_IB_z")[last]);
  EXPECT_DOUBLE_EQ(traj.Col("t_s")[last], f.t_end);
  std::printf("  tolerances / %-4g: %ld RHS evaluations, %.2f s wall\n", tighten, r.rhs_evals,
              r.wall_time_s);
  std::filesystem::remove_all(dir);
  return f;
}

struct Diff {
  double pos = 0, vel = 0, att = 0, mass = 0, event = 0;
};

Diff Compare(const Flight& a, const Flight& b) {
  Diff d;
  d.pos = (a.p_I - b.p_I).norm();
  d.vel = (a.v_I - b.v_I).norm();
  d.att = a.q_IB.angularDistance(b.q_IB);
  d.mass = std::fabs(a.mass - b.mass);
  const json& ea = a.summary.at("events");
  const json& eb = b.summary.at("events");
  EXPECT_EQ(ea.size(), eb.size());
  for (std::size_t i = 0; i < std::min(ea.size(), eb.size()); ++i) {
    EXPECT_EQ(ea[i].at("event"), eb[i].at("event")) << "event " << i;
    EXPECT_EQ(ea[i].at("detail"), eb[i].at("detail")) << "event " << i;
    d.event =
        std::max(d.event, std::fabs(ea[i].at("t_s").get<double>() - eb[i].at("t_s").get<double>()));
  }
  return d;
}

TEST(DynamicsConvergence, AscentNominalEndStateAndEventsConvergeWithTolerance) {
  const Flight f1 = Fly(1.0), f10 = Fly(10.0), f100 = Fly(100.0), ref = Fly(1000.0);

  // The flight is the one the scenario describes: full duration, the five events in order.
  std::vector<std::string> seq;
  for (const auto& e : f1.summary.at("events")) {
    seq.push_back(e.at("event").get<std::string>() + ":" + e.at("detail").get<std::string>());
  }
  const std::vector<std::string> expected = {"ignition:stage1", "burnout:stage1",
                                             "separation:stage1", "ignition:stage2",
                                             "burnout:stage2"};
  EXPECT_EQ(seq, expected);
  EXPECT_DOUBLE_EQ(f1.t_end, 380.0);

  const Diff d = Compare(f1, f10), e1 = Compare(f1, ref), e10 = Compare(f10, ref),
             e100 = Compare(f100, ref);
  auto print = [](const char* what, const Diff& x) {
    std::printf(
        "  %-18s |dp| %.3e m, |dv| %.3e m/s, attitude %.3e rad, mass %.3e kg, events "
        "%.3e s\n",
        what, x.pos, x.vel, x.att, x.mass, x.event);
  };
  print("default vs 10x", d);
  print("default vs 1000x", e1);
  print("10x vs 1000x", e10);
  print("100x vs 1000x", e100);
  std::printf("  (final |p| %.0f m, |v| %.1f m/s, mass %.1f kg)\n", f1.p_I.norm(), f1.v_I.norm(),
              f1.mass);

  // The requested check, default vs all tolerances 10x tighter (measured 3.7e-2 m, 2.4e-4 m/s,
  // 3.4e-8 rad): bounds ~4x.
  EXPECT_LT(d.pos, 0.15);
  EXPECT_LT(d.vel, 1e-3);
  EXPECT_LT(d.att, 1.5e-7);
  // The end mass is the stage-2 dry mass in every run (both stages burn to depletion, found by
  // the propellant root): equal to rounding.
  EXPECT_LT(d.mass, 1e-6);
  // Event times: burnouts are roots of the propellant states, which are linear in t between
  // events, so they agree to the root-finding precision (measured 1.5e-11 s). Separation and
  // stage-2 ignition are scheduled from them. Bound 1e-9 s.
  EXPECT_LT(d.event, 1e-9);
  // The default run's actual error, against the 1000x reference (measured 0.87 m, 5.5e-3 m/s,
  // 7.8e-7 rad): bounds ~3.5x. This is the figure the IntegrationParams comment should quote.
  EXPECT_LT(e1.pos, 3.0);
  EXPECT_LT(e1.vel, 0.02);
  EXPECT_LT(e1.att, 3e-6);
  EXPECT_LT(e1.event, 1e-9);
  // Convergence: past the plateau the error falls with the tolerance; the 100x run is at
  // least 5x closer to the reference than the default run (measured 14x).
  EXPECT_LT(e100.pos, 0.2 * e1.pos);
  EXPECT_LT(e100.vel, 0.2 * e1.vel);
  EXPECT_LT(e100.att, 0.2 * e1.att);
}

}  // namespace
}  // namespace rocketsim::scenarios
