#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "sensors/geometry.h"

namespace rocketsim::sensors {
namespace {

constexpr double kEps = 2.220446049250313e-16;

TEST(Geometry, DodecahedronMatchesEq18ToPrintedDigits) {
  MatN3 printed(6, 3);
  printed << 0.52573, 0, 0.85065,  //
      -0.52573, 0, 0.85065,        //
      0.85065, 0.52573, 0,         //
      0.85065, -0.52573, 0,        //
      0, 0.85065, 0.52573,         //
      0, 0.85065, -0.52573;
  const MatN3 H = DodecahedronAxes();
  ASSERT_EQ(H.rows(), 6);
  // Five printed digits: rounding error at most 0.5e-5.
  EXPECT_LE((H - printed).cwiseAbs().maxCoeff(), 0.5e-5);
}

TEST(Geometry, DodecahedronIsExact) {
  const MatN3 H = DodecahedronAxes();
  const double half_cone = std::atan(2.0) / 2.0;
  EXPECT_NEAR(half_cone * 180.0 / M_PI, 31.7175, 5e-5);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(H.row(i).norm(), 1.0, 2 * kEps) << "axis " << i + 1;
    // Angle to the nearest coordinate axis is the half-cone angle.
    const double max_cos = H.row(i).cwiseAbs().maxCoeff();
    EXPECT_NEAR(std::acos(max_cos), half_cone, 1e-14) << "axis " << i + 1;
    for (int j = i + 1; j < 6; ++j) {
      EXPECT_NEAR(std::abs(H.row(i).dot(H.row(j))), 1.0 / std::sqrt(5.0), 4 * kEps)
          << i + 1 << "," << j + 1;
    }
  }
  const Eigen::Matrix3d HtH = H.transpose() * H;
  EXPECT_LE((HtH - 2.0 * Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 8 * kEps);
}

// v_j^T v_j is the diagonal of the projector onto the left null space of H.
Eigen::VectorXd ParityDiag(const Eigen::MatrixXd& H) {
  const Eigen::MatrixXd P = Eigen::MatrixXd::Identity(H.rows(), H.rows()) -
                            H * (H.transpose() * H).inverse() * H.transpose();
  return P.diagonal();
}

TEST(Geometry, DodecahedronParityColumnNorms) {
  const Eigen::MatrixXd H = DodecahedronAxes();
  EXPECT_LE((ParityDiag(H).array() - 0.5).abs().maxCoeff(), 1e-14);
  for (int drop = 0; drop < 6; ++drop) {
    Eigen::MatrixXd H5(5, 3);
    for (int i = 0, r = 0; i < 6; ++i)
      if (i != drop) H5.row(r++) = H.row(i);
    EXPECT_LE((ParityDiag(H5).array() - 0.4).abs().maxCoeff(), 1e-14) << "drop " << drop + 1;
  }
}

TEST(Geometry, ValidateAxesAcceptsGoodSets) {
  EXPECT_EQ(ValidateAxes(DodecahedronAxes()), "");
  MatN3 four(4, 3);
  four << 1, 0, 0, 0, 1, 0, 0, 0, 1, 1 / std::sqrt(3.0), 1 / std::sqrt(3.0), 1 / std::sqrt(3.0);
  EXPECT_EQ(ValidateAxes(four), "");
  MatN3 twelve(12, 3);
  twelve << DodecahedronAxes(), -DodecahedronAxes();
  EXPECT_EQ(ValidateAxes(twelve), "");
}

TEST(Geometry, ValidateAxesRejectsEachRule) {
  const MatN3 H = DodecahedronAxes();
  const MatN3 three = H.topRows(3);
  EXPECT_NE(ValidateAxes(three).find("3 axes"), std::string::npos) << ValidateAxes(three);

  MatN3 long_axis = H;
  long_axis.row(3) *= 1.01;
  const std::string m = ValidateAxes(long_axis);
  EXPECT_NE(m.find("axis 4 "), std::string::npos) << m;
  EXPECT_NE(m.find("length"), std::string::npos) << m;

  MatN3 nan_axis = H;
  nan_axis(1, 2) = std::nan("");
  EXPECT_NE(ValidateAxes(nan_axis).find("axis 2 "), std::string::npos);

  MatN3 planar(5, 3);
  for (int i = 0; i < 5; ++i) planar.row(i) << std::cos(0.7 * i), std::sin(0.7 * i), 0.0;
  EXPECT_NE(ValidateAxes(planar).find("rank"), std::string::npos) << ValidateAxes(planar);
}

TEST(Geometry, ValidateAxesTolerance) {
  MatN3 printed(6, 3);  // Eq. 18 as printed, lengths 1 - 1.5e-6
  printed << 0.52573, 0, 0.85065, -0.52573, 0, 0.85065, 0.85065, 0.52573, 0, 0.85065, -0.52573, 0,
      0, 0.85065, 0.52573, 0, 0.85065, -0.52573;
  EXPECT_EQ(ValidateAxes(printed, kAxisUnitTol), "");
  EXPECT_NE(ValidateAxes(printed, 1e-7), "");
  const MatN3 n = NormalizeRows(printed);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(n.row(i).norm(), 1.0, 2 * kEps);
}

TEST(Geometry, MisalignmentBasisIsOrthonormalAndDocumented) {
  std::mt19937_64 gen(7);
  std::normal_distribution<double> nd;  // only to pick test axes
  MatN3 H(12, 3);
  H.topRows(6) = DodecahedronAxes();
  H.row(6) << 1, 0, 0;
  H.row(7) << 0, -1, 0;
  H.row(8) << 0, 0, 1;
  for (int i = 9; i < 12; ++i) {
    H.row(i) << nd(gen), nd(gen), nd(gen);
    H.row(i).normalize();
  }
  const MisalignmentBasis b = ComputeMisalignmentBasis(H);
  for (int i = 0; i < 12; ++i) {
    const Eigen::Vector3d h = H.row(i).transpose(), u = b.u.row(i).transpose(),
                          w = b.w.row(i).transpose();
    EXPECT_NEAR(u.norm(), 1.0, 4 * kEps);
    EXPECT_NEAR(w.norm(), 1.0, 4 * kEps);
    EXPECT_NEAR(u.dot(h), 0.0, 4 * kEps);
    EXPECT_NEAR(w.dot(h), 0.0, 4 * kEps);
    EXPECT_NEAR(u.dot(w), 0.0, 4 * kEps);
    EXPECT_LE((u.cross(w) - h).norm(), 8 * kEps);  // right-handed (u, w, h)
  }
  // Documented construction: h1 = (s, 0, c) has smallest |component| on y, so
  // u1 = e_y and w1 = h1 x e_y = (-c, 0, s).
  EXPECT_LE((b.u.row(0) - Eigen::RowVector3d(0, 1, 0)).norm(), 4 * kEps);
  EXPECT_LE((b.w.row(0) - Eigen::RowVector3d(-H(0, 2), 0, H(0, 0))).norm(), 4 * kEps);
  // h = e_x: ties between y and z go to the lower index: u = e_y, w = e_z.
  EXPECT_LE((b.u.row(6) - Eigen::RowVector3d(0, 1, 0)).norm(), 0.0);
  EXPECT_LE((b.w.row(6) - Eigen::RowVector3d(0, 0, 1)).norm(), 0.0);
}

TEST(Geometry, MisalignmentMatrixTiltsAxisByTheAngles) {
  const MatN3 H = DodecahedronAxes();
  const MisalignmentBasis b = ComputeMisalignmentBasis(H);
  MatN2 d(6, 2);
  d << 1e-4, 0, 0, 1e-4, 3e-5, -4e-5, -2e-4, 1e-4, 0, 0, 7e-5, 7e-5;
  const MatN3 Hma = MisalignmentMatrix(b, d);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(Hma.row(i).dot(H.row(i)), 0.0, 1e-19);
    EXPECT_NEAR(Hma.row(i).dot(b.u.row(i)), d(i, 0), 1e-19);
    EXPECT_NEAR(Hma.row(i).dot(b.w.row(i)), d(i, 1), 1e-19);
    const Eigen::RowVector3d tilted = (H.row(i) + Hma.row(i)).normalized();
    const double angle = std::atan2(tilted.cross(H.row(i)).norm(), tilted.dot(H.row(i)));
    // atan(|d|) = |d| (1 - |d|^2 / 3): tilt angle equals |d| to 1e-8 relative.
    EXPECT_NEAR(angle, d.row(i).norm(), 1e-8 * d.row(i).norm() + 1e-11) << "axis " << i + 1;
  }
}

}  // namespace
}  // namespace rocketsim::sensors
