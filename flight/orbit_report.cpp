#include "flight/orbit_report.h"

#include <cmath>
#include <limits>

#include "dynamics/rocket_model.h"
#include "dynamics/vehicle.h"

namespace rocketsim::flight {

using dynamics::kRadToDeg;
using nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double ReferenceRadius(const Scenario& s) {
  const auto& earth = s.truth.environment.earth;
  return earth.shape == dynamics::EarthParams::Shape::Sphere ? earth.sphere_radius_m
                                                             : earth.equatorial_radius_m;
}

// JSON has no infinity: an unbound orbit's apogee is null.
json Finite(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace

const std::vector<std::string>& OrbitColumns() {
  static const std::vector<std::string> cols = {"orbit_a_m",      "orbit_e",        "orbit_i_deg",
                                                "orbit_raan_deg", "orbit_argp_deg", "orbit_nu_deg",
                                                "perigee_alt_m",  "apogee_alt_m"};
  return cols;
}

json ElementsJson(const dynamics::OrbitalElements& e) {
  return {{"a_m", Finite(e.a_m)},
          {"e", e.e},
          {"i_deg", e.i_rad * kRadToDeg},
          {"raan_deg", e.raan_rad * kRadToDeg},
          {"argp_deg", e.argp_rad * kRadToDeg},
          {"nu_deg", e.nu_rad * kRadToDeg},
          {"perigee_alt_m", e.perigee_alt_m},
          {"apogee_alt_m", Finite(e.apogee_alt_m)},
          {"energy_J_kg", e.energy_J_kg},
          {"circular", e.circular},
          {"equatorial", e.equatorial}};
}

OrbitReport::OrbitReport(const Scenario& s)
    : s_(s),
      mu_(s.truth.environment.gravity.gm_m3_s2),
      radius_(ReferenceRadius(s)),
      columns_on_(s.output.orbit_after_event == "launch") {
  if (!s.guidance.enabled || !s.guidance.orbit) return;
  const auto& st = s.truth.vehicle.stages;
  for (std::size_t i = 0; i < st.size(); ++i) {
    if (st[i].name == s.guidance.orbit->stage) stage_ = static_cast<int>(i);
  }
}

void OrbitReport::AfterTick(const ClosedLoop& loop,
                            const std::vector<dynamics::SimEvent>& new_events) {
  for (const auto& e : new_events) {
    if (!columns_on_ && e.type == s_.output.orbit_after_event &&
        (s_.output.orbit_after_detail.empty() || e.detail == s_.output.orbit_after_detail)) {
      columns_on_ = true;
    }
    if (stage_ < 0 || ins_.reached || e.type != "burnout" || e.detail != s_.guidance.orbit->stage)
      continue;
    // The thrust has ended within this tick: the state at its end is the coast's first.
    const dynamics::TruthSimulation& truth = loop.truth();
    const dynamics::ModelOutputs& o = loop.outputs(dynamics::OutputDetail::Flight);
    ins_.reached = true;
    ins_.t_s = o.t_s;
    const gnc::OrbitGuidance* g = loop.orbit_guidance();
    ins_.by = g && g->status().cutoff_commanded ? "guidance" : "depletion";
    ins_.truth = dynamics::ElementsFromState(o.p_IB_I, o.v_IB_I, mu_, radius_);
    if (const gnc::StrapdownNavigator* nav = loop.navigator()) {
      ins_.has_navigation = true;
      ins_.navigation =
          dynamics::ElementsFromState(nav->state().p_IB_I, nav->state().v_IB_I, mu_, radius_);
    }
    const gnc::OrbitTarget& target = s_.guidance.orbit->target;
    ins_.perigee_err_m = ins_.truth.perigee_alt_m - target.perigee_alt_m;
    ins_.apogee_err_m = ins_.truth.apogee_alt_m - target.apogee_alt_m;
    const double i_target = g ? g->status().target_inclination_rad : ins_.truth.i_rad;
    ins_.inclination_err_rad = ins_.truth.i_rad - i_target;
    ins_.propellant_left_kg = truth.state()[dynamics::StateLayout::kProp + stage_];
    const double ve = s_.guidance.orbit->exhaust_velocity_m_s;
    const double m = o.mass.mass_kg;
    ins_.margin_dv_m_s =
        m > ins_.propellant_left_kg ? ve * std::log(m / (m - ins_.propellant_left_kg)) : 0.0;
  }
}

void OrbitReport::AppendColumns(const dynamics::ModelOutputs& o, std::vector<double>* row) const {
  if (!columns_on_) {
    row->insert(row->end(), OrbitColumns().size(), kNaN);
    return;
  }
  const dynamics::OrbitalElements e = dynamics::ElementsFromState(o.p_IB_I, o.v_IB_I, mu_, radius_);
  row->insert(row->end(),
              {e.a_m, e.e, e.i_rad * kRadToDeg, e.raan_rad * kRadToDeg, e.argp_rad * kRadToDeg,
               e.nu_rad * kRadToDeg, e.perigee_alt_m, e.apogee_alt_m});
}

json OrbitReport::Json(const ClosedLoop& loop) const {
  if (stage_ < 0) return nullptr;
  const gnc::OrbitGuidanceParams& p = *s_.guidance.orbit;
  json j;
  j["reference_radius_m"] = radius_;
  j["altitudes"] =
      "above a sphere of the Earth model's equatorial radius (reference_radius_m), not geodetic";
  j["frame"] =
      "inertial frame of the simulation (RAAN from its x axis, Greenwich at t = 0, not the "
      "equinox)";
  const gnc::OrbitGuidance* g = loop.orbit_guidance();
  const gnc::OrbitGuidanceStatus* st = g ? &g->status() : nullptr;
  json target = {{"perigee_alt_m", p.target.perigee_alt_m},
                 {"apogee_alt_m", p.target.apogee_alt_m}};
  target["inclination_deg"] =
      p.target.inclination_rad ? json(*p.target.inclination_rad * kRadToDeg) : json(nullptr);
  target["inclination_flown_deg"] =
      st && st->started ? json(st->target_inclination_rad * kRadToDeg) : json(nullptr);
  j["target"] = target;
  j["stage"] = p.stage;
  j["state_source"] =
      s_.feedback == Scenario::Feedback::Navigation && loop.navigator() ? "navigation" : "truth";
  json gj = {{"started", st && st->started}, {"cutoff_commanded", st && st->cutoff_commanded}};
  if (st && st->started) {
    gj["start_s"] = st->start_s;
    gj["t_go_at_start_s"] = st->t_go_at_start_s;
    gj["major_cycles"] = st->major_cycles;
    gj["converged"] = st->converged;
    gj["insufficient_propellant"] = st->insufficient;
    gj["thrust_trim_deg"] = st->thrust_trim_rad * kRadToDeg;
  }
  if (st && st->cutoff_commanded) gj["cutoff_s"] = st->cutoff_s;
  j["guidance"] = gj;
  if (!ins_.reached) {
    j["insertion"] = nullptr;
    return j;
  }
  json ins = {{"t_s", ins_.t_s},
              {"by", ins_.by},
              {"truth", ElementsJson(ins_.truth)},
              {"errors",
               {{"perigee_alt_m", ins_.perigee_err_m},
                {"apogee_alt_m", Finite(ins_.apogee_err_m)},
                {"inclination_deg", ins_.inclination_err_rad * kRadToDeg}}},
              {"propellant_left_kg", ins_.propellant_left_kg},
              {"margin_dv_m_s", ins_.margin_dv_m_s}};
  ins["navigation"] = ins_.has_navigation ? ElementsJson(ins_.navigation) : json(nullptr);
  j["insertion"] = ins;
  return j;
}

}  // namespace rocketsim::flight
