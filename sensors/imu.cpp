#include "sensors/imu.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rocketsim::sensors {

namespace {

constexpr uint64_t kStreamBias = 1;
constexpr uint64_t kStreamScaleFactor = 2;
constexpr uint64_t kStreamMisalignment = 3;
constexpr uint64_t kStreamNoise = 4;
constexpr uint64_t kStreamGaussMarkov = 5;
constexpr uint64_t kStreamGSensitivity = 6;
constexpr uint64_t kStreamTemperatureCoeff = 7;

uint64_t StreamSeed(uint64_t seed, SensorKind kind, uint64_t stream) {
  return DeriveSeed(seed, 1 + static_cast<uint64_t>(kind), stream);
}

const MatN3& AxesOf(const ImuConfig& c, SensorKind kind) {
  return kind == SensorKind::Gyro ? c.gyro_axes : c.accel_axes;
}
const SensorErrorParams& ParamsOf(const ImuConfig& c, SensorKind kind) {
  return kind == SensorKind::Gyro ? c.gyro : c.accel;
}

bool NonNegFinite(double x) { return std::isfinite(x) && x >= 0.0; }

// The errors beyond Eq. 1 (imu.h steps 1' and 2').
std::string ValidateExtras(const std::string& f, const SensorErrorParams& p, int n) {
  const auto bad = [&](const std::string& field, const std::string& rule) {
    return f + "." + field + ": " + rule;
  };
  const bool gyro = f == "gyro";
  if (!NonNegFinite(p.g_sensitivity_sigma))
    return bad("g_sensitivity_sigma", "must be finite and >= 0");
  if (p.fixed_g_sensitivity) {
    if (p.fixed_g_sensitivity->rows() != n)
      return bad("fixed_g_sensitivity", "has " + std::to_string(p.fixed_g_sensitivity->rows()) +
                                            " rows, must have one per sensor (" +
                                            std::to_string(n) + ")");
    if (!p.fixed_g_sensitivity->allFinite()) return bad("fixed_g_sensitivity", "must be finite");
  }
  if (!gyro && (p.g_sensitivity_sigma > 0.0 || p.fixed_g_sensitivity))
    return bad("g_sensitivity_sigma", "only gyros have a g-sensitivity");
  if (!std::isfinite(p.scale_factor_nonlinearity))
    return bad("scale_factor_nonlinearity", "must be finite");
  if (!(std::isfinite(p.scale_factor_asymmetry) && std::abs(p.scale_factor_asymmetry) < 1.0))
    return bad("scale_factor_asymmetry", "must be in (-1, 1)");
  if (!NonNegFinite(p.bias_temperature_coeff_sigma))
    return bad("bias_temperature_coeff_sigma", "must be finite and >= 0");
  if (p.fixed_bias_temperature_coeff) {
    if (p.fixed_bias_temperature_coeff->size() != n)
      return bad("fixed_bias_temperature_coeff",
                 "has " + std::to_string(p.fixed_bias_temperature_coeff->size()) +
                     " values, must have one per sensor (" + std::to_string(n) + ")");
    if (!p.fixed_bias_temperature_coeff->allFinite())
      return bad("fixed_bias_temperature_coeff", "must be finite");
  }
  if (!std::isfinite(p.temperature_rise_K)) return bad("temperature_rise_K", "must be finite");
  if (!NonNegFinite(p.warmup_time_constant_s))
    return bad("warmup_time_constant_s", "must be finite and >= 0");
  if (p.temperature_rise_K != 0.0 && !(p.warmup_time_constant_s > 0.0))
    return bad("warmup_time_constant_s", "must be > 0 when temperature_rise_K is not 0");
  return "";
}

std::string ValidateParams(const std::string& f, const SensorErrorParams& p, int n) {
  std::ostringstream m;
  auto bad = [&](const std::string& field, const std::string& rule) {
    m << f << "." << field << ": " << rule;
    return m.str();
  };
  if (!NonNegFinite(p.bias_sigma)) return bad("bias_sigma", "must be finite and >= 0");
  if (!NonNegFinite(p.scale_factor_sigma))
    return bad("scale_factor_sigma", "must be finite and >= 0");
  if (!NonNegFinite(p.misalignment_sigma_rad))
    return bad("misalignment_sigma_rad", "must be finite and >= 0");
  if (!NonNegFinite(p.noise_sigma)) return bad("noise_sigma", "must be finite and >= 0");
  if (p.noise_density_per_sqrt_s) {
    if (!NonNegFinite(*p.noise_density_per_sqrt_s))
      return bad("noise_density_per_sqrt_s", "must be finite and >= 0");
    if (p.noise_sigma > 0.0)
      return bad("noise_density_per_sqrt_s",
                 "give either noise_sigma or noise_density_per_sqrt_s, not both");
  }
  if (p.fixed_bias) {
    if (p.fixed_bias->size() != n)
      return bad("fixed_bias", "has " + std::to_string(p.fixed_bias->size()) +
                                   " values, must have one per sensor (" + std::to_string(n) + ")");
    if (!p.fixed_bias->allFinite()) return bad("fixed_bias", "must be finite");
  }
  if (p.fixed_scale_factor) {
    if (p.fixed_scale_factor->size() != n)
      return bad("fixed_scale_factor", "has " + std::to_string(p.fixed_scale_factor->size()) +
                                           " values, must have one per sensor (" +
                                           std::to_string(n) + ")");
    if (!p.fixed_scale_factor->allFinite() || (p.fixed_scale_factor->array() <= -1.0).any())
      return bad("fixed_scale_factor", "must be finite and > -1");
  }
  if (p.fixed_misalignment_rad) {
    if (p.fixed_misalignment_rad->rows() != n)
      return bad("fixed_misalignment_rad",
                 "has " + std::to_string(p.fixed_misalignment_rad->rows()) +
                     " rows, must have one (d1, d2) row per sensor (" + std::to_string(n) + ")");
    if (!p.fixed_misalignment_rad->allFinite())
      return bad("fixed_misalignment_rad", "must be finite");
  }
  if (!NonNegFinite(p.gm_sigma)) return bad("gm_sigma", "must be finite and >= 0");
  if (p.gm_sigma > 0.0 && !(std::isfinite(p.gm_tau_s) && p.gm_tau_s > 0.0))
    return bad("gm_tau_s", "must be finite and > 0 when gm_sigma > 0");
  if (!NonNegFinite(p.gm_tau_s)) return bad("gm_tau_s", "must be finite and >= 0");
  if (!NonNegFinite(p.quantum)) return bad("quantum", "must be finite and >= 0 (0 = off)");
  if (std::isnan(p.saturation) || !(p.saturation > 0.0))
    return bad("saturation", "must be > 0 (+inf = off)");
  return ValidateExtras(f, p, n);
}

}  // namespace

