#include "fdi/compensator.h"

#include <cmath>
#include <stdexcept>

namespace rocketsim::fdi {
namespace {

// In-place lower Cholesky factor of a small SPD matrix S (m <= kMaxParity).
void Cholesky(MatPP* S) {
  MatPP& L = *S;
  const int m = static_cast<int>(L.rows());
  for (int j = 0; j < m; ++j) {
    double d = L(j, j);
    for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    if (!(d > 0.0)) throw std::runtime_error("Compensator: innovation covariance not positive");
    d = std::sqrt(d);
    L(j, j) = d;
    for (int i = j + 1; i < m; ++i) {
      double s = L(i, j);
      for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s / d;
    }
    for (int i = 0; i < j; ++i) L(i, j) = 0.0;
  }
}

// x <- L^-1 x (forward substitution), x of length m.
template <typename Vec>
void ForwardSolve(const MatPP& L, Vec&& x) {
  const int m = static_cast<int>(L.rows());
  for (int i = 0; i < m; ++i) {
    double s = x(i);
    for (int k = 0; k < i; ++k) s -= L(i, k) * x(k);
    x(i) = s / L(i, i);
  }
}

}  // namespace

MatS Compensator::InitialCovariance(const MatN3& H, const MatPN& V,
                                    const CompensatorParams& params) {
  const int m = static_cast<int>(V.rows());
  const int n = static_cast<int>(V.cols());
  if (H.rows() != n) throw std::invalid_argument("Compensator: H and V sizes differ");
  const double sma2 = params.misalignment_sigma_rad * params.misalignment_sigma_rad;
  const double ssf2 = params.scale_factor_sigma * params.scale_factor_sigma;
  const double sb2 = params.bias_sigma * params.bias_sigma;
  MatS P = MatS::Zero(4 * m, 4 * m);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d h = H.row(i).transpose();
    const Eigen::Vector3d hu = h / h.norm();
    // The outer products are evaluated on their own (Eigen would otherwise fold the scalar
    // into one factor), so C(c, d) and C(d, c) are the same operations: P0 is then exactly
    // symmetric, which the update relies on.
    const Eigen::Matrix3d uu = hu * hu.transpose();
    const Eigen::Matrix3d hh = h * h.transpose();
    const Eigen::Matrix3d C = sma2 * (Eigen::Matrix3d::Identity() - uu) + ssf2 * hh;
    for (int r = 0; r < m; ++r) {
      for (int s = 0; s < m; ++s) {
        P.block<3, 3>(3 * r, 3 * s) += V(r, i) * V(s, i) * C;
      }
    }
  }
  P.block(3 * m, 3 * m, m, m).diagonal().setConstant(sb2);
  return P;
}

void Compensator::Reset(const MatN3& H, const MatPN& V, const CompensatorParams& params) {
  if (!(params.noise_sigma > 0.0)) throw std::invalid_argument("Compensator: noise_sigma <= 0");
  params_ = params;
  m_ = static_cast<int>(V.rows());
  e_ = VecS::Zero(4 * m_);
  P_ = InitialCovariance(H, V, params);
  predicted_ = false;
}

void Compensator::Transform(const MatPP& T) {
  const int mo = m_;
  const int mn = static_cast<int>(T.rows());
  if (T.cols() != mo) throw std::invalid_argument("Compensator::Transform: T has wrong width");
  // Tf = blockdiag(T (x) I_3, T), 4mn x 4mo.
  MatS Tf = MatS::Zero(4 * mn, 4 * mo);
  for (int r = 0; r < mn; ++r) {
    for (int s = 0; s < mo; ++s) {
      Tf.block<3, 3>(3 * r, 3 * s).diagonal().setConstant(T(r, s));
      Tf(3 * mn + r, 3 * mo + s) = T(r, s);
    }
  }
  VecS e = Tf * e_;
  MatS TP = Tf * P_;
  MatS P = TP * Tf.transpose();
  e_ = e;
  P_ = 0.5 * (P + P.transpose());
  m_ = mn;
  predicted_ = false;
}

namespace {

// The update kernels, written once for a compile-time parity dimension M (Eigen::Dynamic:
// the run-time m). The fixed sizes let the compiler unroll and vectorise the 4m x 4m loops;
// every element is computed by the same operations in the same order for any M, so the
// fixed and dynamic instances give bit-identical results.
template <int M>
struct Kernels {
  static constexpr int kS = M == Eigen::Dynamic ? Eigen::Dynamic : 4 * M;
  using P = Eigen::Map<Eigen::Matrix<double, kS, kS>>;
  using E = Eigen::Map<Eigen::Matrix<double, kS, 1>>;
  using W = Eigen::Map<Eigen::Matrix<double, kS, M>>;

