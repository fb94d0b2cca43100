// Declarations (schema.h) of the `imu` section (layout, per-channel error models, faults) and
// the `fdi` section (per-channel detection and isolation).
#include <limits>
#include <sstream>
#include <string>

#include "scenarios/schema.h"
#include "sensors/geometry.h"
#include "sensors/imu.h"

namespace rocketsim::scenarios {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string Format(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// "0.005 with model table1 (the paper's Table 1), 0 with model ideal".
std::string FromModel(double table1) {
  return Format(table1) + " with model table1 (the paper's Table 1), 0 with model ideal";
}

void DeclareSensorErrors(const input::SchemaTable& t, bool gyro) {
  const sensors::SensorErrorParams p =
      gyro ? sensors::PaperTable1Gyro() : sensors::PaperTable1Accel();
  const double unit = gyro ? sensors::kDegPerHourToRadPerS : sensors::kG0;
  const input::Range error_range = input::Range::Closed(0.0, gyro ? 1e4 : 1.0);
  const std::string g = gyro ? "_deg_h" : "_g";
  t.Key("model")
      .OneOfValues({"table1", "ideal"})
      .DefStr("table1")
      .Doc("the defaults of the keys below: the paper's Table 1 sensor, or an ideal one");
  t.Key("bias_1sigma" + g)
      .Num(error_range)
      .Derived(FromModel(p.bias_sigma / unit))
      .Doc("turn-on bias, 1 sigma, drawn per sensor");
  t.Key("scale_factor_3sigma")
      .Num(input::Range::Closed(0.0, 0.1))
      .Derived(FromModel(3.0 * p.scale_factor_sigma))
      .Doc("scale-factor error, 3 sigma");
  t.Key("misalignment_3sigma_arcsec")
      .Num(input::Range::Closed(0.0, 3600.0))
      .Derived(FromModel(3.0 * p.misalignment_sigma_rad / sensors::kArcsecToRad))
      .Doc("misalignment of each axis, 3 sigma");
  const std::string noise = "noise_1sigma" + g,
                    density = gyro ? "arw_deg_sqrt_h" : "vrw_m_s_sqrt_h";
  t.Key(noise)
      .Num(error_range)
      .Derived(FromModel(p.noise_sigma / unit))
      .Doc("white noise per sample, 1 sigma");
  t.Key(density)
      .Num(input::Range::Closed(0.0, gyro ? 100.0 : 10.0))
      .Optional()
      .Doc(gyro ? "angle random walk (the noise per sample follows from the rate)"
                : "velocity random walk (the noise per sample follows from the rate)");
  t.AtMostOne({{noise}, {density}});
  t.Key("fixed").Map().Optional().Doc("fixed (not drawn) errors, one entry per sensor");
  const input::SchemaTable f = t.In("fixed");
  f.Key(gyro ? "bias_deg_h" : "bias_g")
      .List()
      .Optional()
      .Rule("one entry per sensor")
      .Doc("bias of each sensor");
  f.Key("scale_factor")
      .List(input::Range::Open(-1.0, 1.0))
      .Optional()
      .Rule("one entry per sensor")
      .Doc("scale-factor error of each sensor");
  f.Key("misalignment_arcsec")
      .Shape("list of [d1, d2] pairs",
             R"({"type": "array", "minItems": 1, "items": {"type": "array", "minItems": 2, )"
             R"("maxItems": 2, "items": {"type": "number", "minimum": -3600, "maximum": 3600}}})")
      .Optional()
      .Rule("one pair per sensor, each within [-3600, 3600]")
      .Doc("misalignment of each sensor's axis in its two perpendicular directions");
  t.Key("gauss_markov").Map().Optional().Doc("a first-order Gauss-Markov bias instability");
  const input::SchemaTable gm = t.In("gauss_markov");
  gm.Key(gyro ? "sigma_deg_h" : "sigma_g").Num(error_range).Required().Doc("steady-state sigma");
  gm.Key("tau_s").Num(input::Range::OpenClosed(0.0, 1e7)).Required().Doc("correlation time");
  t.Key(gyro ? "quantum_rad" : "quantum_m_s")
      .Num(input::Range::Closed(0.0, 0.1))
      .Def(0.0, "0 (none)")
      .Doc("output quantum (of the increment per sample)");
  if (gyro) {
    t.Key("saturation_deg_s")
        .Num(input::Range::Open(0.0, kInf))
        .Def(kInf, "none")
        .Doc("output saturation");
  } else {
    t.Key("saturation_g").Num(input::Range::Positive()).Def(kInf, "none").Doc("output saturation");
  }
}

// The errors beyond the paper's Eq. 1 (sensors/imu.h steps 1' and 2'), all off by default.
void DeclareSensorExtras(const input::SchemaTable& t, bool gyro) {
  const input::SchemaTable f = t.In("fixed");
  if (gyro) {
    f.Key("g_sensitivity_deg_h_per_g")
        .Shape("list of [x, y, z] rows",
               R"({"type": "array", "minItems": 1, "items": {"type": "array", "minItems": 3, )"
               R"("maxItems": 3, "items": {"type": "number", "minimum": -1000, )"
               R"("maximum": 1000}}})")
        .Optional()
        .Rule("one row per sensor, each within [-1000, 1000]")
        .Doc("g-sensitivity 3-vector k of each gyro (case axes), instead of the draw");
  }
  f.Key(gyro ? "bias_temperature_coeff_deg_h_per_K" : "bias_temperature_coeff_g_per_K")
      .List(input::Range::Closed(gyro ? -1e3 : -1e-2, gyro ? 1e3 : 1e-2))
      .Optional()
      .Rule("one entry per sensor")
      .Doc("bias temperature coefficient of each sensor, instead of the draw");
  if (gyro) {
    t.Key("g_sensitivity_1sigma_deg_h_per_g")
        .Num(input::Range::Closed(0.0, 1e3))
        .Def(0.0, "0 (none)")
        .Doc(
            "g-sensitive bias: each component of each gyro's 3-vector k (bias += k . f, f "
            "the specific force in case axes), 1 sigma, drawn per sensor");
  }
  t.Key(gyro ? "scale_factor_nonlinearity_ppm_per_deg_s" : "scale_factor_nonlinearity_ppm_per_g")
      .Num(input::Range::Closed(-1e5, 1e5))
      .Def(0.0, "0 (none)")
      .Doc(
          "quadratic scale-factor term k2: output += k2 |u| u, u the sensed input (the same "
          "for every sensor)");
  t.Key("scale_factor_asymmetry_ppm")
      .Num(input::Range::Closed(-1e5, 1e5))
      .Def(0.0, "0 (none)")
      .Doc(
          "scale factor for positive input minus that for negative input (the same for "
          "every sensor)");
  t.Key(gyro ? "bias_temperature_coeff_1sigma_deg_h_per_K"
             : "bias_temperature_coeff_1sigma_g_per_K")
      .Num(input::Range::Closed(0.0, gyro ? 1e3 : 1e-2))
      .Def(0.0, "0 (none)")
      .Doc("bias change per kelvin of warm-up, 1 sigma, drawn per sensor");
  t.Key("temperature_rise_K")
      .Num(input::Range::Closed(-200.0, 200.0))
      .Def(0.0, "0 (none)")
      .Doc("warm-up: T(t) - T(0) = rise (1 - exp(-t / tau)), t from the flight's start");
  t.Key("warmup_time_constant_s")
      .Num(input::Range::Closed(0.0, 1e6))
      .Def(0.0, "0 (none)")
      .Rule("must be > 0 when temperature_rise_K is not 0")
      .Doc("time constant tau of the warm-up");
}

void DeclareFaults(const input::SchemaTable& imu) {
  imu.Key("faults").Maps().Optional().Doc("sensor faults injected during the flight");
  const input::SchemaTable f = imu.In("faults[]");
  f.Key("channel").OneOfValues({"gyro", "accel"}).Required().Doc("the faulty sensor's type");
  f.Key("sensor")
      .Int(input::Range::Closed(1, sensors::kMaxSensors))
      .RangeFrom("must be in [1, n], n the channel's sensors (gyro_axes or accel_axes)")
      .Required()
      .Doc("the faulty sensor's number");
  f.Key("type")
      .OneOfValues({"step", "ramp", "stuck", "zero", "noise", "scale_factor"})
      .Required()
      .Doc("the kind of fault");
  f.Key("onset_s")
      .Num(input::Range::Closed(0.0, 1e6))
      .Required()
      .Doc("time of flight of the onset");
  f.Key("end_s")
      .Num(input::Range::Positive())
      .Def(kInf, "never")
      .Rule("must be > onset_s")
      .Doc("time of flight the fault ends");
  struct Magnitude {
    const char* key;
    const char* channel;
    const char* type;
    const char* doc;
  };
  const Magnitude magnitudes[] = {
      {"bias_deg_h", "gyro", "step", "bias step"},
      {"bias_deg_s", "gyro", "step", "bias step"},
      {"bias_mg", "accel", "step", "bias step"},
      {"bias_m_s2", "accel", "step", "bias step"},
      {"rate_deg_h_per_s", "gyro", "ramp", "bias ramp rate"},
      {"rate_mg_per_s", "accel", "ramp", "bias ramp rate"},
      {"rate_m_s2_per_s", "accel", "ramp", "bias ramp rate"},
  };
  for (const auto& m : magnitudes) {
    f.Key(m.key).Num().Optional().If("channel", {m.channel}).If("type", {m.type}).Doc(m.doc);
  }
  f.ExactlyOne({{"bias_deg_h"}, {"bias_deg_s"}}, {{"channel", {"gyro"}}, {"type", {"step"}}});
  f.ExactlyOne({{"bias_mg"}, {"bias_m_s2"}}, {{"channel", {"accel"}}, {"type", {"step"}}});
  f.ExactlyOne({{"rate_deg_h_per_s"}}, {{"channel", {"gyro"}}, {"type", {"ramp"}}});
  f.ExactlyOne({{"rate_mg_per_s"}, {"rate_m_s2_per_s"}},
               {{"channel", {"accel"}}, {"type", {"ramp"}}});
  f.Key("factor")
      .Num(input::Range::Closed(0.0, 100.0))
      .Required()
      .If("type", {"noise"})
      .Doc("factor on the sensor's noise");
  f.Key("delta")
      .Num(input::Range::Open(-1.0, 1.0))
      .RangeFrom("must be in (-1, 1)")
      .Optional()
      .If("type", {"scale_factor"})
      .Doc("scale-factor change");
  f.Key("delta_ppm")
      .Num(input::Range::Open(-1e6, 1e6))
      .RangeFrom("must be in (-1000000, 1000000)")
      .Optional()
      .If("type", {"scale_factor"})
      .Doc("scale-factor change");
  f.ExactlyOne({{"delta"}, {"delta_ppm"}}, {{"type", {"scale_factor"}}});
}

// Defaults of the model errors of the analytic redundancy, calibrated on dispersed
// fault-free flights (analysis_base, seeds 1-3, all ticks): the 1 - 1e-3 quantile of
// |windowed residual mean| (0.1 s) divided by Phi^-1(1 - 1e-3 / 2) = 3.29, so that the
// default pfa 1e-3 holds on them (docs/verification/analytic_redundancy.md).
constexpr double kModelSigmaGyroDegS = 0.27;
constexpr double kModelSigmaAccelMS2 = 0.054;

void DeclareFdiChannel(const input::SchemaTable& c, bool gyro) {
  c.Key("enabled").Bool().DefStr("true").Doc("whether the channel runs");
  c.Key("pfa")
      .Num(input::Range::Open(0.0, 1.0))
      .Def(1e-6)
      .Doc("false-alarm probability per sample of the detection test");
  c.Key("threshold")
      .Num(input::Range::OpenClosed(0.0, 1e6))
      .Optional()
      .Doc("chi-square threshold of the detection test, instead of pfa");
  c.AtMostOne({{"pfa"}, {"threshold"}});
  c.Key("persistence").Map().Optional().Doc("m-of-n persistence of the detection (absent: 1 of 1)");
  const input::SchemaTable p = c.In("persistence");
  p.Key("m")
      .Int(input::Range::Closed(1, 64))
      .Required()
      .Rule("must be <= n")
      .Doc("detections needed");
  p.Key("n").Int(input::Range::Closed(1, 64)).Required().Doc("in this many samples");
  c.Key("decide")
      .OneOfValues({"compensated", "raw"})
      .DefStr("compensated")
      .Doc("which parity vector the tests decide on");
  c.Key("regressor")
      .OneOfValues({"ls", "truth", "model"})
      .DefStr("ls")
      .Doc("the rate or specific force the compensation filter regresses on");
  c.Key("process_noise_a")
      .Num(input::Range::NonNegative())
      .Def(0.0)
      .Doc("process noise of the compensation filter's scale-factor states");
  c.Key(gyro ? "process_noise_b_rad2_s2" : "process_noise_b_m2_s4")
      .Num(input::Range::NonNegative())
      .Def(0.0)
      .Doc("process noise of the compensation filter's bias states");
  c.Key("absorption_guard")
      .Map()
      .Optional()
      .Doc("stops the compensation filter from absorbing a fault");
  const input::SchemaTable g = c.In("absorption_guard");
  g.Key("enabled").Bool().DefStr("true").Doc("whether the guard acts");
  g.Key("pfa")
      .Num(input::Range::Open(0.0, 1.0))
      .Def(1e-3)
      .Doc("false-alarm probability of the guard");
  g.Key("threshold")
      .Num(input::Range::OpenClosed(0.0, 1e6))
      .Optional()
      .Doc("chi-square threshold of the guard, instead of pfa");
  g.AtMostOne({{"pfa"}, {"threshold"}});
  c.Key("after_isolation")
      .OneOfValues({"reset", "transform"})
      .DefStr("reset")
      .Doc("what the compensation filter does once a sensor is isolated");
  c.Key("isolation").Bool().DefStr("true").Doc("isolate (exclude) the faulty sensor");
  c.Key("exclude")
      .List(input::Range::Closed(1, sensors::kMaxSensors))
      .RangeFrom("each must be in [1, n], n the channel's sensors")
      .Optional()
      .Rule("whole sensor numbers, each at most once, leaving at least 3")
      .Doc("sensors excluded from the start");
  c.Key("settle_s")
      .Num(input::Range::Closed(0.0, 1e4))
      .Def(0.0)
      .Doc("time after the start during which the tests do not decide");
  c.Key("analytic")
      .OneOfValues({"off", "isolate", "detect_and_isolate"})
      .DefStr("off")
      .Doc(
          "analytic redundancy: the onboard model's residuals isolate at 4 trusted sensors "
          "(isolate), and also detect and isolate at 3 (detect_and_isolate)");
  c.Key("analytic_pfa")
      .Num(input::Range::Open(0.0, 1.0))
      .Def(1e-3)
      .Doc("false-alarm probability per sample and sensor of the model-residual test");
  c.Key("analytic_window_s")
      .Num(input::Range::OpenClosed(0.0, 10.0))
      .Def(0.1)
      .Rule("at least one tick")
      .Doc("window of the model-residual mean (well below onboard_model.time_constant_s)");
  c.Key("analytic_hold_s")
      .Num(input::Range::Closed(0.0, 1e3))
      .Def(2.0)
      .Doc("longest the onboard model's anchor is held while a model decision is pending");
  c.Key(gyro ? "analytic_model_sigma_deg_s" : "analytic_model_sigma_m_s2")
      .Num(input::Range::OpenClosed(0.0, 1e3))
      .Def(gyro ? kModelSigmaGyroDegS : kModelSigmaAccelMS2)
      .Doc(gyro ? "1-sigma model error of the predicted gyro outputs (dispersed flights)"
                : "1-sigma model error of the predicted accelerometer outputs (dispersed flights)");
}

}  // namespace

void DeclareImu(Schema* s) {
  const input::SchemaTable t(s, "");
  t.Key("imu").Map().Optional().Doc(
      "the redundant IMU (absent: the flight software flies on truth)");
  const input::SchemaTable imu = t.In("imu");
  imu.Key("rate_hz")
      .Num(input::Range::OpenClosed(0.0, 1e5))
      .Derived("tick_rate_hz")
      .Rule("must equal tick_rate_hz")
      .Doc("sample rate");
  imu.Key("position_m").Vec3().DefVec(0, 0, 0).Doc("lever arm of the IMU (body axes)");
  imu.Key("mounting_deg").Map().Optional().Doc("case axes relative to the body, 3-2-1");
  const input::SchemaTable m = imu.In("mounting_deg");
  m.Key("yaw").Num(input::Range::Closed(-360.0, 360.0)).Required().Doc("yaw");
  m.Key("pitch").Num(input::Range::Closed(-90.0, 90.0)).Required().Doc("pitch");
  m.Key("roll").Num(input::Range::Closed(-360.0, 360.0)).Required().Doc("roll");
  const std::string n = std::to_string(sensors::kMaxSensors);
  for (const char* k : {"gyro_axes", "accel_axes"}) {
    imu.Key(k)
        .Shape("dodecahedron or a list of 4 to " + n + " [x, y, z] axes",
               R"({"anyOf": [{"const": "dodecahedron"}, {"type": "array", "minItems": 4, )"
               R"("maxItems": )" +
                   n +
                   R"(, "items": {"type": "array", "minItems": 3, "maxItems": 3, "items": )"
                   R"({"type": "number"}}}]})")
        .DefStr("dodecahedron")
        .Rule("axes of unit length (normalised), no two parallel")
        .Doc("sensing axes in case axes (the paper's six-sensor dodecahedron layout by default)");
  }
  for (const bool gyro : {true, false}) {
    const char* k = gyro ? "gyro" : "accel";
    imu.Key(k).Map().Optional().Doc(gyro ? "the gyros' error model"
                                         : "the accelerometers' error model");
    DeclareSensorErrors(imu.In(k), gyro);
    DeclareSensorExtras(imu.In(k), gyro);
  }
  DeclareFaults(imu);
  imu.Key("csv").Bool().DefStr("false").Doc("write imu.csv");
}

void DeclareFdi(Schema* s) {
  const input::SchemaTable t(s, "");
  t.Key("fdi").Map().Optional().Doc("fault detection and isolation (needs an imu section)");
  const input::SchemaTable f = t.In("fdi");
  f.Key("enabled").Bool().DefStr("true").Doc("false: both channels off");
  for (const bool gyro : {true, false}) {
    const char* k = gyro ? "gyro" : "accel";
    f.Key(k).Map().Optional().Doc(gyro ? "the gyro channel" : "the accelerometer channel");
    DeclareFdiChannel(f.In(k), gyro);
  }
  f.Key("csv").Bool().DefStr("true").Doc("write fdi.csv");
}

}  // namespace rocketsim::scenarios
