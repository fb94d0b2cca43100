#include "flight/orbit_report.h"

#include <fmt/format.h>

#include <algorithm>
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

const std::vector<std::string>& OrbitStatuses() {
  static const std::vector<std::string> s = {"reached", "propellant_exhausted",
                                             "target_unreachable", "not_inserted"};
  return s;
}

double PlaneAngle(const dynamics::Vec3& n, const dynamics::Vec3& n_ref) {
  // atan2 of |n x n_ref| and n . n_ref: accurate for small angles, unlike acos.
  return std::atan2(n.cross(n_ref).norm(), n.dot(n_ref));
}

double RaanError(const dynamics::Vec3& n, const dynamics::Vec3& n_ref) {
  const auto equatorial = [](const dynamics::Vec3& m) {
    return std::hypot(m.x(), m.y()) < dynamics::kEquatorialSinTol * m.norm();
  };
  if (equatorial(n) || equatorial(n_ref)) return kNaN;
  const double d = std::atan2(n.x(), -n.y()) - std::atan2(n_ref.x(), -n_ref.y());
  double w = std::remainder(d, 2.0 * dynamics::kPi);  // [-pi, pi]
  if (w <= -dynamics::kPi) w += 2.0 * dynamics::kPi;  // (-pi, pi]
  return w;
}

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
  }
  if (stage_ < 0) return;
  if (!have_target_plane_) TargetPlaneAtStart(loop);
  for (const auto& e : new_events) {
    if (ins_.reached || e.type != "burnout" || e.detail != s_.guidance.orbit->stage) continue;
    Insert(loop);
  }
}

void OrbitReport::TargetPlaneAtStart(const ClosedLoop& loop) {
  const gnc::OrbitGuidance* g = loop.orbit_guidance();
  const double* y = loop.truth().state();
  const dynamics::Vec3 r(y[dynamics::StateLayout::kPos], y[dynamics::StateLayout::kPos + 1],
                         y[dynamics::StateLayout::kPos + 2]);
  const dynamics::Vec3 v(y[dynamics::StateLayout::kVel], y[dynamics::StateLayout::kVel + 1],
                         y[dynamics::StateLayout::kVel + 2]);
  if (!g || !g->status().started) {
    r_prev_ = r;
    v_prev_ = v;
    return;
  }
  // The guidance started at the beginning of this tick: the true state then is the last
  // tick's end (this one's if the closed loop started on the first tick).
  if (r_prev_.isZero()) {
    r_prev_ = r;
    v_prev_ = v;
  }
  const gnc::TargetPlane plane = gnc::TargetPlaneThrough(
      r_prev_, v_prev_, s_.guidance.orbit->target.inclination_rad, g->status().plane_normal_I);
  target_n_ = plane.normal_I;
  target_reachable_ = plane.reachable;
  have_target_plane_ = true;
}

void OrbitReport::Insert(const ClosedLoop& loop) {
  // The thrust has ended within this tick: the state at its end is the coast's first.
  const dynamics::TruthSimulation& truth = loop.truth();
  const dynamics::ModelOutputs& o = loop.outputs(dynamics::OutputDetail::Flight);
  ins_.reached = true;
  ins_.t_s = o.t_s;
  const gnc::OrbitGuidance* g = loop.orbit_guidance();
  ins_.by = g && g->status().cutoff_commanded ? "guidance" : "depletion";
  ins_.truth = dynamics::ElementsFromState(o.p_IB_I, o.v_IB_I, mu_, radius_);
  // Without a target plane (the guidance never started): the orbit's own.
  const dynamics::Vec3 n = o.p_IB_I.cross(o.v_IB_I).normalized();
  const dynamics::Vec3 n_T = have_target_plane_ ? target_n_ : n;
  ins_.plane_angle_rad = PlaneAngle(n, n_T);
  ins_.raan_err_rad = RaanError(n, n_T);
  ins_.plane_angle_nav_rad = ins_.raan_err_nav_rad = kNaN;
  if (const gnc::StrapdownNavigator* nav = loop.navigator()) {
    const gnc::NavState& x = nav->state();
    ins_.has_navigation = true;
    ins_.navigation = dynamics::ElementsFromState(x.p_IB_I, x.v_IB_I, mu_, radius_);
    const dynamics::Vec3 n_nav = x.p_IB_I.cross(x.v_IB_I).normalized();
    ins_.plane_angle_nav_rad = PlaneAngle(n_nav, n_T);
    ins_.raan_err_nav_rad = RaanError(n_nav, n_T);
  }
  const gnc::OrbitTarget& target = s_.guidance.orbit->target;
  ins_.perigee_err_m = ins_.truth.perigee_alt_m - target.perigee_alt_m;
  ins_.apogee_err_m = ins_.truth.apogee_alt_m - target.apogee_alt_m;
  // Against the inclination asked for, also when it was out of reach (the status says so).
  ins_.target_inclination_rad =
      target.inclination_rad ? *target.inclination_rad : std::acos(std::clamp(n_T.z(), -1.0, 1.0));
  ins_.inclination_err_rad = ins_.truth.i_rad - ins_.target_inclination_rad;
  ins_.propellant_left_kg = truth.state()[dynamics::StateLayout::kProp + stage_];
  const double ve = s_.guidance.orbit->exhaust_velocity_m_s;
  const double m = o.mass.mass_kg;
  ins_.margin_dv_m_s =
      m > ins_.propellant_left_kg ? ve * std::log(m / (m - ins_.propellant_left_kg)) : 0.0;
  Status();
}

