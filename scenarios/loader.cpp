// Scenario loader: YAML text -> Scenario, validated strictly (see yaml_reader.h).
// Units: every key carries its unit suffix and is converted to SI here.
#include "scenarios/loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

#include "input/yaml_reader.h"
#include "scenarios/guidance_loader.h"
#include "scenarios/schema.h"
#include "scenarios/section_readers.h"
#include "scenarios/vehicle_loader.h"
#include "sensors/geometry.h"

namespace rocketsim::scenarios {

using dynamics::kDegToRad;
using dynamics::Mat3;
using dynamics::Vec3;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

dynamics::EnvironmentParams ReadEnvironment(const input::Node& n) {
  dynamics::EnvironmentParams env;
  if (auto e = n.OptionalChild("earth")) {
    const std::string shape = e->Choice("shape");
    env.earth.shape = shape == "wgs84" ? dynamics::EarthParams::Shape::Wgs84
                                       : dynamics::EarthParams::Shape::Sphere;
    if (shape == "sphere") {
      // Bodies from a small moon (100 km) to a gas giant (100,000 km).
      env.earth.sphere_radius_m = e->Number("radius_m");
    }
    // Up to 14 times the Earth's rate (a 1.7 h day; Jupiter's is 9.9 h).
    env.earth.rotation_rate_rad_s = e->Bool("rotating") ? e->Number("rotation_rate_rad_s") : 0.0;
    e->Finish();
  }
  if (auto g = n.OptionalChild("gravity")) {
    const std::string m = g->Choice("model");
    env.gravity.model = m == "normal_gravity" ? dynamics::GravityParams::Model::NormalGravity
                        : m == "j2"           ? dynamics::GravityParams::Model::J2
                        : m == "point_mass"   ? dynamics::GravityParams::Model::PointMass
                                              : dynamics::GravityParams::Model::None;
    // From a small moon's (1e9) to beyond Jupiter's (1.27e17) gravitational parameter.
    env.gravity.gm_m3_s2 = g->Number("gm_m3_s2");
    env.gravity.j2 = g->Number("j2");
    env.gravity.reference_radius_m = g->Number("reference_radius_m");
    g->Finish();
  }
  env.atmosphere = n.Choice("atmosphere") == "us1976";
  if (auto w = n.OptionalChild("wind")) {
    const std::string mode = w->Choice("mode");
    if (mode == "constant") {
      env.wind.mode = dynamics::WindParams::Mode::Constant;
      env.wind.constant_ned_m_s = w->Vector3("ned_m_s");
    } else if (mode == "table") {
      env.wind.mode = dynamics::WindParams::Mode::Table;
      env.wind.table_alt_m = w->Numbers("alt_m");
      const std::size_t k = env.wind.table_alt_m.size();
      std::vector<double> comp[3];
      const char* keys[3] = {"north_m_s", "east_m_s", "down_m_s"};
      for (int c = 0; c < 3; ++c) {
        if (w->Has(keys[c])) {
          comp[c] = w->Numbers(keys[c]);
          if (comp[c].size() != k) {
            w->Child(keys[c]).Fail("must have as many entries as alt_m (" + std::to_string(k) +
                                   ")");
          }
        } else {
          comp[c].assign(k, 0.0);
        }
      }
      for (std::size_t i = 0; i < k; ++i)
        env.wind.table_ned_m_s.emplace_back(comp[0][i], comp[1][i], comp[2][i]);
    }
    w->Finish();
  }
  n.Finish();
  return env;
}

dynamics::IntegrationParams ReadIntegrator(const input::Node& n) {
  dynamics::IntegrationParams p;
  p.method = n.Choice("method") == "adams" ? dynamics::IntegratorOptions::Method::Adams
                                           : dynamics::IntegratorOptions::Method::Bdf;
  // Tolerances: below 1e-14 relative the local error test asks for less than double
  // precision resolves in an orbital radius (CVODE then fails or crawls); above 1e-2 the
  // solution is not a trajectory. The absolute tolerances span the same 12 decades around
  // their defaults (they matter where a component passes through zero).
  p.rel_tol = n.Number("rel_tol");
  p.abs_tol_position_m = n.Number("abs_tol_position_m");
  p.abs_tol_velocity_m_s = n.Number("abs_tol_velocity_m_s");
  p.abs_tol_attitude = n.Number("abs_tol_attitude");
  p.abs_tol_rate_rad_s = n.Number("abs_tol_rate_rad_s");
  p.abs_tol_mass_kg = n.Number("abs_tol_mass_kg");
  // 0: no limit; otherwise at least 1 us (a limit below that makes a flight crawl: 0.2 us
  // steps flew 0.5 s in 11 s).
  p.max_step_s = n.Number("max_step_s");
  if (p.max_step_s > 0.0 && p.max_step_s < 1e-6)
    n.Child("max_step_s").Fail("must be 0 (no limit) or >= 1e-06");
  p.max_order = n.Integer("max_order");
  if (p.method == dynamics::IntegratorOptions::Method::Bdf && p.max_order > 5) {
    n.Child("max_order").Fail("must be <= 5 for bdf");
  }
  n.Finish();
  return p;
}

dynamics::InitialConditions ReadInitial(const input::Node& n, double* ground_alt_m) {
  dynamics::InitialConditions ic;
  ic.lat_rad = n.Number("lat_deg") * kDegToRad;
  ic.lon_rad = n.Number("lon_deg") * kDegToRad;
  ic.alt_m = n.Number("alt_m");
  ic.v_ned_m_s = n.Vector3("velocity_ned_m_s");
  if (auto e = n.OptionalChild("euler_deg")) {
    ic.euler.yaw_rad = e->Number("yaw") * kDegToRad;
    ic.euler.pitch_rad = e->Number("pitch") * kDegToRad;
    ic.euler.roll_rad = e->Number("roll") * kDegToRad;
    e->Finish();
  }
  const bool deg = n.Has("body_rates_deg_s"), rad = n.Has("body_rates_rad_s");
  if (deg && rad) n.Fail("give at most one of body_rates_deg_s and body_rates_rad_s");
  if (deg) ic.omega_IB_B_rad_s = n.Vector3("body_rates_deg_s") * kDegToRad;
  if (rad) ic.omega_IB_B_rad_s = n.Vector3("body_rates_rad_s");
  // One turn per second about any axis bounds a vehicle that is still in one piece.
  if ((deg || rad) && ic.omega_IB_B_rad_s.cwiseAbs().maxCoeff() > 2.0 * M_PI) {
    n.Child(deg ? "body_rates_deg_s" : "body_rates_rad_s")
        .Fail("each component must be within one turn per second (360 deg/s)");
  }
  ic.rates_relative_to_earth = n.Choice("rates_relative_to") == "earth";
  *ground_alt_m = n.NumberOr("ground_alt_m", std::min(0.0, ic.alt_m));
  if (*ground_alt_m > ic.alt_m) n.Child("ground_alt_m").Fail("must not be above alt_m");
  n.Finish();
  return ic;
}

// The errors beyond Eq. 1 (sensors/imu.h steps 1' and 2'), converted to SI.
void ReadSensorExtras(const input::Node& n, bool gyro, sensors::SensorErrorParams* p) {
  using sensors::kDegPerHourToRadPerS;
  using sensors::kG0;
  const double unit = gyro ? kDegPerHourToRadPerS : kG0;  // deg/h or g -> SI
  if (gyro) p->g_sensitivity_sigma = n.Number("g_sensitivity_1sigma_deg_h_per_g") * unit / kG0;
  // ppm per deg/s or per g -> 1 / (rad/s) or 1 / (m/s^2).
  p->scale_factor_nonlinearity = n.Number(gyro ? "scale_factor_nonlinearity_ppm_per_deg_s"
                                               : "scale_factor_nonlinearity_ppm_per_g") *
                                 1e-6 / (gyro ? kDegToRad : kG0);
  p->scale_factor_asymmetry = n.Number("scale_factor_asymmetry_ppm") * 1e-6;
  p->bias_temperature_coeff_sigma = n.Number(gyro ? "bias_temperature_coeff_1sigma_deg_h_per_K"
                                                  : "bias_temperature_coeff_1sigma_g_per_K") *
                                    unit;
  p->temperature_rise_K = n.Number("temperature_rise_K");
  p->warmup_time_constant_s = n.Number("warmup_time_constant_s");
  if (p->temperature_rise_K != 0.0 && !(p->warmup_time_constant_s > 0.0)) {
    (n.Has("warmup_time_constant_s") ? n.Child("warmup_time_constant_s")
                                     : n.Child("temperature_rise_K"))
        .Fail("warmup_time_constant_s must be > 0 when temperature_rise_K is not 0");
  }
}

// Fixed values of the errors beyond Eq. 1, from the `fixed` map (case axes, SI inside).
void ReadFixedExtras(const input::Node& f, bool gyro, sensors::SensorErrorParams* p) {
  using sensors::kDegPerHourToRadPerS;
  using sensors::kG0;
  const double unit = gyro ? kDegPerHourToRadPerS : kG0;
  if (gyro) {
    if (auto m = f.OptionalChild("g_sensitivity_deg_h_per_g")) {
      if (!m->IsSequence() || m->size() < 1)
        m->Fail("must be a list of [x, y, z] rows, one per sensor");
      sensors::MatN3 k(static_cast<Eigen::Index>(m->size()), 3);
      for (std::size_t i = 0; i < m->size(); ++i) {
        const input::Node row = m->Element(i);
        if (!row.IsSequence() || row.size() != 3) row.Fail("must be a row [x, y, z] in deg/h/g");
        const auto v = row.AsNumbers(3, false, input::Range::Closed(-1e3, 1e3));
        for (int j = 0; j < 3; ++j) k(static_cast<Eigen::Index>(i), j) = v[j] * unit / kG0;
      }
      p->fixed_g_sensitivity = k;
    }
  }
  const char* tk = gyro ? "bias_temperature_coeff_deg_h_per_K" : "bias_temperature_coeff_g_per_K";
  if (f.Has(tk)) {
    const auto v = f.Numbers(tk);
    p->fixed_bias_temperature_coeff = sensors::VecN(static_cast<Eigen::Index>(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i)
      (*p->fixed_bias_temperature_coeff)[static_cast<Eigen::Index>(i)] = v[i] * unit;
  }
}

// One sensor type's error model. Keys carry their units: gyro values in deg/h (rates),
// accelerometer values in g (mg for faults) or m/s^2; scale factor and misalignment are
// given as the paper gives them, 3-sigma.
sensors::SensorErrorParams ReadSensorErrors(const input::Node& n, bool gyro, double rate_hz) {
  using sensors::kArcsecToRad;
  using sensors::kDegPerHourToRadPerS;
  using sensors::kG0;
  const std::string model = n.Choice("model");
  sensors::SensorErrorParams p = model == "ideal" ? sensors::SensorErrorParams{}
                                 : gyro           ? sensors::PaperTable1Gyro()
                                                  : sensors::PaperTable1Accel();
  const double unit = gyro ? kDegPerHourToRadPerS : kG0;  // deg/h or g -> SI
  const char* bias_key = gyro ? "bias_1sigma_deg_h" : "bias_1sigma_g";
  const char* noise_key = gyro ? "noise_1sigma_deg_h" : "noise_1sigma_g";
  const char* density_key = gyro ? "arw_deg_sqrt_h" : "vrw_m_s_sqrt_h";
  p.bias_sigma = n.NumberOr(bias_key, p.bias_sigma / unit) * unit;
  p.scale_factor_sigma = n.NumberOr("scale_factor_3sigma", 3.0 * p.scale_factor_sigma) / 3.0;
  p.misalignment_sigma_rad =
      n.NumberOr("misalignment_3sigma_arcsec", 3.0 * p.misalignment_sigma_rad / kArcsecToRad) /
      3.0 * kArcsecToRad;
  if (n.Has(noise_key) && n.Has(density_key)) {
    n.Child(density_key)
        .Fail(std::string("give at most one of ") + noise_key + " and " + density_key);
  }
  if (n.Has(noise_key)) p.noise_sigma = n.Number(noise_key) * unit;
  if (n.Has(density_key)) {
    const double d = n.Number(density_key);  // deg/sqrt(h), m/s/sqrt(h)
    p.noise_sigma = 0.0;
    p.noise_density_per_sqrt_s = gyro ? sensors::ArwDegPerSqrtHourToRadPerSqrtS(d)
                                      : sensors::VrwMPerSPerSqrtHourToMPerSPerSqrtS(d);
  }
  if (auto f = n.OptionalChild("fixed")) {
    const char* fb = gyro ? "bias_deg_h" : "bias_g";
    if (f->Has(fb)) {
      const auto v = f->Numbers(fb);
      p.fixed_bias = sensors::VecN(static_cast<Eigen::Index>(v.size()));
      for (std::size_t i = 0; i < v.size(); ++i)
        (*p.fixed_bias)[static_cast<Eigen::Index>(i)] = v[i] * unit;
    }
    if (f->Has("scale_factor")) {
      const auto v = f->Numbers("scale_factor");
      p.fixed_scale_factor = sensors::VecN(static_cast<Eigen::Index>(v.size()));
      for (std::size_t i = 0; i < v.size(); ++i)
        (*p.fixed_scale_factor)[static_cast<Eigen::Index>(i)] = v[i];
    }
    if (auto m = f->OptionalChild("misalignment_arcsec")) {
      if (!m->IsSequence() || m->size() < 1)
        m->Fail("must be a list of [d1, d2] pairs, one per sensor");
      sensors::MatN2 a(static_cast<Eigen::Index>(m->size()), 2);
      for (std::size_t i = 0; i < m->size(); ++i) {
        const input::Node row = m->Element(i);
        if (!row.IsSequence() || row.size() != 2) row.Fail("must be a pair [d1, d2] in arcsec");
        const auto v = row.AsNumbers(2, false, input::Range::Closed(-3600.0, 3600.0));
        a(static_cast<Eigen::Index>(i), 0) = v[0] * kArcsecToRad;
        a(static_cast<Eigen::Index>(i), 1) = v[1] * kArcsecToRad;
      }
      p.fixed_misalignment_rad = a;
    }
    ReadFixedExtras(*f, gyro, &p);
    f->Finish();
  }
  if (auto gm = n.OptionalChild("gauss_markov")) {
    p.gm_sigma = gm->Number(gyro ? "sigma_deg_h" : "sigma_g") * unit;
    p.gm_tau_s = gm->Number("tau_s");
    gm->Finish();
  }
  // Output quantum: at most 0.1 rad or 0.1 m/s per count (real sensors: 1e-7 to 1e-4).
  p.quantum = n.Number(gyro ? "quantum_rad" : "quantum_m_s");
  p.saturation = gyro ? n.Number("saturation_deg_s") * kDegToRad : n.Number("saturation_g") * kG0;
  ReadSensorExtras(n, gyro, &p);
  (void)rate_hz;
  n.Finish();
  return p;
}

sensors::MatN3 ReadAxes(const input::Node& parent, const std::string& key) {
  if (!parent.Has(key)) return sensors::DodecahedronAxes();
  const input::Node n = parent.Child(key);
  if (n.IsScalar()) {
    if (n.raw().Scalar() != "dodecahedron")
      n.Fail("must be 'dodecahedron' or a list of [x, y, z] axes");
    return sensors::DodecahedronAxes();
  }
  if (!n.IsSequence() || n.size() < 4 ||
      n.size() > static_cast<std::size_t>(sensors::kMaxSensors)) {
    n.Fail("must be 'dodecahedron' or a list of 4 to " + std::to_string(sensors::kMaxSensors) +
           " [x, y, z] axes");
  }
  sensors::MatN3 H(static_cast<Eigen::Index>(n.size()), 3);
  for (std::size_t i = 0; i < n.size(); ++i) {
    const input::Node row = n.Element(i);
    if (!row.IsSequence() || row.size() != 3) row.Fail("each axis must be a list of 3 numbers");
    const auto v = row.AsNumbers(3);
    for (int c = 0; c < 3; ++c) H(static_cast<Eigen::Index>(i), c) = v[static_cast<std::size_t>(c)];
  }
  const std::string err = sensors::ValidateAxes(H, sensors::kAxisUnitTol);
  if (!err.empty()) n.Fail(err);
  return sensors::NormalizeRows(H);
}

sensors::FaultSpec ReadFault(const input::Node& n, const sensors::ImuConfig& imu) {
  sensors::FaultSpec f;
  const std::string ch = n.Choice("channel");
  const bool gyro = ch == "gyro";
  f.kind = gyro ? sensors::SensorKind::Gyro : sensors::SensorKind::Accel;
  const int count = static_cast<int>(gyro ? imu.gyro_axes.rows() : imu.accel_axes.rows());
  f.sensor_index = n.Integer("sensor", input::Range::Closed(1, count)) - 1;
  const std::string type = n.Choice("type");
  f.onset_s = n.Number("onset_s");
  f.end_s = n.Number("end_s");
  if (!(f.end_s > f.onset_s)) n.Child("end_s").Fail("must be > onset_s");
  const double g0 = sensors::kG0;
  // Exactly one magnitude key, in the unit its name says.
  // The range applies to the value in SI (after the key's unit scale).
  auto one_of = [&](const std::vector<std::pair<std::string, double>>& keys, input::Range r) {
    std::string found;
    double value = 0.0;
    std::string all;
    for (const auto& kv : keys) all += (all.empty() ? "" : ", ") + kv.first;
    for (const auto& [k, scale] : keys) {
      n.Declare(k);
      if (!n.Has(k)) continue;
      if (!found.empty())
        n.Child(k).Fail("give only one of the magnitude keys (" + found + " already given)");
      found = k;
      value = n.Number(k, input::Range::Any()) * scale;
      if (!r.Contains(value)) {
        input::Range shown = r;
        shown.lo /= scale;
        shown.hi /= scale;
        n.Child(k).Fail(shown.Describe() + ", found " + std::to_string(value / scale));
      }
    }
    if (found.empty()) {
      std::string names;
      for (const auto& kv : keys) names += (names.empty() ? "" : ", ") + kv.first;
      n.Fail("a " + type + " fault needs one of: " + names);
    }
    return value;
  };
  if (type == "step") {
    f.type = sensors::FaultType::Step;
    f.magnitude =
        gyro ? one_of({{"bias_deg_h", sensors::kDegPerHourToRadPerS}, {"bias_deg_s", kDegToRad}},
                      input::Range::Any())
             : one_of({{"bias_mg", 1e-3 * g0}, {"bias_m_s2", 1.0}}, input::Range::Any());
  } else if (type == "ramp") {
    f.type = sensors::FaultType::Ramp;
    f.magnitude =
        gyro
            ? one_of({{"rate_deg_h_per_s", sensors::kDegPerHourToRadPerS}}, input::Range::Any())
            : one_of({{"rate_mg_per_s", 1e-3 * g0}, {"rate_m_s2_per_s", 1.0}}, input::Range::Any());
  } else if (type == "noise") {
    f.type = sensors::FaultType::NoiseScale;
    f.magnitude = n.Number("factor");  // a noise scale of up to 100x
  } else if (type == "scale_factor") {
    f.type = sensors::FaultType::ScaleFactor;
    f.magnitude = one_of({{"delta", 1.0}, {"delta_ppm", 1e-6}}, input::Range::Open(-1.0, 1.0));
  } else {
    f.type = type == "stuck" ? sensors::FaultType::Stuck : sensors::FaultType::Zero;
  }
  n.Finish();
  return f;
}

}  // namespace

sensors::ImuConfig ReadImu(const input::Node& n, double tick_rate_hz, bool* csv,
                           ImuSectionUse use) {
  sensors::ImuConfig c;
  c.rate_hz = n.NumberOr("rate_hz", tick_rate_hz);
  if (std::fabs(c.rate_hz - tick_rate_hz) > 1e-9 * tick_rate_hz) {
    n.Child("rate_hz").Fail("must equal tick_rate_hz (" + std::to_string(tick_rate_hz) +
                            "): the IMU is sampled once per simulation tick");
  }
  if (use == ImuSectionUse::Flight) c.position_B_m = n.Vector3("position_m");
  if (auto m = n.OptionalChild("mounting_deg")) {
    dynamics::Euler321 e;
    e.yaw_rad = m->Number("yaw") * kDegToRad;
    e.pitch_rad = m->Number("pitch") * kDegToRad;
    e.roll_rad = m->Number("roll") * kDegToRad;
    m->Finish();
    c.R_BC = dynamics::RotationFromEuler321(e);  // case axes relative to body, 3-2-1
  }
  c.gyro_axes = ReadAxes(n, "gyro_axes");
  c.accel_axes = ReadAxes(n, "accel_axes");
  if (auto g = n.OptionalChild("gyro")) {
    c.gyro = ReadSensorErrors(*g, true, c.rate_hz);
  }
  if (auto a = n.OptionalChild("accel")) {
    c.accel = ReadSensorErrors(*a, false, c.rate_hz);
  }
  if (auto fl = n.OptionalChild("faults")) {
    if (!fl->IsSequence()) fl->Fail("must be a list of faults");
    for (std::size_t i = 0; i < fl->size(); ++i) c.faults.push_back(ReadFault(fl->Element(i), c));
  }
  if (use == ImuSectionUse::Flight) *csv = n.Bool("csv");
  const std::string err = c.Validate();
  if (!err.empty()) n.Fail(err);
  n.Finish();
  return c;
}

namespace {
double EffectiveNoiseSigma(const sensors::SensorErrorParams& p, double rate_hz) {
  if (p.noise_density_per_sqrt_s)
    return sensors::NoiseSigmaFromDensity(*p.noise_density_per_sqrt_s, rate_hz);
  return p.noise_sigma;
}

// fdi.<channel>.analytic and its parameters (fdi/model_residuals.h).
void ReadAnalytic(const input::Node& n, bool gyro, double tick_rate_hz,
                  fdi::ModelResidualConfig* a) {
  using Mode = fdi::ModelResidualConfig::Mode;
  const std::string mode = n.Choice("analytic");
  a->mode = mode == "off" ? Mode::Off : mode == "isolate" ? Mode::Isolate : Mode::DetectAndIsolate;
  a->pfa = n.Number("analytic_pfa");
  const long ticks = std::lround(n.Number("analytic_window_s") * tick_rate_hz);
  if (ticks < 1) {
    (n.Has("analytic_window_s") ? n.Child("analytic_window_s") : n)
        .Fail("analytic_window_s must be at least one tick (1 / tick_rate_hz)");
  }
  a->window_ticks = static_cast<int>(ticks);
  a->hold_ticks = static_cast<int>(std::lround(n.Number("analytic_hold_s") * tick_rate_hz));
  a->model_sigma = gyro ? n.Number("analytic_model_sigma_deg_s") * sensors::kDegToRad
                        : n.Number("analytic_model_sigma_m_s2");
}

}  // namespace

flight::Scenario::FdiChannelSpec ReadFdiChannel(const input::Node& n, const sensors::ImuConfig& imu,
                                                bool gyro, double tick_rate_hz) {
  flight::Scenario::FdiChannelSpec spec;
  spec.enabled = n.Bool("enabled");
  fdi::ChannelConfig& c = spec.config;
  const bool has_pfa = n.Has("pfa"), has_thr = n.Has("threshold");
  if (has_pfa && has_thr) n.Child("threshold").Fail("give at most one of pfa and threshold");
  c.pfa = n.Number("pfa");
  // A chi-square threshold of up to 1e6 (pfa 1e-15 on 6 sensors is about 90).
  if (has_thr) c.threshold = n.Number("threshold");
  if (auto p = n.OptionalChild("persistence")) {
    c.persistence_m = p->Integer("m");
    c.persistence_n = p->Integer("n");
    if (c.persistence_m > c.persistence_n) p->Child("m").Fail("must be <= n");
    p->Finish();
  }
  c.decide = n.Choice("decide") == "raw" ? fdi::ChannelConfig::Decide::Raw
                                         : fdi::ChannelConfig::Decide::Compensated;
  const std::string reg = n.Choice("regressor");
  c.regressor = reg == "ls"      ? fdi::ChannelConfig::RegressorSource::Ls
                : reg == "truth" ? fdi::ChannelConfig::RegressorSource::Truth
                                 : fdi::ChannelConfig::RegressorSource::Model;
  c.process_noise_a = n.Number("process_noise_a");
  c.process_noise_b = n.Number(gyro ? "process_noise_b_rad2_s2" : "process_noise_b_m2_s4");
  if (auto g = n.OptionalChild("absorption_guard")) {
    c.absorption_guard = g->Bool("enabled");
    const bool gp = g->Has("pfa"), gt = g->Has("threshold");
    if (gp && gt) g->Child("threshold").Fail("give at most one of pfa and threshold");
    c.guard_pfa = g->Number("pfa");
    if (gt) c.guard_threshold = g->Number("threshold");
    g->Finish();
  }
  c.reset_on_reconfiguration = n.Choice("after_isolation") == "reset";
  c.isolation_enabled = n.Bool("isolation");
  if (n.Has("exclude")) {
    const int count = static_cast<int>(gyro ? imu.gyro_axes.rows() : imu.accel_axes.rows());
    const input::Node ex = n.Child("exclude");
    for (const double v : n.Numbers("exclude", input::Range::Closed(1, count))) {
      if (v != std::floor(v))
        ex.Fail("must list sensor numbers (integers 1.." + std::to_string(count) + ")");
      const int j = static_cast<int>(v) - 1;
      if (std::find(c.excluded_at_start.begin(), c.excluded_at_start.end(), j) !=
          c.excluded_at_start.end()) {
        ex.Fail("lists sensor " + std::to_string(j + 1) + " twice");
      }
      c.excluded_at_start.push_back(j);
    }
    if (count - static_cast<int>(c.excluded_at_start.size()) < 3) {
      ex.Fail("must leave at least 3 of the " + std::to_string(count) +
              " sensors (navigation needs 3)");
    }
  }
  c.settle_ticks = static_cast<int>(std::lround(n.Number("settle_s") * tick_rate_hz));
  ReadAnalytic(n, gyro, tick_rate_hz, &c.analytic);
  const sensors::SensorErrorParams& e = gyro ? imu.gyro : imu.accel;
  const double sigma = EffectiveNoiseSigma(e, imu.rate_hz);
  if (spec.enabled && !(sigma > 0.0)) {
    n.Fail(std::string("FDI needs white noise on the ") + (gyro ? "gyros" : "accelerometers") +
           " (R = sigma^2 I): set imu." + (gyro ? "gyro" : "accel") + " noise > 0");
  }
  // The compensation filter's covariance loses positivity in double precision when the
  // noise is many decades below the sensor errors it estimates (a gyro noise of 1e-10 deg/h
  // fails at the first tick, 1e-8 deg/h flies): a floor two decades above that, far below
  // any real sensor (the paper's low-noise case is 1e-3 deg/h).
  const double floor = gyro ? 1e-6 * sensors::kDegPerHourToRadPerS : 1e-9 * sensors::kG0;
  if (spec.enabled && sigma < floor) {
    n.Fail(std::string("FDI needs a sensor noise of at least ") +
           (gyro ? "1e-06 deg/h" : "1e-09 g") +
           " per sample (the compensation filter is not positive in double precision below it): "
           "raise imu." +
           (gyro ? "gyro.noise_1sigma_deg_h" : "accel.noise_1sigma_g") + " or disable fdi." +
           (gyro ? "gyro" : "accel"));
  }
  n.Finish();
  return spec;
}

namespace {

void ReadNavigation(const input::Node& n, flight::Scenario* s) {
  const std::string fb = n.Choice("feedback");
  s->feedback =
      fb == "truth" ? flight::Scenario::Feedback::Truth : flight::Scenario::Feedback::Navigation;
  if (auto a = n.OptionalChild("alignment")) {
    s->alignment.attitude_rad = a->Vector3("attitude_deg") * dynamics::kDegToRad;
    s->alignment.position_ned_m = a->Vector3("position_ned_m");
    s->alignment.velocity_ned_m_s = a->Vector3("velocity_ned_m_s");
    if (s->alignment.attitude_rad.norm() > 10.0 * dynamics::kDegToRad) {
      a->Child("attitude_deg").Fail("alignment errors are small angles: at most 10 deg in all");
    }
    a->Finish();
  }
  s->navigation.coning_correction = n.Bool("coning_correction");
  s->navigation.sculling_correction = n.Bool("sculling_correction");
  s->navigation_csv = n.Bool("csv");
  n.Finish();
}

bool DividesEvenly(double rate, double sub_rate) {
  const double k = rate / sub_rate;
  return std::fabs(k - std::round(k)) < 1e-9 && std::round(k) >= 1.0;
}

}  // namespace

namespace {
std::string ReadBaseText(const input::Node& root, const std::string& file, std::string* base_file) {
  const input::Node b = root.Child("base");
  if (!b.IsScalar()) b.Fail("must be the name of a shipped scenario or a path");
  const std::string name = b.raw().Scalar();
  // A path is relative to the scenario file's folder; otherwise a shipped scenario.
  const std::filesystem::path p = std::filesystem::path(file).parent_path() / name;
  if (file.rfind("embedded:", 0) != 0 && std::filesystem::is_regular_file(p)) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    *base_file = p.string();
    return ss.str();
  }
  const std::string text = EmbeddedScenarioText(name);
  if (text.empty())
    b.Fail("no such file next to the scenario and no shipped scenario '" + name + "'");
  *base_file = "embedded:" + name + ".yaml";
  return text;
}

// Resolves `base:` (recursively, up to 4 levels): the base document, validated on its own
// first, with this document merged over it (maps merge key by key; anything else replaces).
YAML::Node ResolveBase(const input::Node& root, const std::string& file, int depth) {
  if (!root.Has("base")) return root.raw();
  if (depth >= 4) root.Child("base").Fail("base scenarios nest too deeply (more than 4 levels)");
  std::string base_file;
  const std::string base_text = ReadBaseText(root, file, &base_file);
  const input::Node base_root = ParseDocument(base_text, base_file);
  YAML::Node merged = input::WithoutMarks(ResolveBase(base_root, base_file, depth + 1));
  // This document's own nodes go in as they are (YAML::Clone would drop their marks, and
  // errors on this file's keys would lose their lines).
  YAML::Node over(YAML::NodeType::Map);
  for (const auto& kv : root.raw()) {
    if (kv.first.Scalar() != "base") over[kv.first] = kv.second;
  }
  input::DeepMerge(merged, over);
  return merged;
}

// Removes every map entry whose value is null (`key: null`, `key: ~` or `key:`): null means
// "absent", so that a file or --set can take back a key its base gives.
void StripNulls(YAML::Node n) {
  if (n.IsSequence()) {
    for (auto e : n) StripNulls(e);
    return;
  }
  if (!n.IsMap()) return;
  std::vector<std::string> nulls;
  for (auto kv : n) {
    if (kv.second.IsNull()) {
      nulls.push_back(kv.first.Scalar());
    } else {
      StripNulls(kv.second);
    }
  }
  for (const auto& k : nulls) n.remove(k);
}

// The document to validate: base: resolved, the overrides applied, nulls removed, and a file
// with base: but no name of its own named after itself (its file stem), not after its base
// (otherwise it would write into the base's runs/<name>/ directory).
YAML::Node ResolveDocument(const input::Node& root, const std::string& file,
                           const std::vector<input::Override>& overrides) {
  bool named_here = root.Has("name") || !root.Has("base") || file.rfind("embedded:", 0) == 0;
  for (const auto& o : overrides) named_here = named_here || o.path == "name";
  YAML::Node raw = ResolveBase(root, file, 0);
  for (const auto& o : overrides) input::ApplyOverride(raw, o);
  if (!named_here) raw["name"] = std::filesystem::path(file).stem().string();
  StripNulls(raw);
  return raw;
}

// output.files: exactly the files listed are written (summary.json always is).
void ReadOutputFiles(const input::Node& o, flight::Scenario* s) {
  const input::Node list = o.Child("files");
  const std::vector<std::string>& kinds = o.Declaration("files").choices;
  if (!list.IsSequence())
    list.Fail("must be a list of file kinds (" + input::Join(kinds) + "), e.g. [trajectory, fdi]");
  std::set<std::string> chosen;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const input::Node e = list.Element(i);
    const std::string name = e.IsScalar() ? e.raw().Scalar() : "";
    bool known = false;
    for (const auto& k : kinds) known = known || k == name;
    if (!known) e.Fail("must be one of: " + input::Join(kinds) + ", found '" + name + "'");
    if (!chosen.insert(name).second) e.Fail("'" + name + "' is listed twice");
  }
  s->output.trajectory = chosen.count("trajectory") > 0;
  s->output.events = chosen.count("events") > 0;
  s->output.kml = chosen.count("kml") > 0;
  s->navigation_csv = chosen.count("navigation") > 0;
  s->imu_csv = chosen.count("imu") > 0;
  s->fdi_csv = chosen.count("fdi") > 0;
  if (s->imu_csv && !s->imu) list.Fail("lists imu, but the scenario has no imu section");
  if (s->fdi_csv && !(s->fdi_gyro.enabled || s->fdi_accel.enabled))
    list.Fail("lists fdi, but no FDI channel is enabled");
}

