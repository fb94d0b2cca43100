// Redundant strapdown IMU: n skewed gyros and n skewed accelerometers with the
// error model of method.md Eq. 1, optional extras, and fault injection.
//
// Frames and units (SI throughout):
// - B: vehicle body. C: IMU case. R_BC maps C components to B components
//   (v_B = R_BC v_C), so the case-frame truth is w_C = R_BC^T w_B and the axes
//   expressed in B are H_B = H_C R_BC^T.
// - Gyros measure the inertial angular rate omega_IB_B [rad/s]; accelerometers the
//   specific force f_B [m/s^2] at the IMU location (the caller adds the lever arm).
//   Outputs are rates and specific forces (not increments), averaged over the tick.
//
// Sensor numbering: 0-based in code (FaultSpec::sensor_index, row i of H, bit i of
// the fault masks); method.md Eq. 18 and all messages number sensors 1..n
// (sensor number = index + 1).
//
// Measurement of sensor i of one type, tick k (t_k = k / rate_hz):
//   1. y_i = (h_i + h_ma,i) . w_C + b_i + g_i + k_i * sigma * eps_i
//        h_ma,i = d1_i u_i + d2_i w_i (geometry.h), b_i the constant bias,
//        g_i the Gauss-Markov drift (off by default), eps_i ~ N(0,1) white,
//        k_i the product of active NoiseScale factors (1 if none).
//   2. z_i = (1 + sf_i + dsf_i) y_i + s_i + r_i (t_k - onset)
//        sf_i the drawn scale factor, dsf_i the sum of active ScaleFactor faults,
//        s_i / r_i the sums of active Step magnitudes / Ramp rates.
//      With no fault and no extras this is exactly Eq. 1:
//        Z = (I + H_sf)[(H + H_ma) w + b + eps].
//   Errors beyond Eq. 1 (each off by default; with all off the arithmetic is the
//   expression above, bit for bit). With u_i = (h_i + h_ma,i) . x_C the sensed input
//   and f_C the specific force at the IMU (case frame):
//   1'. y_i += k_g,i . f_C                                 (gyro g-sensitivity)
//            + c_i (T(t_k) - T_0)                          (temperature bias drift)
//        k_g,i a per-sensor 3-vector [rad/s per m/s^2] (gyros only);
//        T(t) - T_0 = dT (1 - exp(-t / tau)): first-order warm-up from power-on at
//        t = 0 to T_0 + dT, dT = temperature_rise_K, tau = warmup_time_constant_s;
//        c_i the bias temperature coefficient [U/K].
//   2'. z_i += (k2 |u_i| + (a / 2) sgn(u_i)) u_i          (scale-factor nonlinearity,
//                                                          asymmetry; sgn(0) = 0)
//        k2 [1/U] the quadratic coefficient, a [-] the asymmetry: the scale factor
//        for positive input minus that for negative input (positive input sees
//        1 + sf + a/2, negative 1 + sf - a/2). Both the same for every sensor of
//        a type (not drawn). The term acts on the sensed input u_i, not on the
//        bias or the noise.
//   3. Quantisation (quantum q > 0): the increment z_i dt is added to an
//      accumulator a_i; the output is the whole number of pulses
//      c = floor(a_i / q + 1/2), a_i -= c q, z_i = c q / dt (residual carry as in a
//      pulse-output IMU: sum of z dt tracks the sum of true increments within q/2).
//   4. Saturation: z_i is clamped to [-saturation, +saturation].
//   5. Output-replacing faults: Zero gives z_i = 0; otherwise Stuck gives the
//      output of the previous Sample() call (the last tick before onset). If the
//      Stuck fault is already active on the first call, it holds that call's
//      output from steps 1-4. Zero takes precedence over Stuck.
//
// Random streams (all from the constructor seed; kind = 0 gyro, 1 accel):
//   DeriveSeed(seed, 1 + kind, stream) with stream 1 bias, 2 scale factor,
//   3 misalignment, 4 white noise, 5 Gauss-Markov, 6 g-sensitivity (k_g,i: x, y, z
//   per sensor), 7 bias temperature coefficient. Each error draw and each noise
//   sequence is therefore unaffected by fixing other parameters, by faults, or by
//   the other sensor type. Draws use sensor order 0..n-1 (misalignment: d1_i then
//   d2_i per sensor); noise draws n deviates per Sample() call when sigma > 0.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "sensors/geometry.h"
#include "sensors/random.h"
#include "sensors/types.h"

