#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <cstdio>
#include <string>

#include "fdi/compensator.h"
#include "fdi/parity.h"
#include "stats.h"
#include "synthetic.h"

namespace rocketsim::fdi {
namespace {

using testing::AccelErrors;
using testing::Rng;

CompensatorParams AccelParams() {
  CompensatorParams p;
  p.noise_sigma = AccelErrors::noise;
  p.bias_sigma = AccelErrors::bias;
  p.scale_factor_sigma = AccelErrors::sf;
  p.misalignment_sigma_rad = AccelErrors::ma;
  return p;
}

// e = [vec_rows(V H_e); V b], the quantity the filter estimates.
VecS TrueState(const MatPN& V, const MatN3& H, const testing::SensorErrors& err) {
  const int m = static_cast<int>(V.rows());
  const MatP3 A = V * err.He(H);
  VecS e(4 * m);
  for (int r = 0; r < m; ++r) e.segment<3>(3 * r) = A.row(r).transpose();
  e.tail(m) = V * err.bias;
  return e;
}

double Chi2Quantile(int dof, double p) {
  return boost::math::quantile(boost::math::chi_squared_distribution<double>(dof), p);
}

// P0 against the sample covariance of e over error draws from the test's own generator.
TEST(FdiCompensator, InitialCovarianceMatchesMonteCarloOfTheErrorModel) {
  Rng rng(11);
  const MatN3 H = testing::RandomAxes(7, rng);  // generic axes: off-diagonal terms matter
  const MatPN V = ParityMatrix(H);
  CompensatorParams par = AccelParams();
  par.scale_factor_sigma = 3e-5;  // distinct from the misalignment so both terms are tested
  par.misalignment_sigma_rad = 1e-5;
  const MatS P0 = Compensator::InitialCovariance(H, V, par);
  const int ns = 16;
  ASSERT_EQ(P0.rows(), ns);
  const int N = 40000;
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(ns, ns);
  for (int k = 0; k < N; ++k) {
    const auto err = testing::DrawErrors(H, par.bias_sigma, par.scale_factor_sigma,
                                         par.misalignment_sigma_rad, rng);
    const Eigen::VectorXd e = TrueState(V, H, err);
    S += e * e.transpose();
  }
  S /= N;
  // Per entry: sd of the sample second moment = sqrt((P_ii P_jj + P_ij^2) / N); 4.5 sd keeps
  // the family-wise false-failure rate of the 256 entries below 0.1 %.
  int bad = 0;
  for (int i = 0; i < ns; ++i) {
    for (int j = 0; j < ns; ++j) {
      const double sd = std::sqrt((P0(i, i) * P0(j, j) + P0(i, j) * P0(i, j)) / N);
      if (std::abs(S(i, j) - P0(i, j)) > 4.5 * sd) ++bad;
    }
  }
  EXPECT_EQ(bad, 0);
  // A diagonal-only P0 would be wrong here: some off-diagonal correlation is large.
  double max_corr = 0;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < i; ++j)
      max_corr = std::max(max_corr, std::abs(P0(i, j)) / std::sqrt(P0(i, i) * P0(j, j)));
  EXPECT_GT(max_corr, 0.05);
  EXPECT_LT(
      (P0.bottomRightCorner(4, 4) - par.bias_sigma * par.bias_sigma * Eigen::Matrix4d::Identity())
          .cwiseAbs()
          .maxCoeff(),
      1e-20);
}

// The structured update equals the textbook dense Kalman filter (Joseph form), for every
// compiled kernel: n = 4, 5, 6 (m = 1, 2, 3, fixed sizes) and n = 7, 8 (the generic path).
void CheckStructuredAgainstDense(const MatN3& H, Rng& rng) {
  const MatPN V = ParityMatrix(H);
  CompensatorParams par = AccelParams();
  par.process_noise_a = 1e-14;
  par.process_noise_b = 1e-12;
  Compensator c;
  c.Reset(H, V, par);
  const int m = static_cast<int>(V.rows()), ns = 4 * m;
  Eigen::VectorXd e = Eigen::VectorXd::Zero(ns);
  Eigen::MatrixXd P = Compensator::InitialCovariance(H, V, par);
  const double r = par.noise_sigma * par.noise_sigma;
  for (int k = 0; k < 60; ++k) {
    const Eigen::Vector3d w = testing::ManoeuvreForce(0.05 * k);
    VecN p(m);
    for (int i = 0; i < m; ++i) p(i) = 1e-3 * testing::Normal(rng);
    VecN p_star;
    const double d = c.Predict(p, w, &p_star);
    c.Correct();
    // Dense reference.
    P.diagonal().head(3 * m).array() += par.process_noise_a;
    P.diagonal().tail(m).array() += par.process_noise_b;
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(m, ns);
    for (int i = 0; i < m; ++i) {
      M.block(i, 3 * i, 1, 3) = w.transpose();
      M(i, 3 * m + i) = 1.0;
    }
    const Eigen::VectorXd nu = p - M * e;
    const double scale = p.norm() + (M * e).norm();
    const Eigen::MatrixXd Sk = M * P * M.transpose() + r * Eigen::MatrixXd::Identity(m, m);
    const Eigen::MatrixXd K = P * M.transpose() * Sk.inverse();
    e += K * nu;
    const Eigen::MatrixXd IKM = Eigen::MatrixXd::Identity(ns, ns) - K * M;
    P = IKM * P * IKM.transpose() + r * K * K.transpose();
    // Relative to the terms: the innovation p - M e can be a difference of nearly equal ones.
    EXPECT_NEAR((Eigen::VectorXd(p_star) - nu).norm(), 0.0, 1e-12 * scale);
    EXPECT_NEAR(d, nu.dot(Sk.ldlt().solve(nu)), 1e-9 * d);
  }
  EXPECT_LT((Eigen::VectorXd(c.e_hat()) - e).norm(), 1e-8 * e.norm());
  EXPECT_LT((Eigen::MatrixXd(c.P()) - P).cwiseAbs().maxCoeff(), 1e-8 * P.cwiseAbs().maxCoeff());
  // Exactly symmetric, bit for bit, after 60 updates.
  const Eigen::MatrixXd Pc = c.P();
  EXPECT_TRUE(Pc == Pc.transpose());
}

TEST(FdiCompensator, StructuredUpdateEqualsDenseJosephKalmanFilter) {
  Rng rng(5);
  const MatN3 D = testing::Dodecahedron();
  for (int n = 4; n <= 6; ++n) {
    SCOPED_TRACE("dodecahedron axes, n = " + std::to_string(n));
    CheckStructuredAgainstDense(D.topRows(n), rng);
  }
  for (int n = 7; n <= 8; ++n) {
    SCOPED_TRACE("random axes, n = " + std::to_string(n));
    CheckStructuredAgainstDense(testing::RandomAxes(n, rng), rng);
  }
}

// P0 is exactly symmetric, bit for bit (the update relies on it to keep P symmetric).
TEST(FdiCompensator, InitialCovarianceIsExactlySymmetric) {
  Rng rng(9);
  for (int n = 4; n <= 8; ++n) {
    const MatN3 H = testing::RandomAxes(n, rng);
    CompensatorParams par = AccelParams();
    par.scale_factor_sigma = 3e-5;
    par.misalignment_sigma_rad = 1e-5;
    const Eigen::MatrixXd P0 = Compensator::InitialCovariance(H, ParityMatrix(H), par);
    EXPECT_TRUE(P0 == P0.transpose()) << "n = " << n;
  }
}

// No fault, manoeuvres on all axes, paper accelerometer errors at 1 kHz for 20 s: e_hat
// converges to the true [V H_e; V b] and is consistent with P.
void RunConvergence(bool ls_regressor, double* rel_a, double* rel_b, double* nees) {
  Rng rng(ls_regressor ? 101 : 202);
  const MatN3 H = testing::Dodecahedron();
  const MatPN V = ParityMatrix(H);
  const Mat3N G = LeastSquaresMatrix(H);
  const auto err = testing::DrawErrors(H, AccelErrors::bias, AccelErrors::sf, AccelErrors::ma, rng);
  Compensator c;
  c.Reset(H, V, AccelParams());
  const int N = 20000;
  for (int k = 0; k < N; ++k) {
    const Eigen::Vector3d f = testing::ManoeuvreForce(1e-3 * k);
    const VecN z = testing::Measure(H, err, f, AccelErrors::noise, rng);
    const Eigen::Vector3d w = ls_regressor ? Eigen::Vector3d(G * z) : f;
    VecN p_star;
    c.Predict(V * z, w, &p_star);
    c.Correct();
  }
  const VecS et = TrueState(V, H, err);
  const Eigen::VectorXd de = c.e_hat() - et;
  *rel_a = de.head(9).norm() / et.head(9).norm();
  *rel_b = de.tail(3).norm() / et.tail(3).norm();
  *nees = de.dot(Eigen::MatrixXd(c.P()).ldlt().solve(de));
  // P stays symmetric and positive definite.
  const Eigen::MatrixXd P = c.P();
  EXPECT_EQ((P - P.transpose()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(P).eigenvalues()(0), 0.0);
}

TEST(FdiCompensator, ConvergesToTrueParityErrorsTruthRegressor) {
  double ra, rb, nees;
  RunConvergence(false, &ra, &rb, &nees);
  std::printf("truth regressor: |da|/|a| = %.3g, |db1|/|b1| = %.3g, NEES = %.2f (12 states)\n", ra,
              rb, nees);
  EXPECT_LT(nees, Chi2Quantile(12, testing::kConfidence));  // 99.9 % consistency bound
  EXPECT_LT(ra, 0.01);
  EXPECT_LT(rb, 0.01);
}

TEST(FdiCompensator, ConvergesToTrueParityErrorsLsRegressor) {
  double ra, rb, nees;
  RunConvergence(true, &ra, &rb, &nees);
  std::printf("ls regressor:    |da|/|a| = %.3g, |db1|/|b1| = %.3g, NEES = %.2f (12 states)\n", ra,
              rb, nees);
  EXPECT_LT(nees, Chi2Quantile(12, testing::kConfidence));
  EXPECT_LT(ra, 0.01);
  EXPECT_LT(rb, 0.01);
}

TEST(FdiCompensator, TransformMapsStateAndCovariance) {
  Rng rng(9);
  const MatN3 H = testing::Dodecahedron();
  const MatPN V = ParityMatrix(H);
  Compensator c;
  c.Reset(H, V, AccelParams());
  for (int k = 0; k < 30; ++k) {
    VecN p(3), ps;
    for (int i = 0; i < 3; ++i) p(i) = 1e-3 * testing::Normal(rng);
    c.Predict(p, testing::ManoeuvreForce(0.1 * k), &ps);
    c.Correct();
  }
  MatPP T(2, 3);
  T << 0.3, -0.5, 0.8, 0.9, 0.1, -0.2;
  const MatP3 A = c.A_hat();
  const VecN b = c.b1_hat();
  const MatS P = c.P();
  c.Transform(T);
  ASSERT_EQ(c.parity_dim(), 2);
  EXPECT_LT((c.A_hat() - T * A).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((c.b1_hat() - T * b).cwiseAbs().maxCoeff(), 1e-15);
  // Variance of b1'_0 = T_0 Cov(b1) T_0^T.
  const double var = T.row(0) * P.bottomRightCorner(3, 3) * T.row(0).transpose();
  EXPECT_NEAR(c.P()(6, 6), var, 1e-12 * var);
}

}  // namespace
}  // namespace rocketsim::fdi
