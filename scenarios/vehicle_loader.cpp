// The `vehicle` section: stages (dry and propellant mass properties, engine, ignition and
// separation), the staging sequence check, and TVC.
#include "scenarios/vehicle_loader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Eigenvalues>

#include "dynamics/rocket_model.h"
#include "scenarios/aero_loader.h"
#include "scenarios/mass_table_loader.h"

namespace rocketsim::scenarios {

using dynamics::kDegToRad;
using dynamics::Mat3;
using dynamics::Vec3;

Mat3 ReadInertia(const Node& parent, const std::string& key, bool allow_zero) {
  const Node n = parent.Child(key);
  const double xx = n.Number("xx", Range::NonNegative());
  const double yy = n.Number("yy", Range::NonNegative());
  const double zz = n.Number("zz", Range::NonNegative());
  const double xy = n.NumberOr("xy", 0.0), xz = n.NumberOr("xz", 0.0), yz = n.NumberOr("yz", 0.0);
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

dynamics::EngineParams ReadEngine(const Node& n, dynamics::StageParams* stage) {
  dynamics::EngineParams e;
  const bool has_const = n.Has("thrust_vac_N"), has_table = n.Has("thrust_table");
  if (has_const == has_table) n.Fail("give exactly one of thrust_vac_N and thrust_table");
  if (has_const) {
    e.mode = dynamics::EngineParams::ThrustMode::Vacuum;
    e.thrust_vac_N = n.Number("thrust_vac_N", Range::Positive());
  } else {
    const Node t = n.Child("thrust_table");
    e.mode = dynamics::EngineParams::ThrustMode::Table;
    const auto time = t.Numbers("time_s", 2, true, Range::NonNegative());
    const auto thrust = t.Numbers("thrust_vac_N", 2, false, Range::NonNegative());
    if (thrust.size() != time.size()) {
      t.Child("thrust_vac_N").Fail("must have as many entries as time_s (" + std::to_string(time.size()) + ")");
    }
    e.thrust_vac_table.emplace(time, thrust, t.path());
    t.Finish();
  }
  const bool has_isp = n.Has("isp_vac_s"), has_mdot = n.Has("mass_flow_kg_s");
  if (has_isp == has_mdot) n.Fail("give exactly one of isp_vac_s and mass_flow_kg_s");
  if (has_isp) e.isp_vac_s = n.Number("isp_vac_s", Range::Positive());
  if (has_mdot) e.mass_flow_kg_s = n.Number("mass_flow_kg_s", Range::Positive());
  e.nozzle_exit_area_m2 = n.NumberOr("nozzle_exit_area_m2", 0.0, Range::NonNegative());
  e.gimbal_point_m = n.Vector3("gimbal_point_m");
  if (n.Has("nozzle_exit_m")) e.nozzle_exit_m = n.Vector3("nozzle_exit_m");
  const Node ign = n.Child("ignition");
  const bool at = ign.Has("time_s"), after = ign.Has("after_separation_s");
  if (at == after) ign.Fail("give exactly one of time_s and after_separation_s");
  if (at) stage->ignition_time_s = ign.Number("time_s", Range::NonNegative());
  if (after) {
    stage->ignition_after_separation = true;
    stage->ignition_time_s = ign.Number("after_separation_s", Range::NonNegative());
  }
  ign.Finish();
  n.Finish();
  return e;
}

// The dry element and the (optional) draining propellant, then the engine.
void ReadDryAndPropellant(const Node& n, dynamics::StageParams* s) {
  const Node dry = n.Child("dry");
  s->dry.mass_kg = dry.Number("mass_kg", Range::Positive());
  s->dry.cg_m = dry.Vector3("cg_m");
  s->dry.inertia_kg_m2 = ReadInertia(dry, "inertia_kg_m2", false);
  dry.Finish();
  if (auto p = n.OptionalChild("propellant")) {
    s->propellant_mass_kg = p->Number("mass_kg", Range::NonNegative());
    s->propellant_cg_full_m = p->Vector3("cg_full_m");
    s->propellant_cg_empty_m = p->Vector3Or("cg_empty_m", s->propellant_cg_full_m);
    if (p->Has("inertia_full_kg_m2")) {
      s->propellant_inertia_full_kg_m2 = ReadInertia(*p, "inertia_full_kg_m2", true);
    }
    p->Finish();
  }
  if (auto e = n.OptionalChild("engine")) {
    s->engine = ReadEngine(*e, s);
    if (s->propellant_mass_kg <= 0.0) e->Fail("an engine needs propellant (propellant.mass_kg > 0)");
  }
}

// Mass properties given as a table (after the engine, which a time table needs).
void ReadTableStage(const Node& n, dynamics::StageParams* s) {
  const std::optional<Node> e = n.OptionalChild("engine");
  if (e) s->engine = ReadEngine(*e, s);
  s->mass_table = ReadMassTable(n.Child("mass_table"), s->engine ? &*s->engine : nullptr,
                                &s->propellant_mass_kg);
}

dynamics::StageParams ReadStage(const Node& n, std::size_t index) {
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
      s.separation_time_s = sep->Number("time_s", Range::NonNegative());
    } else {
      s.separation = dynamics::StageParams::Separation::AtBurnout;
      s.separation_time_s = sep->Number("after_burnout_s", Range::NonNegative());
      if (!s.engine) sep->Fail("after_burnout_s needs an engine on this stage");
    }
    sep->Finish();
  }
  if (auto a = n.OptionalChild("aero")) s.aero = ReadAero(*a);
  n.Finish();
  return s;
}