namespace rocketsim::sensors {

// ---- Units --------------------------------------------------------------------
inline constexpr double kG0 = 9.80665;  ///< standard gravity [m/s^2]
inline constexpr double kDegToRad = std::numbers::pi / 180.0;
inline constexpr double kDegPerHourToRadPerS = kDegToRad / 3600.0;
inline constexpr double kArcsecToRad = kDegToRad / 3600.0;

/// Per-sample white-noise sigma at rate_hz from a density [unit/sqrt(s), i.e.
/// unit*s/sqrt(s) for an angle or velocity random walk]: sigma = N sqrt(rate_hz).
double NoiseSigmaFromDensity(double density_per_sqrt_s, double rate_hz);
/// Angle random walk [deg/sqrt(h)] -> [rad/sqrt(s)] (divide by 60 = sqrt(3600)).
double ArwDegPerSqrtHourToRadPerSqrtS(double arw_deg_sqrt_h);
/// Velocity random walk [m/s/sqrt(h)] -> [m/s/sqrt(s)].
double VrwMPerSPerSqrtHourToMPerSPerSqrtS(double vrw_m_s_sqrt_h);

// ---- Error parameters -----------------------------------------------------------
/// Error parameters of one sensor type. Units: "U" is rad/s for gyros and m/s^2 for
/// accelerometers. All sigmas are 1-sigma (the loader converts 3-sigma values).
/// Default-constructed: an ideal sensor (every error zero, every extra off).
struct SensorErrorParams {
  double bias_sigma = 0.0;              ///< constant bias b, per-run draw [U]
  double scale_factor_sigma = 0.0;      ///< scale-factor error, per-run draw [-]
  double misalignment_sigma_rad = 0.0;  ///< each of the 2 misalignment angles [rad]
  /// White noise eps: per-sample 1-sigma at the IMU rate [U] ...
  double noise_sigma = 0.0;
  /// ... or as a density [U sqrt(s)] (exclusive with noise_sigma > 0); converted
  /// with NoiseSigmaFromDensity at ImuConfig::rate_hz.
  std::optional<double> noise_density_per_sqrt_s;
  /// Fixed values instead of draws (size n; misalignment n x 2 [rad]).
  std::optional<VecN> fixed_bias;
  std::optional<VecN> fixed_scale_factor;
  std::optional<MatN2> fixed_misalignment_rad;
  /// First-order Gauss-Markov bias drift: stationary 1-sigma [U] and correlation
  /// time [s]; off when gm_sigma == 0. Exact discretisation
  /// g_k = phi g_{k-1} + gm_sigma sqrt(1 - phi^2) n_k, phi = exp(-dt / tau); the
  /// initial g_0 is drawn from the stationary distribution N(0, gm_sigma^2).
  double gm_sigma = 0.0;
  double gm_tau_s = 0.0;
  /// Output quantum per pulse [U s: rad or m/s]; 0 = off. See imu.h step 3.
  double quantum = 0.0;
  /// Output range [U]; +inf = off.
  double saturation = std::numeric_limits<double>::infinity();

