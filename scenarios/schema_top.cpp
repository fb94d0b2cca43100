// Declarations (schema.h) of a scenario's top-level keys, `output`, `environment`,
// `integrator`, `initial`, `dispersions`, `navigation` and `onboard_model`.
#include <limits>

#include "flight/scenario.h"
#include "scenarios/schema.h"

namespace rocketsim::scenarios {

void DeclareTopLevel(Schema* s) {
  const input::SchemaTable t(s, "");
  t.Key("name")
      .Str()
      .Required()
      .Rule(
          "names the output directory runs/<name>/: no '/', '\\', "
          "control characters, '.' or '..'")
      .Doc("the scenario's name");
  t.Key("description").Str().DefStr("").Doc("free text, copied into summary.json");
  t.Key("base").Str().Optional().Doc(
      "a shipped scenario's name or a path relative to this file: its keys are the defaults of "
      "this one (maps merge key by key, lists and values replace)");
  t.Key("seed").Int(input::Range::Closed(0, 2e9)).Def(1).Doc("seed of the sensor error draws");
  t.Key("duration_s").Num(input::Range::Open(0.0, 1e6)).Required().Doc("flight time simulated");
  t.Key("tick_rate_hz")
      .Num(input::Range::Closed(1.0, 10000.0))
      .Def(100)
      .Rule("a multiple of output.trajectory_rate_hz")
      .Doc("rate of the flight software (and of the IMU samples)");

  const input::SchemaTable o = t.In("output");
  t.Key("output").Map().Optional().Doc("what is written to the run directory");
  o.Key("trajectory_rate_hz")
      .Num(input::Range::OpenClosed(0.0, 1e5))
      .Def(10)
      .Rule("must divide tick_rate_hz evenly")
      .Doc("rate of the trajectory.csv rows");
  o.Key("kml").Bool().DefStr("true").Doc("write trajectory.kml (Google Earth)");
  o.Key("orbit_elements_after")
      .Str()
      .Optional()
      .Rule(
          "launch or <event>[:<stage>] with event one of launch, ignition, cutoff, burnout, "
          "separation, apogee (e.g. ignition:stage2)")
      .Doc("report the osculating orbit from this event on");
  o.Key("files")
      .ChoiceList(flight::OutputFileNames())
      .Optional()
      .Rule("each at most once; summary.json is always written")
      .Doc("exactly the files to write (absent: the sections' own csv and kml keys decide)");
}

void DeclareEnvironment(Schema* s) {
  const input::SchemaTable t(s, "");
  const dynamics::EnvironmentParams env;
  t.Key("environment").Map().Optional().Doc("the Earth, its gravity, atmosphere and wind");
  const input::SchemaTable e = t.In("environment");
  e.Key("earth").Map().Optional().Doc("shape and rotation of the central body");
  const input::SchemaTable earth = e.In("earth");
  earth.Key("shape")
      .OneOfValues({"wgs84", "sphere"})
      .DefStr("wgs84")
      .Doc("WGS-84 ellipsoid or a sphere");
  earth.Key("radius_m")
      .Num(input::Range::Closed(1e5, 1e8))
      .Def(env.earth.sphere_radius_m)
      .If("shape", {"sphere"})
      .Doc("radius of the sphere");
  earth.Key("rotating").Bool().DefStr("true").Doc("whether the body rotates");
  earth.Key("rotation_rate_rad_s")
      .Num(input::Range::Closed(0.0, 1e-3))
      .Def(env.earth.rotation_rate_rad_s)
      .If("rotating", {"true"})
      .Doc("rotation rate about the polar axis");
  e.Key("gravity").Map().Optional().Doc("the gravitational field");
  const input::SchemaTable g = e.In("gravity");
  g.Key("model")
      .OneOfValues({"normal_gravity", "j2", "point_mass", "none"})
      .DefStr("normal_gravity")
      .Doc("field model");
  g.Key("gm_m3_s2")
      .Num(input::Range::Closed(1e9, 1e18))
      .Def(env.gravity.gm_m3_s2)
      .Doc("gravitational parameter");
  g.Key("j2")
      .Num(input::Range::Closed(-0.1, 0.1))
      .Def(env.gravity.j2)
      .Doc("second zonal harmonic (j2 model)");
  g.Key("reference_radius_m")
      .Num(input::Range::Closed(1e5, 1e8))
      .Def(env.gravity.reference_radius_m)
      .Doc("reference radius of the J2 term");
  e.Key("atmosphere")
      .OneOfValues({"us1976", "none"})
      .DefStr("us1976")
      .Doc("US Standard Atmosphere 1976, or vacuum");
  e.Key("wind").Map().Optional().Doc("wind, as a constant or a table against altitude");
  const input::SchemaTable w = e.In("wind");
  w.Key("mode").OneOfValues({"none", "constant", "table"}).Required().Doc("the wind's form");
  w.Key("ned_m_s")
      .Vec3()
      .Required()
      .If("mode", {"constant"})
      .Doc("the constant wind (north, east, down)");
  w.Key("alt_m")
      .List(input::Range::Any(), 1, true)
      .Required()
      .If("mode", {"table"})
      .Doc("altitudes of the table rows");
  for (const char* k : {"north_m_s", "east_m_s", "down_m_s"}) {
    w.Key(k)
        .List()
        .Derived("zeros")
        .If("mode", {"table"})
        .Rule("as many entries as alt_m")
        .Doc("wind component at each altitude");
  }

  t.Key("integrator").Map().Optional().Doc("the truth model's integrator (SUNDIALS CVODE)");
  const dynamics::IntegrationParams ip;
  const input::SchemaTable i = t.In("integrator");
  i.Key("method")
      .OneOfValues({"adams", "bdf"})
      .DefStr("adams")
      .Doc("CVODE's linear multistep method");
  i.Key("rel_tol").Num(input::Range::Closed(1e-14, 1e-2)).Def(ip.rel_tol).Doc("relative tolerance");
  i.Key("abs_tol_position_m")
      .Num(input::Range::Closed(1e-9, 1e3))
      .Def(ip.abs_tol_position_m)
      .Doc("absolute tolerance of the position");
  i.Key("abs_tol_velocity_m_s")
      .Num(input::Range::Closed(1e-12, 1.0))
      .Def(ip.abs_tol_velocity_m_s)
      .Doc("absolute tolerance of the velocity");
  i.Key("abs_tol_attitude")
      .Num(input::Range::Closed(1e-15, 1e-3))
      .Def(ip.abs_tol_attitude)
      .Doc("absolute tolerance of the quaternion and integrated angle");
  i.Key("abs_tol_rate_rad_s")
      .Num(input::Range::Closed(1e-15, 1e-3))
      .Def(ip.abs_tol_rate_rad_s)
      .Doc("absolute tolerance of the body rates");
  i.Key("abs_tol_mass_kg")
      .Num(input::Range::Closed(1e-9, 1e3))
      .Def(ip.abs_tol_mass_kg)
      .Doc("absolute tolerance of the propellant masses");
  i.Key("max_step_s")
      .Num(input::Range::Closed(0.0, 1e6))
      .Def(0.0, "0 (no limit)")
      .Rule("0 (no limit) or >= 1e-06")
      .Doc("largest integration step");
  i.Key("max_order")
      .Int(input::Range::Closed(0, 12))
      .Def(0.0, "0 (CVODE's)")
      .Rule("<= 5 for bdf")
      .Doc("highest method order");

  t.Key("initial").Map().Required().Doc("the state at launch");
  const input::SchemaTable in = t.In("initial");
  in.Key("lat_deg").Num(input::Range::Closed(-90.0, 90.0)).Required().Doc("geodetic latitude");
  in.Key("lon_deg").Num(input::Range::Closed(-180.0, 360.0)).Required().Doc("longitude");
  in.Key("alt_m").Num(input::Range::Closed(-1e4, 1e7)).Required().Doc("height above the ellipsoid");
  in.Key("velocity_ned_m_s")
      .Vec3()
      .DefVec(0, 0, 0)
      .Doc("velocity relative to the Earth (north, east, down)");
  in.Key("euler_deg").Map().Optional().Doc("attitude of the body axes to north-east-down, 3-2-1");
  const input::SchemaTable eu = in.In("euler_deg");
  eu.Key("yaw").Num(input::Range::Closed(-360.0, 360.0)).Required().Doc("heading");
  eu.Key("pitch")
      .Num(input::Range::Closed(-90.0, 90.0))
      .Required()
      .Doc("elevation of the body x axis");
  eu.Key("roll")
      .Num(input::Range::Closed(-360.0, 360.0))
      .Required()
      .Doc("roll about the body x axis");
  for (const char* k : {"body_rates_deg_s", "body_rates_rad_s"}) {
    in.Key(k)
        .Vec3()
        .Optional()
        .Rule("each component within one turn per second (360 deg/s)")
        .Doc("initial body rates (absent: zero)");
  }
  in.AtMostOne({{"body_rates_deg_s"}, {"body_rates_rad_s"}});
  in.Key("rates_relative_to")
      .OneOfValues({"inertial", "earth"})
      .DefStr("inertial")
      .Doc("frame the body rates are given in");
  in.Key("ground_alt_m")
      .Num(input::Range::Closed(-1e4, 1e5))
      .Derived("min(0, alt_m)")
      .Rule("must not be above alt_m")
      .Doc("height of the ground (the flight ends on it)");
}

void DeclareOnboard(Schema* s) {
  const input::SchemaTable t(s, "");
  t.Key("dispersions")
      .Map()
      .Optional()
      .Doc(
          "offsets of the flown vehicle from its nominal data (the flight software keeps the "
          "nominal)");
  const input::SchemaTable d = t.In("dispersions");
  for (const char* k : {"thrust_scale", "isp_scale", "dry_mass_scale"}) {
    d.Key(k).Num(input::Range::Open(-1.0, 10.0)).Def(0.0).Doc("relative offset (0.01: +1 %)");
  }
  d.Key("cg_offset_m").Vec3().DefVec(0, 0, 0).Doc("offset of every stage's dry centre of mass");
  for (const char* k : {"aero_axial_scale", "aero_normal_scale", "aero_moment_scale"}) {
    d.Key(k)
        .Num(input::Range::Open(-1.0, 10.0))
        .Def(0.0)
        .Doc("relative offset of the coefficients");
  }

  t.Key("navigation").Map().Optional().Doc("the strapdown navigation (needs an imu section)");
  const input::SchemaTable n = t.In("navigation");
  n.Key("feedback")
      .OneOfValues({"navigation", "truth"})
      .DefStr("navigation")
      .Doc("what guidance and autopilot fly on");
  n.Key("alignment").Map().Optional().Doc("errors of the initial alignment");
  const input::SchemaTable a = n.In("alignment");
  a.Key("attitude_deg")
      .Vec3()
      .DefVec(0, 0, 0)
      .Rule("at most 10 deg in all")
      .Doc("attitude error (small angles)");
  a.Key("position_ned_m").Vec3().DefVec(0, 0, 0).Doc("position error");
  a.Key("velocity_ned_m_s").Vec3().DefVec(0, 0, 0).Doc("velocity error");
  n.Key("coning_correction").Bool().DefStr("true").Doc("apply the coning correction");
  n.Key("sculling_correction").Bool().DefStr("true").Doc("apply the sculling correction");
  n.Key("csv").Bool().DefStr("true").Doc("write navigation.csv");

  t.Key("onboard_model")
      .Map()
      .Optional()
      .Doc("the onboard dynamics model (FDI regressor `model`; needs an imu section)");
  t.In("onboard_model")
      .Key("time_constant_s")
      .Num(input::Range::Closed(0.02, 1e6))
      .Def(2)
      .Doc("time constant of its anchoring to the navigation");
}

}  // namespace rocketsim::scenarios
