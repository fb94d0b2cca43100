// Lookup tables: 1-D linear interpolation (scalar or 3-vector values), 2-D bilinear and 3-D
// trilinear interpolation, all clamped at the ends (no extrapolation).
//
// Construction validates the data and throws std::invalid_argument naming the rule broken and the
// index. Lookup is noexcept, allocation-free and stateless (std::upper_bound on the breakpoints),
// so one table object may be shared by any number of threads. A NaN query returns NaN.
//
// Units are the caller's; tables are unit-agnostic.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace rocketsim::dynamics {

// y(x) piecewise linear through the points (x[i], y[i]); y(x) = y.front() for x <= x.front() and
// y.back() for x >= x.back(). One point means a constant. Value is double or Eigen::Vector3d.
template <typename Value>
class BasicTable1D {
 public:
  // Requires: x.size() == y.size() >= 1, every x and y finite, x strictly increasing.
  // `name` prefixes the error messages (e.g. the scenario key the table came from).
  BasicTable1D(std::vector<double> x, std::vector<Value> y, std::string_view name = "Table1D");

  Value operator()(double x) const noexcept;

  const std::vector<double>& x() const noexcept { return x_; }
  const std::vector<Value>& y() const noexcept { return y_; }

 private:
  std::vector<double> x_;
  std::vector<Value> y_;
};

using Table1D = BasicTable1D<double>;
using Table1DVector3 = BasicTable1D<Eigen::Vector3d>;

extern template class BasicTable1D<double>;
extern template class BasicTable1D<Eigen::Vector3d>;

// z(x, y) bilinear on the grid x (size n) by y (size m), z(i, j) = value at (x[i], y[j]), so z is
// n rows by m columns. Each axis is clamped independently; an axis with one breakpoint is constant
// along that axis.
class Table2D {
 public:
  // Requires: x.size() >= 1, y.size() >= 1, z.rows() == x.size(), z.cols() == y.size(), every
  // entry finite, x and y strictly increasing.
  Table2D(std::vector<double> x, std::vector<double> y, Eigen::MatrixXd z,
          std::string_view name = "Table2D");

  double operator()(double x, double y) const noexcept;

  const std::vector<double>& x() const noexcept { return x_; }
  const std::vector<double>& y() const noexcept { return y_; }
  const Eigen::MatrixXd& z() const noexcept { return z_; }

 private:
  std::vector<double> x_;
  std::vector<double> y_;
  Eigen::MatrixXd z_;
};

// v(x, y, z) trilinear on the grid x (size nx) by y (size ny) by z (size nz). The values are
// stored flat with z fastest: values[(i * ny + j) * nz + k] = value at (x[i], y[j], z[k]), the
// order of a nested list [x][y][z] read front to back. Each axis is clamped independently; an
// axis with one breakpoint is constant along that axis.
class Table3D {
 public:
  // Requires: each axis non-empty, finite and strictly increasing; values.size() ==
  // nx * ny * nz; every value finite.
  Table3D(std::vector<double> x, std::vector<double> y, std::vector<double> z,
          std::vector<double> values, std::string_view name = "Table3D");

  double operator()(double x, double y, double z) const noexcept;

  const std::vector<double>& x() const noexcept { return x_; }
  const std::vector<double>& y() const noexcept { return y_; }
  const std::vector<double>& z() const noexcept { return z_; }
  const std::vector<double>& values() const noexcept { return v_; }
  // Value at the grid point (x[i], y[j], z[k]); indices unchecked.
  double at(std::size_t i, std::size_t j, std::size_t k) const noexcept {
    return v_[(i * y_.size() + j) * z_.size() + k];
  }

 private:
  std::vector<double> x_;
  std::vector<double> y_;
  std::vector<double> z_;
  std::vector<double> v_;
};

}  // namespace rocketsim::dynamics