  // ---- Errors beyond Eq. 1 (imu.h steps 1' and 2'), all off by default ----
  /// Gyro g-sensitivity: each case-frame component of k_g,i drawn N(0, sigma^2)
  /// [rad/s per m/s^2], or fixed rows (n x 3, case frame). Gyros only.
  double g_sensitivity_sigma = 0.0;
  std::optional<MatN3> fixed_g_sensitivity;
  /// Scale-factor nonlinearity k2 [1/U] and asymmetry a [-] (step 2').
  double scale_factor_nonlinearity = 0.0;
  double scale_factor_asymmetry = 0.0;
  /// Bias temperature coefficient c_i drawn N(0, sigma^2) [U/K], or fixed (size n).
  double bias_temperature_coeff_sigma = 0.0;
  std::optional<VecN> fixed_bias_temperature_coeff;
  /// Warm-up profile T(t) - T_0 = temperature_rise_K (1 - exp(-t / tau)) [K];
  /// tau = warmup_time_constant_s > 0 when the rise is not 0.
  double temperature_rise_K = 0.0;
  double warmup_time_constant_s = 0.0;
};

/// T(t) - T_0 [K] of the warm-up profile at t_s [s] since power-on (imu.h step 1').
double WarmupTemperatureRiseK(const SensorErrorParams& p, double t_s);

/// Table 1 of the paper in SI: bias 0.05 deg/h and 5e-5 g (1-sigma); scale factor
/// 5e-5 and misalignment 15 arcsec (3-sigma, so sigma = value / 3); noise
/// 0.01 deg/h and 5e-6 g (per-sample 1-sigma); g0 = 9.80665 m/s^2. Extras off.
SensorErrorParams PaperTable1Gyro();
SensorErrorParams PaperTable1Accel();

// ---- Faults ---------------------------------------------------------------------
enum class SensorKind : uint8_t { Gyro = 0, Accel = 1 };
enum class FaultType : uint8_t { Step, Ramp, Stuck, Zero, NoiseScale, ScaleFactor };
const char* ToString(SensorKind kind);  ///< "gyro" / "accel"
const char* ToString(FaultType type);   ///< "step", "ramp", "stuck", "zero", ...

/// One fault. Active on ticks k with onset_tick <= k < end_tick, where
/// onset_tick = FirstTickAtOrAfter(onset_s), end_tick = FirstTickAtOrAfter(end_s)
/// (so t_k >= onset_s and t_k < end_s, decided on integer ticks).
/// When a fault ends the sensor recovers (its contribution disappears).
struct FaultSpec {
  SensorKind kind = SensorKind::Gyro;
  int sensor_index = 0;  ///< 0-based (sensor number in Eq. 18 minus 1)
  FaultType type = FaultType::Step;
  double onset_s = 0.0;                                    ///< >= 0
  double end_s = std::numeric_limits<double>::infinity();  ///< > onset_s; inf = never
  /// Step: added output [U]. Ramp: drift rate [U/s], output += rate (t_k - onset_s).
  /// NoiseScale: factor k >= 0 on eps. ScaleFactor: added scale factor (> -1).
  /// Stuck, Zero: unused.
  double magnitude = 0.0;
};

/// Smallest tick k with k / rate_hz >= t_s, robust to round-off: t_s * rate_hz
/// within 1e-9 tick (1e-9 relative above 1 tick) of an integer k counts as k, so
/// e.g. 0.07 s at 100 Hz is tick 7. +inf gives INT64_MAX.
int64_t FirstTickAtOrAfter(double t_s, double rate_hz);

/// Capacity of ImuSample::transitions; ImuConfig::Validate rejects configurations
/// where more fault starts and ends than this fall on one tick.
inline constexpr int kMaxTransitionsPerTick = 32;

// ---- Configuration ----------------------------------------------------------------
/// Default-constructed: the paper's configuration (dodecahedron axes for both
/// types, case aligned with the body, 100 Hz, Table 1 errors, no faults).
struct ImuConfig {
  MatN3 gyro_axes = DodecahedronAxes();                    ///< unit rows, case frame C
  MatN3 accel_axes = DodecahedronAxes();                   ///< unit rows, case frame C
  Eigen::Matrix3d R_BC = Eigen::Matrix3d::Identity();      ///< C components -> B components
  Eigen::Vector3d position_B_m = Eigen::Vector3d::Zero();  ///< IMU location in B (lever arm)
  double rate_hz = 100.0;                                  ///< sample rate = simulation tick rate
  SensorErrorParams gyro = PaperTable1Gyro();
  SensorErrorParams accel = PaperTable1Accel();
  std::vector<FaultSpec> faults;
  double axis_unit_tol = kAxisUnitTol;

