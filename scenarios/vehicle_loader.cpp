// The `vehicle` section: stages (dry and propellant mass properties, engine, ignition and
// separation), the staging sequence check, and TVC.
#include "scenarios/vehicle_loader.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "dynamics/rocket_model.h"
#include "scenarios/aero_loader.h"
#include "scenarios/mass_table_loader.h"

namespace rocketsim::scenarios {

using dynamics::kDegToRad;
using dynamics::Mat3;
using dynamics::Vec3;

Mat3 ReadInertia(const input::Node& parent, const std::string& key, bool allow_zero) {
  const input::Node n = parent.Child(key);
  // Up to 1e12 kg m^2 (a Saturn V at lift-off: about 1e10).
  const double xx = n.Number("xx"), yy = n.Number("yy"), zz = n.Number("zz");
  const double xy = n.Number("xy"), xz = n.Number("xz"), yz = n.Number("yz");
  n.Finish();
  Mat3 J;
  // Products of inertia in the positive-integral convention (Ixy = integral of x y dm).
  J << xx, -xy, -xz, -xy, yy, -yz, -xz, -yz, zz;
  if (allow_zero && J.norm() == 0.0) return J;
  const std::string problem = InertiaTensorProblem(J);
  if (!problem.empty()) n.Fail(problem);
  return J;
}

std::string InertiaTensorProblem(const Mat3& J) {
  const Eigen::SelfAdjointEigenSolver<Mat3> es(J);
  const Vec3 ev = es.eigenvalues();
  const double tol = 1e-9 * std::max(1.0, ev.maxCoeff());
  if (ev.minCoeff() <= 0.0) return "inertia tensor must be positive definite";
  if (ev[0] + ev[1] < ev[2] - tol || ev[0] + ev[2] < ev[1] - tol || ev[1] + ev[2] < ev[0] - tol) {
    return "principal moments of inertia must satisfy the triangle inequality";
  }
  return {};
}

namespace {

dynamics::EngineParams ReadEngine(const input::Node& n, dynamics::StageParams* stage) {
  dynamics::EngineParams e;
  const bool has_const = n.Has("thrust_vac_N"), has_table = n.Has("thrust_table");
  if (has_const == has_table) n.Fail("give exactly one of thrust_vac_N and thrust_table");
  if (has_const) {
    e.mode = dynamics::EngineParams::ThrustMode::Vacuum;
    // Up to 1 GN (ten times the largest first stage flown).
    e.thrust_vac_N = n.Number("thrust_vac_N");
  } else {
    const input::Node t = n.Child("thrust_table");
    e.mode = dynamics::EngineParams::ThrustMode::Table;
    const auto time = t.Numbers("time_s");
    const auto thrust = t.Numbers("thrust_vac_N");
    if (thrust.size() != time.size()) {
      t.Child("thrust_vac_N")
          .Fail("must have as many entries as time_s (" + std::to_string(time.size()) + ")");
    }
    e.thrust_vac_table.emplace(time, thrust, t.path());
    t.Finish();
  }
  const bool has_isp = n.Has("isp_vac_s"), has_mdot = n.Has("mass_flow_kg_s");
  if (has_isp == has_mdot) n.Fail("give exactly one of isp_vac_s and mass_flow_kg_s");
  // Specific impulse up to 10,000 s (electric propulsion; chemical engines stay below 470 s).
  if (has_isp) e.isp_vac_s = n.Number("isp_vac_s");
  if (has_mdot) e.mass_flow_kg_s = n.Number("mass_flow_kg_s");  // up to 8x a Saturn V first stage
  e.nozzle_exit_area_m2 = n.Number("nozzle_exit_area_m2");
  e.gimbal_point_m = n.Vector3("gimbal_point_m");
  if (n.Has("nozzle_exit_m")) e.nozzle_exit_m = n.Vector3("nozzle_exit_m");
  // Thrust decay after a commanded cut-off (guidance.orbit's engine cut-off); 0: at once.
  e.tail_off_s = n.Number("tail_off_s");
  const input::Node ign = n.Child("ignition");
  const bool at = ign.Has("time_s"), after = ign.Has("after_separation_s");
  if (at == after) ign.Fail("give exactly one of time_s and after_separation_s");
  if (at) stage->ignition_time_s = ign.Number("time_s");  // a flight lasts at most 1e6 s
  if (after) {
    stage->ignition_after_separation = true;
    stage->ignition_time_s = ign.Number("after_separation_s");
  }
  ign.Finish();
  n.Finish();
  return e;
}

// A group of identical strap-on boosters: `count` of them equally spaced in roll from the
// first (whose data the stage gives), or their roll positions listed; and the cant of their
// fixed nozzles toward the vehicle axis.
dynamics::BoosterGroup ReadBoosters(const input::Node& n) {
  dynamics::BoosterGroup g;
  const bool has_count = n.Has("count"), has_list = n.Has("roll_positions_deg");
  if (has_count == has_list) n.Fail("give exactly one of count and roll_positions_deg");
  if (has_count) {
    const double c = n.Number("count");
    if (c != std::floor(c)) n.Child("count").Fail("must be a whole number of boosters (2 to 6)");
    const int k = static_cast<int>(c);
    for (int i = 0; i < k; ++i) g.roll_positions_rad.push_back(2.0 * dynamics::kPi * i / k);
  } else {
    const input::Node l = n.Child("roll_positions_deg");
    if (!l.IsSequence() || l.size() < 2 || l.size() > 6) l.Fail("must list 2 to 6 roll positions");
    const std::vector<double> deg = l.AsNumbers(l.size());
    if (deg[0] != 0.0)
      l.Element(0).Fail("must be 0 (the first booster is the one the stage describes)");
    for (std::size_t i = 0; i < deg.size(); ++i) {
      if (!(deg[i] >= 0.0 && deg[i] < 360.0)) l.Element(i).Fail("must be in [0, 360)");
      if (i > 0 && !(deg[i] > deg[i - 1])) l.Element(i).Fail("must be strictly increasing");
      g.roll_positions_rad.push_back(deg[i] * kDegToRad);
    }
  }
  g.cant_rad = n.Number("cant_deg") * kDegToRad;
  n.Finish();
  return g;
}

// Positions on the vehicle (body axes from its reference point) within 1 km: no launch
// vehicle is longer than about 120 m, so this catches a unit slip (mm for m, 1e12).
void CheckPosition(const input::Node& n, const std::string& key, const Eigen::Vector3d& p) {
  if (!(p.cwiseAbs().maxCoeff() <= 1000.0))
    n.Child(key).Fail("each component must be within [-1000, 1000] m of the reference point");
}

// The dry element and the (optional) draining propellant, then the engine.
void ReadDryAndPropellant(const input::Node& n, dynamics::StageParams* s) {
  const input::Node dry = n.Child("dry");
  // Masses up to 1e7 kg (three times a Saturn V).
  s->dry.mass_kg = dry.Number("mass_kg");
  s->dry.cg_m = dry.Vector3("cg_m");
  CheckPosition(dry, "cg_m", s->dry.cg_m);
  s->dry.inertia_kg_m2 = ReadInertia(dry, "inertia_kg_m2", false);
  dry.Finish();
  if (auto p = n.OptionalChild("propellant")) {
    s->propellant_mass_kg = p->Number("mass_kg");
    s->propellant_cg_full_m = p->Vector3("cg_full_m");
    CheckPosition(*p, "cg_full_m", s->propellant_cg_full_m);
    s->propellant_cg_empty_m = p->Vector3Or("cg_empty_m", s->propellant_cg_full_m);
    if (p->Has("cg_empty_m")) CheckPosition(*p, "cg_empty_m", s->propellant_cg_empty_m);
    if (p->Has("inertia_full_kg_m2")) {
      s->propellant_inertia_full_kg_m2 = ReadInertia(*p, "inertia_full_kg_m2", true);
    }
    p->Finish();
  }
  if (auto e = n.OptionalChild("engine")) {
    s->engine = ReadEngine(*e, s);
    if (s->propellant_mass_kg <= 0.0)
      e->Fail("an engine needs propellant (propellant.mass_kg > 0)");
  }
}

// Mass properties given as a table (after the engine, which a time table needs).
void ReadTableStage(const input::Node& n, dynamics::StageParams* s) {
  const std::optional<input::Node> e = n.OptionalChild("engine");
  if (e) s->engine = ReadEngine(*e, s);
  s->mass_table = ReadMassTable(n.Child("mass_table"), s->engine ? &*s->engine : nullptr,
                                &s->propellant_mass_kg);
}

dynamics::StageParams ReadStage(const input::Node& n, std::size_t index) {
  dynamics::StageParams s;
  s.name = n.StringOr("name", "stage" + std::to_string(index + 1));
  const bool has_table = n.Has("mass_table");
  if (has_table == (n.Has("dry") || n.Has("propellant"))) {
    n.Fail("give exactly one form of mass properties: dry (with propellant) or mass_table");
  }
  if (has_table) {
    ReadTableStage(n, &s);
  } else {
    ReadDryAndPropellant(n, &s);
  }
  if (auto sep = n.OptionalChild("separation")) {
    const bool at = sep->Has("time_s"), after = sep->Has("after_burnout_s");
    if (at == after) sep->Fail("give exactly one of time_s and after_burnout_s");
    if (at) {
      s.separation = dynamics::StageParams::Separation::AtTime;
      s.separation_time_s = sep->Number("time_s");
    } else {
      s.separation = dynamics::StageParams::Separation::AtBurnout;
      s.separation_time_s = sep->Number("after_burnout_s");
      if (!s.engine) sep->Fail("after_burnout_s needs an engine on this stage");
    }
    sep->Finish();
  }
  if (auto b = n.OptionalChild("boosters")) {
    s.boosters = ReadBoosters(*b);
    if (!s.engine) b->Fail("a booster group needs an engine (one booster's)");
    if (s.separation == dynamics::StageParams::Separation::Never) {
      b->Fail("a booster group must separate (give separation: time_s or after_burnout_s)");
    }
    if (n.Has("aero")) {
      n.Child("aero").Fail(
          "a booster group has no configuration of its own: give what it adds to "
          "the stage above as aero_increment");
    }
    if (auto a = n.OptionalChild("aero_increment")) s.aero_increment = ReadAero(*a);
  } else if (n.Has("aero_increment")) {
    n.Child("aero_increment").Fail("only a booster group (boosters:) has an aero_increment");
  }
  if (!s.boosters) {
    if (auto a = n.OptionalChild("aero")) s.aero = ReadAero(*a);
  }
  n.Finish();
  return s;
}

// The staging sequence, checked before flight from the nominal burn times so that an
// impossible one is an input error, not a runtime failure: two stages may burn at the same
// time only where every stage between them (the lower included) is a booster group.
void CheckStagingSequence(const input::Node& stages, const dynamics::VehicleParams& v) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::size_t n = v.stages.size();
  std::vector<double> ignition(n, kInf), burn_end(n, -kInf), separation(n, kInf);
  double prev_separation = kInf;
  for (std::size_t i = 0; i < n; ++i) {
    const dynamics::StageParams& s = v.stages[i];
    double burnout = kInf;
    if (s.engine) {
      ignition[i] =
          s.ignition_after_separation ? prev_separation + s.ignition_time_s : s.ignition_time_s;
      burnout = ignition[i] + dynamics::BurnDuration(*s.engine, s.propellant_mass_kg);
    }
    if (s.separation == dynamics::StageParams::Separation::AtTime)
      separation[i] = s.separation_time_s;
    if (s.separation == dynamics::StageParams::Separation::AtBurnout)
      separation[i] = burnout + s.separation_time_s;
    if (s.engine) burn_end[i] = std::min(burnout, separation[i]);
    prev_separation = separation[i];
  }
  // Stages leave from the bottom: none separates while a stage below it is still attached
  // (a booster group, say, still strapped onto its core).
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (separation[i] < separation[j] - 1e-9) {
        stages.Element(i)
            .Child("separation")
            .Fail("separates at " + std::to_string(separation[i]) + " s while stage '" +
                  v.stages[j].name + "' below it stays attached until " +
                  (std::isfinite(separation[j]) ? std::to_string(separation[j]) + " s"
                                                : std::string("the end")) +
                  " (stages separate from the bottom up)");
      }
    }
  }
  for (std::size_t b = 0; b < n; ++b) {
    if (!std::isfinite(ignition[b])) continue;
    for (std::size_t a = 0; a < n; ++a) {
      if (a == b || !std::isfinite(ignition[a]) || dynamics::MayBurnInParallel(v, a, b)) continue;
      // Does stage b ignite while stage a burns?
      if (ignition[a] <= ignition[b] + 1e-9 && ignition[b] < burn_end[a] - 1e-9) {
        const std::string why = a < b ? "one engine burns at a time; only booster groups burn in "
                                        "parallel with the stage above them"
                                      : "it sits below stage '" + v.stages[a].name +
                                            "' and only booster groups burn in parallel with the "
                                            "stages above them";
        stages.Element(b).Child("engine").Fail(
            "ignites at " + std::to_string(ignition[b]) + " s while stage '" + v.stages[a].name +
            "' burns until " + std::to_string(burn_end[a]) + " s (" + why + ")");
      }
    }
  }
}

