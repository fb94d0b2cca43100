// Kalman-filter compensation of the parity vector (method.md "Kalman-filter compensation").
//
// Model, for one sensor type with parity matrix V (m x n, m = n - 3):
//   p_k = A w_k + b1 + eps1_k = M_k e + eps1_k,   E[eps1 eps1^T] = sigma^2 I_m,
//   A = V H_e (m x 3, dimensionless), b1 = V b (m, sensor units),
//   e = [vec(A); b1] (4m states), vec() stacks the ROWS of A: e(3r + c) = A(r, c),
//   M_k = [I_m (x) w_hat_k^T, I_m],
//   e_{k+1} = e_k + process noise (variance q_a per A element, q_b per b1 element, per tick).
// The compensated parity vector is the one-step innovation p* = p - M_k e_hat_{k|k-1}.
//
// Initial covariance (derivation). Row i of H_e = H_ma + H_sf H is
//   d1_i u_i^T + d2_i w_i^T + sf_i h_i^T, with (u_i, w_i, h_i/|h_i|) orthonormal,
//   d1, d2 ~ N(0, s_ma^2), sf_i ~ N(0, s_sf^2), all independent, so
//   Cov((H_e)_i.) = C_i = s_ma^2 (I - h^_i h^_i^T) + s_sf^2 h_i h_i^T
// (diagonal: s_sf^2 h_ic^2 + s_ma^2 (1 - h_ic^2) for unit h_i). Rows are independent, so
//   Cov(A_rc, A_sd) = sum_i V_ri V_si C_i(c, d)
// is used EXACTLY (off-diagonal terms included). b is independent of the axis errors with
// Cov(b) = s_b^2 I_n, so Cov(b1) = s_b^2 V V^T = s_b^2 I_m, and Cov(vec A, b1) = 0.
//
// Update: R is diagonal and M is structured, so P M^T (4m x m) and S = M P M^T + R are
// formed from column blocks of P (O(m^2) per column instead of a dense product); the gain
// is applied through the Cholesky factor L of S: W = (P M^T) L^-T, e += W L^-1 p*,
// P -= W W^T. This symmetric square-root-of-S form is algebraically equal to the Joseph
// form for the optimal gain. P stays exactly symmetric by construction: P(i,j) and P(j,i)
// always receive the same operations in the same order. The kernels are compiled for
// m = 1, 2, 3 (n = 4, 5, 6 sensors) and generically for larger m, with identical results.
#pragma once

#include <Eigen/Core>

#include "fdi/types.h"

namespace rocketsim::fdi {

struct CompensatorParams {
  double noise_sigma = 0.0;             // per-sample 1-sigma noise, sensor units (> 0)
  double bias_sigma = 0.0;              // 1-sigma constant bias, sensor units
  double scale_factor_sigma = 0.0;      // 1-sigma scale-factor error, dimensionless
  double misalignment_sigma_rad = 0.0;  // 1-sigma of each of the two axis-tilt components, rad
  double process_noise_a = 0.0;         // variance added per tick to each A element (1)
  double process_noise_b = 0.0;         // variance added per tick to each b1 element (units^2)
};

class Compensator {
 public:
  Compensator() = default;

  // Sets the sizes from V (m x n), e_hat = 0, P = InitialCovariance(H, V, params).
  void Reset(const MatN3& H, const MatPN& V, const CompensatorParams& params);

  // Re-expresses the filter in a new parity basis after a reconfiguration: with the new
  // parity matrix padded by a zero column at the dropped sensor, V'_pad = T V exactly
  // (T = V'_pad V^T, m' x m), hence A' = T A and b1' = T b1; e and P are mapped accordingly.
  // The component of b1 along the dropped sensor's column v_j (where a bias fault on that
  // sensor was absorbed) is annihilated by T.
  void Transform(const MatPP& T);

  // Time update (P += Q), then the innovation p* = p - M(w) e_hat (written to *p_star),
  // S = M P M^T + sigma^2 I. Returns the innovation-normalised statistic p*^T S^-1 p*
  // (chi^2(m) with no fault whether or not the filter has converged). Caches what
  // Correct() needs. w: the regressor (rate or specific force), sensor units.
  double Predict(const VecN& p, const Eigen::Vector3d& w, VecN* p_star);

  // Measurement update with the quantities cached by the last Predict().
  void Correct();

  // Prior covariance of e for the configuration (H, V): see the file comment.
  static MatS InitialCovariance(const MatN3& H, const MatPN& V, const CompensatorParams& params);

  int parity_dim() const { return m_; }
  int state_dim() const { return 4 * m_; }
  const VecS& e_hat() const { return e_; }
  const MatS& P() const { return P_; }
  MatP3 A_hat() const;  // m x 3
  VecN b1_hat() const;  // m

 private:
  CompensatorParams params_;
  int m_ = 0;
  VecS e_;
  MatS P_;
  // Cached by Predict() for Correct().
  VecN innovation_;  // whitened: L^-1 p*
  MatSP PMt_;
  MatPP L_;
  bool predicted_ = false;
};

}  // namespace rocketsim::fdi