  /// "" if valid, else "<field>: <rule broken>" for the first problem found,
  /// e.g. "faults[2].sensor_index: 6 out of range for 6 accel sensors (0-based 0..5)".
  std::string Validate() const;
};

// ---- Outputs ------------------------------------------------------------------------
/// The per-run error values of one sensor type (for summary.json and for FDI
/// tests needing the true H_e = H_ma + H_sf H).
struct DrawnErrors {
  VecN bias;                    ///< b [U]
  VecN scale_factor;            ///< diagonal of H_sf [-]
  MatN2 misalignment_rad;       ///< (d1_i, d2_i) [rad]
  MatN3 H_ma;                   ///< misalignment matrix, case frame
  VecN gm_initial;              ///< Gauss-Markov drift at the first sample [U] (0 if off)
  double noise_sigma = 0;       ///< effective per-sample white-noise sigma [U]
  MatN3 g_sensitivity;          ///< k_g,i [U per m/s^2], case frame (0 if off)
  VecN bias_temperature_coeff;  ///< c_i [U/K] (0 if off)
};

struct FaultTransition {
  int fault_index = -1;  ///< index into ImuConfig::faults
  bool started = false;  ///< true: became active on this tick; false: ended
  SensorKind kind = SensorKind::Gyro;
  int sensor_index = 0;  ///< 0-based
  FaultType type = FaultType::Step;
};

struct ImuSample {
  int64_t tick = 0;
  double t_s = 0.0;               ///< tick / rate_hz
  VecN z_gyro;                    ///< gyro outputs [rad/s]
  VecN z_accel;                   ///< accelerometer outputs [m/s^2]
  uint32_t gyro_fault_mask = 0;   ///< bit i set: some fault active on gyro i
  uint32_t accel_fault_mask = 0;  ///< bit i set: some fault active on accel i
  /// Fault starts/ends on this tick (relative to the previous Sample() call):
  /// gyro faults first, then accel faults, each in ImuConfig::faults order.
  int num_transitions = 0;
  std::array<FaultTransition, kMaxTransitionsPerTick> transitions{};
};

/// One sensor type (gyros or accelerometers) of the IMU. Holds the drawn errors
/// and the state (Gauss-Markov drift, quantiser residuals, last outputs, fault
/// activity). Normally used through Imu.
class SensorChannel {
 public:
  /// config must be valid (Imu checks). seed: the Imu seed (streams see above).
  SensorChannel(SensorKind kind, const ImuConfig& config, uint64_t seed);

  /// Outputs for tick (strictly increasing between calls) given the truth x_B
  /// (rate or specific force in B) and the specific force f_B at the IMU (for the
  /// g-sensitivity; the accelerometers' x_B). Appends transitions to out.
  void Sample(int64_t tick, const Eigen::Vector3d& x_B, const Eigen::Vector3d& f_B, VecN& z,
              uint32_t& fault_mask, ImuSample& out);

  const DrawnErrors& errors() const { return errors_; }
  /// A fault added during the run (Imu::AddFault checked it); index as in ImuConfig::faults.
  void AddFault(int index, const FaultSpec& f);
  const MatN3& axes_case() const { return H_case_; }
  MatN3 axes_body() const;          ///< nominal H_B = H_C R_BC^T
  MatN3 error_matrix_body() const;  ///< H_e = (H_ma + H_sf H_C) R_BC^T

 private:
  struct Fault {
    int index;
    FaultSpec spec;
    int64_t onset_tick;
    int64_t end_tick;
    bool active = false;
    bool held_valid = false;
    double held = 0.0;
  };

