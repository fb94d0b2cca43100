#include "fdi/channel.h"

#include <Eigen/LU>
#include <bit>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "fdi/glt.h"
#include "fdi/parity.h"

namespace rocketsim::fdi {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Broken(const char* field, const char* rule, double value) {
  std::ostringstream os;
  os << "ChannelConfig." << field << ": " << rule << " (got " << value << ")";
  return os.str();
}

bool FiniteNonNeg(double x) { return std::isfinite(x) && x >= 0.0; }

}  // namespace

const char* ToString(ChannelState s) {
  switch (s) {
    case ChannelState::Nominal:
      return "nominal";
    case ChannelState::Reconfigured:
      return "reconfigured";
    case ChannelState::DetectOnly:
      return "detect_only";
    case ChannelState::NoRedundancy:
      return "no_redundancy";
  }
  return "?";
}

std::string ChannelConfig::Validate() const {
  const int n = static_cast<int>(H.rows());
  if (n < 4 || n > kMaxSensors) return Broken("H", "needs 4 <= rows <= 12", n);
  for (int i = 0; i < n; ++i) {
    const double nr = H.row(i).norm();
    if (!std::isfinite(nr) || std::abs(nr - 1.0) > 1e-9) {
      std::ostringstream os;
      os << "ChannelConfig.H: row " << i << " must be a unit vector (got norm " << nr << ")";
      return os.str();
    }
  }
  for (std::size_t k = 0; k < excluded_at_start.size(); ++k) {
    const int j = excluded_at_start[k];
    if (j < 0 || j >= n) return Broken("excluded_at_start", "needs sensor indices in [0, n)", j);
    for (std::size_t l = 0; l < k; ++l) {
      if (excluded_at_start[l] == j) return Broken("excluded_at_start", "lists a sensor twice", j);
    }
  }
  if (n - static_cast<int>(excluded_at_start.size()) < 3) {
    return Broken("excluded_at_start", "must leave at least 3 sensors",
                  static_cast<int>(excluded_at_start.size()));
  }
  const Eigen::Matrix3d HtH = H.transpose() * H;
  if (!(std::abs(HtH.determinant()) > 1e-10)) {
    return Broken("H", "sensor axes must span 3-D (det(H^T H) > 1e-10)", HtH.determinant());
  }
  if (!(std::isfinite(noise_sigma) && noise_sigma > 0.0))
    return Broken("noise_sigma", "must be finite and > 0", noise_sigma);
  if (!FiniteNonNeg(error_bias_sigma))
    return Broken("error_bias_sigma", "must be finite and >= 0", error_bias_sigma);
  if (!FiniteNonNeg(error_scale_factor_sigma))
    return Broken("error_scale_factor_sigma", "must be finite and >= 0", error_scale_factor_sigma);
  if (!FiniteNonNeg(error_misalignment_sigma_rad))
    return Broken("error_misalignment_sigma_rad", "must be finite and >= 0",
                  error_misalignment_sigma_rad);
  if (!threshold && !(pfa > 0.0 && pfa < 1.0)) return Broken("pfa", "must be in (0, 1)", pfa);
  if (threshold && !(std::isfinite(*threshold) && *threshold > 0.0))
    return Broken("threshold", "must be finite and > 0", *threshold);
  if (!(persistence_n >= 1 && persistence_n <= 64))
    return Broken("persistence_n", "must be in [1, 64]", persistence_n);
  if (!(persistence_m >= 1 && persistence_m <= persistence_n))
    return Broken("persistence_m", "must be in [1, persistence_n]", persistence_m);
  if (!FiniteNonNeg(process_noise_a))
    return Broken("process_noise_a", "must be finite and >= 0", process_noise_a);
  if (!FiniteNonNeg(process_noise_b))
    return Broken("process_noise_b", "must be finite and >= 0", process_noise_b);
  if (absorption_guard && !guard_threshold && !(guard_pfa > 0.0 && guard_pfa < 1.0))
    return Broken("guard_pfa", "must be in (0, 1)", guard_pfa);
  if (guard_threshold && !(std::isfinite(*guard_threshold) && *guard_threshold > 0.0))
    return Broken("guard_threshold", "must be finite and > 0", *guard_threshold);
  if (settle_ticks < 0) return Broken("settle_ticks", "must be >= 0", settle_ticks);
  if (std::string a = analytic.Validate(); !a.empty()) return "ChannelConfig.analytic: " + a;
  if (!compensate && decide != Decide::Raw) {
    return "ChannelConfig.compensate: false needs decide: raw (got decide: compensated)";
  }
  return {};
}