// Each engine's largest vacuum thrust against the weight of everything it can be pushing
// when it ignites (its stage and those above it, full): at most 100 g. Launch-vehicle
// stages ignite at 1.2 to 5 g and burn out below 10 g, missiles reach a few tens of g;
// a thrust of 1e15 N (6.8e8 g) is a unit slip.
void CheckThrustToWeight(const input::Node& stages, const dynamics::VehicleParams& v) {
  for (std::size_t i = 0; i < v.stages.size(); ++i) {
    const dynamics::StageParams& s = v.stages[i];
    if (!s.engine) continue;
    double mass = 0.0;
    for (std::size_t j = i; j < v.stages.size(); ++j) {
      const dynamics::StageParams& sj = v.stages[j];
      const double each = dynamics::StageMass(sj, sj.propellant_mass_kg).mass_kg;
      mass += each * (sj.boosters ? sj.boosters->count() : 1);
    }
    double thrust = s.engine->thrust_vac_N;
    if (s.engine->thrust_vac_table) {
      for (double x : s.engine->thrust_vac_table->y()) thrust = std::max(thrust, x);
    }
    thrust *= s.boosters ? s.boosters->count() : 1;
    const double g = thrust / (mass * dynamics::kG0);
    if (g > 100.0) {
      char msg[200];
      std::snprintf(msg, sizeof msg,
                    "vacuum thrust %.4g N on %.4g kg is %.4g g at ignition: more than 100 g (check "
                    "the units)",
                    thrust, mass, g);
      stages.Element(i).Child("engine").Fail(msg);
    }
  }
}

}  // namespace