  SensorKind kind_;
  int n_;
  double rate_hz_;
  double dt_;
  MatN3 H_case_;
  Eigen::Matrix3d R_BC_;
  SensorErrorParams params_;
  DrawnErrors errors_;
  std::array<Eigen::Vector3d, kMaxSensors> h_eff_B_{};  // rows of (H + H_ma) R_BC^T
  std::array<double, kMaxSensors> bias_{};
  std::array<double, kMaxSensors> one_plus_sf_{};
  std::array<double, kMaxSensors> gm_{};
  std::array<double, kMaxSensors> quant_acc_{};
  std::array<double, kMaxSensors> last_z_{};
  // Errors beyond Eq. 1 (extras_on_ false: the Eq. 1 arithmetic, bit for bit).
  void DrawExtras(uint64_t seed);
  double ExtraBias(int i, const Eigen::Vector3d& f_B, double dT_K) const;
  double ScaleNonlinearity(int i, const Eigen::Vector3d& x_B) const;
  bool extras_on_ = false;
  bool g_sens_on_ = false;
  bool temp_on_ = false;
  bool sf_nl_on_ = false;
  std::array<Eigen::Vector3d, kMaxSensors> g_sens_B_{};  // rows of k_g R_BC^T
  bool gm_on_ = false;
  double gm_phi_ = 0.0;
  double gm_drive_ = 0.0;  // gm_sigma sqrt(1 - phi^2)
  double noise_sigma_ = 0.0;
  bool has_last_ = false;
  bool has_stuck_ = false;  // last_z_ is only kept when a Stuck fault exists
  int64_t last_tick_ = 0;
  Rng noise_rng_;
  Rng gm_rng_;
  std::vector<Fault> faults_;  // faults of this kind only (sized at construction)
};

/// The redundant IMU: gyro and accelerometer channels sharing one configuration.
class Imu {
 public:
  /// Throws std::invalid_argument with ImuConfig::Validate()'s message if invalid.
  Imu(const ImuConfig& config, uint64_t seed);

  /// Outputs for tick k (t_k = k / rate_hz). Call once per tick with strictly
  /// increasing ticks (throws std::invalid_argument otherwise); a gap of m ticks
  /// propagates the Gauss-Markov drift over m dt. omega_IB_B [rad/s] and f_B
  /// [m/s^2] at the IMU location, averaged over the tick. Does not allocate.
  ImuSample Sample(int64_t tick, const Eigen::Vector3d& omega_IB_B_rad_s,
                   const Eigen::Vector3d& f_B_m_s2);
  void Sample(int64_t tick, const Eigen::Vector3d& omega_IB_B_rad_s,
              const Eigen::Vector3d& f_B_m_s2, ImuSample& out);

  const DrawnErrors& gyro_errors() const { return gyro_.errors(); }
  const DrawnErrors& accel_errors() const { return accel_.errors(); }
  const DrawnErrors& errors(SensorKind kind) const { return channel(kind).errors(); }
  /// Nominal (normalised) axes in B: H_C R_BC^T.
  MatN3 gyro_axes_body() const { return gyro_.axes_body(); }
  MatN3 accel_axes_body() const { return accel_.axes_body(); }
  MatN3 axes_body(SensorKind kind) const { return channel(kind).axes_body(); }
  /// True error matrix H_e = (H_ma + H_sf H_C) R_BC^T (method.md, first order).
  MatN3 error_matrix_body(SensorKind kind) const { return channel(kind).error_matrix_body(); }

  const ImuConfig& config() const { return config_; }
  double rate_hz() const { return config_.rate_hz; }
  /// Adds a fault during the run (appended to config().faults), before the sample of tick
  /// next_tick: throws std::invalid_argument with ImuConfig::Validate()'s message, or when
  /// the fault would start before next_tick.
  void AddFault(const FaultSpec& f, int64_t next_tick);

 private:
  const SensorChannel& channel(SensorKind kind) const {
    return kind == SensorKind::Gyro ? gyro_ : accel_;
  }
  static const ImuConfig& Checked(const ImuConfig& config);

  ImuConfig config_;
  SensorChannel gyro_;
  SensorChannel accel_;
  bool started_ = false;
  int64_t last_tick_ = 0;
};

}  // namespace rocketsim::sensors
