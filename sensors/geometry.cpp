#include "sensors/geometry.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace rocketsim::sensors {

MatN3 DodecahedronAxes() {
  const double a = std::atan(2.0) / 2.0;
  const double s = std::sin(a);
  const double c = std::cos(a);
  MatN3 H(6, 3);
  H << s, 0, c,  //
      -s, 0, c,  //
      c, s, 0,   //
      c, -s, 0,  //
      0, c, s,   //
      0, c, -s;
  return H;
}

std::string ValidateAxes(const MatN3& H, double unit_tol) {
  std::ostringstream msg;
  const int n = static_cast<int>(H.rows());
  if (n < 4 || n > kMaxSensors) {
    msg << "axis set has " << n << " axes (must have 4 to " << kMaxSensors << ")";
    return msg.str();
  }
  for (int i = 0; i < n; ++i) {
    if (!H.row(i).allFinite()) {
      msg << "axis " << i + 1 << " has a non-finite component";
      return msg.str();
    }
    const double len = H.row(i).norm();
    if (!(std::abs(len - 1.0) <= unit_tol)) {
      msg.precision(10);
      msg << "axis " << i + 1 << " has length " << len << " (must be 1 within " << unit_tol << ")";
      return msg.str();
    }
  }
  // Singular values of H are the square roots of the eigenvalues of H^T H.
  const Eigen::Matrix3d HtH = H.transpose() * H;
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(HtH).eigenvalues();
  const double s_max = std::sqrt(std::max(ev(2), 0.0)), s_min = std::sqrt(std::max(ev(0), 0.0));
  if (!(s_min >= kAxisRankTol * s_max)) {
    msg << "axis set has rank < 3 (singular values " << s_max << " ... " << s_min
        << "): the axes must span 3-D space";
    return msg.str();
  }
  return "";
}

MatN3 NormalizeRows(const MatN3& H) {
  MatN3 out = H;
  for (int i = 0; i < out.rows(); ++i) out.row(i).normalize();
  return out;
}

MisalignmentBasis ComputeMisalignmentBasis(const MatN3& H) {
  const int n = static_cast<int>(H.rows());
  MisalignmentBasis b{MatN3(n, 3), MatN3(n, 3)};
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d h = H.row(i).transpose().normalized();
    int j = 0;
    for (int k = 1; k < 3; ++k) {
      if (std::abs(h(k)) < std::abs(h(j))) j = k;
    }
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(j);
    const Eigen::Vector3d u = (e - h.dot(e) * h).normalized();
    const Eigen::Vector3d w = h.cross(u);
    b.u.row(i) = u.transpose();
    b.w.row(i) = w.transpose();
  }
  return b;
}

MatN3 MisalignmentMatrix(const MisalignmentBasis& basis, const MatN2& angles_rad) {
  const int n = static_cast<int>(basis.u.rows());
  MatN3 H_ma(n, 3);
  for (int i = 0; i < n; ++i) {
    H_ma.row(i) = angles_rad(i, 0) * basis.u.row(i) + angles_rad(i, 1) * basis.w.row(i);
  }
  return H_ma;
}

}  // namespace rocketsim::sensors
