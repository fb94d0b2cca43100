// One FDI channel: the redundant sensors of one type (gyros OR accelerometers).
//
// Per tick (Update): the parity vector p of the trusted sensors, the compensated parity
// vector p* (Kalman compensation, fdi/compensator.h), the GLT statistics on both (always
// both computed and reported), the decision on the configured one with an m-of-N
// persistence rule, isolation and reconfiguration, and the fault-tolerant least-squares
// estimate from the sensors still trusted (for navigation).
//
// Units: the channel is unit-agnostic; z, noise_sigma, error_bias_sigma, the regressor and
// w_ls are all in the sensor's unit (SI: rad/s for gyros, m/s^2 for accelerometers). The
// statistics FD, FI, thresholds are dimensionless. Sensor indices are 0-based positions
// in the configured H.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fdi/compensator.h"
#include "fdi/model_residuals.h"
#include "fdi/types.h"

namespace rocketsim::fdi {

struct ChannelConfig {
  enum class Decide { Raw, Compensated };
  // Where the regressor w_hat of M_k comes from. Ls: the least-squares estimate from this
  // tick's trusted sensors (method.md Eq. 9). Truth (oracle upper bound) and Model (e.g.
  // the onboard dynamics model): supplied by the caller to Update() every tick.
  enum class RegressorSource { Ls, Truth, Model };

  MatN3 H;                                    // n x 3 unit sensor axes, body frame, 4<=n<=12
  double noise_sigma = 0.0;                   // per-sample 1-sigma noise, sensor units (> 0)
  double error_bias_sigma = 0.0;              // 1-sigma bias, sensor units (for P0)
  double error_scale_factor_sigma = 0.0;      // 1-sigma scale factor, dimensionless (for P0)
  double error_misalignment_sigma_rad = 0.0;  // 1-sigma per tilt component, rad (for P0)

  double pfa = 1e-6;                // per-sample false-alarm probability -> chi^2(n_t-3) quantile
  std::optional<double> threshold;  // explicit threshold on FD/FD*, all sizes (overrides pfa)
  int persistence_m = 1;            // alarm when >= m of the last N decision samples exceed
  int persistence_n = 1;            // 1 <= m <= N <= 64
  Decide decide = Decide::Compensated;
  RegressorSource regressor = RegressorSource::Ls;

  double process_noise_a = 0.0;  // variance per tick added to each A element (dimensionless^2)
  double process_noise_b = 0.0;  // variance per tick added to each b1 element (units^2)

  // Fault-absorption guard: skip the filter's measurement update while the innovation
  // statistic p*^T S^-1 p* (S = M P M^T + sigma^2 I; equal to FD* once the filter has
  // converged, but not inflated by an unconverged P, so the guard cannot lock the filter
  // out at start-up) exceeds the guard threshold: guard_threshold if given, else the
  // chi^2(n_t-3) quantile of guard_pfa.
  bool absorption_guard = false;
  double guard_pfa = 1e-3;
  std::optional<double> guard_threshold;

  // After an isolation: true -> reset the filter (e_hat = 0, P0 for the new size);
  // false -> transform it into the new parity basis (Compensator::Transform, exact).
  bool reset_on_reconfiguration = true;
  bool isolation_enabled = true;  // false: alarms only, never reconfigure
  // Compensated decisions are suppressed for this many ticks after every filter reset (the
  // start and each reset-reconfiguration) while the filter converges; FD* is still
  // reported. Raw decisions are never suppressed.
  int settle_ticks = 0;

  // false: no compensation filter at all, only with decide: Raw (a plain GLT). FD*, p*,
  // FI*, e_hat_norm and the innovation statistic are then NaN and alarm_comp never rises.
  // For Monte Carlo's raw configurations, whose filter would be computed and never used.
  bool compensate = true;

  // Sensors (0-based) excluded from the start, as ExcludeSensor would: known bad before the
  // flight. At least 3 must remain.
  std::vector<int> excluded_at_start;

  // Analytic redundancy (fdi/model_residuals.h): decisions of the onboard model's residuals
  // where parity runs out. The channel itself only offers IsolateExternal(); the caller
  // (flight/fdi_loop.h) runs the residual test. Off by default.
  ModelResidualConfig analytic;