double WarmupTemperatureRiseK(const SensorErrorParams& p, double t_s) {
  if (p.temperature_rise_K == 0.0) return 0.0;
  return p.temperature_rise_K * -std::expm1(-t_s / p.warmup_time_constant_s);
}

double NoiseSigmaFromDensity(double density_per_sqrt_s, double rate_hz) {
  return density_per_sqrt_s * std::sqrt(rate_hz);
}
double ArwDegPerSqrtHourToRadPerSqrtS(double arw) { return arw * kDegToRad / 60.0; }
double VrwMPerSPerSqrtHourToMPerSPerSqrtS(double vrw) { return vrw / 60.0; }

SensorErrorParams PaperTable1Gyro() {
  SensorErrorParams p;
  p.bias_sigma = 0.05 * kDegPerHourToRadPerS;            // 1-sigma
  p.scale_factor_sigma = 5e-5 / 3.0;                     // 3-sigma in Table 1
  p.misalignment_sigma_rad = 15.0 * kArcsecToRad / 3.0;  // 3-sigma in Table 1
  p.noise_sigma = 0.01 * kDegPerHourToRadPerS;           // 1-sigma per sample
  return p;
}

SensorErrorParams PaperTable1Accel() {
  SensorErrorParams p;
  p.bias_sigma = 5e-5 * kG0;
  p.scale_factor_sigma = 5e-5 / 3.0;
  p.misalignment_sigma_rad = 15.0 * kArcsecToRad / 3.0;
  p.noise_sigma = 5e-6 * kG0;
  return p;
}

