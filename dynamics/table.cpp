#include "dynamics/table.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace rocketsim::dynamics {
namespace {

// 15 significant digits, or 17 if 15 do not read back as the same double (so that two distinct
// breakpoints never print alike). NaN and infinities print as "nan", "inf", "-inf".
std::string Num(double v) {
  std::ostringstream s;
  s.precision(15);
  s << v;
  if (std::isfinite(v) && std::strtod(s.str().c_str(), nullptr) != v) {
    s.str("");
    s.precision(17);
    s << v;
  }
  return s.str();
}

[[noreturn]] void Fail(std::string_view name, const std::string& what) {
  throw std::invalid_argument(std::string(name) + ": " + what);
}

// Breakpoints of one axis: non-empty, finite, strictly increasing. `axis` is "x", "y" or "z".
void ValidateAxis(const std::vector<double>& v, std::string_view axis, std::string_view name) {
  const std::string a(axis);
  if (v.empty()) Fail(name, "at least 1 breakpoint required: " + a + " is empty");
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      Fail(name, "breakpoints must be finite: " + a + "[" + std::to_string(i) + "] = " + Num(v[i]));
    }
    if (i > 0 && !(v[i] > v[i - 1])) {
      Fail(name, "breakpoints must be strictly increasing: " + a + "[" + std::to_string(i) +
                     "] = " + Num(v[i]) + " <= " + a + "[" + std::to_string(i - 1) +
                     "] = " + Num(v[i - 1]));
    }
  }
}

void ValidateValue(double v, std::size_t i, std::string_view name) {
  if (!std::isfinite(v)) {
    Fail(name, "values must be finite: y[" + std::to_string(i) + "] = " + Num(v));
  }
}

void ValidateValue(const Eigen::Vector3d& v, std::size_t i, std::string_view name) {
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(v[k])) {
      Fail(name, "values must be finite: y[" + std::to_string(i) + "][" + std::to_string(k) +
                     "] = " + Num(v[k]));
    }
  }
}

// Interval of q on the breakpoints x (validated): value = (1 - t) v[i0] + t v[i1], clamped so
// that q outside [x.front(), x.back()] gives exactly the end value.
struct Bracket {
  std::size_t i0, i1;
  double t;
};

Bracket Locate(const std::vector<double>& x, double q) noexcept {
  const std::size_t n = x.size();
  if (q <= x.front()) return {0, 0, 0.0};
  if (q >= x.back()) return {n - 1, n - 1, 0.0};
  // x.front() < q < x.back(), so n >= 2 and 1 <= upper index <= n - 1.
  const auto hi = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), q) - x.begin());
  const std::size_t lo = hi - 1;
  return {lo, hi, (q - x[lo]) / (x[hi] - x[lo])};
}

template <typename Value>
Value NanValue() noexcept {
  if constexpr (std::is_same_v<Value, double>) {
    return std::numeric_limits<double>::quiet_NaN();
  } else {
    return Value::Constant(std::numeric_limits<double>::quiet_NaN());
  }
}

}  // namespace

template <typename Value>
BasicTable1D<Value>::BasicTable1D(std::vector<double> x, std::vector<Value> y,
                                  std::string_view name)
    : x_(std::move(x)), y_(std::move(y)) {
  if (x_.size() != y_.size()) {
    Fail(name, "x and y sizes differ: x has " + std::to_string(x_.size()) + " entries, y has " +
                   std::to_string(y_.size()));
  }
  ValidateAxis(x_, "x", name);
  for (std::size_t i = 0; i < y_.size(); ++i) ValidateValue(y_[i], i, name);
}

template <typename Value>
Value BasicTable1D<Value>::operator()(double x) const noexcept {
  if (std::isnan(x)) return NanValue<Value>();
  const Bracket b = Locate(x_, x);
  if (b.i0 == b.i1) return y_[b.i0];
  return Value(y_[b.i0] + b.t * (y_[b.i1] - y_[b.i0]));
}

template class BasicTable1D<double>;
template class BasicTable1D<Eigen::Vector3d>;