flight::Scenario LoadScenarioUnchecked(const std::string& text, const std::string& file,
                                       const std::vector<input::Override>& overrides) {
  input::Node root = ParseDocument(text, file);
  const YAML::Node raw = ResolveDocument(root, file, overrides);
  // Without base: and overrides the nodes are this file's own, with their lines.
  root = input::Node(raw, file, "", DocumentSchema(Document::Scenario));
  root.SetOverrides(overrides);
  flight::Scenario s;
  s.source = file;
  {
    YAML::Emitter emit;
    emit << raw;
    s.resolved_yaml = std::string(emit.c_str()) + "\n";
    // Text that is not UTF-8 is refused below (name, description); until then U+FFFD.
    s.resolved_json =
        input::YamlToJson(raw).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }
  s.name = root.String("name");
  if (const std::string rule = input::NameRule(s.name); !rule.empty())
    root.Child("name").Fail(rule);
  s.description = root.String("description");
  s.seed = static_cast<std::uint64_t>(root.Integer("seed"));
  s.duration_s = root.Number("duration_s");
  s.tick_rate_hz = root.Number("tick_rate_hz");
  const std::optional<input::Node> output_node = root.OptionalChild("output");
  if (const input::Node* o = output_node ? &*output_node : nullptr) {
    s.output.trajectory_rate_hz = o->Number("trajectory_rate_hz");
    if (!DividesEvenly(s.tick_rate_hz, s.output.trajectory_rate_hz)) {
      o->Child("trajectory_rate_hz")
          .Fail("must divide tick_rate_hz (" + std::to_string(s.tick_rate_hz) + ") evenly");
    }
    s.output.kml = o->Bool("kml");
    if (o->Has("orbit_elements_after")) {
      const input::Node e = o->Child("orbit_elements_after");
      const std::string v = o->String("orbit_elements_after");
      static const std::vector<std::string> types = {"launch",  "ignition",   "cutoff",
                                                     "burnout", "separation", "apogee"};
      const auto colon = v.find(':');
      s.output.orbit_after_event = v.substr(0, colon);
      s.output.orbit_after_detail = colon == std::string::npos ? "" : v.substr(colon + 1);
      if (std::find(types.begin(), types.end(), s.output.orbit_after_event) == types.end()) {
        e.Fail("must be launch or <event>[:<stage>] with event one of " + input::Join(types) +
               ", e.g. ignition:stage2; found '" + v + "'");
      }
      if (s.output.orbit_after_event == "launch" && !s.output.orbit_after_detail.empty())
        e.Fail("launch takes no stage");
    }
    // output.files is read at the end, once the sections it refers to are known.
  } else if (!DividesEvenly(s.tick_rate_hz, s.output.trajectory_rate_hz)) {
    root.Child("tick_rate_hz").Fail("must be a multiple of the default trajectory rate 10 Hz");
  }
  if (auto e = root.OptionalChild("environment")) s.truth.environment = ReadEnvironment(*e);
  if (auto i = root.OptionalChild("integrator")) s.truth.integration = ReadIntegrator(*i);
  s.truth.initial = ReadInitial(root.Child("initial"), &s.truth.ground_alt_m);
  s.truth.vehicle = ReadVehicle(root.Child("vehicle"));
  std::pair<double, double> orbit_ae{0.0, 0.0};
  if (auto g = root.OptionalChild("guidance")) {
    s.guidance = ReadGuidance(*g, &orbit_ae);
  } else {
    s.guidance.enabled = false;
  }
  if (auto a = root.OptionalChild("autopilot")) {
    s.autopilot = ReadAutopilot(*a);
  } else {
    s.autopilot.enabled = false;
  }
  if (auto imu = root.OptionalChild("imu")) {
    if (s.truth.vehicle.imu_position_m != Vec3::Zero() &&
        root.Child("vehicle").Has("imu_position_m")) {
      imu->Fail(
          "give the IMU position once, as imu.position_m (vehicle.imu_position_m is for scenarios "
          "without an imu section)");
    }
    s.imu = ReadImu(*imu, s.tick_rate_hz, &s.imu_csv, ImuSectionUse::Flight);
    s.truth.vehicle.imu_position_m = s.imu->position_B_m;
  }
  s.nominal_vehicle = s.truth.vehicle;
  if (auto d = root.OptionalChild("dispersions")) {
    s.dispersions = ReadDispersions(*d);
    s.truth.vehicle = dynamics::ApplyDispersions(s.nominal_vehicle, s.dispersions);
  }
  s.feedback = s.imu ? flight::Scenario::Feedback::Navigation : flight::Scenario::Feedback::Truth;
  if (auto nav = root.OptionalChild("navigation")) {
    if (!s.imu)
      nav->Fail("navigation needs an imu section (without one the flight software flies on truth)");
    ReadNavigation(*nav, &s);
  }
  if (auto m = root.OptionalChild("onboard_model")) {
    if (!s.imu)
      m->Fail("the onboard model needs an imu section (it is anchored to the navigation)");
    s.onboard_model.time_constant_s = m->Number("time_constant_s");
    m->Finish();
  }
  if (auto f = root.OptionalChild("fdi")) {
    if (!s.imu) f->Fail("the fdi section needs an imu section");
    const bool fdi_on = f->Bool("enabled");
    if (auto g = f->OptionalChild("gyro"))
      s.fdi_gyro = ReadFdiChannel(*g, *s.imu, true, s.tick_rate_hz);
    if (auto a = f->OptionalChild("accel"))
      s.fdi_accel = ReadFdiChannel(*a, *s.imu, false, s.tick_rate_hz);
    s.fdi_csv = f->Bool("csv");
    if (!fdi_on) s.fdi_gyro.enabled = s.fdi_accel.enabled = false;
    f->Finish();
  }
  CompleteOrbitGuidance(root, orbit_ae, &s);
  if (s.autopilot.enabled && !s.guidance.enabled) {
    root.Child("autopilot")
        .Fail("an enabled autopilot needs a guidance programme (guidance.mode: program)");
  }
  if (output_node) {
    if (output_node->Has("files")) ReadOutputFiles(*output_node, &s);
    output_node->Finish();
  }
  root.Finish();
  return s;
}
}  // namespace

