#include "scenarios/guidance_loader.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "dynamics/rocket_model.h"

namespace rocketsim::scenarios {

using dynamics::kDegToRad;

gnc::GuidanceParams ReadGuidance(const Node& n, std::pair<double, double>* orbit_ae) {
  gnc::GuidanceParams g;
  g.enabled = n.ChoiceOr("mode", "program", {"program", "none"}) == "program";
  if (!g.enabled) {
    n.Finish();
    return g;
  }
  g.azimuth_rad = n.Number("azimuth_deg", Range::Closed(-360.0, 360.0)) * kDegToRad;
  const Node phases = n.Child("phases");
  if (!phases.IsSequence() || phases.size() < 1)
    phases.Fail("must be a list of at least one phase");
  double prev_end = 0.0;
  for (std::size_t i = 0; i < phases.size(); ++i) {
    const Node p = phases.Element(i);
    gnc::GuidancePhase ph;
    const std::string type =
        p.Choice("type", {"vertical", "kick", "pitch_rate", "gravity_turn", "table"});
    ph.end_s =
        p.Number("end_s", Range::OpenClosed(0.0, 1e6));  // times: within a flight of at most 1e6 s
    if (!(ph.end_s > prev_end)) {
      p.Child("end_s").Fail("phase end times must be strictly increasing (previous end " +
                            std::to_string(prev_end) + " s)");
    }
    if (type == "vertical") {
      ph.type = gnc::GuidancePhase::Type::Vertical;
    } else if (type == "kick") {
      ph.type = gnc::GuidancePhase::Type::Kick;
      const double angle = p.Number("angle_deg", Range::Open(0.0, 90.0)) * kDegToRad;
      ph.pitch_rate_rad_s = -angle / (ph.end_s - prev_end);
    } else if (type == "pitch_rate") {
      ph.type = gnc::GuidancePhase::Type::Kick;
      ph.pitch_rate_rad_s = p.Number("pitch_rate_deg_s", Range::Closed(-20.0, 20.0)) * kDegToRad;
    } else if (type == "gravity_turn") {
      ph.type = gnc::GuidancePhase::Type::GravityTurn;
      ph.blend_time_constant_s =
          p.NumberOr("blend_time_constant_s", 5.0, Range::OpenClosed(0.0, 1e4));
    } else {
      ph.type = gnc::GuidancePhase::Type::Table;
      const auto time = p.Numbers("time_s", 1, true);
      auto angle_table = [&](const char* key, std::optional<dynamics::Table1D>* out) {
        if (!p.Has(key)) return;
        auto v = p.Numbers(key, 1, false, Range::Closed(-360.0, 360.0));
        if (v.size() != time.size()) {
          p.Child(key).Fail("must have as many entries as time_s (" + std::to_string(time.size()) +
                            ")");
        }
        for (double& x : v) x *= kDegToRad;
        out->emplace(time, v, p.path() + "." + key);
      };
      angle_table("pitch_deg", &ph.pitch_rad);
      angle_table("yaw_deg", &ph.yaw_rad);
      angle_table("roll_deg", &ph.roll_rad);
      if (!ph.pitch_rad && !ph.yaw_rad && !ph.roll_rad) {
        p.Fail("a table phase needs at least one of pitch_deg, yaw_deg, roll_deg");
      }
    }
    prev_end = ph.end_s;
    p.Finish();
    g.phases.push_back(std::move(ph));
  }
  if (auto r = n.OptionalChild("roll_program")) {
    gnc::RollProgram rp;
    rp.start_s = r->Number("start_s", Range::Closed(0.0, 1e6));
    rp.end_s = r->Number("end_s", Range::OpenClosed(0.0, 1e6));
    if (!(rp.end_s > rp.start_s)) r->Child("end_s").Fail("must be > start_s");
    rp.pad_azimuth_rad = r->Number("pad_azimuth_deg", Range::Closed(-360.0, 360.0)) * kDegToRad;
    if (g.phases.front().type != gnc::GuidancePhase::Type::Vertical ||
        rp.end_s > g.phases.front().end_s) {
      r->Fail("the roll programme must end within a first, vertical phase");
    }
    r->Finish();
    g.roll_program = rp;
  }
  if (auto w = n.OptionalChild("weaves")) {
    if (!w->IsSequence()) w->Fail("must be a list");
    for (std::size_t i = 0; i < w->size(); ++i) {
      const Node e = w->Element(i);
      gnc::Weave wv;
      const std::string axis = e.Choice("axis", {"roll", "pitch", "yaw"});
      wv.axis = axis == "roll"    ? gnc::Weave::Axis::Roll
                : axis == "pitch" ? gnc::Weave::Axis::Pitch
                                  : gnc::Weave::Axis::Yaw;
      wv.amplitude_rad = e.Number("amplitude_deg", Range::Closed(0.0, 45.0)) * kDegToRad;
      wv.frequency_hz = e.Number(
          "frequency_hz", Range::OpenClosed(0.0, 50.0));  // below a 100 Hz loop's Nyquist rate
      wv.start_s = e.Number("start_s", Range::Closed(0.0, 1e6));
      wv.end_s = e.Number("end_s", Range::OpenClosed(0.0, 1e6));
      if (!(wv.end_s > wv.start_s)) e.Child("end_s").Fail("must be > start_s");
      e.Finish();
      g.weaves.push_back(wv);
    }
  }
  if (auto o = n.OptionalChild("orbit")) {
    gnc::OrbitGuidanceParams op;
    op.enabled = true;
    op.stage = o->String("stage");
    op.start_delay_s = o->NumberOr("start_delay_s", 2.0, Range::Closed(0.0, 1e4));
    // The target orbit's size and shape: perigee and apogee altitude, or semi-major axis and
    // eccentricity (converted once the reference radius is known: CompleteOrbitGuidance).
    if (o->Has("semi_major_axis_km") || o->Has("eccentricity")) {
      for (const char* k : {"perigee_alt_km", "apogee_alt_km"}) {
        if (o->Has(k))
          o->Child(k).Fail(
              "give either perigee_alt_km and apogee_alt_km or semi_major_axis_km and "
              "eccentricity");
      }
      orbit_ae->first = o->Number("semi_major_axis_km", Range::Closed(6000.0, 1e6)) * 1e3;
      orbit_ae->second = o->Number("eccentricity", Range::Closed(0.0, 0.99));
    } else {
      op.target.perigee_alt_m = o->Number("perigee_alt_km", Range::Closed(80.0, 1e5)) * 1e3;
      op.target.apogee_alt_m = o->Number("apogee_alt_km", Range::Closed(80.0, 1e6)) * 1e3;
      if (op.target.apogee_alt_m < op.target.perigee_alt_m) {
        o->Child("apogee_alt_km").Fail("must be >= perigee_alt_km (insertion is at perigee)");
      }
    }
    if (o->Has("inclination_deg")) {
      op.target.inclination_rad =
          o->Number("inclination_deg", Range::Closed(0.0, 180.0)) * kDegToRad;
    }
    op.cycle_s = o->NumberOr("cycle_s", 0.5, Range::Closed(0.01, 10.0));
    op.terminal_s = o->NumberOr("terminal_s", 4.0, Range::Closed(0.1, 60.0));
    op.max_turn_rate_rad_s =
        o->NumberOr("max_turn_rate_deg_s", 3.0, Range::OpenClosed(0.0, 90.0)) * kDegToRad;
    op.thrust_trim_time_constant_s =
        o->NumberOr("thrust_trim_time_constant_s", 2.0, Range::Closed(0.0, 1e3));
    op.max_thrust_trim_rad =
        o->NumberOr("max_thrust_trim_deg", 2.0, Range::Closed(0.0, 10.0)) * kDegToRad;
    o->Finish();
    g.orbit = op;
  }
  n.Finish();
  return g;
}

void CompleteOrbitGuidance(const Node& root, const std::pair<double, double>& orbit_ae,
                           flight::Scenario* s) {
  if (!s->guidance.orbit) return;
  gnc::OrbitGuidanceParams& op = *s->guidance.orbit;
  const Node o = root.Child("guidance").Child("orbit");
  const auto& stages = s->nominal_vehicle.stages;
  const auto it = std::find_if(stages.begin(), stages.end(),
                               [&](const auto& st) { return st.name == op.stage; });
  std::vector<std::string> names;
  for (const auto& st : stages) names.push_back(st.name);
  if (it == stages.end())
    o.Child("stage").Fail("no stage of that name (stages: " + Join(names) + ")");
  if (!it->engine || it->boosters)
    o.Child("stage").Fail("must name a stage with an engine that is not a booster group");
  const dynamics::EngineParams& e = *it->engine;
  const double mdot = dynamics::MassFlow(e, 0.0);
  op.exhaust_velocity_m_s = dynamics::VacuumThrust(e, 0.0) / mdot;
  op.tail_off_s = e.tail_off_s;
  op.mu_m3_s2 = s->truth.environment.gravity.gm_m3_s2;
  const auto& earth = s->truth.environment.earth;
  op.reference_radius_m = earth.shape == dynamics::EarthParams::Shape::Sphere
                              ? earth.sphere_radius_m
                              : earth.equatorial_radius_m;
  if (orbit_ae.first > 0.0) {
    const auto [a, ecc] = orbit_ae;
    op.target.perigee_alt_m = a * (1.0 - ecc) - op.reference_radius_m;
    op.target.apogee_alt_m = a * (1.0 + ecc) - op.reference_radius_m;
    if (op.target.perigee_alt_m < 80e3) {
      o.Child("eccentricity")
          .Fail("the perigee a (1 - e) lies " + std::to_string(op.target.perigee_alt_m / 1e3) +
                " km above the equatorial radius: at least 80 km");
    }
  }
  if (!s->autopilot.enabled)
    o.Fail("closed-loop guidance needs the autopilot (autopilot.enabled: true)");
}

gnc::AutopilotParams ReadAutopilot(const Node& n) {
  gnc::AutopilotParams a;
  a.enabled = n.BoolOr("enabled", true);
  a.rate_feedforward = n.BoolOr("rate_feedforward", true);
  auto axis = [&](const char* key, gnc::AxisGains* g) {
    if (auto c = n.OptionalChild(key)) {
      g->natural_frequency_rad_s =
          c->Number("natural_frequency_rad_s", Range::OpenClosed(0.0, 1000.0));
      g->damping_ratio = c->Number("damping_ratio", Range::OpenClosed(0.0, 10.0));
      c->Finish();
    }
  };
  axis("roll", &a.roll);
  axis("pitch", &a.pitch);
  axis("yaw", &a.yaw);
  n.Finish();
  return a;
}

}  // namespace rocketsim::scenarios
