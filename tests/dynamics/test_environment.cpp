// Tables and wind. Expected values are hand-derived: linear and bilinear interpolation reproduce
// linear / bilinear functions exactly, so tolerances are a few ulp.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "dynamics/table.h"
#include "dynamics/wind.h"

namespace rocketsim::dynamics {
namespace {

const double kNan = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// Asserts that `f` throws std::invalid_argument with exactly `message`.
void ExpectInvalid(const std::function<void()>& f, const std::string& message) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected: " << message;
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), message);
  } catch (...) {
    ADD_FAILURE() << "wrong exception type; expected std::invalid_argument: " << message;
  }
}

TEST(EnvironmentTable, Table1DInterpolatesLinearlyAndHitsBreakpoints) {
  const Table1D t({0.0, 1.0, 3.0}, {10.0, 20.0, 0.0});
  EXPECT_DOUBLE_EQ(t(0.0), 10.0);
  EXPECT_DOUBLE_EQ(t(1.0), 20.0);
  EXPECT_DOUBLE_EQ(t(3.0), 0.0);
  EXPECT_DOUBLE_EQ(t(0.25), 12.5);
  EXPECT_DOUBLE_EQ(t(2.0), 10.0);
  EXPECT_DOUBLE_EQ(t(2.5), 5.0);
  // Slightly inside either end of a segment: no jump across a breakpoint.
  EXPECT_NEAR(t(1.0 - 1e-9), 20.0, 1e-7);
  EXPECT_NEAR(t(1.0 + 1e-9), 20.0, 1e-7);
}

TEST(EnvironmentTable, Table1DClampsOutsideRange) {
  const Table1D t({-1.0, 2.0}, {4.0, -2.0});
  EXPECT_EQ(t(-1.0001), 4.0);
  EXPECT_EQ(t(-1e300), 4.0);
  EXPECT_EQ(t(-kInf), 4.0);
  EXPECT_EQ(t(2.5), -2.0);
  EXPECT_EQ(t(kInf), -2.0);
  EXPECT_DOUBLE_EQ(t(0.5), 1.0);
}

TEST(EnvironmentTable, Table1DSinglePointIsConstantAndNanPropagates) {
  const Table1D t({2.0}, {7.0});
  EXPECT_EQ(t(-1e9), 7.0);
  EXPECT_EQ(t(2.0), 7.0);
  EXPECT_EQ(t(1e9), 7.0);
  EXPECT_TRUE(std::isnan(t(kNan)));
  EXPECT_TRUE(std::isnan(Table1D({0.0, 1.0}, {0.0, 1.0})(kNan)));
}

TEST(EnvironmentTable, Table1DVector3InterpolatesEachComponent) {
  const Table1DVector3 t({0.0, 10.0}, {Eigen::Vector3d(0, 10, -4), Eigen::Vector3d(20, 0, 4)});
  const Eigen::Vector3d v = t(2.5);
  EXPECT_DOUBLE_EQ(v.x(), 5.0);
  EXPECT_DOUBLE_EQ(v.y(), 7.5);
  EXPECT_DOUBLE_EQ(v.z(), -2.0);
  EXPECT_EQ(t(-3.0), Eigen::Vector3d(0, 10, -4));
  EXPECT_EQ(t(30.0), Eigen::Vector3d(20, 0, 4));
  EXPECT_TRUE(t(kNan).array().isNaN().all());
}