Table2D::Table2D(std::vector<double> x, std::vector<double> y, Eigen::MatrixXd z,
                 std::string_view name)
    : x_(std::move(x)), y_(std::move(y)), z_(std::move(z)) {
  ValidateAxis(x_, "x", name);
  ValidateAxis(y_, "y", name);
  if (static_cast<std::size_t>(z_.rows()) != x_.size()) {
    Fail(name, "z must have one row per x breakpoint: z has " + std::to_string(z_.rows()) +
                   " rows, x has " + std::to_string(x_.size()) + " entries");
  }
  if (static_cast<std::size_t>(z_.cols()) != y_.size()) {
    Fail(name, "z must have one column per y breakpoint: z has " + std::to_string(z_.cols()) +
                   " columns, y has " + std::to_string(y_.size()) + " entries");
  }
  for (Eigen::Index i = 0; i < z_.rows(); ++i) {
    for (Eigen::Index j = 0; j < z_.cols(); ++j) {
      if (!std::isfinite(z_(i, j))) {
        Fail(name, "values must be finite: z(" + std::to_string(i) + ", " + std::to_string(j) +
                       ") = " + Num(z_(i, j)));
      }
    }
  }
}

double Table2D::operator()(double x, double y) const noexcept {
  if (std::isnan(x) || std::isnan(y)) return std::numeric_limits<double>::quiet_NaN();
  const Bracket bx = Locate(x_, x);
  const Bracket by = Locate(y_, y);
  const auto i0 = static_cast<Eigen::Index>(bx.i0), i1 = static_cast<Eigen::Index>(bx.i1);
  const auto j0 = static_cast<Eigen::Index>(by.i0), j1 = static_cast<Eigen::Index>(by.i1);
  const double z0 = z_(i0, j0) + by.t * (z_(i0, j1) - z_(i0, j0));  // along y at x[i0]
  const double z1 = z_(i1, j0) + by.t * (z_(i1, j1) - z_(i1, j0));  // along y at x[i1]
  return z0 + bx.t * (z1 - z0);
}

Table3D::Table3D(std::vector<double> x, std::vector<double> y, std::vector<double> z,
                 std::vector<double> values, std::string_view name)
    : x_(std::move(x)), y_(std::move(y)), z_(std::move(z)), v_(std::move(values)) {
  ValidateAxis(x_, "x", name);
  ValidateAxis(y_, "y", name);
  ValidateAxis(z_, "z", name);
  const std::size_t n = x_.size() * y_.size() * z_.size();
  if (v_.size() != n) {
    Fail(name,
         "values must have one entry per grid point (x * y * z = " + std::to_string(x_.size()) +
             " * " + std::to_string(y_.size()) + " * " + std::to_string(z_.size()) + " = " +
             std::to_string(n) + "): values has " + std::to_string(v_.size()) + " entries");
  }
  for (std::size_t i = 0; i < x_.size(); ++i) {
    for (std::size_t j = 0; j < y_.size(); ++j) {
      for (std::size_t k = 0; k < z_.size(); ++k) {
        if (!std::isfinite(at(i, j, k))) {
          Fail(name, "values must be finite: v(" + std::to_string(i) + ", " + std::to_string(j) +
                         ", " + std::to_string(k) + ") = " + Num(at(i, j, k)));
        }
      }
    }
  }
}

double Table3D::operator()(double x, double y, double z) const noexcept {
  if (std::isnan(x) || std::isnan(y) || std::isnan(z)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const Bracket bx = Locate(x_, x);
  const Bracket by = Locate(y_, y);
  const Bracket bz = Locate(z_, z);
  // Along z at the four (x, y) corners, then along y, then along x: the same order as Table2D
  // (inner axis first), so a table constant along z gives Table2D's numbers.
  auto along_z = [&](std::size_t i, std::size_t j) {
    const double v0 = at(i, j, bz.i0);
    return v0 + bz.t * (at(i, j, bz.i1) - v0);
  };
  const double v00 = along_z(bx.i0, by.i0), v01 = along_z(bx.i0, by.i1);
  const double v10 = along_z(bx.i1, by.i0), v11 = along_z(bx.i1, by.i1);
  const double v0 = v00 + by.t * (v01 - v00);  // along y at x[i0]
  const double v1 = v10 + by.t * (v11 - v10);  // along y at x[i1]
  return v0 + bx.t * (v1 - v0);
}

}  // namespace rocketsim::dynamics