sensors::FaultSpec LoadFault(const std::string& yaml_map, const sensors::ImuConfig& imu,
                             const std::string& file) {
  const input::Node n = ParseDocument(yaml_map, file, Document::Scenario, "imu.faults[]");
  return ReadFault(n, imu);
}

flight::Scenario LoadScenarioWithOverrides(const std::string& text, const std::string& file,
                                           const std::vector<input::Override>& overrides) {
  try {
    return LoadScenarioUnchecked(text, file, overrides);
  } catch (const std::invalid_argument& e) {
    // Tables and models validate themselves; their messages name the key path.
    throw input::InputError(file, 0, "", e.what());
  }
}

nlohmann::json ResolvedScenarioDocumentWithOverrides(
    const std::string& path_or_name, const std::vector<input::Override>& overrides) {
  std::string text, file = path_or_name;
  if (std::filesystem::is_regular_file(path_or_name)) {
    std::ifstream in(path_or_name);
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  } else {
    std::string name = path_or_name;
    if (name.size() > 5 && name.substr(name.size() - 5) == ".yaml") name.resize(name.size() - 5);
    text = EmbeddedScenarioText(name);
    file = "embedded:" + name + ".yaml";
    if (text.empty())
      throw input::InputError(path_or_name, 0, "",
                              "no such file, and no shipped scenario of that name");
  }
  const input::Node root = ParseDocument(text, file);
  return input::YamlToJson(ResolveDocument(root, file, overrides));
}