// Burn duration of a full stage [s]: until the propellant is used or the thrust table ends.
double BurnDuration(const dynamics::StageParams& s) {
  const dynamics::EngineParams& e = *s.engine;
  const double table_end = e.mode == dynamics::EngineParams::ThrustMode::Table
                               ? e.thrust_vac_table->x().back()
                               : std::numeric_limits<double>::infinity();
  if (e.mass_flow_kg_s > 0.0 || e.mode == dynamics::EngineParams::ThrustMode::Vacuum) {
    return std::min(s.propellant_mass_kg / dynamics::MassFlow(e, 0.0), table_end);
  }
  // Table thrust with an Isp: integrate the mass flow over the table (trapezoids, fine steps).
  double used = 0.0;
  const double h = std::max(table_end / 20000.0, 1e-4);
  for (double t = 0.0; t < table_end; t += h) {
    const double dm = 0.5 * (dynamics::MassFlow(e, t) + dynamics::MassFlow(e, t + h)) * h;
    if (used + dm >= s.propellant_mass_kg) return t + h * (s.propellant_mass_kg - used) / dm;
    used += dm;
  }
  return table_end;
}

// The staging sequence must let one engine burn at a time: checked before flight from the
// nominal burn durations, so that an overlap is an input error, not a runtime failure.
void CheckStagingSequence(const Node& stages, const dynamics::VehicleParams& v) {
  double prev_burnout = -std::numeric_limits<double>::infinity();
  double prev_separation = std::numeric_limits<double>::infinity();
  std::string prev_name;
  for (std::size_t i = 0; i < v.stages.size(); ++i) {
    const dynamics::StageParams& s = v.stages[i];
    double ignition = std::numeric_limits<double>::infinity();
    double burnout = std::numeric_limits<double>::infinity();
    if (s.engine) {
      ignition = s.ignition_after_separation ? prev_separation + s.ignition_time_s : s.ignition_time_s;
      if (std::isfinite(ignition) && ignition < prev_burnout - 1e-9) {
        stages.Element(i).Child("engine").Fail(
            "ignites at " + std::to_string(ignition) + " s while stage '" + prev_name +
            "' burns until " + std::to_string(prev_burnout) + " s (one engine burns at a time)");
      }
      burnout = ignition + BurnDuration(s);
    }
    double separation = std::numeric_limits<double>::infinity();
    if (s.separation == dynamics::StageParams::Separation::AtTime) separation = s.separation_time_s;
    if (s.separation == dynamics::StageParams::Separation::AtBurnout) separation = burnout + s.separation_time_s;
    if (s.engine) {
      prev_burnout = burnout;
      prev_name = s.name;
    }
    prev_separation = separation;
  }
}

}  // namespace

dynamics::VehicleParams ReadVehicle(const Node& n) {
  dynamics::VehicleParams v;
  v.name = n.StringOr("name", "vehicle");
  v.imu_position_m = n.Vector3Or("imu_position_m", Vec3::Zero());
  if (n.ChoiceOr("variable_mass_terms", "rigid", {"full", "rigid"}) == "full") {
    v.variable_mass_terms = dynamics::VehicleParams::RotationalTerms::Full;
  }
  const Node stages = n.Child("stages");
  if (!stages.IsSequence() || stages.size() < 1 || stages.size() > dynamics::kMaxStages) {
    stages.Fail("must be a list of 1 to " + std::to_string(dynamics::kMaxStages) + " stages");
  }
  for (std::size_t i = 0; i < stages.size(); ++i) v.stages.push_back(ReadStage(stages.Element(i), i));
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
  CheckStagingSequence(stages, v);
  if (auto t = n.OptionalChild("tvc")) {
    v.tvc.max_gimbal_rad = t->NumberOr("max_gimbal_deg", 5.0, Range::Closed(0.0, 30.0)) * kDegToRad;
    v.tvc.max_gimbal_rate_rad_s =
        t->NumberOr("max_gimbal_rate_deg_s", 20.0, Range::Positive()) * kDegToRad;
    v.tvc.time_constant_s = t->NumberOr("time_constant_s", 0.05, Range::Positive());
    v.tvc.max_roll_torque_Nm = t->NumberOr("max_roll_torque_Nm", 0.0, Range::NonNegative());
    v.tvc.roll_time_constant_s = t->NumberOr("roll_time_constant_s", 0.05, Range::Positive());
    t->Finish();
  }
  n.Finish();
  return v;
}
}  // namespace rocketsim::scenarios
