// The filter's state estimate e_hat = [vec(A_hat); b1_hat] against the truth A = V H_e and
// b1 = V b computed from the IMU's drawn errors (H_e = imu.error_matrix_body(kind), b the
// drawn bias), at the end of the no-fault paper flight (roll programme, kick, gravity turn,
// yaw and pitch weaves, staging), for both channels and both regressor sources (ls: the
// least-squares estimate from the same sensors, as in the paper; truth: the true interval
// average, the oracle). For the gyros the truth rate includes the Earth rate, which is also
// in w, so b is the drawn bias alone.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "paper_support.h"
#include "scenarios/loader.h"

namespace rocketsim::paper {
namespace {

TEST(PaperEhat, ConvergesToTrueErrorTerms) {
  using Src = fdi::ChannelConfig::RegressorSource;
  for (int seed : {1, 2, 3}) {
    const flight::Scenario s = scenarios::LoadScenarioFile(
        "paper_no_fault", {"seed=" + std::to_string(seed), "output.kml=false"});
    ASSERT_TRUE(s.imu.has_value());
    std::vector<ProbeImu> probes(1);
    probes[0].config = *s.imu;
    probes[0].label = "Table 1";
    for (const auto kind : {sensors::SensorKind::Gyro, sensors::SensorKind::Accel}) {
      for (const Src src : {Src::Ls, Src::Truth}) {
        ProbeChannel c;
        c.kind = kind;
        c.config = kind == sensors::SensorKind::Gyro ? s.fdi_gyro.config : s.fdi_accel.config;
        c.config.regressor = src;
        c.label = std::string(sensors::ToString(kind)) + (src == Src::Ls ? " ls" : " truth");
        probes[0].channels.push_back(std::move(c));
      }
    }
    FlyWhiteBox(s, &probes);
    const sensors::Imu& imu = *probes[0].imu;
    for (const ProbeChannel& c : probes[0].channels) {
      const fdi::Channel& ch = *c.channel;
      // No fault: the channel keeps its 6 sensors (a false isolation would change V; the
      // comparison below would still be valid for the trusted set, but report it).
      EXPECT_EQ(ch.n_trusted(), 6) << c.label << " seed " << seed;
      const fdi::MatP3 A = TrueA(ch, imu, c.kind);
      const fdi::VecN b1 = TrueB1(ch, imu, c.kind);
      const fdi::MatP3 A_hat = ch.compensator().A_hat();
      const fdi::VecN b1_hat = ch.compensator().b1_hat();
      const double relA = (A_hat - A).norm() / A.norm();
      const double relb = (b1_hat - b1).norm() / b1.norm();
      double rel_col[3];
      for (int j = 0; j < 3; ++j) rel_col[j] = (A_hat.col(j) - A.col(j)).norm() / A.col(j).norm();
      // Consistency: the estimation error against the filter's own covariance, NEES =
      // err^T P^-1 err ~ chi^2(12) if the filter is consistent (its model is exact here to
      // first order). Criterion: NEES < 45 (chi^2(12) upper 1e-5 quantile ~ 44.6).
      const int m = A.rows();
      fdi::VecS e_true(4 * m);
      for (int r = 0; r < m; ++r) {
        for (int k = 0; k < 3; ++k) e_true(3 * r + k) = A(r, k);
      }
      for (int r = 0; r < m; ++r) e_true(3 * m + r) = b1(r);
      const Eigen::VectorXd err = (ch.compensator().e_hat() - e_true).cast<double>();
      const Eigen::MatrixXd P = ch.compensator().P();
      // Scale to unit diagonal before solving (A and b1 elements differ by orders of magnitude).
      const Eigen::VectorXd d = P.diagonal().cwiseSqrt();
      const Eigen::MatrixXd Pn = d.asDiagonal().inverse() * P * d.asDiagonal().inverse();
      const Eigen::VectorXd en = err.cwiseQuotient(d);
      const double nees = en.dot(Pn.ldlt().solve(en));
      std::printf(
          "[paper] e_hat seed %d %-11s: |A_hat-A|/|A| %.2e (columns x %.2e y %.2e z %.2e), "
          "|b1_hat-b1|/|b1| %.2e, |A| %.3e |b1| %.3e, NEES %.1f (chi2(12))\n",
          seed, c.label.c_str(), relA, rel_col[0], rel_col[1], rel_col[2], relb, A.norm(),
          b1.norm(), nees);
      EXPECT_LT(nees, 45.0) << c.label << " seed " << seed;
      // Accuracy reached (measured over seeds 1-3, see docs/verification/paper_reproduction.md),
      // asserted with a margin of about 3x:
      //  gyros: |A_hat - A|/|A| 1.3e-3..3.0e-3, |b1_hat - b1|/|b1| 0.5e-3..1.3e-3;
      //  accelerometers: b1 1.0e-3..3.2e-3; A's x column (the thrust axis, specific force
      //  1.2-5 g) 0.4e-3..1.8e-3, but its y and z columns only 3 %..42 %: the lateral
      //  specific force is a small fraction of a g, so those columns are weakly observable
      //  (the filter knows it: NEES stays chi^2(12)); |A_hat - A|/|A| 7 %..22 %.
      if (c.kind == sensors::SensorKind::Gyro) {
        EXPECT_LT(relA, 0.01) << c.label << " seed " << seed;
        EXPECT_LT(relb, 0.005) << c.label << " seed " << seed;
      } else {
        EXPECT_LT(relA, 0.6) << c.label << " seed " << seed;
        EXPECT_LT(rel_col[0], 0.006) << c.label << " seed " << seed;
        EXPECT_LT(relb, 0.01) << c.label << " seed " << seed;
      }
      // ls and truth regressors reach the same accuracy (the LS regressor's error G(H_e w +
      // b + eps) is ~1e-5 relative and uncorrelated with p since V G^T = 0).
    }
  }
}

}  // namespace
}  // namespace rocketsim::paper