  // Empty if valid, else "ChannelConfig.<field>: <rule broken> (got <value>)" for the first
  // broken rule.
  std::string Validate() const;
};

enum class ChannelState {
  Nominal,       // all configured sensors trusted, >= 5: detect and isolate
  Reconfigured,  // sensors isolated/excluded, still >= 5 trusted: detect and isolate
  DetectOnly,    // exactly 4 trusted: detection only (an alarm cannot be isolated)
  NoRedundancy,  // < 4 trusted: no parity relation left, statistics NaN, no alarms
};

const char* ToString(ChannelState s);

struct ChannelOutput {
  int64_t tick = -1;  // Update() calls since construction, 0-based
  // Trusted set and state AFTER this tick's decision.
  int n_trusted = 0;
  uint32_t trusted_mask = 0;  // bit j set: sensor j trusted
  ChannelState state = ChannelState::Nominal;
  // Statistics of this tick, computed on the sensors trusted at its START (length m = n_t - 3;
  // empty and NaN in NoRedundancy).
  VecN p, p_star;               // sensor units
  double fd = 0, fd_star = 0;   // |p|^2/sigma^2, |p*|^2/sigma^2
  double fd_star_innov = 0;     // p*^T S^-1 p* (what the absorption guard tests)
  double threshold = 0;         // threshold used this tick (for the start-of-tick size)
  VecN fi, fi_star;             // length n (all configured sensors); NaN if not trusted
  bool alarm_raw = false;       // fd > threshold
  bool alarm_comp = false;      // fd_star > threshold
  bool alarm = false;           // decision after persistence (and settling)
  bool settling = false;        // compensated decisions suppressed this tick
  bool filter_updated = false;  // false: measurement update skipped (guard or isolation)
  int isolated_sensor = -1;     // sensor isolated this tick, else -1
  bool reconfigured = false;    // trusted set changed this tick
  double e_hat_norm = 0;        // |e_hat| after this tick
  Eigen::Vector3d w_regressor = Eigen::Vector3d::Zero();  // the w_hat used in M_k
  // Fault-tolerant LS estimate from the sensors trusted after this tick's decision
  // (NaN if fewer than 3 remain).
  Eigen::Vector3d w_ls = Eigen::Vector3d::Zero();
};

class Channel {
 public:
  // Throws std::invalid_argument carrying Validate()'s message.
  explicit Channel(const ChannelConfig& config);

  // z: all n configured sensor outputs (entries of untrusted sensors are ignored).
  // external_regressor: required (non-null) when config.regressor != Ls, ignored otherwise.
  // No heap allocation. Throws std::invalid_argument on a wrong z size or a missing regressor.
  const ChannelOutput& Update(const VecN& z, const Eigen::Vector3d* external_regressor = nullptr);

  // LS estimate (H_t^T H_t)^-1 H_t^T z_t from the currently trusted sensors (NaN if < 3).
  Eigen::Vector3d EstimateLs(const VecN& z) const;
  // The same for the last z given to Update(), i.e. output().w_ls.
  Eigen::Vector3d EstimateLs() const { return out_.w_ls; }

  // External exclusion (e.g. a built-in-test failure): drops sensor j as an isolation
  // would, and may go below 4 sensors (NoRedundancy). No-op if j is already excluded.
  void ExcludeSensor(int j);
  // Isolation decided outside the parity test (e.g. by the model residuals) on the tick just
  // updated, z its sensor outputs: drops sensor j as Update's isolation would (down to 2
  // trusted sensors; the LS estimate is then NaN) and rewrites output()'s isolated_sensor,
  // reconfigured, w_ls, trusted set and state. Throws std::invalid_argument if j is not
  // trusted or fewer than 3 are.
  void IsolateExternal(int j, const VecN& z);

  const ChannelConfig& config() const { return cfg_; }
  const ChannelOutput& output() const { return out_; }
  int n_sensors() const { return n_; }
  int n_trusted() const { return nt_; }
  uint32_t trusted_mask() const;
  ChannelState state() const;
  // Trusted sensor indices (ascending), n_trusted() of them; the columns of V follow them.
  const int* trusted() const { return idx_; }
  const MatPN& V() const { return V_; }  // (n_t - 3) x n_t, valid if n_t >= 4
  const Compensator& compensator() const { return comp_; }
  double threshold() const;  // current detection threshold (NaN if n_t < 4)

 private:
  void Rebuild();    // V, G, thresholds for the current trusted set
  void Drop(int j);  // remove sensor j from the trusted set, rebuild, reset or transform
  CompensatorParams Params() const;

  ChannelConfig cfg_;
  int n_ = 0;
  int nt_ = 0;
  int idx_[kMaxSensors] = {};
  MatN3 Ht_;
  MatPN V_;
  Mat3N G_;
  Compensator comp_;
  double thr_[kMaxParity + 1] = {};    // by dof
  double guard_[kMaxParity + 1] = {};  // by dof
  uint64_t history_ = 0;
  int64_t since_reset_ = 0;
  int64_t tick_ = 0;
  ChannelOutput out_;
};

}  // namespace rocketsim::fdi