TEST(EnvironmentTable, Table1DValidationMessages) {
  ExpectInvalid(
      [] {
        Table1D({0, 1, 2}, {0, 1});
      },
      "Table1D: x and y sizes differ: x has 3 entries, y has 2");
  ExpectInvalid([] { Table1D({}, {}); }, "Table1D: at least 1 breakpoint required: x is empty");
  ExpectInvalid(
      [] {
        Table1D({0, 1, 2, 2}, {0, 0, 0, 0});
      },
      "Table1D: breakpoints must be strictly increasing: x[3] = 2 <= x[2] = 2");
  ExpectInvalid(
      [] {
        Table1D({0, 1, 0.5}, {0, 0, 0});
      },
      "Table1D: breakpoints must be strictly increasing: x[2] = 0.5 <= x[1] = 1");
  ExpectInvalid(
      [] {
        Table1D({0, kNan}, {0, 0});
      },
      "Table1D: breakpoints must be finite: x[1] = nan");
  ExpectInvalid(
      [] {
        Table1D({-kInf, 0}, {0, 0});
      },
      "Table1D: breakpoints must be finite: x[0] = -inf");
  ExpectInvalid(
      [] {
        Table1D({0, 1, 2}, {0, 1, kInf});
      },
      "Table1D: values must be finite: y[2] = inf");
  ExpectInvalid(
      [] {
        Table1DVector3({0, 1}, {Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, kNan)});
      },
      "Table1D: values must be finite: y[1][2] = nan");
  ExpectInvalid(
      [] {
        Table1D({0, 0.1, 0.1}, {0, 0, 0}, "thrust_N");
      },
      "thrust_N: breakpoints must be strictly increasing: x[2] = 0.1 <= x[1] = 0.1");
  // Values that differ beyond 15 digits are printed with 17 so the message is not "1 <= 1".
  ExpectInvalid(
      [] {
        Table1D({1.0000000000000002, 1.0}, {0, 0});
      },
      "Table1D: breakpoints must be strictly increasing: x[1] = 1 <= x[0] = "
      "1.0000000000000002");
}

// z = 1 + 2x + 3y + 4xy is bilinear, so bilinear interpolation on any grid reproduces it exactly.
double Bilinear(double x, double y) { return 1.0 + 2.0 * x + 3.0 * y + 4.0 * x * y; }

Table2D MakeBilinearTable() {
  const std::vector<double> xs{-1.0, 0.5, 2.0, 6.0};
  const std::vector<double> ys{0.0, 1.0, 4.0};
  Eigen::MatrixXd z(4, 3);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) z(i, j) = Bilinear(xs[i], ys[j]);
  return Table2D(xs, ys, z);
}

TEST(EnvironmentTable, Table2DIsExactOnBilinearFunction) {
  const Table2D t = MakeBilinearTable();
  for (double x : {-1.0, -0.3, 0.5, 1.1, 2.0, 5.9, 6.0})
    for (double y : {0.0, 0.2, 1.0, 3.7, 4.0})
      EXPECT_NEAR(t(x, y), Bilinear(x, y), 1e-13) << "x=" << x << " y=" << y;
}

TEST(EnvironmentTable, Table2DClampsEachAxis) {
  const Table2D t = MakeBilinearTable();
  EXPECT_NEAR(t(-5.0, 2.0), Bilinear(-1.0, 2.0), 1e-13);
  EXPECT_NEAR(t(9.0, 2.0), Bilinear(6.0, 2.0), 1e-13);
  EXPECT_NEAR(t(1.0, -3.0), Bilinear(1.0, 0.0), 1e-13);
  EXPECT_NEAR(t(1.0, 8.0), Bilinear(1.0, 4.0), 1e-13);
  EXPECT_NEAR(t(9.0, 8.0), Bilinear(6.0, 4.0), 1e-13);
  EXPECT_TRUE(std::isnan(t(kNan, 1.0)));
  EXPECT_TRUE(std::isnan(t(1.0, kNan)));
}

