#include "fdi/model_residuals.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "fdi/glt.h"

namespace rocketsim::fdi {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

const char* ToString(ModelResidualConfig::Mode m) {
  switch (m) {
    case ModelResidualConfig::Mode::Off:
      return "off";
    case ModelResidualConfig::Mode::Isolate:
      return "isolate";
    case ModelResidualConfig::Mode::DetectAndIsolate:
      return "detect_and_isolate";
  }
  return "?";
}

std::string ModelResidualConfig::Validate() const {
  std::ostringstream os;
  if (mode == Mode::Off) return {};
  if (!(std::isfinite(model_sigma) && model_sigma > 0.0)) {
    os << "ModelResidualConfig.model_sigma: must be finite and > 0 (got " << model_sigma << ")";
  } else if (window_ticks < 1 || window_ticks > 100000) {
    os << "ModelResidualConfig.window_ticks: must be in [1, 100000] (got " << window_ticks << ")";
  } else if (!(pfa > 0.0 && pfa < 1.0)) {
    os << "ModelResidualConfig.pfa: must be in (0, 1) (got " << pfa << ")";
  } else if (hold_ticks < 0) {
    os << "ModelResidualConfig.hold_ticks: must be >= 0 (got " << hold_ticks << ")";
  }
  return os.str();
}

ModelResiduals::ModelResiduals(const MatN3& H, double noise_sigma,
                               const ModelResidualConfig& config)
    : cfg_(config), H_(H), n_(static_cast<int>(H.rows())) {
  const std::string err = cfg_.Validate();
  if (!err.empty()) throw std::invalid_argument(err);
  sn2_ = noise_sigma * noise_sigma;
  sm2_ = cfg_.model_sigma * cfg_.model_sigma;
  lambda_ = ChiSquareThreshold(1, cfg_.pfa);
  hold_ = ChiSquareThreshold(1, kModelHoldPfa);
  ring_.assign(static_cast<std::size_t>(n_) * static_cast<std::size_t>(cfg_.window_ticks), 0.0);
  sum_ = VecN::Zero(n_);
  r_ = nu_ = T_ = VecN::Constant(n_, kNaN);
}

void ModelResiduals::Update(const VecN& z, const Eigen::Vector3d& x_pred) {
  if (z.size() != n_) throw std::invalid_argument("ModelResiduals::Update: z must have n entries");
  const int N = cfg_.window_ticks;
  double* slot = ring_.data() + static_cast<std::size_t>(head_) * static_cast<std::size_t>(n_);
  if (count_ < N) ++count_;
  for (int j = 0; j < n_; ++j) {
    r_(j) = z(j) - H_.row(j).dot(x_pred);
    // A non-finite sample (no prediction) would poison the running sum: count it as 0.
    const double r = std::isfinite(r_(j)) ? r_(j) : 0.0;
    sum_(j) += r - slot[j];
    slot[j] = r;
  }
  head_ = (head_ + 1) % N;
  const double s = std::sqrt(sn2_ / count_ + sm2_);
  for (int j = 0; j < n_; ++j) {
    nu_(j) = sum_(j) / count_ / s;
    T_(j) = nu_(j) * nu_(j);
  }
}

double ModelResiduals::MaxStatistic(std::uint32_t trusted_mask) const {
  double best = kNaN;
  for (int j = 0; j < n_; ++j) {
    if (((trusted_mask >> j) & 1u) && !(T_(j) <= best)) best = T_(j);
  }
  return best;
}

int ModelResiduals::Decide(std::uint32_t trusted_mask, bool* undecided) const {
  int best = -1;
  double t1 = -1.0, t2 = -1.0;  // largest and runner-up T_j
  for (int j = 0; j < n_; ++j) {
    if (!((trusted_mask >> j) & 1u) || !std::isfinite(T_(j))) continue;
    if (T_(j) > t1) {
      t2 = t1;
      t1 = T_(j);
      best = j;
    } else if (T_(j) > t2) {
      t2 = T_(j);
    }
  }
  const bool alarm = t1 > lambda_;
  const bool separated = alarm && t2 <= lambda_;
  if (undecided) *undecided = alarm && !separated;
  return separated ? best : -1;
}

}  // namespace rocketsim::fdi