flight::Scenario LoadScenarioFileWithOverrides(const std::string& path_or_name,
                                               const std::vector<input::Override>& overrides) {
  // A regular file of that name wins; otherwise a shipped scenario (so a folder called
  // like a scenario, e.g. a previous run's output, does not shadow it).
  std::ifstream in;
  if (std::filesystem::is_regular_file(path_or_name)) in.open(path_or_name);
  if (in.is_open()) {
    std::stringstream ss;
    ss << in.rdbuf();
    return LoadScenarioWithOverrides(ss.str(), path_or_name, overrides);
  }
  const std::string text = EmbeddedScenarioText(path_or_name);
  if (text.empty()) {
    std::string names;
    for (const auto& n : EmbeddedScenarioNames()) names += (names.empty() ? "" : ", ") + n;
    throw input::InputError(
        path_or_name, 0, "",
        "no such file, and no shipped scenario of that name (shipped: " + names + ")");
  }
  std::string name = path_or_name;
  if (name.size() > 5 && name.substr(name.size() - 5) == ".yaml") name.resize(name.size() - 5);
  return LoadScenarioWithOverrides(text, "embedded:" + name + ".yaml", overrides);
}

std::vector<input::Override> ParseOverrides(const std::vector<std::string>& assignments) {
  std::vector<input::Override> out;
  out.reserve(assignments.size());
  for (const auto& a : assignments) out.push_back(input::ParseOverride(a));
  return out;
}

