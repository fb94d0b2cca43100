// Declarations (schema.h) of a Monte Carlo campaign file (montecarlo/campaign_file.h): the
// scenario and its overrides, the runs, the fault and dispersion draws, the sweep, the
// per-sample windows, the mission tolerances and the FDI configurations.
#include "scenarios/schema.h"

namespace rocketsim::scenarios {

namespace {
// A false-alarm budget: one of a per-mission and a per-sample share.
void DeclareBudget(const input::SchemaTable& t, const std::string& whose) {
  t.Key("false_alarm_per_mission")
      .Num(input::Range::OpenClosed(0.0, 0.5))
      .Optional()
      .Rule("not with false_alarm_per_sample")
      .Doc("budget, " + whose +
           ": at most this share of fault-free missions with any alarm (split evenly between "
           "the channels)");
  t.Key("false_alarm_per_sample")
      .Num(input::Range::OpenClosed(0.0, 0.5))
      .Optional()
      .Rule("not with false_alarm_per_mission")
      .Doc("budget, " + whose + ": at most this share of each channel's decision samples in alarm");
  t.AtMostOne({{"false_alarm_per_mission"}, {"false_alarm_per_sample"}});
}

// faults.size (fault sizes in multiples of the layout's smallest detectable step) and
// faults.size_bins_min_step (docs/montecarlo.md).
void DeclareFaultSize(const input::SchemaTable& f) {
  f.Key("size")
      .Map()
      .Optional()
      .Rule("unit min_step: instead of step: and ramp:")
      .Doc("fault sizes in units of min_step, and the min_step yardstick");
  const input::SchemaTable z = f.In("size");
  z.Key("unit")
      .OneOfValues({"min_step", "physical"})
      .Required()
      .Doc("min_step: range is in min_step; physical: the sizes are step: and ramp:'s");
  z.Key("distribution")
      .OneOfValues({"uniform", "log_uniform"})
      .DefStr("log_uniform")
      .Rule("only with unit min_step")
      .Doc("how the sizes are drawn in range");
  z.Key("range")
      .List(input::Range::Positive(), 2, true)
      .Optional()
      .Rule("[low, high], 0 < low < high; required with unit min_step, only with it")
      .Doc("the sizes drawn, in min_step");
  z.Key("pfa")
      .Num(input::Range::Open(0.0, 1.0))
      .Def(1e-6)
      .Doc("per-sample false-alarm probability of min_step");
  z.Key("pd").Num(input::Range::Open(0.0, 1.0)).Def(0.5).Doc("per-sample P_D of min_step");
  z.Key("ramp_time_s")
      .Num(input::Range::OpenClosed(0.0, 1e6))
      .Def(10)
      .Doc("a ramp's size is the step it reaches this long after its onset");
  f.Key("size_bins_min_step")
      .List(input::Range::Positive(), 2, true)
      .Optional()
      .Rule("at least 2 edges, > 0, strictly increasing")
      .Doc("edges of the report's size bins in min_step (absent: 0.1, 0.3, 1, 3, 10, 30, 100)");
}

}  // namespace

void DeclareCampaign(Schema* s) {
  const input::SchemaTable t(s, "");
  t.Key("name")
      .Str()
      .Required()
      .Rule(
          "names the output directory: no '/', '\\', control "
          "characters, '.' or '..'")
      .Doc("the campaign's name");
  t.Key("description").Str().DefStr("").Doc("free text, copied into the summary");
  t.Key("scenario")
      .Str()
      .Required()
      .Doc("the scenario flown: a shipped scenario's name or a path relative to this file");
  t.Key("set").StrList().Optional().Doc("overrides of the scenario, key.path=value");
  t.Key("runs")
      .Int(input::Range::Closed(1, 1000000))
      .Required()
      .Doc("flights per configuration (--runs overrides)");
  t.Key("seed").Int(input::Range::Closed(0, 2e9)).Def(1).Doc("seed of the campaign's draws");

  t.Key("faults").Map().Optional().Doc("one fault drawn per run (absent: no faults)");
  const input::SchemaTable f = t.In("faults");
  f.Key("probability")
      .Num(input::Range::Closed(0.0, 1.0))
      .Def(0.5)
      .Doc("probability that a run has a fault");
  f.Key("channels").ChoiceList({"gyro", "accel"}).Required().Doc("channels a fault is drawn on");
  f.Key("sensors")
      .List(input::Range::Closed(1, 12), 2)
      .Required()
      .Rule("[first, last], whole sensor numbers, first <= last, at most the IMU's sensors")
      .Doc("sensors a fault is drawn on");
  f.Key("types").ChoiceList({"step", "ramp", "stuck"}).Required().Doc("fault types drawn");
  f.Key("onset_s")
      .List(input::Range::Closed(0.0, 1e6), 2)
      .Required()
      .Rule("[low, high] with low <= high, inside the flight")
      .Doc("uniform range of the onset");
  const char* kPair = "[low, high] with low <= high";
  f.Key("step")
      .Map()
      .Optional()
      .Rule("required when types lists step")
      .Doc("uniform ranges of the step sizes");
  const input::SchemaTable st = f.In("step");
  st.Key("gyro_deg_h")
      .List(input::Range::Closed(0.0, 1e6), 2)
      .Optional()
      .Rule(kPair)
      .Doc("gyro bias step (required when channels lists gyro)");
  st.Key("accel_mg")
      .List(input::Range::Closed(0.0, 1e6), 2)
      .Optional()
      .Rule(kPair)
      .Doc("accelerometer bias step (required when channels lists accel)");
  const char* kDist = "log_uniform needs low > 0";
  st.Key("distribution")
      .OneOfValues({"uniform", "log_uniform"})
      .DefStr("uniform")
      .Rule(kDist)
      .Doc("how the step sizes are drawn in their ranges");
  f.Key("ramp")
      .Map()
      .Optional()
      .Rule("required when types lists ramp")
      .Doc("uniform ranges of the ramp rates");
  const input::SchemaTable rp = f.In("ramp");
  rp.Key("gyro_deg_h_per_s")
      .List(input::Range::Closed(0.0, 1e6), 2)
      .Optional()
      .Rule(kPair)
      .Doc("gyro bias ramp rate (required when channels lists gyro)");
  rp.Key("accel_mg_per_s")
      .List(input::Range::Closed(0.0, 1e6), 2)
      .Optional()
      .Rule(kPair)
      .Doc("accelerometer bias ramp rate (required when channels lists accel)");
  rp.Key("distribution")
      .OneOfValues({"uniform", "log_uniform"})
      .DefStr("uniform")
      .Rule(kDist)
      .Doc("how the ramp rates are drawn in their ranges");
  DeclareFaultSize(f);

  t.Key("dispersions")
      .Map()
      .Optional()
      .Doc("1-sigma Gaussian dispersions drawn per run (the scenario's dispersions keys)");
  const input::SchemaTable d = t.In("dispersions");
  for (const char* k : {"thrust_scale", "isp_scale", "dry_mass_scale"}) {
    d.Key(k).Num(input::Range::Closed(0.0, 0.5)).Def(0.0).Doc("1 sigma of the relative offset");
  }
  d.Key("cg_offset_m")
      .Vec3(input::Range::Closed(0.0, 1.0))
      .DefVec(0, 0, 0)
      .Doc("1 sigma of the dry CG offset per axis");
  for (const char* k : {"aero_axial_scale", "aero_normal_scale", "aero_moment_scale"}) {
    d.Key(k).Num(input::Range::Closed(0.0, 0.5)).Def(0.0).Doc("1 sigma of the relative offset");
  }

  t.Key("sweep").Map().Optional().Doc(
      "flies every configuration at each value: keys set to base times the value");
  const input::SchemaTable sw = t.In("sweep");
  sw.Key("name").Str().Required().Doc("name of the swept quantity (a column of the summary)");
  sw.Key("keys").StrList().Required().Doc("scenario key paths set at each value");
  sw.Key("base").List().Required().Rule("one base value per key").Doc("the keys' values at 1");
  sw.Key("values").List(input::Range::Positive(), 1, true).Required().Doc("the factors flown");

  t.Key("per_sample_windows")
      .Maps()
      .Optional()
      .Rule("at most 8 windows")
      .Doc("windows relative to the onset in which per-sample rates are counted");
  const input::SchemaTable w = t.In("per_sample_windows[]");
  w.Key("name")
      .Str()
      .Required()
      .Rule("1 to 40 characters of a-z, 0-9 and _, unique")
      .Doc("the window's name (columns of runs.csv)");
  w.Key("from_onset_s")
      .Num(input::Range::Closed(-1e6, 1e6))
      .Required()
      .Doc("start, from the onset");
  w.Key("to_onset_s")
      .Num(input::Range::Closed(-1e6, 1e6))
      .Required()
      .Rule("must be greater than from_onset_s; a window lies wholly before or after the onset")
      .Doc("end, from the onset");

  t.Key("mission").Map().Optional().Doc(
      "insertion tolerances a run must meet to count as a mission success");
  const input::SchemaTable m = t.In("mission");
  m.Key("perigee_alt_km")
      .Num(input::Range::OpenClosed(0.0, 1e4))
      .Required()
      .Doc("tolerance on the perigee altitude");
  m.Key("apogee_alt_km")
      .Num(input::Range::OpenClosed(0.0, 1e4))
      .Required()
      .Doc("tolerance on the apogee altitude");
  m.Key("inclination_deg")
      .Num(input::Range::OpenClosed(0.0, 180.0))
      .Required()
      .Doc("tolerance on the inclination");
  m.Key("plane_angle_deg")
      .Num(input::Range::OpenClosed(0.0, 180.0))
      .Optional()
      .Doc(
          "tolerance on the angle between the achieved and the target orbit plane (absent: not "
          "checked); the inclination alone misses a plane rotated about the position near the "
          "orbit's northern- or southern-most point");

  t.Key("calibration")
      .Map()
      .Optional()
      .Doc(
          "fault-free flights on which the configurations' thresholds are set to a false-alarm "
          "budget");
  const input::SchemaTable cal = t.In("calibration");
  cal.Key("runs")
      .Int(input::Range::Closed(1, 1000000))
      .Required()
      .Rule("enough for the budget: at least channels / per_mission - 1")
      .Doc("calibration flights, on seeds disjoint from the runs'");
  DeclareBudget(cal, "the configurations' default");

  t.Key("fly")
      .Str()
      .Required()
      .Rule("a configuration's name, or each")
      .Doc("the configuration whose flight software flies (each: every one flies its own)");
  // A configuration's other keys are the scenario's fdi channel keys (for both channels), or
  // maps gyro: and accel: of them (for one): the scenario's loader checks them.
  t.Key("configurations")
      .Maps()
      .Required()
      .Open()
      .Rule("at least one")
      .Doc("the FDI configurations compared: a name and fdi channel keys");
  t.In("configurations[]")
      .Key("name")
      .Str()
      .Required()
      .Rule("unique, without spaces, commas or quotes")
      .Doc("the configuration's name");
  const input::SchemaTable cc = t.In("configurations[]");
  DeclareBudget(cc, "this configuration's (instead of the calibration section's)");
  cc.Key("calibrate")
      .Bool()
      .DefStr("true")
      .Doc("false: fly the thresholds the configuration's keys give, uncalibrated");
}

}  // namespace rocketsim::scenarios
