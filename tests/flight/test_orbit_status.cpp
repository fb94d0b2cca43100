// The whole orbit in the score and the orbit status of a run: the plane angle and RAAN error
// (flight::PlaneAngle, RaanError) between element sets whose normals differ by a known
// rotation, and at the orbit's northern-most point, where a plane turned about the position
// keeps its inclination; orbit_insertion flown to an inclination below the site's latitude
// and with too little upper-stage propellant (status, reason, the inclination error against
// the target asked for, the check warnings); the attitude through a one-orbit coast; the
// thrust trim frozen once the thrust has ended.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "dynamics/orbit_elements.h"
#include "flight/closed_loop.h"
#include "flight/orbit_report.h"
#include "scenarios/loader.h"
#include "scenarios/warnings.h"

namespace rocketsim::flight {
namespace {

using dynamics::kDegToRad;
using dynamics::kRadToDeg;
using dynamics::Vec3;

constexpr double kMu = 3.986004418e14;
constexpr double kA = 6578137.0;

// The unit normal of the orbit with these elements, from its state (StateFromElements).
Vec3 Normal(double i_deg, double raan_deg, double u_deg = 30.0) {
  Vec3 r, v;
  dynamics::StateFromElements(kA, 0.0, i_deg * kDegToRad, raan_deg * kDegToRad, 0.0,
                              u_deg * kDegToRad, kMu, &r, &v);
  return r.cross(v).normalized();
}

// Same inclination, RAANs 5 deg apart: spherical trigonometry gives the angle between the
// normals, sin(theta / 2) = sin i sin(dRAAN / 2) (i = 30: 2.49940 deg). Inclinations 1.5 deg
// apart on one node: 1.5 deg, RAAN error 0. The RAAN error wraps to (-180, 180].
TEST(OrbitScore, PlaneAngleAndRaanErrorOfKnownOrbits) {
  const double theta = 2.0 * std::asin(0.5 * std::sin(2.5 * kDegToRad)) * kRadToDeg;
  EXPECT_NEAR(theta, 2.49940, 1e-5);  // the hand value
  EXPECT_NEAR(PlaneAngle(Normal(30, 45), Normal(30, 40)) * kRadToDeg, theta, 1e-10);
  EXPECT_NEAR(RaanError(Normal(30, 45), Normal(30, 40)) * kRadToDeg, 5.0, 1e-10);
  EXPECT_NEAR(RaanError(Normal(30, 40), Normal(30, 45)) * kRadToDeg, -5.0, 1e-10);
  EXPECT_NEAR(PlaneAngle(Normal(30, 40), Normal(28.5, 40)) * kRadToDeg, 1.5, 1e-10);
  EXPECT_NEAR(RaanError(Normal(30, 40), Normal(28.5, 40)) * kRadToDeg, 0.0, 1e-10);
  EXPECT_NEAR(RaanError(Normal(51.6, 1), Normal(51.6, 359)) * kRadToDeg, 2.0, 1e-10);
  EXPECT_NEAR(RaanError(Normal(51.6, 359), Normal(51.6, 1)) * kRadToDeg, -2.0, 1e-10);
  EXPECT_NEAR(RaanError(Normal(51.6, 190), Normal(51.6, 10)) * kRadToDeg, 180.0, 1e-9);
  EXPECT_NEAR(PlaneAngle(Normal(51.6, 10), Normal(51.6, 10)), 0.0, 1e-15);
  // Equatorial: no RAAN.
  EXPECT_TRUE(std::isnan(RaanError(Vec3::UnitZ(), Normal(30, 40))));
  // Retrograde against prograde through one node: 180 - 2 i apart.
  EXPECT_NEAR(PlaneAngle(Normal(150, 40), Normal(30, 40)) * kRadToDeg, 120.0, 1e-9);
}

// At argument of latitude u = 90 deg (the northern-most point), the velocity turned by
// d = 0.1 deg about the position: the plane is off by exactly d, the inclination by d cos u
// = 0 to first order (second order: d^2 / (2 tan i) ~ 1.6e-4 deg), and the RAAN by
// d sin u / sin i = 0.1 / sin(28.5 deg) = 0.20945 deg. At u = 0 (the node) the same turn
// is all inclination.
TEST(OrbitScore, NearTheNorthernMostPointThePlaneMovesAndTheInclinationDoesNot) {
  const double i = 28.5, d = 0.1;
  for (const double u : {90.0, 0.0}) {
    SCOPED_TRACE(u);
    Vec3 r, v;
    dynamics::StateFromElements(kA, 0.0, i * kDegToRad, 40.0 * kDegToRad, 0.0, u * kDegToRad, kMu,
                                &r, &v);
    const Vec3 v2 = Eigen::AngleAxisd(d * kDegToRad, r.normalized()) * v;
    const auto e1 = dynamics::ElementsFromState(r, v, kMu, 6378137.0);
    const auto e2 = dynamics::ElementsFromState(r, v2, kMu, 6378137.0);
    const Vec3 n1 = r.cross(v).normalized(), n2 = r.cross(v2).normalized();
    EXPECT_NEAR(PlaneAngle(n2, n1) * kRadToDeg, d, 1e-10);
    const double di = (e2.i_rad - e1.i_rad) * kRadToDeg;
    const double draan = RaanError(n2, n1) * kRadToDeg;
    const double cu = std::cos(u * kDegToRad), su = std::sin(u * kDegToRad);
    EXPECT_NEAR(std::fabs(di), d * std::fabs(cu), 2e-4);
    EXPECT_NEAR(std::fabs(draan), d * su / std::sin(i * kDegToRad), 2e-4);
    if (u == 90.0) EXPECT_LT(std::fabs(di), 2e-4);  // an inclination tolerance sees nothing
  }
}

struct Flown {
  Insertion ins;
  nlohmann::json orbit;
  double trim_at_thrust_end_rad = -1.0, trim_at_end_rad = -1.0;
  double max_rate_after_rad_s = 0.0, max_roll_rate_after_rad_s = 0.0;
  double max_turn_after_rad = 0.0;  // of the body from its attitude at rates_after_s
};

// Flies orbit_insertion with `sets`; from `rates_after_s` after the guided thrust ended on,
// the largest body rate (every 10th tick).
Flown Fly(const std::vector<std::string>& sets, double rates_after_s = 1e9) {
  const Scenario s = scenarios::LoadScenarioFile("orbit_insertion", sets);
  ClosedLoop loop(s);
  OrbitReport report(s);
  Flown f;
  std::vector<dynamics::SimEvent> events;
  dynamics::Quat q0(0.0, 0.0, 0.0, 0.0);
  while (!loop.finished()) {
    loop.Step(&events);
    report.AfterTick(loop, events);
    events.clear();
    const auto& st = loop.orbit_guidance()->status();
    if (st.thrust_ended && f.trim_at_thrust_end_rad < 0.0)
      f.trim_at_thrust_end_rad = st.thrust_trim_rad;
    if (report.insertion().reached && loop.tick() % 10 == 0 &&
        loop.truth().t() > report.insertion().t_s + rates_after_s) {
      const dynamics::ModelOutputs& o = loop.outputs(dynamics::OutputDetail::Flight);
      const Vec3 w = o.omega_IB_B;
      if (q0.w() == 0.0 && q0.vec().isZero()) q0 = o.q_IB;
      f.max_turn_after_rad = std::max(f.max_turn_after_rad, q0.angularDistance(o.q_IB));
      f.max_rate_after_rad_s = std::max(f.max_rate_after_rad_s, w.norm());
      f.max_roll_rate_after_rad_s = std::max(f.max_roll_rate_after_rad_s, std::fabs(w.x()));
    }
  }
  f.trim_at_end_rad = loop.orbit_guidance()->status().thrust_trim_rad;
  f.ins = report.insertion();
  f.orbit = report.Json(loop);
  return f;
}

bool HasWarning(const Scenario& s, const std::string& key) {
  const auto w = scenarios::ScenarioWarnings(s);
  return std::any_of(w.begin(), w.end(), [&](const auto& x) { return x.key == key; });
}

// The shipped scenario reaches its target: status reached, no reason, a plane angle far
// inside mission_outcome's 0.05 deg, and no orbit warning.
TEST(OrbitStatus, ShippedScenarioReachesItsTarget) {
  const Flown f = Fly({"duration_s=380"});
  ASSERT_TRUE(f.ins.reached);
  EXPECT_EQ(f.ins.status, "reached");
  EXPECT_EQ(f.orbit["status"], "reached");
  EXPECT_TRUE(f.orbit["reason"].is_null());
  EXPECT_TRUE(f.orbit["target"]["reachable"].get<bool>());
  EXPECT_LT(f.ins.plane_angle_rad * kRadToDeg, 0.01);
  EXPECT_GE(f.ins.plane_angle_rad, std::fabs(f.ins.inclination_err_rad) - 1e-12);
  EXPECT_LT(f.ins.plane_angle_nav_rad * kRadToDeg, 0.01);
  const Scenario s = scenarios::LoadScenarioFile("orbit_insertion", {});
  EXPECT_FALSE(HasWarning(s, "guidance.orbit"));
  EXPECT_FALSE(HasWarning(s, "guidance.orbit.inclination_deg"));
}

// 26 deg from a site at 28.5 deg geodetic (28.3 geocentric): no orbit of it passes over the
// site. The guidance flies the closest plane (about 28.34 deg); the run says
// target_unreachable, and its inclination error is against the 26 deg asked for (+2.34 deg,
// not the ~0 of the plane flown). `check` warns; at 30 deg it does not.
TEST(OrbitStatus, InclinationBelowTheSiteLatitudeIsUnreachable) {
  const std::vector<std::string> sets = {"duration_s=380", "guidance.orbit.inclination_deg=26"};
  const Flown f = Fly(sets);
  ASSERT_TRUE(f.ins.reached);
  EXPECT_EQ(f.ins.by, "guidance");
  EXPECT_EQ(f.ins.status, "target_unreachable");
  EXPECT_NE(f.ins.reason.find("below the latitude"), std::string::npos) << f.ins.reason;
  EXPECT_EQ(f.orbit["status"], "target_unreachable");
  EXPECT_FALSE(f.orbit["target"]["reachable"].get<bool>());
  EXPECT_NEAR(f.ins.inclination_err_rad, f.ins.truth.i_rad - 26.0 * kDegToRad, 1e-15);
  EXPECT_NEAR(f.ins.inclination_err_rad * kRadToDeg, 2.34, 0.05);
  // Scored against the closest plane through the true position: that plane is flown well.
  EXPECT_LT(f.ins.plane_angle_rad * kRadToDeg, 0.01);
  EXPECT_TRUE(HasWarning(scenarios::LoadScenarioFile("orbit_insertion", sets),
                         "guidance.orbit.inclination_deg"));
  EXPECT_FALSE(HasWarning(
      scenarios::LoadScenarioFile("orbit_insertion", {"guidance.orbit.inclination_deg=30"}),
      "guidance.orbit.inclination_deg"));
}

// 14 t of upper-stage propellant instead of 19.8: the stage burns out by depletion with the
// perigee far below the target: propellant_exhausted. The thrust-trim estimate stops at the
// end of thrust (it read 129 deg after a depletion when it learnt from the accelerometers'
// noise). The delta-v warning is an upper bound of the speed at ignition: it does not fire
// at 14 t (real losses make the shortfall) but does at 4 t, short even without losses.
TEST(OrbitStatus, PropellantExhaustedBeforeTheCutoff) {
  const Flown f = Fly({"duration_s=330", "vehicle.stages[1].propellant.mass_kg=14000"});
  ASSERT_TRUE(f.ins.reached);
  EXPECT_EQ(f.ins.by, "depletion");
  EXPECT_EQ(f.ins.status, "propellant_exhausted");
  EXPECT_EQ(f.orbit["status"], "propellant_exhausted");
  EXPECT_NE(f.orbit["reason"].get<std::string>().find("propellant ran out"), std::string::npos);
  EXPECT_LT(f.ins.perigee_err_m, -100e3);
  EXPECT_TRUE(f.orbit["guidance"].contains("thrust_ended_s"));
  ASSERT_GE(f.trim_at_thrust_end_rad, 0.0);
  EXPECT_EQ(f.trim_at_end_rad, f.trim_at_thrust_end_rad);
  EXPECT_LT(f.trim_at_end_rad * kRadToDeg, 1.0);
  EXPECT_TRUE(HasWarning(
      scenarios::LoadScenarioFile("orbit_insertion", {"vehicle.stages[1].propellant.mass_kg=4000"}),
      "guidance.orbit"));
}

// One orbit of coast (about 88 min at 200 km) after the cut-off. The autopilot holds the
// attitude of the cut-off with the roll-control torque; pitch and yaw have no actuator
// without thrust and keep the rates they had at the cut-off, the thrust direction's turn at
// about the orbital rate (sqrt(mu / r^3) = 1.2e-3 rad/s). Criterion: the body rate below
// 0.01 rad/s, eight times that, and the roll rate below 1e-3 rad/s; a roll channel fed by the
// free pitch and yaw errors reached the roll-torque limit's rates (60 kN m on 8100 kg m^2:
// rad/s within a second; 1.55 rad/s measured before the twist-only roll error).
TEST(OrbitStatus, AttitudeHeldThroughAOneOrbitCoast) {
  const Flown f = Fly({"duration_s=5700", "navigation.feedback=truth"}, 2.0);
  ASSERT_TRUE(f.ins.reached);
  EXPECT_EQ(f.ins.status, "reached");
  EXPECT_GT(f.max_rate_after_rad_s, 0.0);
  EXPECT_LT(f.max_rate_after_rad_s, 0.01);
  EXPECT_LT(f.max_roll_rate_after_rad_s, 1e-3);
  // Pitch drifts: without reaction control nothing stops the cut-off's pitch rate.
  EXPECT_GT(f.max_turn_after_rad, 1.0);
}

// With a pitch and yaw reaction control of 500 N m (vehicle.tvc.max_rcs_torque_Nm) the whole
// attitude of the cut-off is held: from 20 s after it (the cut-off's rates nulled: 7e-4 rad/s
// x 70900 kg m^2 / 500 N m = 0.1 s of full torque) the body turns by less than 0.05 deg over
// the orbit (on truth the command is exact; the autopilot's standing error with a PD law and
// no disturbance torque is nil). The insertion is the same as without it.
TEST(OrbitStatus, AttitudeHeldWithReactionControl) {
  const Flown f = Fly(
      {"duration_s=5700", "navigation.feedback=truth", "vehicle.tvc.max_rcs_torque_Nm=500"}, 20.0);
  ASSERT_TRUE(f.ins.reached);
  EXPECT_LT(f.max_turn_after_rad * kRadToDeg, 0.05);
  EXPECT_LT(f.max_rate_after_rad_s, 1e-4);
}

}  // namespace
}  // namespace rocketsim::flight
