// Synthetic sensor data for the fdi tests: method.md Eq. 1 with our own draws,
// Z = (I + H_sf) [ (H + H_ma) w + b + eps ], and manoeuvres exciting all axes.
#pragma once

#include <Eigen/Geometry>
#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_real_distribution.hpp>
#include <cmath>
#include <random>

#include "fdi/types.h"

namespace rocketsim::fdi::testing {

using Rng = std::mt19937_64;

inline constexpr double kG0 = 9.80665;
inline constexpr double kArcsec = 4.84813681109536e-6;      // rad
inline constexpr double kDegPerHour = 4.84813681109536e-6;  // rad/s

// Regular dodecahedron configuration, method.md Eq. 18 (exact form).
inline MatN3 Dodecahedron() {
  const double a = std::sqrt((5.0 - std::sqrt(5.0)) / 10.0);  // 0.52573
  const double b = std::sqrt((5.0 + std::sqrt(5.0)) / 10.0);  // 0.85065
  MatN3 H(6, 3);
  H << a, 0, b, -a, 0, b, b, a, 0, b, -a, 0, 0, b, a, 0, b, -a;
  return H;
}

inline double Normal(Rng& rng) {
  boost::random::normal_distribution<double> nd(0.0, 1.0);
  return nd(rng);
}

// n random unit axes (isotropic).
inline MatN3 RandomAxes(int n, Rng& rng) {
  MatN3 H(n, 3);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d v(Normal(rng), Normal(rng), Normal(rng));
    H.row(i) = v.normalized().transpose();
  }
  return H;
}

struct SensorErrors {
  VecN bias;  // n, sensor units
  VecN sf;    // n, dimensionless (diagonal of H_sf)
  MatN3 ma;   // n x 3, row i = d1 u_i^T + d2 w_i^T, perpendicular to h_i
  MatN3 He(const MatN3& H) const { return ma + sf.asDiagonal() * H; }
};

inline SensorErrors DrawErrors(const MatN3& H, double s_b, double s_sf, double s_ma, Rng& rng) {
  const int n = static_cast<int>(H.rows());
  SensorErrors e;
  e.bias.resize(n);
  e.sf.resize(n);
  e.ma.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d h = H.row(i).transpose();
    const Eigen::Vector3d u = h.unitOrthogonal();
    const Eigen::Vector3d w = h.cross(u);
    e.bias(i) = s_b * Normal(rng);
    e.sf(i) = s_sf * Normal(rng);
    e.ma.row(i) = (s_ma * Normal(rng) * u + s_ma * Normal(rng) * w).transpose();
  }
  return e;
}

// Eq. 1 exactly (second-order terms included), plus an additive fault vector.
inline VecN Measure(const MatN3& H, const SensorErrors& e, const Eigen::Vector3d& w, double sigma,
                    Rng& rng, const VecN* fault = nullptr) {
  const int n = static_cast<int>(H.rows());
  VecN eps(n);
  for (int i = 0; i < n; ++i) eps(i) = sigma * Normal(rng);
  VecN inner = (H + e.ma) * w + e.bias + eps;
  VecN z = inner + e.sf.cwiseProduct(inner);
  if (fault) z += *fault;
  return z;
}

// Specific force 1-5 g with a direction sweeping the whole sphere, m/s^2.
inline Eigen::Vector3d ManoeuvreForce(double t) {
  const double mag = kG0 * (3.0 + 2.0 * std::sin(0.7 * t));
  const double az = 0.9 * t, el = 1.3 * std::sin(0.37 * t);
  return mag *
         Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
}

// Sinusoidal body rates on all axes, rad/s.
inline Eigen::Vector3d ManoeuvreRate(double t) {
  return Eigen::Vector3d(0.5 * std::sin(1.1 * t) + 0.1, 0.3 * std::sin(0.7 * t + 1.0),
                         0.4 * std::cos(0.5 * t));
}

// Paper Table 1, accelerometers, SI (1-sigma; the table gives sf and ma as 3-sigma).
struct AccelErrors {
  static constexpr double bias = 5e-5 * kG0;
  static constexpr double sf = 5e-5 / 3.0;
  static constexpr double ma = 15.0 * kArcsec / 3.0;
  static constexpr double noise = 5e-6 * kG0;
};

}  // namespace rocketsim::fdi::testing