TEST(EnvironmentTable, Table2DSingleBreakpointAxisIsConstantAlongIt) {
  Eigen::MatrixXd z(1, 2);
  z << 3.0, 5.0;
  const Table2D t({7.0}, {0.0, 2.0}, z);
  EXPECT_DOUBLE_EQ(t(-100.0, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(t(100.0, 0.5), 3.5);
  Eigen::MatrixXd c(1, 1);
  c << 9.0;
  EXPECT_EQ(Table2D({0.0}, {0.0}, c)(3.0, -4.0), 9.0);
}

TEST(EnvironmentTable, Table2DValidationMessages) {
  const Eigen::MatrixXd z22 = Eigen::MatrixXd::Zero(2, 2);
  ExpectInvalid(
      [&] {
        Table2D({0, 1, 2}, {0, 1}, z22);
      },
      "Table2D: z must have one row per x breakpoint: z has 2 rows, x has 3 entries");
  ExpectInvalid(
      [&] {
        Table2D({0, 1}, {0, 1, 2}, z22);
      },
      "Table2D: z must have one column per y breakpoint: z has 2 columns, y has 3 "
      "entries");
  ExpectInvalid(
      [&] {
        Table2D({}, {0, 1}, Eigen::MatrixXd(0, 2));
      },
      "Table2D: at least 1 breakpoint required: x is empty");
  ExpectInvalid(
      [&] {
        Table2D({0, 1}, {}, Eigen::MatrixXd(2, 0));
      },
      "Table2D: at least 1 breakpoint required: y is empty");
  ExpectInvalid(
      [&] {
        Table2D({1, 0}, {0, 1}, z22);
      },
      "Table2D: breakpoints must be strictly increasing: x[1] = 0 <= x[0] = 1");
  ExpectInvalid(
      [&] {
        Table2D({0, 1}, {3, 3}, z22);
      },
      "Table2D: breakpoints must be strictly increasing: y[1] = 3 <= y[0] = 3");
  ExpectInvalid(
      [&] {
        Table2D({0, kInf}, {0, 1}, z22);
      },
      "Table2D: breakpoints must be finite: x[1] = inf");
  Eigen::MatrixXd bad = z22;
  bad(1, 0) = kNan;
  ExpectInvalid(
      [&] {
        Table2D({0, 1}, {0, 1}, bad, "cd_mach_alpha");
      },
      "cd_mach_alpha: values must be finite: z(1, 0) = nan");
}

TEST(EnvironmentWind, NoneIsStillAir) {
  const Wind w{WindParams{}};
  EXPECT_EQ(w.VelocityNed(0.0), Eigen::Vector3d::Zero());
  EXPECT_EQ(w.VelocityNed(30000.0), Eigen::Vector3d::Zero());
}

TEST(EnvironmentWind, ConstantIsTheSameAtEveryAltitude) {
  WindParams p;
  p.mode = WindParams::Mode::Constant;
  p.constant_ned_m_s = {3.0, -4.0, 0.5};
  const Wind w(p);
  for (double h : {-100.0, 0.0, 1.0e4, 1.0e5}) EXPECT_EQ(w.VelocityNed(h), p.constant_ned_m_s);
}

TEST(EnvironmentWind, TableIsLinearInAltitudeAndClamped) {
  WindParams p;
  p.mode = WindParams::Mode::Table;
  p.table_alt_m = {0.0, 1000.0, 5000.0};
  p.table_ned_m_s = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 5, 0),
                     Eigen::Vector3d(30, -5, 1)};
  const Wind w(p);
  EXPECT_TRUE(w.VelocityNed(500.0).isApprox(Eigen::Vector3d(5, 2.5, 0), 1e-15));
  EXPECT_TRUE(w.VelocityNed(3000.0).isApprox(Eigen::Vector3d(20, 0, 0.5), 1e-15));
  EXPECT_EQ(w.VelocityNed(1000.0), Eigen::Vector3d(10, 5, 0));
  EXPECT_EQ(w.VelocityNed(-50.0), Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(w.VelocityNed(9000.0), Eigen::Vector3d(30, -5, 1));
}

TEST(EnvironmentWind, InvalidParamsAreRejected) {
  WindParams p;
  p.mode = WindParams::Mode::Table;
  p.table_alt_m = {0.0, 1000.0};
  p.table_ned_m_s = {Eigen::Vector3d::Zero()};
  ExpectInvalid([&] { Wind w(p); },
                "WindParams table (alt_m -> ned_m_s): x and y sizes differ: x has 2 entries, y "
                "has 1");
  p.table_alt_m = {};
  p.table_ned_m_s = {};
  ExpectInvalid([&] { Wind w(p); },
                "WindParams table (alt_m -> ned_m_s): at least 1 breakpoint required: x is empty");
  WindParams c;
  c.mode = WindParams::Mode::Constant;
  c.constant_ned_m_s = {0.0, kNan, 0.0};
  ExpectInvalid([&] { Wind w(c); }, "WindParams: constant_ned_m_s must be finite");
  // A table is only validated (and required) in Table mode.
  WindParams none;
  none.table_alt_m = {1.0, 0.0};
  EXPECT_NO_THROW(Wind{none});
}

}  // namespace
}  // namespace rocketsim::dynamics
