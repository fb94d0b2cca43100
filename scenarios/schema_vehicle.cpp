// Declarations (schema.h) of the `vehicle` section: stages (dry and propellant mass properties
// or a mass table, engine, ignition, separation, boosters, aerodynamics) and TVC.
#include <string>

#include "dynamics/rocket_model.h"
#include "scenarios/schema.h"

namespace rocketsim::scenarios {

namespace {

constexpr const char* kPositionRule =
    "each component within [-1000, 1000] m of the reference point";

// A coefficient: a number, or a list per Mach breakpoint of numbers, of lists per angle
// breakpoint, or of lists of lists per third-angle breakpoint.
constexpr const char* kCoefficientJson =
    R"({"anyOf": [{"type": "number"}, {"type": "array", "minItems": 1, "items": {"anyOf": [)"
    R"({"type": "number"}, {"type": "array", "items": {"anyOf": [{"type": "number"}, )"
    R"({"type": "array", "items": {"type": "number"}}]}}]}}]})";

void DeclareInertia(const input::SchemaTable& t) {
  for (const char* k : {"xx", "yy", "zz"}) {
    t.Key(k).Num(input::Range::Closed(0.0, 1e12)).Required().Doc("moment of inertia about the CG");
  }
  for (const char* k : {"xy", "xz", "yz"}) {
    t.Key(k).Num().Def(0.0).Doc("product of inertia (positive-integral convention)");
  }
}

void DeclareEngine(const input::SchemaTable& stage) {
  stage.Key("engine").Map().Optional().Doc("the stage's engine (one engine per stage)");
  const input::SchemaTable e = stage.In("engine");
  e.Key("thrust_vac_N")
      .Num(input::Range::OpenClosed(0.0, 1e9))
      .Optional()
      .Doc("constant vacuum thrust");
  e.Key("thrust_table").Map().Optional().Doc("vacuum thrust against time since ignition");
  const input::SchemaTable tt = e.In("thrust_table");
  tt.Key("time_s")
      .List(input::Range::Closed(0.0, 1e5), 2, true)
      .Required()
      .Doc("times since ignition");
  tt.Key("thrust_vac_N")
      .List(input::Range::Closed(0.0, 1e9), 2)
      .Required()
      .Rule("as many entries as time_s")
      .Doc("vacuum thrust at each time");
  e.ExactlyOne({{"thrust_vac_N"}, {"thrust_table"}});
  e.Key("isp_vac_s")
      .Num(input::Range::OpenClosed(0.0, 1e4))
      .Optional()
      .Doc("vacuum specific impulse (mass flow = thrust / (Isp g0))");
  e.Key("mass_flow_kg_s")
      .Num(input::Range::OpenClosed(0.0, 1e5))
      .Optional()
      .Doc("constant mass flow");
  e.ExactlyOne({{"isp_vac_s"}, {"mass_flow_kg_s"}});
  e.Key("nozzle_exit_area_m2")
      .Num(input::Range::Closed(0.0, 100.0))
      .Def(0.0)
      .Doc("exit area of the back-pressure loss F = F_vac - p A_e");
  e.Key("gimbal_point_m").Vec3().Required().Doc("where the thrust acts (body axes)");
  e.Key("nozzle_exit_m")
      .Vec3()
      .Derived("gimbal_point_m")
      .Doc("where the exhaust leaves the vehicle (lever arm of the jet damping)");
  e.Key("tail_off_s")
      .Num(input::Range::Closed(0.0, 60.0))
      .Def(0.0)
      .Doc("thrust decay after a commanded cut-off (0: at once)");
  e.Key("ignition").Map().Required().Doc("when the engine ignites");
  const input::SchemaTable ig = e.In("ignition");
  ig.Key("time_s")
      .Num(input::Range::Closed(0.0, 1e6))
      .Optional()
      .Doc("time of flight of the ignition");
  ig.Key("after_separation_s")
      .Num(input::Range::Closed(0.0, 1e6))
      .Optional()
      .Doc("delay after the separation of the stage below");
  ig.ExactlyOne({{"time_s"}, {"after_separation_s"}});
}

void DeclareMassTable(const input::SchemaTable& stage) {
  stage.Key("mass_table")
      .Map()
      .Optional()
      .Doc("mass, CG and inertia of the whole stage against a consumption variable");
  const input::SchemaTable m = stage.In("mass_table");
  m.Key("variable")
      .OneOfValues({"propellant_fraction", "consumed_propellant_kg", "time_since_ignition_s"})
      .Required()
      .Doc("what the breakpoints are");
  m.Key("breakpoints")
      .List(input::Range::NonNegative(), 2, true)
      .RangeFrom("each must be in [0, 1] (propellant_fraction) or >= 0")
      .Required()
      .Rule("a fraction table spans [0, 1]; the others start at 0")
      .Doc("the variable at each row");
  m.Key("mass_kg")
      .List(input::Range::OpenClosed(0.0, 1e7))
      .Required()
      .Rule("one entry per breakpoint; falls by the propellant consumed")
      .Doc("stage mass at each row");
  m.Key("cg_x_m").List().Required().Rule("one entry per breakpoint").Doc("CG, body x");
  for (const char* k : {"cg_y_m", "cg_z_m"}) {
    m.Key(k).List().Derived("zeros").Rule("one entry per breakpoint").Doc("CG, body y or z");
  }
  for (const char* k : {"Ixx_kg_m2", "Iyy_kg_m2", "Izz_kg_m2"}) {
    m.Key(k)
        .List(input::Range::Closed(0.0, 1e12))
        .Required()
        .Rule("one entry per breakpoint")
        .Doc("moment of inertia at each row");
  }
  for (const char* k : {"Ixy_kg_m2", "Ixz_kg_m2", "Iyz_kg_m2"}) {
    m.Key(k)
        .List()
        .Derived("zeros")
        .Rule("one entry per breakpoint")
        .Doc("product of inertia at each row (positive-integral convention)");
  }
  m.Key("inertia_about")
      .OneOfValues({"cg", "reference"})
      .Required()
      .Doc("the point the inertia columns are about");
}

void DeclareBoosters(const input::SchemaTable& stage) {
  stage.Key("boosters")
      .Map()
      .Optional()
      .Doc("makes the stage a group of identical strap-on boosters (its data: one booster's)");
  const input::SchemaTable b = stage.In("boosters");
  b.Key("count")
      .Int(input::Range::Closed(2.0, 6.0))
      .Optional()
      .Doc("number of boosters, equally spaced in roll");
  b.Key("roll_positions_deg")
      .Shape("list of 2 to 6 numbers",
             R"({"type": "array", "minItems": 2, "maxItems": 6, "items": {"type": "number", )"
             R"("minimum": 0, "exclusiveMaximum": 360}})")
      .Optional()
      .Unit("deg")
      .Rule("the first 0, strictly increasing, each in [0, 360)")
      .Doc("roll positions of the boosters");
  b.ExactlyOne({{"count"}, {"roll_positions_deg"}});
  b.Key("cant_deg")
      .Num(input::Range::Closed(-30.0, 30.0))
      .Def(0.0)
      .Doc("cant of the fixed nozzles toward the vehicle axis");
}

void DeclareStage(const input::SchemaTable& v) {
  v.Key("stages")
      .Maps()
      .Required()
      .Rule("1 to " + std::to_string(dynamics::kMaxStages) +
            " stages, bottom first; booster groups before the stage they strap onto")
      .Doc("the stages");
  const input::SchemaTable s = v.In("stages[]");
  s.Key("name").Str().Derived("stage<n>, n its place in the list from 1").Doc("the stage's name");
  s.Key("dry").Map().Optional().Doc("the dry element");
  const input::SchemaTable dry = s.In("dry");
  dry.Key("mass_kg").Num(input::Range::OpenClosed(0.0, 1e7)).Required().Doc("dry mass");
  dry.Key("cg_m").Vec3().Required().Rule(kPositionRule).Doc("dry centre of mass (body axes)");
  dry.Key("inertia_kg_m2").Map().Required().Doc("dry inertia about its CG");
  DeclareInertia(dry.In("inertia_kg_m2"));
  s.Key("propellant").Map().Optional().Doc("the propellant, draining toward cg_empty_m");
  const input::SchemaTable p = s.In("propellant");
  p.Key("mass_kg").Num(input::Range::Closed(0.0, 1e7)).Required().Doc("loaded propellant mass");
  p.Key("cg_full_m").Vec3().Required().Rule(kPositionRule).Doc("propellant CG when full");
  p.Key("cg_empty_m")
      .Vec3()
      .Derived("cg_full_m")
      .Rule(kPositionRule)
      .Doc("propellant CG as it runs out");
  p.Key("inertia_full_kg_m2")
      .Map()
      .Optional()
      .Doc("propellant inertia about its CG when full (absent: a point mass)");
  DeclareInertia(p.In("inertia_full_kg_m2"));
  DeclareMassTable(s);
  s.ExactlyOne({{"dry"}, {"mass_table"}});
  s.AtMostOne({{"propellant"}, {"mass_table"}});
  DeclareEngine(s);
  s.Key("separation").Map().Optional().Doc("when the stage separates (absent: never)");
  const input::SchemaTable sep = s.In("separation");
  sep.Key("time_s")
      .Num(input::Range::Closed(0.0, 1e6))
      .Optional()
      .Doc("time of flight of separation");
  sep.Key("after_burnout_s")
      .Num(input::Range::Closed(0.0, 1e6))
      .Optional()
      .Doc("delay after the engine's burnout");
  sep.ExactlyOne({{"time_s"}, {"after_burnout_s"}});
  DeclareBoosters(s);
  s.Key("aero").Map().Optional().Doc(
      "aerodynamics of the vehicle while this is its lowest stage (not for a booster group)");
  DeclareAero(s.In("aero"));
  s.Key("aero_increment")
      .Map()
      .Optional()
      .Doc("what a booster group adds to the aerodynamics of the stage above it");
  DeclareAero(s.In("aero_increment"));
}

}  // namespace

void DeclareAero(const input::SchemaTable& a) {
  a.Key("angle_mode")
      .OneOfValues({"total", "alpha_beta"})
      .DefStr("total")
      .Doc("total: tables against the total angle of attack; alpha_beta: against alpha, beta");
  a.Key("reference_area_m2")
      .Num(input::Range::OpenClosed(0.0, 1000.0))
      .Required()
      .Doc("reference area of the coefficients");
  a.Key("reference_length_m")
      .Num(input::Range::OpenClosed(0.0, 1000.0))
      .Def(1)
      .Doc("reference length of the moments");
  a.Key("reference_span_m")
      .Num(input::Range::OpenClosed(0.0, 1000.0))
      .Derived("reference_length_m")
      .Doc("reference span b of Cl, Cn and their damping");
  a.Key("reference_chord_m")
      .Num(input::Range::OpenClosed(0.0, 1000.0))
      .Derived("reference_length_m")
      .Doc("reference chord c of Cm and its damping");
  a.Key("moment_reference_m")
      .Vec3()
      .DefVec(0, 0, 0)
      .Doc("point the moment coefficients are about (body axes)");
  a.Key("mach")
      .List(input::Range::Closed(0.0, 50.0), 1, true)
      .Optional()
      .Doc("Mach breakpoints (absent: coefficients constant in Mach)");
  a.Key("angle_deg")
      .List(input::Range::Closed(-180.0, 180.0), 1, true)
      .Optional()
      .Doc("angle-of-attack breakpoints (total angle or alpha)");
  a.Key("roll_angle_deg")
      .List(input::Range::Closed(-180.0, 180.0), 1, true)
      .Optional()
      .If("angle_mode", {"total"})
      .Doc("aerodynamic roll angle breakpoints (third table axis)");
  a.Key("beta_deg")
      .List(input::Range::Closed(-90.0, 90.0), 1, true)
      .Optional()
      .If("angle_mode", {"alpha_beta"})
      .Doc("sideslip breakpoints (third table axis)");
  const std::pair<const char*, const char*> coefficients[] = {
      {"CA", "axial force"},      {"CN", "normal force"},     {"CY", "side force"},
      {"Cl", "rolling moment"},   {"Cm", "pitching moment"},  {"Cn", "yawing moment"},
      {"CD", "drag (wind axes)"}, {"CL", "lift (wind axes)"}, {"CC", "cross force (wind axes)"},
  };
  for (const auto& [k, what] : coefficients) {
    input::KeyDecl& d =
        a.Key(k)
            .Shape("number or table", kCoefficientJson)
            .Optional()
            .Rule(
                "each value within [-100, 100]; a table has one entry per mach, rows "
                "per angle_deg, entries per third-axis breakpoint")
            .Doc(std::string(what) + " coefficient");
    const std::string key = k;
    if (key == "CY" || key == "Cn" || key == "CC") d.If("angle_mode", {"alpha_beta"});
  }
  a.Key("damping").Map().Optional().Doc("damping derivatives");
  const input::SchemaTable d = a.In("damping");
  d.Key("Clp_per_rad").Num().Def(0.0).Doc("roll damping");
  d.Key("Cmq_per_rad").Num().Def(0.0).Doc("pitch damping");
  d.Key("Cnr_per_rad").Num().Def(0.0).Doc("yaw damping");
  d.Key("rates")
      .OneOfValues({"air", "inertial"})
      .DefStr("air")
      .Doc("the rates the damping acts on");
}

void DeclareVehicle(Schema* s) {
  const input::SchemaTable t(s, "");
  t.Key("vehicle").Map().Required().Doc("the launch vehicle");
  const input::SchemaTable v = t.In("vehicle");
  v.Key("name").Str().DefStr("vehicle").Doc("the vehicle's name");
  v.Key("imu_position_m")
      .Vec3()
      .DefVec(0, 0, 0)
      .Doc("IMU lever arm for scenarios without an imu section");
  v.Key("variable_mass_terms")
      .OneOfValues({"full", "rigid"})
      .DefStr("rigid")
      .Doc("full: the variable-mass rotational terms (jet damping); rigid: without them");
  DeclareStage(v);
  v.Key("tvc").Map().Optional().Doc("thrust vector control actuators");
  const input::SchemaTable tvc = v.In("tvc");
  tvc.Key("max_gimbal_deg").Num(input::Range::Closed(0.0, 30.0)).Def(5).Doc("gimbal angle limit");
  tvc.Key("max_gimbal_rate_deg_s")
      .Num(input::Range::OpenClosed(0.0, 1000.0))
      .Def(20)
      .Doc("gimbal rate limit");
  tvc.Key("time_constant_s")
      .Num(input::Range::OpenClosed(0.0, 100.0))
      .Def(0.05)
      .Doc("gimbal actuator time constant");
  tvc.Key("max_roll_torque_Nm")
      .Num(input::Range::Closed(0.0, 1e8))
      .Def(0.0)
      .Doc("roll control torque limit (0: no roll control)");
  tvc.Key("roll_time_constant_s")
      .Num(input::Range::OpenClosed(0.0, 100.0))
      .Def(0.05)
      .Doc("roll actuator time constant (also of the pitch and yaw reaction control)");
  tvc.Key("max_rcs_torque_Nm")
      .Num(input::Range::Closed(0.0, 1e8))
      .Def(0.0)
      .Doc(
          "pitch and yaw reaction-control torque limit, per axis (0: none); the autopilot uses "
          "it when no gimballed engine thrusts");
}

}  // namespace rocketsim::scenarios
