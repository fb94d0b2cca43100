// Declarations (schema.h) of the `guidance` section (the pitch programme's phases, roll
// programme, weaves, closed-loop orbit guidance) and the `autopilot` section.
#include "scenarios/schema.h"

namespace rocketsim::scenarios {

namespace {

void DeclarePhases(const input::SchemaTable& g) {
  g.Key("phases")
      .Maps()
      .Required()
      .If("mode", {"program"})
      .Doc("the pitch programme's phases, in time order");
  const input::SchemaTable p = g.In("phases[]");
  p.Key("type")
      .OneOfValues({"vertical", "kick", "pitch_rate", "gravity_turn", "table"})
      .Required()
      .Doc("what the phase commands");
  p.Key("end_s")
      .Num(input::Range::OpenClosed(0.0, 1e6))
      .Required()
      .Rule("strictly increasing from phase to phase")
      .Doc("time of flight at which the phase ends");
  p.Key("angle_deg")
      .Num(input::Range::Open(0.0, 90.0))
      .Required()
      .If("type", {"kick"})
      .Doc("pitch-over angle reached at the end of the kick");
  p.Key("pitch_rate_deg_s")
      .Num(input::Range::Closed(-20.0, 20.0))
      .Required()
      .If("type", {"pitch_rate"})
      .Doc("constant pitch rate");
  p.Key("blend_time_constant_s")
      .Num(input::Range::OpenClosed(0.0, 1e4))
      .Def(5)
      .If("type", {"gravity_turn"})
      .Doc("time constant of the blend into the velocity direction");
  p.Key("time_s")
      .List(input::Range::Any(), 1, true)
      .Required()
      .If("type", {"table"})
      .Doc("times of flight of the table");
  for (const char* k : {"pitch_deg", "yaw_deg", "roll_deg"}) {
    p.Key(k)
        .List(input::Range::Closed(-360.0, 360.0))
        .Optional()
        .If("type", {"table"})
        .Rule("as many entries as time_s; at least one of pitch_deg, yaw_deg, roll_deg")
        .Doc("commanded attitude angle at each time");
  }
}

void DeclareOrbit(const input::SchemaTable& g) {
  g.Key("orbit")
      .Map()
      .Optional()
      .If("mode", {"program"})
      .Doc("closed-loop guidance of the named stage into an orbit (needs the autopilot)");
  const input::SchemaTable o = g.In("orbit");
  o.Key("stage")
      .Str()
      .Required()
      .Rule("a stage with an engine that is not a booster group")
      .Doc("the stage whose burn is guided");
  o.Key("start_delay_s")
      .Num(input::Range::Closed(0.0, 1e4))
      .Def(2)
      .Doc("delay after the stage's ignition");
  o.Key("perigee_alt_km")
      .Num(input::Range::Closed(80.0, 1e5))
      .Optional()
      .Doc("target perigee altitude (insertion is at perigee)");
  o.Key("apogee_alt_km")
      .Num(input::Range::Closed(80.0, 1e6))
      .Optional()
      .Rule("must be >= perigee_alt_km")
      .Doc("target apogee altitude");
  o.Key("semi_major_axis_km")
      .Num(input::Range::Closed(6000.0, 1e6))
      .Optional()
      .Doc("target semi-major axis");
  o.Key("eccentricity")
      .Num(input::Range::Closed(0.0, 0.99))
      .Optional()
      .Rule("the perigee a (1 - e) at least 80 km above the equatorial radius")
      .Doc("target eccentricity");
  o.ExactlyOne({{"perigee_alt_km", "apogee_alt_km"}, {"semi_major_axis_km", "eccentricity"}});
  o.Key("inclination_deg")
      .Num(input::Range::Closed(0.0, 180.0))
      .Optional()
      .Doc("target inclination (absent: the plane the ascent gives)");
  o.Key("cycle_s").Num(input::Range::Closed(0.01, 10.0)).Def(0.5).Doc("guidance cycle");
  o.Key("terminal_s")
      .Num(input::Range::Closed(0.1, 60.0))
      .Def(4)
      .Doc("time to go below which the steering is held");
  o.Key("max_turn_rate_deg_s")
      .Num(input::Range::OpenClosed(0.0, 90.0))
      .Def(3)
      .Doc("limit of the commanded attitude's rate");
  o.Key("thrust_trim_time_constant_s")
      .Num(input::Range::Closed(0.0, 1e3))
      .Def(2)
      .Doc("time constant of the thrust-direction trim");
  o.Key("max_thrust_trim_deg")
      .Num(input::Range::Closed(0.0, 10.0))
      .Def(2)
      .Doc("limit of the thrust-direction trim");
}

}  // namespace

void DeclareGuidance(Schema* s) {
  const input::SchemaTable t(s, "");
  t.Key("guidance").Map().Optional().Doc("the guidance programme (absent: none)");
  const input::SchemaTable g = t.In("guidance");
  g.Key("mode")
      .OneOfValues({"program", "none"})
      .DefStr("program")
      .Doc("program: fly the phases; none: no guidance");
  g.Key("azimuth_deg")
      .Num(input::Range::Closed(-360.0, 360.0))
      .Required()
      .If("mode", {"program"})
      .Doc("launch azimuth the programme pitches in");
  DeclarePhases(g);
  g.Key("roll_program")
      .Map()
      .Optional()
      .If("mode", {"program"})
      .Doc("roll from the pad azimuth to the launch azimuth during the first, vertical phase");
  const input::SchemaTable r = g.In("roll_program");
  r.Key("start_s").Num(input::Range::Closed(0.0, 1e6)).Required().Doc("start of the roll");
  r.Key("end_s")
      .Num(input::Range::OpenClosed(0.0, 1e6))
      .Required()
      .Rule("must be > start_s, within the first phase")
      .Doc("end of the roll");
  r.Key("pad_azimuth_deg")
      .Num(input::Range::Closed(-360.0, 360.0))
      .Required()
      .Doc("azimuth the vehicle stands at on the pad");
  g.Key("weaves")
      .Maps()
      .Optional()
      .If("mode", {"program"})
      .Doc("sinusoidal attitude weaves added to the commands");
  const input::SchemaTable w = g.In("weaves[]");
  w.Key("axis").OneOfValues({"roll", "pitch", "yaw"}).Required().Doc("axis of the weave");
  w.Key("amplitude_deg").Num(input::Range::Closed(0.0, 45.0)).Required().Doc("amplitude");
  w.Key("frequency_hz").Num(input::Range::OpenClosed(0.0, 50.0)).Required().Doc("frequency");
  w.Key("start_s").Num(input::Range::Closed(0.0, 1e6)).Required().Doc("start");
  w.Key("end_s")
      .Num(input::Range::OpenClosed(0.0, 1e6))
      .Required()
      .Rule("must be > start_s")
      .Doc("end");
  DeclareOrbit(g);

  t.Key("autopilot").Map().Optional().Doc("the attitude autopilot (absent: none)");
  const input::SchemaTable a = t.In("autopilot");
  a.Key("enabled").Bool().DefStr("true").Doc("whether the autopilot flies");
  a.Key("rate_feedforward").Bool().DefStr("true").Doc("feed the commanded rates forward");
  for (const char* axis : {"roll", "pitch", "yaw"}) {
    a.Key(axis).Map().Optional().Doc(std::string("gains of the ") + axis + " loop");
    const input::SchemaTable c = a.In(axis);
    c.Key("natural_frequency_rad_s")
        .Num(input::Range::OpenClosed(0.0, 1000.0))
        .Required()
        .Doc("closed-loop natural frequency");
    c.Key("damping_ratio")
        .Num(input::Range::OpenClosed(0.0, 10.0))
        .Required()
        .Doc("closed-loop damping ratio");
  }
}

}  // namespace rocketsim::scenarios