void OrbitReport::Status() {
  const auto deg = [](double rad) { return fmt::format("{:.4f}", rad * kRadToDeg); };
  ins_.status = "reached";
  ins_.reason.clear();
  if (!target_reachable_) {
    const double i = *s_.guidance.orbit->target.inclination_rad;
    ins_.status = "target_unreachable";
    ins_.reason = "the target inclination " + deg(i) +
                  " deg is below the latitude where the closed loop started; the guidance flew "
                  "the closest plane (inclination " +
                  deg(std::acos(std::clamp(target_n_.z(), -1.0, 1.0))) + " deg)";
    if (ins_.by == "depletion") ins_.reason += ", and the propellant ran out before the cut-off";
  } else if (ins_.by == "depletion") {
    ins_.status = "propellant_exhausted";
    ins_.reason =
        "the guided stage's propellant ran out before the guidance commanded the "
        "cut-off";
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
  // The plane the insertion is scored against (the header comment).
  target["plane_inclination_deg"] =
      have_target_plane_ ? json(std::acos(std::clamp(target_n_.z(), -1.0, 1.0)) * kRadToDeg)
                         : json(nullptr);
  // Its RAAN, [0, 360) deg: the error against a plane of RAAN 0 (normal -y), shifted.
  const double raan_T = RaanError(target_n_, dynamics::Vec3(0.0, -1.0, 0.0));
  target["plane_raan_deg"] =
      have_target_plane_ && std::isfinite(raan_T)
          ? json((raan_T < 0.0 ? raan_T + 2.0 * dynamics::kPi : raan_T) * kRadToDeg)
          : json(nullptr);
  target["reachable"] = target_reachable_;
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
  if (st && st->thrust_ended) gj["thrust_ended_s"] = st->thrust_ended_s;
  j["guidance"] = gj;
  if (!ins_.reached) {
    j["status"] = "not_inserted";
    j["reason"] = st && st->started
                      ? "the guided stage's thrust had not ended when the flight ended"
                      : "the closed-loop guidance did not start";
    j["insertion"] = nullptr;
    return j;
  }
  j["status"] = ins_.status;
  j["reason"] = ins_.reason.empty() ? json(nullptr) : json(ins_.reason);
  json ins = {{"t_s", ins_.t_s},
              {"by", ins_.by},
              {"truth", ElementsJson(ins_.truth)},
              {"errors",
               {{"perigee_alt_m", ins_.perigee_err_m},
                {"apogee_alt_m", Finite(ins_.apogee_err_m)},
                {"inclination_deg", ins_.inclination_err_rad * kRadToDeg},
                {"plane_angle_deg", ins_.plane_angle_rad * kRadToDeg},
                {"raan_err_deg", Finite(ins_.raan_err_rad * kRadToDeg)}}},
              {"propellant_left_kg", ins_.propellant_left_kg},
              {"margin_dv_m_s", ins_.margin_dv_m_s}};
  ins["navigation"] = ins_.has_navigation ? ElementsJson(ins_.navigation) : json(nullptr);
  ins["navigation_errors"] = ins_.has_navigation
                                 ? json{{"plane_angle_deg", ins_.plane_angle_nav_rad * kRadToDeg},
                                        {"raan_err_deg", Finite(ins_.raan_err_nav_rad * kRadToDeg)}}
                                 : json(nullptr);
  j["insertion"] = ins;
  return j;
}

}  // namespace rocketsim::flight
