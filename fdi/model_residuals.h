// Analytic redundancy: the onboard dynamics model's prediction used as a further "sensor"
// of one FDI channel, where the parity relations run out (4 trusted sensors: parity detects
// but cannot isolate; 3: no parity at all).
//
// Residuals. Per tick k and configured sensor j (unit axis h_j, body frame):
//   r_j(k) = z_j(k) - h_j^T x_pred(k)                                  [sensor units]
// with x_pred the model's interval-average prediction of the tick (gnc/onboard_model.h:
// w_pred in rad/s for gyros, f_pred in m/s^2 for accelerometers).
// Windowed mean over the last N ticks (fewer, n_k = min(k+1, N), right after the start):
//   rbar_j = (1/n_k) sum_{i<n_k} r_j(k-i)
// Its predicted standard deviation splits the residual into white sensor noise (sigma_n,
// per sample, averages down) and model error (sigma_m, slowly varying over a window of
// a tenth of a second, so it does NOT average down; it also carries the sensor errors
// beyond white noise, i.e. bias, scale factor and misalignment, which the onboard model
// cannot know):
//   s^2 = sigma_n^2 / n_k + sigma_m^2,   nu_j = rbar_j / s   (dimensionless, ~N(0,1) under H0)
// The windowed GLT statistic of a bias in sensor j is T_j = nu_j^2 ~ chi^2(1) under H0, and
// the per-sample, per-sensor false-alarm probability pfa gives the threshold
//   lambda = F^-1_{chi^2(1)}(1 - pfa) = (Phi^-1(1 - pfa/2))^2.
// sigma_m is an empirical per-channel constant (a configuration key), measured on dispersed
// fault-free flights (docs/verification/analytic_redundancy.md).
//
// Decisions (Decide): among the trusted sensors, the one with the largest T_j is isolated if
// it stands out: T_best > lambda and T_second <= lambda (separation rule). Otherwise, with
// T_best > lambda the decision is "undecided" (more than one sensor disagrees with the
// model: model error, not one sensor); with T_best <= lambda there is nothing to decide.
//
// The anchor. The model's rate is anchored to the fault-tolerant estimate with time scale
// tau (~2 s), so a fault on a trusted sensor leaks into x_pred and, with 3 sensors (the LS
// fit is exact), removes itself from the residuals after a few tau. The window (N / rate,
// 0.1 s by default) is much faster than tau. At 4 sensors, while the parity alarm is up
// and the model has not decided, the caller holds the anchor of the channel
// (flight/fdi_loop.h), for at most hold_ticks: a held model coasts on its own equations
// and drifts away from the vehicle (a 0.5 deg/s gyro step held 29 s at 4 sensors drifted
// the model until a good sensor stood out), so past the hold the decision stays
// "undecided" and the anchor resumes. At 3 sensors there is no parity to say a fault is
// present and the anchor is not held (holding it whenever a T_j rose above the hold level
// lambda_hold, the chi^2(1) quantile of kModelHoldPfa, made the model drift into false
// isolations at staging); there Hold() (T_j above lambda_hold) only opens the pending
// episode within whose first hold_ticks the model may decide.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fdi/types.h"

namespace rocketsim::fdi {

struct ModelResidualConfig {
  enum class Mode { Off, Isolate, DetectAndIsolate };
  Mode mode = Mode::Off;
  double model_sigma = 0.0;  // sigma_m, sensor units (> 0 when on)
  int window_ticks = 10;     // N in [1, 100000]
  double pfa = 1e-3;         // per-sample, per-sensor false-alarm probability, (0, 1)
  int hold_ticks = 200;      // longest anchor hold of a pending decision, ticks (>= 0)
  // Empty if valid, else "ModelResidualConfig.<field>: <rule> (got <value>)".
  std::string Validate() const;
};

const char* ToString(ModelResidualConfig::Mode m);

// Decision outcome of one tick (the decided_by column codes).
enum class DecidedBy { None = 0, Parity = 1, Model = 2, Undecided = 3 };

inline constexpr double kModelHoldPfa = 1e-2;  // pfa_hold of the anchor hold

class ModelResiduals {
 public:
  // H: n x 3 unit sensor axes; noise_sigma: sigma_n per sample, sensor units.
  ModelResiduals(const MatN3& H, double noise_sigma, const ModelResidualConfig& config);

  // One tick: all n sensor outputs and the model's prediction. No heap allocation.
  void Update(const VecN& z, const Eigen::Vector3d& x_pred);

  // Separation rule above over the sensors in trusted_mask: the sensor to isolate (0-based)
  // or -1; *undecided set when some T_j exceeds lambda but the rule fails.
  int Decide(std::uint32_t trusted_mask, bool* undecided) const;
  // Max T_j over the trusted sensors (NaN if none).
  double MaxStatistic(std::uint32_t trusted_mask) const;
  bool Alarm(std::uint32_t trusted_mask) const { return MaxStatistic(trusted_mask) > lambda_; }
  bool Hold(std::uint32_t trusted_mask) const { return MaxStatistic(trusted_mask) > hold_; }

  const VecN& residual() const { return r_; }     // r_j this tick, sensor units
  const VecN& normalised() const { return nu_; }  // nu_j
  const VecN& statistic() const { return T_; }    // T_j
  double threshold() const { return lambda_; }
  double hold_threshold() const { return hold_; }
  const ModelResidualConfig& config() const { return cfg_; }

 private:
  ModelResidualConfig cfg_;
  MatN3 H_;
  double sn2_ = 0.0, sm2_ = 0.0;
  double lambda_ = 0.0, hold_ = 0.0;
  int n_ = 0;
  std::vector<double> ring_;  // the last N residuals, N x n, allocated once
  VecN sum_, r_, nu_, T_;
  int head_ = 0, count_ = 0;
};

}  // namespace rocketsim::fdi