const char* ToString(SensorKind kind) { return kind == SensorKind::Gyro ? "gyro" : "accel"; }

const char* ToString(FaultType type) {
  switch (type) {
    case FaultType::Step:
      return "step";
    case FaultType::Ramp:
      return "ramp";
    case FaultType::Stuck:
      return "stuck";
    case FaultType::Zero:
      return "zero";
    case FaultType::NoiseScale:
      return "noise_scale";
    case FaultType::ScaleFactor:
      return "scale_factor";
  }
  return "unknown";
}

int64_t FirstTickAtOrAfter(double t_s, double rate_hz) {
  const double x = t_s * rate_hz;
  if (x >= 9.0e18) return std::numeric_limits<int64_t>::max();
  if (x <= -9.0e18) return std::numeric_limits<int64_t>::min();
  const double tol = 1e-9 * std::max(1.0, std::abs(x));
  return static_cast<int64_t>(std::ceil(x - tol));
}

std::string ImuConfig::Validate() const {
  std::ostringstream m;
  if (!(std::isfinite(rate_hz) && rate_hz > 0.0)) return "rate_hz: must be finite and > 0";
  if (!(std::isfinite(axis_unit_tol) && axis_unit_tol >= 0.0 && axis_unit_tol < 0.5))
    return "axis_unit_tol: must be in [0, 0.5)";
  if (auto e = ValidateAxes(gyro_axes, axis_unit_tol); !e.empty()) return "gyro_axes: " + e;
  if (auto e = ValidateAxes(accel_axes, axis_unit_tol); !e.empty()) return "accel_axes: " + e;
  if (!R_BC.allFinite() ||
      (R_BC.transpose() * R_BC - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-9 ||
      R_BC.determinant() < 0.0)
    return "R_BC: must be a rotation matrix (orthonormal within 1e-9, determinant +1)";
  if (!position_B_m.allFinite()) return "position_B_m: must be finite";
  if (auto e = ValidateParams("gyro", gyro, static_cast<int>(gyro_axes.rows())); !e.empty())
    return e;
  if (auto e = ValidateParams("accel", accel, static_cast<int>(accel_axes.rows())); !e.empty())
    return e;

  std::vector<int64_t> transition_ticks;
  for (size_t j = 0; j < faults.size(); ++j) {
    const FaultSpec& f = faults[j];
    const std::string name = "faults[" + std::to_string(j) + "]";
    if (static_cast<unsigned>(f.kind) > static_cast<unsigned>(SensorKind::Accel))
      return name + ".kind: must be gyro or accel";
    const int n = static_cast<int>(AxesOf(*this, f.kind).rows());
    if (f.sensor_index < 0 || f.sensor_index >= n) {
      m << name << ".sensor_index: " << f.sensor_index << " out of range for " << n << " "
        << ToString(f.kind) << " sensors (0-based 0.." << n - 1 << ", i.e. sensor numbers 1.." << n
        << ")";
      return m.str();
    }
    if (static_cast<unsigned>(f.type) > static_cast<unsigned>(FaultType::ScaleFactor))
      return name + ".type: unknown fault type";
    if (!NonNegFinite(f.onset_s)) return name + ".onset_s: must be finite and >= 0";
    if (std::isnan(f.end_s) || !(f.end_s > f.onset_s))
      return name + ".end_s: must be > onset_s (+inf = never ends)";
    const int64_t on = FirstTickAtOrAfter(f.onset_s, rate_hz);
    const int64_t end = FirstTickAtOrAfter(f.end_s, rate_hz);
    if (end <= on)
      return name + ".end_s: ends on the onset tick (active for no sample at " +
             std::to_string(rate_hz) + " Hz)";
    if (!std::isfinite(f.magnitude)) return name + ".magnitude: must be finite";
    if (f.type == FaultType::NoiseScale && f.magnitude < 0.0)
      return name + ".magnitude: noise factor k must be >= 0";
    if (f.type == FaultType::ScaleFactor && f.magnitude <= -1.0)
      return name + ".magnitude: added scale factor must be > -1";
    transition_ticks.push_back(on);
    if (end != std::numeric_limits<int64_t>::max()) transition_ticks.push_back(end);
  }
  std::sort(transition_ticks.begin(), transition_ticks.end());
  for (size_t i = 0; i < transition_ticks.size();) {
    size_t k = i;
    while (k < transition_ticks.size() && transition_ticks[k] == transition_ticks[i]) ++k;
    if (k - i > static_cast<size_t>(kMaxTransitionsPerTick)) {
      m << "faults: " << k - i << " fault starts/ends on tick " << transition_ticks[i]
        << " (at most " << kMaxTransitionsPerTick << " per tick)";
      return m.str();
    }
    i = k;
  }
  return "";
}

// ---- SensorChannel ------------------------------------------------------------

SensorChannel::SensorChannel(SensorKind kind, const ImuConfig& config, uint64_t seed)
    : kind_(kind),
      n_(static_cast<int>(AxesOf(config, kind).rows())),
      rate_hz_(config.rate_hz),
      dt_(1.0 / config.rate_hz),
      H_case_(NormalizeRows(AxesOf(config, kind))),
      R_BC_(config.R_BC),
      params_(ParamsOf(config, kind)),
      noise_rng_(StreamSeed(seed, kind, kStreamNoise)),
      gm_rng_(StreamSeed(seed, kind, kStreamGaussMarkov)) {
  const SensorErrorParams& p = params_;
  // Per-run draws, each from its own stream.
  errors_.bias.resize(n_);
  if (p.fixed_bias) {
    errors_.bias = *p.fixed_bias;
  } else {
    Rng rng(StreamSeed(seed, kind, kStreamBias));
    for (int i = 0; i < n_; ++i) errors_.bias(i) = p.bias_sigma * rng.Normal();
  }
  errors_.scale_factor.resize(n_);
  if (p.fixed_scale_factor) {
    errors_.scale_factor = *p.fixed_scale_factor;
  } else {
    Rng rng(StreamSeed(seed, kind, kStreamScaleFactor));
    for (int i = 0; i < n_; ++i) errors_.scale_factor(i) = p.scale_factor_sigma * rng.Normal();
  }
  errors_.misalignment_rad.resize(n_, 2);
  if (p.fixed_misalignment_rad) {
    errors_.misalignment_rad = *p.fixed_misalignment_rad;
  } else {
    Rng rng(StreamSeed(seed, kind, kStreamMisalignment));
    for (int i = 0; i < n_; ++i) {
      errors_.misalignment_rad(i, 0) = p.misalignment_sigma_rad * rng.Normal();
      errors_.misalignment_rad(i, 1) = p.misalignment_sigma_rad * rng.Normal();
    }
  }
  errors_.H_ma = MisalignmentMatrix(ComputeMisalignmentBasis(H_case_), errors_.misalignment_rad);

  noise_sigma_ = p.noise_density_per_sqrt_s
                     ? NoiseSigmaFromDensity(*p.noise_density_per_sqrt_s, config.rate_hz)
                     : p.noise_sigma;
  errors_.noise_sigma = noise_sigma_;

  gm_on_ = p.gm_sigma > 0.0;
  errors_.gm_initial = VecN::Zero(n_);
  if (gm_on_) {
    gm_phi_ = std::exp(-dt_ / p.gm_tau_s);
    gm_drive_ = p.gm_sigma * std::sqrt(1.0 - gm_phi_ * gm_phi_);
    for (int i = 0; i < n_; ++i) {
      gm_[i] = p.gm_sigma * gm_rng_.Normal();
      errors_.gm_initial(i) = gm_[i];
    }
  }

  DrawExtras(seed);

  const MatN3 H_eff_B = (H_case_ + errors_.H_ma) * R_BC_.transpose();
  for (int i = 0; i < n_; ++i) {
    h_eff_B_[i] = H_eff_B.row(i).transpose();
    bias_[i] = errors_.bias(i);
    one_plus_sf_[i] = 1.0 + errors_.scale_factor(i);
  }

  for (size_t j = 0; j < config.faults.size(); ++j) {
    const FaultSpec& f = config.faults[j];
    if (f.kind != kind) continue;
    faults_.push_back(Fault{static_cast<int>(j), f, FirstTickAtOrAfter(f.onset_s, config.rate_hz),
                            FirstTickAtOrAfter(f.end_s, config.rate_hz)});
    has_stuck_ = has_stuck_ || f.type == FaultType::Stuck;
  }
}

void SensorChannel::DrawExtras(uint64_t seed) {
  const SensorErrorParams& p = params_;
  errors_.g_sensitivity = MatN3::Zero(n_, 3);
  if (p.fixed_g_sensitivity) {
    errors_.g_sensitivity = *p.fixed_g_sensitivity;
  } else if (p.g_sensitivity_sigma > 0.0) {
    Rng rng(StreamSeed(seed, kind_, kStreamGSensitivity));
    for (int i = 0; i < n_; ++i) {
      for (int j = 0; j < 3; ++j)
        errors_.g_sensitivity(i, j) = p.g_sensitivity_sigma * rng.Normal();
    }
  }
  errors_.bias_temperature_coeff = VecN::Zero(n_);
  if (p.fixed_bias_temperature_coeff) {
    errors_.bias_temperature_coeff = *p.fixed_bias_temperature_coeff;
  } else if (p.bias_temperature_coeff_sigma > 0.0) {
    Rng rng(StreamSeed(seed, kind_, kStreamTemperatureCoeff));
    for (int i = 0; i < n_; ++i)
      errors_.bias_temperature_coeff(i) = p.bias_temperature_coeff_sigma * rng.Normal();
  }
  g_sens_on_ = !errors_.g_sensitivity.isZero(0.0);
  temp_on_ = p.temperature_rise_K != 0.0 && !errors_.bias_temperature_coeff.isZero(0.0);
  sf_nl_on_ = p.scale_factor_nonlinearity != 0.0 || p.scale_factor_asymmetry != 0.0;
  extras_on_ = g_sens_on_ || temp_on_ || sf_nl_on_;
  const MatN3 k_B = errors_.g_sensitivity * R_BC_.transpose();
  for (int i = 0; i < n_; ++i) g_sens_B_[i] = k_B.row(i).transpose();
}

double SensorChannel::ExtraBias(int i, const Eigen::Vector3d& f_B, double dT_K) const {
  double b = 0.0;
  if (g_sens_on_) b += g_sens_B_[i].dot(f_B);
  if (temp_on_) b += errors_.bias_temperature_coeff(i) * dT_K;
  return b;
}

double SensorChannel::ScaleNonlinearity(int i, const Eigen::Vector3d& x_B) const {
  if (!sf_nl_on_) return 0.0;
  const double u = h_eff_B_[i].dot(x_B);
  const double sgn = u > 0.0 ? 1.0 : (u < 0.0 ? -1.0 : 0.0);
  return (params_.scale_factor_nonlinearity * std::abs(u) +
          0.5 * params_.scale_factor_asymmetry * sgn) *
         u;
}

void SensorChannel::AddFault(int index, const FaultSpec& f) {
  faults_.push_back(Fault{index, f, FirstTickAtOrAfter(f.onset_s, rate_hz_),
                          FirstTickAtOrAfter(f.end_s, rate_hz_)});
  // A stuck fault holds the sensor's previous output, kept from now on (a stuck fault that
  // starts on the very next tick holds that tick's own output).
  has_stuck_ = has_stuck_ || f.type == FaultType::Stuck;
}

MatN3 SensorChannel::axes_body() const { return H_case_ * R_BC_.transpose(); }

MatN3 SensorChannel::error_matrix_body() const {
  return (errors_.H_ma + errors_.scale_factor.asDiagonal() * H_case_) * R_BC_.transpose();
}

void SensorChannel::Sample(int64_t tick, const Eigen::Vector3d& x_B, const Eigen::Vector3d& f_B,
                           VecN& z, uint32_t& fault_mask, ImuSample& out) {
  const int n = n_;
  z.resize(n);
  fault_mask = 0;
  // Fault modifiers for this tick.
  std::array<double, kMaxSensors> add{};
  std::array<double, kMaxSensors> dsf{};
  std::array<double, kMaxSensors> noise_k;
  noise_k.fill(1.0);
  bool any_active = false;
  for (Fault& f : faults_) {
    const bool now = f.onset_tick <= tick && tick < f.end_tick;
    if (now != f.active) {
      f.active = now;
      if (out.num_transitions < kMaxTransitionsPerTick) {
        out.transitions[out.num_transitions++] =
            FaultTransition{f.index, now, kind_, f.spec.sensor_index, f.spec.type};
      }
      if (now && f.spec.type == FaultType::Stuck) {
        f.held_valid = has_last_;
        f.held = last_z_[f.spec.sensor_index];
      }
    }
    if (!now) continue;
    any_active = true;
    const int s = f.spec.sensor_index;
    fault_mask |= 1u << s;
    switch (f.spec.type) {
      case FaultType::Step:
        add[s] += f.spec.magnitude;
        break;
      case FaultType::Ramp: {
        const double t = static_cast<double>(tick) / rate_hz_;
        add[s] += f.spec.magnitude * std::max(0.0, t - f.spec.onset_s);
        break;
      }
      case FaultType::NoiseScale:
        noise_k[s] *= f.spec.magnitude;
        break;
      case FaultType::ScaleFactor:
        dsf[s] += f.spec.magnitude;
        break;
      case FaultType::Stuck:
      case FaultType::Zero:
        break;  // applied after quantisation and saturation
    }
  }

  // Gauss-Markov propagation factor (exact over a gap of m ticks).
  double phi = gm_phi_, drive = gm_drive_;
  if (gm_on_ && has_last_ && tick - last_tick_ != 1) {
    phi = std::pow(gm_phi_, static_cast<double>(tick - last_tick_));
    drive = params_.gm_sigma * std::sqrt(1.0 - phi * phi);
  }
  const bool propagate_gm = gm_on_ && has_last_;
  const bool noise_on = noise_sigma_ > 0.0;
  const bool quant_on = params_.quantum > 0.0;
  const double q = params_.quantum;
  const double inv_q = quant_on ? 1.0 / q : 0.0;
  const double q_rate = q * rate_hz_;
  const double sat = params_.saturation;

  // Random draws first (sensor order), then the arithmetic.
  std::array<double, kMaxSensors> eps{};
  if (noise_on) {
    for (int i = 0; i < n; ++i) eps[i] = noise_sigma_ * noise_rng_.Normal();
  }
  if (propagate_gm) {
    for (int i = 0; i < n; ++i) gm_[i] = phi * gm_[i] + drive * gm_rng_.Normal();
  }
  // Quantisation (pulse output with residual carry), then saturation.
  const auto finish = [&](int i, double zi) {
    if (quant_on) {
      quant_acc_[i] += zi * dt_;
      const double pulses = std::floor(quant_acc_[i] * inv_q + 0.5);
      quant_acc_[i] -= pulses * q;
      zi = pulses * q_rate;  // pulses * q / dt
    }
    z(i) = std::clamp(zi, -sat, sat);
  };
  if (extras_on_) {
    const double dT =
        temp_on_ ? WarmupTemperatureRiseK(params_, static_cast<double>(tick) / rate_hz_) : 0.0;
    for (int i = 0; i < n; ++i) {
      const double y =
          h_eff_B_[i].dot(x_B) + bias_[i] + ExtraBias(i, f_B, dT) + gm_[i] + noise_k[i] * eps[i];
      finish(i, (one_plus_sf_[i] + dsf[i]) * y + ScaleNonlinearity(i, x_B) + add[i]);
    }
  } else if (!any_active) {
    for (int i = 0; i < n; ++i) {
      finish(i, one_plus_sf_[i] * (h_eff_B_[i].dot(x_B) + bias_[i] + gm_[i] + eps[i]));
    }
  } else {
    for (int i = 0; i < n; ++i) {
      const double y = h_eff_B_[i].dot(x_B) + bias_[i] + gm_[i] + noise_k[i] * eps[i];
      finish(i, (one_plus_sf_[i] + dsf[i]) * y + add[i]);
    }
  }

  if (any_active) {
    std::array<bool, kMaxSensors> zero{};
    std::array<bool, kMaxSensors> stuck{};
    for (Fault& f : faults_) {
      if (!f.active) continue;
      const int s = f.spec.sensor_index;
      if (f.spec.type == FaultType::Zero) zero[s] = true;
      if (f.spec.type == FaultType::Stuck) {
        if (!f.held_valid) {
          f.held = z(s);
          f.held_valid = true;
        }
        if (!stuck[s]) {
          stuck[s] = true;
          z(s) = f.held;  // earliest-listed active Stuck fault wins
        }
      }
    }
    for (int i = 0; i < n; ++i) {
      if (zero[i]) z(i) = 0.0;
    }
  }

  if (has_stuck_) {
    for (int i = 0; i < n; ++i) last_z_[i] = z(i);
  }
  has_last_ = true;
  last_tick_ = tick;
}

// ---- Imu ------------------------------------------------------------------------

const ImuConfig& Imu::Checked(const ImuConfig& config) {
  if (std::string e = config.Validate(); !e.empty()) throw std::invalid_argument("ImuConfig " + e);
  return config;
}

Imu::Imu(const ImuConfig& config, uint64_t seed)
    : config_(Checked(config)),
      gyro_(SensorKind::Gyro, config_, seed),
      accel_(SensorKind::Accel, config_, seed) {}

ImuSample Imu::Sample(int64_t tick, const Eigen::Vector3d& omega_IB_B_rad_s,
                      const Eigen::Vector3d& f_B_m_s2) {
  ImuSample out;
  Sample(tick, omega_IB_B_rad_s, f_B_m_s2, out);
  return out;
}

void Imu::AddFault(const FaultSpec& f, int64_t next_tick) {
  ImuConfig c = config_;
  c.faults.push_back(f);
  if (const std::string e = c.Validate(); !e.empty()) throw std::invalid_argument(e);
  if (FirstTickAtOrAfter(f.onset_s, config_.rate_hz) < next_tick) {
    throw std::invalid_argument(
        "onset_s: " + std::to_string(f.onset_s) + " s is before the next tick (t = " +
        std::to_string(static_cast<double>(next_tick) / config_.rate_hz) + " s)");
  }
  config_.faults.push_back(f);
  const int index = static_cast<int>(config_.faults.size()) - 1;
  (f.kind == SensorKind::Gyro ? gyro_ : accel_).AddFault(index, f);
}

void Imu::Sample(int64_t tick, const Eigen::Vector3d& omega_IB_B_rad_s,
                 const Eigen::Vector3d& f_B_m_s2, ImuSample& out) {
  if (started_ && tick <= last_tick_)
    throw std::invalid_argument("Imu::Sample: tick " + std::to_string(tick) +
                                " not after the previous tick " + std::to_string(last_tick_));
  started_ = true;
  last_tick_ = tick;
  out.tick = tick;
  out.t_s = static_cast<double>(tick) / config_.rate_hz;
  out.num_transitions = 0;
  gyro_.Sample(tick, omega_IB_B_rad_s, f_B_m_s2, out.z_gyro, out.gyro_fault_mask, out);
  accel_.Sample(tick, f_B_m_s2, f_B_m_s2, out.z_accel, out.accel_fault_mask, out);
}

}  // namespace rocketsim::sensors