Channel::Channel(const ChannelConfig& config) : cfg_(config) {
  const std::string err = cfg_.Validate();
  if (!err.empty()) throw std::invalid_argument(err);
  n_ = static_cast<int>(cfg_.H.rows());
  nt_ = n_;
  for (int i = 0; i < n_; ++i) idx_[i] = i;
  for (int dof = 1; dof <= n_ - 3; ++dof) {
    thr_[dof] = cfg_.threshold ? *cfg_.threshold : ChiSquareThreshold(dof, cfg_.pfa);
    guard_[dof] = cfg_.guard_threshold    ? *cfg_.guard_threshold
                  : cfg_.absorption_guard ? ChiSquareThreshold(dof, cfg_.guard_pfa)
                                          : std::numeric_limits<double>::infinity();
  }
  Rebuild();
  if (cfg_.compensate) comp_.Reset(Ht_, V_, Params());
  out_.n_trusted = nt_;
  out_.trusted_mask = trusted_mask();
  out_.state = state();
  out_.fi = VecN::Constant(n_, kNaN);
  out_.fi_star = VecN::Constant(n_, kNaN);
  for (const int j : cfg_.excluded_at_start) ExcludeSensor(j);
  // The filter starts from its prior for the reduced set (as after a reset isolation).
  if (!cfg_.excluded_at_start.empty() && cfg_.compensate && nt_ >= 4)
    comp_.Reset(Ht_, V_, Params());
}

CompensatorParams Channel::Params() const {
  CompensatorParams p;
  p.noise_sigma = cfg_.noise_sigma;
  p.bias_sigma = cfg_.error_bias_sigma;
  p.scale_factor_sigma = cfg_.error_scale_factor_sigma;
  p.misalignment_sigma_rad = cfg_.error_misalignment_sigma_rad;
  p.process_noise_a = cfg_.process_noise_a;
  p.process_noise_b = cfg_.process_noise_b;
  return p;
}

uint32_t Channel::trusted_mask() const {
  uint32_t mask = 0;
  for (int i = 0; i < nt_; ++i) mask |= 1u << idx_[i];
  return mask;
}

ChannelState Channel::state() const {
  if (nt_ < 4) return ChannelState::NoRedundancy;
  if (nt_ == 4) return ChannelState::DetectOnly;
  return nt_ == n_ ? ChannelState::Nominal : ChannelState::Reconfigured;
}

double Channel::threshold() const { return nt_ >= 4 ? thr_[nt_ - 3] : kNaN; }

void Channel::Rebuild() {
  Ht_ = SelectRows(cfg_.H, idx_, nt_);
  if (nt_ >= 4) {
    V_ = ParityMatrix(Ht_);
  } else {
    V_.resize(0, nt_);
  }
  if (nt_ >= 3) {
    G_ = LeastSquaresMatrix(Ht_);
  } else {
    G_.resize(3, 0);
  }
}

void Channel::Drop(int j) {
  int pos = -1;
  for (int i = 0; i < nt_; ++i) {
    if (idx_[i] == j) pos = i;
  }
  if (pos < 0) return;
  const MatPN V_old = V_;
  const int nt_old = nt_;
  for (int i = pos; i + 1 < nt_; ++i) idx_[i] = idx_[i + 1];
  --nt_;
  Rebuild();
  history_ = 0;
  if (nt_ < 4 || !cfg_.compensate) return;  // no filter without parity, or none at all
  if (cfg_.reset_on_reconfiguration || nt_old < 4) {
    comp_.Reset(Ht_, V_, Params());
    since_reset_ = 0;
  } else {
    // T = V'_pad V_old^T, V'_pad = V_new with a zero column inserted at the dropped position.
    const int mn = nt_ - 3;
    const int mo = nt_old - 3;
    MatPP T = MatPP::Zero(mn, mo);
    for (int k = 0, kn = 0; k < nt_old; ++k) {
      if (k == pos) continue;
      T += V_.col(kn) * V_old.col(k).transpose();
      ++kn;
    }
    comp_.Transform(T);
  }
}

void Channel::ExcludeSensor(int j) {
  if (j < 0 || j >= n_) throw std::invalid_argument("Channel::ExcludeSensor: no such sensor");
  Drop(j);
  out_.n_trusted = nt_;
  out_.trusted_mask = trusted_mask();
  out_.state = state();
}

void Channel::IsolateExternal(int j, const VecN& z) {
  if (j < 0 || j >= n_ || !((trusted_mask() >> j) & 1u))
    throw std::invalid_argument("Channel::IsolateExternal: sensor not trusted");
  if (nt_ < 3) throw std::invalid_argument("Channel::IsolateExternal: fewer than 3 trusted");
  Drop(j);
  out_.isolated_sensor = j;
  out_.reconfigured = true;
  out_.w_ls = EstimateLs(z);
  out_.e_hat_norm = nt_ >= 4 && cfg_.compensate ? comp_.e_hat().norm() : kNaN;
  out_.n_trusted = nt_;
  out_.trusted_mask = trusted_mask();
  out_.state = state();
}

