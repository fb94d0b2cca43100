// Size-bounded Eigen types for the FDI library.
//
// Every dynamic dimension in fdi/ has a compile-time maximum (n <= kMaxSensors = 12 sensors
// per channel), so all vectors and matrices live inline (stack or object) and nothing is
// heap-allocated per tick. VecN and MatN3 are the same plain Eigen types that sensors/
// defines in its own namespace, so they interoperate without conversion.
#pragma once

#include <Eigen/Core>

namespace rocketsim::fdi {

inline constexpr int kMaxSensors = 12;              // n, sensors per channel
inline constexpr int kMaxParity = kMaxSensors - 3;  // m = n - 3, parity-space dimension
inline constexpr int kMaxStates = 4 * kMaxParity;   // 3m (vec A) + m (b1)

// Length n (sensor space) or m (parity space) column vector.
using VecN = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxSensors, 1>;
// n x 3: one row per sensor (e.g. the sensor axes, unit rows, body frame).
using MatN3 = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxSensors, 3>;
// m x n: the parity matrix V.
using MatPN = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxParity, kMaxSensors>;
// m x m.
using MatPP = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxParity, kMaxParity>;
// m x 3: the motion-dependent parity term A = V H_e.
using MatP3 = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxParity, 3>;
// 3 x n: the least-squares estimator (H^T H)^-1 H^T.
using Mat3N = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxSensors>;
// Kalman-filter state e = [vec(A); b1] (4m) and its covariance.
using VecS = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStates, 1>;
using MatS = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStates, kMaxStates>;
// 4m x m: P M^T.
using MatSP = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStates, kMaxParity>;
// n x n.
using MatNN = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxSensors, kMaxSensors>;

}  // namespace rocketsim::fdi
