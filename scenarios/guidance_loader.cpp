#include "scenarios/guidance_loader.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "dynamics/rocket_model.h"

namespace rocketsim::scenarios {

using dynamics::kDegToRad;

gnc::GuidanceParams ReadGuidance(const input::Node& n, std::pair<double, double>* orbit_ae) {
  gnc::GuidanceParams g;
  g.enabled = n.Choice("mode") == "program";
  if (!g.enabled) {
    n.Finish();
    return g;
  }
  g.azimuth_rad = n.Number("azimuth_deg") * kDegToRad;
  const input::Node phases = n.Child("phases");
  if (!phases.IsSequence() || phases.size() < 1)
    phases.Fail("must be a list of at least one phase");
  double prev_end = 0.0;
  for (std::size_t i = 0; i < phases.size(); ++i) {
    const input::Node p = phases.Element(i);
    gnc::GuidancePhase ph;
    const std::string type = p.Choice("type");
    ph.end_s = p.Number("end_s");  // times: within a flight of at most 1e6 s
    if (!(ph.end_s > prev_end)) {
      p.Child("end_s").Fail("phase end times must be strictly increasing (previous end " +
                            std::to_string(prev_end) + " s)");
    }
    if (type == "vertical") {
      ph.type = gnc::GuidancePhase::Type::Vertical;
    } else if (type == "kick") {
      ph.type = gnc::GuidancePhase::Type::Kick;
      const double angle = p.Number("angle_deg") * kDegToRad;
      ph.pitch_rate_rad_s = -angle / (ph.end_s - prev_end);
    } else if (type == "pitch_rate") {
      ph.type = gnc::GuidancePhase::Type::Kick;
      ph.pitch_rate_rad_s = p.Number("pitch_rate_deg_s") * kDegToRad;
    } else if (type == "gravity_turn") {
      ph.type = gnc::GuidancePhase::Type::GravityTurn;
      ph.blend_time_constant_s = p.Number("blend_time_constant_s");
    } else {
      ph.type = gnc::GuidancePhase::Type::Table;
      const auto time = p.Numbers("time_s");
      auto angle_table = [&](const char* key, std::optional<dynamics::Table1D>* out) {
        if (!p.Has(key)) return;
        auto v = p.Numbers(key);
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
    rp.start_s = r->Number("start_s");
    rp.end_s = r->Number("end_s");
    if (!(rp.end_s > rp.start_s)) r->Child("end_s").Fail("must be > start_s");
    rp.pad_azimuth_rad = r->Number("pad_azimuth_deg") * kDegToRad;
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
      const input::Node e = w->Element(i);
      gnc::Weave wv;
      const std::string axis = e.Choice("axis");
      wv.axis = axis == "roll"    ? gnc::Weave::Axis::Roll
                : axis == "pitch" ? gnc::Weave::Axis::Pitch
                                  : gnc::Weave::Axis::Yaw;
      wv.amplitude_rad = e.Number("amplitude_deg") * kDegToRad;
      wv.frequency_hz = e.Number("frequency_hz");  // below a 100 Hz loop's Nyquist rate
      wv.start_s = e.Number("start_s");
      wv.end_s = e.Number("end_s");
      if (!(wv.end_s > wv.start_s)) e.Child("end_s").Fail("must be > start_s");
      e.Finish();
      g.weaves.push_back(wv);
    }
  }
  if (auto o = n.OptionalChild("orbit")) {
    gnc::OrbitGuidanceParams op;
    op.enabled = true;
    op.stage = o->String("stage");
    op.start_delay_s = o->Number("start_delay_s");
    // The target orbit's size and shape: perigee and apogee altitude, or semi-major axis and
    // eccentricity (converted once the reference radius is known: CompleteOrbitGuidance).
    if (o->Has("semi_major_axis_km") || o->Has("eccentricity")) {
      for (const char* k : {"perigee_alt_km", "apogee_alt_km"}) {
        if (o->Has(k))
          o->Child(k).Fail(
              "give either perigee_alt_km and apogee_alt_km or semi_major_axis_km and "
              "eccentricity");
      }
      orbit_ae->first = o->Number("semi_major_axis_km") * 1e3;
      orbit_ae->second = o->Number("eccentricity");
    } else {
      op.target.perigee_alt_m = o->Number("perigee_alt_km") * 1e3;
      op.target.apogee_alt_m = o->Number("apogee_alt_km") * 1e3;
      if (op.target.apogee_alt_m < op.target.perigee_alt_m) {
        o->Child("apogee_alt_km").Fail("must be >= perigee_alt_km (insertion is at perigee)");
      }
    }
    if (o->Has("inclination_deg")) {
      op.target.inclination_rad = o->Number("inclination_deg") * kDegToRad;
    }
    op.cycle_s = o->Number("cycle_s");
    op.terminal_s = o->Number("terminal_s");
    op.max_turn_rate_rad_s = o->Number("max_turn_rate_deg_s") * kDegToRad;
    op.thrust_trim_time_constant_s = o->Number("thrust_trim_time_constant_s");
    op.max_thrust_trim_rad = o->Number("max_thrust_trim_deg") * kDegToRad;
    o->Finish();
    g.orbit = op;
  }
  n.Finish();
  return g;
}

void CompleteOrbitGuidance(const input::Node& root, const std::pair<double, double>& orbit_ae,
                           flight::Scenario* s) {
  if (!s->guidance.orbit) return;
  gnc::OrbitGuidanceParams& op = *s->guidance.orbit;
  const input::Node o = root.Child("guidance").Child("orbit");
  const auto& stages = s->nominal_vehicle.stages;
  const auto it = std::find_if(stages.begin(), stages.end(),
                               [&](const auto& st) { return st.name == op.stage; });
  std::vector<std::string> names;
  for (const auto& st : stages) names.push_back(st.name);
  if (it == stages.end())
    o.Child("stage").Fail("no stage of that name (stages: " + input::Join(names) + ")");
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

gnc::AutopilotParams ReadAutopilot(const input::Node& n) {
  gnc::AutopilotParams a;
  a.enabled = n.Bool("enabled");
  a.rate_feedforward = n.Bool("rate_feedforward");
  auto axis = [&](const char* key, gnc::AxisGains* g) {
    if (auto c = n.OptionalChild(key)) {
      g->natural_frequency_rad_s = c->Number("natural_frequency_rad_s");
      g->damping_ratio = c->Number("damping_ratio");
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