Eigen::Vector3d Channel::EstimateLs(const VecN& z) const {
  if (nt_ < 3) return Eigen::Vector3d::Constant(kNaN);
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  for (int i = 0; i < nt_; ++i) w += G_.col(i) * z(idx_[i]);
  return w;
}

const ChannelOutput& Channel::Update(const VecN& z, const Eigen::Vector3d* external_regressor) {
  if (z.size() != n_) throw std::invalid_argument("Channel::Update: z must have n entries");
  if (cfg_.regressor != ChannelConfig::RegressorSource::Ls && external_regressor == nullptr) {
    throw std::invalid_argument("Channel::Update: regressor source needs an external regressor");
  }
  ChannelOutput& o = out_;
  o.tick = tick_++;
  o.isolated_sensor = -1;
  o.reconfigured = false;
  o.alarm = o.alarm_raw = o.alarm_comp = false;
  o.settling = false;
  o.filter_updated = false;
  o.fi.setConstant(n_, kNaN);
  o.fi_star.setConstant(n_, kNaN);

  if (nt_ < 4) {
    o.p.resize(0);
    o.p_star.resize(0);
    o.fd = o.fd_star = o.fd_star_innov = o.threshold = kNaN;
    o.w_ls = EstimateLs(z);
    o.w_regressor = external_regressor ? *external_regressor : o.w_ls;
    o.e_hat_norm = kNaN;
    o.n_trusted = nt_;
    o.trusted_mask = trusted_mask();
    o.state = state();
    return o;
  }

  const int m = nt_ - 3;
  VecN zt(nt_);
  for (int i = 0; i < nt_; ++i) zt(i) = z(idx_[i]);
  Eigen::Vector3d w_ls = Eigen::Vector3d::Zero();
  o.p.setZero(m);
  for (int i = 0; i < nt_; ++i) {
    w_ls += G_.col(i) * zt(i);
    o.p += V_.col(i) * zt(i);
  }
  o.w_regressor = cfg_.regressor == ChannelConfig::RegressorSource::Ls ? w_ls : *external_regressor;

  // Parity, compensation (prior), statistics.
  if (cfg_.compensate) {
    o.fd_star_innov = comp_.Predict(o.p, o.w_regressor, &o.p_star);
  } else {
    o.p_star.setConstant(m, kNaN);
    o.fd_star_innov = kNaN;
  }
  const double sigma = cfg_.noise_sigma;
  o.fd = DetectionStatistic(o.p, sigma);
  o.fd_star = DetectionStatistic(o.p_star, sigma);
  const double s2 = sigma * sigma;
  for (int i = 0; i < nt_; ++i) {
    const double vv = V_.col(i).squaredNorm();
    const double a = V_.col(i).dot(o.p);
    const double b = V_.col(i).dot(o.p_star);
    o.fi(idx_[i]) = a * a / (s2 * vv);
    o.fi_star(idx_[i]) = b * b / (s2 * vv);
  }
  o.threshold = thr_[m];
  o.alarm_raw = o.fd > o.threshold;
  o.alarm_comp = o.fd_star > o.threshold;

  // Decision with persistence.
  const bool compensated = cfg_.decide == ChannelConfig::Decide::Compensated;
  o.settling = compensated && since_reset_ < cfg_.settle_ticks;
  const bool sample = compensated ? (o.alarm_comp && !o.settling) : o.alarm_raw;
  const uint64_t window =
      cfg_.persistence_n >= 64 ? ~uint64_t{0} : ((uint64_t{1} << cfg_.persistence_n) - 1);
  history_ = ((history_ << 1) | (sample ? 1u : 0u)) & window;
  o.alarm = std::popcount(history_) >= cfg_.persistence_m;

  // Isolation (the faulty sample is not fed to the filter), else the filter update.
  int isolate = -1;
  if (o.alarm && cfg_.isolation_enabled && nt_ >= 5) {
    isolate = ArgMax(compensated ? o.fi_star : o.fi);
  }
  ++since_reset_;
  if (isolate < 0 && cfg_.compensate) {
    const bool frozen = cfg_.absorption_guard && o.fd_star_innov > guard_[m];
    if (!frozen) {
      comp_.Correct();
      o.filter_updated = true;
    }
  } else if (isolate >= 0) {
    Drop(isolate);
    o.isolated_sensor = isolate;
    o.reconfigured = true;
  }

  o.w_ls = isolate < 0 ? w_ls : EstimateLs(z);
  o.e_hat_norm = nt_ >= 4 && cfg_.compensate ? comp_.e_hat().norm() : kNaN;
  o.n_trusted = nt_;
  o.trusted_mask = trusted_mask();
  o.state = state();
  return o;
}

}  // namespace rocketsim::fdi