  // P M^T (column r = P(:, 3r:3r+3) w + P(:, 3m + r)) into pmt, and the lower triangle of
  // S = M P M^T + s2 I into L.
  static void Gain(double* p_data, double* pmt_data, MatPP* L, const Eigen::Vector3d& w, double s2,
                   int m) {
    const int ns = 4 * m;
    const P Pm(p_data, ns, ns);
    W PMt(pmt_data, ns, m);
    for (int r = 0; r < m; ++r) {
      PMt.col(r) = Pm.col(3 * r) * w(0) + Pm.col(3 * r + 1) * w(1) + Pm.col(3 * r + 2) * w(2) +
                   Pm.col(3 * m + r);
    }
    for (int s = 0; s < m; ++s) {
      for (int r = s; r < m; ++r) {
        (*L)(r, s) = PMt.col(s).template segment<3>(3 * r).dot(w) + PMt(3 * m + r, s);
      }
      (*L)(s, s) += s2;
    }
  }

  // W = (P M^T) L^-T in place, e += W y, P -= W W^T.
  static void Update(double* p_data, double* e_data, double* pmt_data, const MatPP& L,
                     const VecN& y, int m) {
    const int ns = 4 * m;
    P Pm(p_data, ns, ns);
    E e(e_data, ns);
    W Wm(pmt_data, ns, m);
    for (int r = 0; r < m; ++r) {
      for (int k = 0; k < r; ++k) Wm.col(r) -= L(r, k) * Wm.col(k);
      Wm.col(r) /= L(r, r);
    }
    for (int r = 0; r < m; ++r) e += y(r) * Wm.col(r);
    // Every element, both triangles: P(i,j) and P(j,i) start equal (P is exactly symmetric)
    // and get the same products subtracted in the same order, so P stays exactly symmetric.
    for (int r = 0; r < m; ++r) {
      for (int j = 0; j < ns; ++j) Pm.col(j) -= Wm(j, r) * Wm.col(r);
    }
  }
};

template <typename F>
void DispatchParity(int m, F&& f) {
  switch (m) {
    case 1:
      f(Kernels<1>{});
      break;
    case 2:
      f(Kernels<2>{});
      break;
    case 3:
      f(Kernels<3>{});
      break;
    default:
      f(Kernels<Eigen::Dynamic>{});
      break;
  }
}

}  // namespace

double Compensator::Predict(const VecN& p, const Eigen::Vector3d& w, VecN* p_star) {
  const int m = m_;
  const int ns = 4 * m;
  if (p.size() != m) throw std::invalid_argument("Compensator::Predict: p has wrong size");
  // Time update: random constants plus optional random-walk process noise.
  if (params_.process_noise_a > 0.0) P_.diagonal().head(3 * m).array() += params_.process_noise_a;
  if (params_.process_noise_b > 0.0) P_.diagonal().tail(m).array() += params_.process_noise_b;

  // p* = p - M e.
  p_star->resize(m);
  for (int r = 0; r < m; ++r) {
    (*p_star)(r) = p(r) - (e_.segment<3>(3 * r).dot(w) + e_(3 * m + r));
  }

  // P M^T by column axpys (no dense product) and S = M P M^T + sigma^2 I from it.
  PMt_.resize(ns, m);
  L_.resize(m, m);
  const double s2 = params_.noise_sigma * params_.noise_sigma;
  DispatchParity(m, [&](auto k) { decltype(k)::Gain(P_.data(), PMt_.data(), &L_, w, s2, m); });
  Cholesky(&L_);
  innovation_ = *p_star;
  ForwardSolve(L_, innovation_);  // whitened innovation L^-1 p*
  predicted_ = true;
  return innovation_.squaredNorm();
}

void Compensator::Correct() {
  if (!predicted_) throw std::logic_error("Compensator::Correct without Predict");
  predicted_ = false;
  // W = (P M^T) L^-T, so K p* = W y (y = L^-1 p*, from Predict) and P M^T S^-1 M P = W W^T.
  DispatchParity(m_, [&](auto k) {
    decltype(k)::Update(P_.data(), e_.data(), PMt_.data(), L_, innovation_, m_);
  });
}

MatP3 Compensator::A_hat() const {
  MatP3 A(m_, 3);
  for (int r = 0; r < m_; ++r) A.row(r) = e_.segment<3>(3 * r).transpose();
  return A;
}

VecN Compensator::b1_hat() const { return e_.tail(m_); }

}  // namespace rocketsim::fdi