dynamics::VehicleParams ReadVehicle(const input::Node& n) {
  dynamics::VehicleParams v;
  v.name = n.String("name");
  v.imu_position_m = n.Vector3("imu_position_m");
  if (n.Choice("variable_mass_terms") == "full") {
    v.variable_mass_terms = dynamics::VehicleParams::RotationalTerms::Full;
  }
  const input::Node stages = n.Child("stages");
  if (!stages.IsSequence() || stages.size() < 1 || stages.size() > dynamics::kMaxStages) {
    stages.Fail("must be a list of 1 to " + std::to_string(dynamics::kMaxStages) + " stages");
  }
  for (std::size_t i = 0; i < stages.size(); ++i)
    v.stages.push_back(ReadStage(stages.Element(i), i));
  for (std::size_t i = 0; i + 1 < v.stages.size(); ++i) {
    if (v.stages[i].separation == dynamics::StageParams::Separation::Never &&
        v.stages[i + 1].ignition_after_separation) {
      stages.Element(i + 1).Fail("ignites after the separation of stage " + std::to_string(i + 1) +
                                 ", which never separates");
    }
  }
  if (!v.stages.empty() && v.stages[0].ignition_after_separation) {
    stages.Element(0).Fail("the first stage cannot ignite after a separation");
  }
  for (std::size_t i = 0; i < v.stages.size(); ++i) {
    if (!v.stages[i].boosters) continue;
    std::size_t core = i + 1;
    while (core < v.stages.size() && v.stages[core].boosters) ++core;
    if (core == v.stages.size()) {
      stages.Element(i)
          .Child("boosters")
          .Fail(
              "a booster group straps onto the stage above it: a stage that is not a booster group "
              "must follow it in the list");
    }
  }
  CheckStagingSequence(stages, v);
  CheckThrustToWeight(stages, v);
  if (auto t = n.OptionalChild("tvc")) {
    v.tvc.max_gimbal_rad = t->Number("max_gimbal_deg") * kDegToRad;
    // TVC actuators: 5-60 deg/s.
    v.tvc.max_gimbal_rate_rad_s = t->Number("max_gimbal_rate_deg_s") * kDegToRad;
    v.tvc.time_constant_s = t->Number("time_constant_s");
    v.tvc.max_roll_torque_Nm = t->Number("max_roll_torque_Nm");
    v.tvc.roll_time_constant_s = t->Number("roll_time_constant_s");
    v.tvc.max_rcs_torque_Nm = t->Number("max_rcs_torque_Nm");
    t->Finish();
  }
  n.Finish();
  return v;
}
}  // namespace rocketsim::scenarios