flight::Scenario LoadScenario(const std::string& text, const std::string& file,
                              const std::vector<std::string>& overrides) {
  return LoadScenarioWithOverrides(text, file, ParseOverrides(overrides));
}

nlohmann::json ResolvedScenarioDocument(const std::string& path_or_name,
                                        const std::vector<std::string>& overrides) {
  return ResolvedScenarioDocumentWithOverrides(path_or_name, ParseOverrides(overrides));
}

flight::Scenario LoadScenarioFile(const std::string& path_or_name,
                                  const std::vector<std::string>& overrides) {
  return LoadScenarioFileWithOverrides(path_or_name, ParseOverrides(overrides));
}

dynamics::Dispersions ReadDispersions(const input::Node& n) {
  dynamics::Dispersions d;
  d.thrust_scale = n.Number("thrust_scale");
  d.isp_scale = n.Number("isp_scale");
  d.dry_mass_scale = n.Number("dry_mass_scale");
  d.cg_offset_m = n.Vector3("cg_offset_m");
  d.aero_axial_scale = n.Number("aero_axial_scale");
  d.aero_normal_scale = n.Number("aero_normal_scale");
  d.aero_moment_scale = n.Number("aero_moment_scale");
  n.Finish();
  return d;
}

}  // namespace rocketsim::scenarios
