// Table3D: trilinear interpolation on (x, y, z) grids, clamped per axis. The truth is
// independent of the implementation: a trilinear polynomial (which trilinear interpolation
// reproduces exactly on any grid), the average of a cell's eight corners at its centre, and
// hand-written values at breakpoints and clamped ends.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "alloc_counter.h"
#include "dynamics/table.h"

namespace rocketsim::dynamics {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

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

// Linear in each variable separately, so trilinear interpolation is exact on any grid.
double Trilinear(double x, double y, double z) {
  return 1.0 + 2.0 * x + 3.0 * y + 5.0 * z + 4.0 * x * y + 6.0 * x * z + 7.0 * y * z +
         8.0 * x * y * z;
}

const std::vector<double> kX{-1.0, 0.5, 2.0, 6.0};
const std::vector<double> kY{0.0, 1.0, 4.0};
const std::vector<double> kZ{-2.0, -1.5, 3.0};

std::vector<double> Sample(const std::function<double(double, double, double)>& f) {
  std::vector<double> v;
  for (double x : kX)
    for (double y : kY)
      for (double z : kZ) v.push_back(f(x, y, z));
  return v;
}

Table3D PolynomialTable() { return Table3D(kX, kY, kZ, Sample(Trilinear)); }

TEST(AeroTable3D, ExactAtBreakpointsAndStoredZFastest) {
  const Table3D t = PolynomialTable();
  for (std::size_t i = 0; i < kX.size(); ++i)
    for (std::size_t j = 0; j < kY.size(); ++j)
      for (std::size_t k = 0; k < kZ.size(); ++k) {
        const double want = Trilinear(kX[i], kY[j], kZ[k]);
        EXPECT_EQ(t(kX[i], kY[j], kZ[k]), want);
        EXPECT_EQ(t.at(i, j, k), want);
      }
  // values[(i * ny + j) * nz + k]: the second stored value is (x0, y0, z1).
  EXPECT_EQ(t.values()[1], Trilinear(-1.0, 0.0, -1.5));
  EXPECT_EQ(t.values()[3], Trilinear(-1.0, 1.0, -2.0));
}

TEST(AeroTable3D, ReproducesATrilinearPolynomialBetweenBreakpoints) {
  const Table3D t = PolynomialTable();
  for (double x : {-1.0, -0.3, 0.5, 1.1, 5.9})
    for (double y : {0.0, 0.2, 3.7, 4.0})
      for (double z : {-2.0, -1.9, 0.0, 2.5})
        EXPECT_NEAR(t(x, y, z), Trilinear(x, y, z), 1e-12) << x << " " << y << " " << z;
}

TEST(AeroTable3D, CellCentreIsTheAverageOfItsEightCorners) {
  // Arbitrary (non-polynomial) corner values on a 2 x 2 x 2 grid.
  const std::vector<double> v{3.0, -1.0, 4.0, 1.5, -5.0, 9.0, 2.0, 6.5};
  const Table3D t({0.0, 2.0}, {10.0, 20.0}, {-1.0, 1.0}, v);
  double mean = 0.0;
  for (double c : v) mean += c / 8.0;  // 2.5
  EXPECT_NEAR(t(1.0, 15.0, 0.0), mean, 1e-15);
  EXPECT_NEAR(mean, 2.5, 1e-15);
  // Centre of a face (z = -1): the mean of its four corners v[0], v[2], v[4], v[6].
  EXPECT_NEAR(t(1.0, 15.0, -1.0), (3.0 + 4.0 - 5.0 + 2.0) / 4.0, 1e-15);
  // Midpoint of an edge (x = 0, y = 10): the mean of its two ends.
  EXPECT_NEAR(t(0.0, 10.0, 0.0), (3.0 - 1.0) / 2.0, 1e-15);
}

TEST(AeroTable3D, ClampsEachAxisIndependently) {
  const Table3D t = PolynomialTable();
  EXPECT_NEAR(t(-5.0, 2.0, 0.5), Trilinear(-1.0, 2.0, 0.5), 1e-12);
  EXPECT_NEAR(t(9.0, 2.0, 0.5), Trilinear(6.0, 2.0, 0.5), 1e-12);
  EXPECT_NEAR(t(1.0, -3.0, 0.5), Trilinear(1.0, 0.0, 0.5), 1e-12);
  EXPECT_NEAR(t(1.0, 8.0, 0.5), Trilinear(1.0, 4.0, 0.5), 1e-12);
  EXPECT_NEAR(t(1.0, 2.0, -7.0), Trilinear(1.0, 2.0, -2.0), 1e-12);
  EXPECT_NEAR(t(1.0, 2.0, 7.0), Trilinear(1.0, 2.0, 3.0), 1e-12);
  EXPECT_EQ(t(-9.0, -9.0, -9.0), Trilinear(-1.0, 0.0, -2.0));  // a corner, exactly
  EXPECT_EQ(t(9.0, 9.0, 9.0), Trilinear(6.0, 4.0, 3.0));
  EXPECT_TRUE(std::isnan(t(kNan, 1.0, 0.0)));
  EXPECT_TRUE(std::isnan(t(1.0, kNan, 0.0)));
  EXPECT_TRUE(std::isnan(t(1.0, 1.0, kNan)));
}

TEST(AeroTable3D, SingleBreakpointAxisIsConstantAlongIt) {
  // One z breakpoint: bilinear in (x, y), any z gives the same value.
  const Table3D tz({0.0, 2.0}, {0.0, 1.0}, {5.0}, {1.0, 3.0, 5.0, 11.0});
  for (double z : {-100.0, 5.0, 100.0}) {
    EXPECT_EQ(tz(0.0, 1.0, z), 3.0);
    EXPECT_DOUBLE_EQ(tz(1.0, 0.5, z), (1.0 + 3.0 + 5.0 + 11.0) / 4.0);
  }
  // One x and one y breakpoint: linear in z only.
  const Table3D txy({7.0}, {-3.0}, {0.0, 4.0}, {2.0, 10.0});
  EXPECT_DOUBLE_EQ(txy(-50.0, 50.0, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(txy(50.0, -50.0, 3.0), 8.0);
  EXPECT_EQ(Table3D({0.0}, {0.0}, {0.0}, {9.0})(3.0, -4.0, 1e9), 9.0);
}

TEST(AeroTable3D, WithOneZBreakpointEqualsTable2DBitForBit) {
  // A 2-D data set stored as 3-D must give Table2D's numbers (same order of operations).
  const std::vector<double> xs{0.0, 0.8, 1.2, 3.0}, ys{-0.3, 0.0, 0.1, 0.35};
  Eigen::MatrixXd z(4, 4);
  std::vector<double> flat;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      z(i, j) = std::sin(1.7 * i + 0.37 * j) + 0.1 * i * j;
      flat.push_back(z(i, j));
    }
  const Table2D t2(xs, ys, z);
  const Table3D t3(xs, ys, {0.0}, flat);
  for (double x : {-1.0, 0.0, 0.31, 0.8, 1.07, 2.999, 5.0})
    for (double y : {-1.0, -0.3, -0.123, 0.05, 0.34, 1.0}) EXPECT_EQ(t3(x, y, 0.7), t2(x, y));
}

TEST(AeroTable3D, LookupIsAllocationFreeAndSafeFromManyThreads) {
  const Table3D t = PolynomialTable();
  ASSERT_TRUE(support::CountsAllocations());
  const long before = support::AllocationCount();
  double sum = 0.0;
  for (int n = 0; n < 1000; ++n) sum += t(-1.0 + 0.007 * n, 0.004 * n, -2.0 + 0.005 * n);
  EXPECT_EQ(support::AllocationCount() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
  // Stateless lookup: concurrent readers all get the single-threaded answer.
  std::vector<int> wrong(4, 0);
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k) {
    threads.emplace_back([&t, &wrong, k] {
      for (int n = 0; n < 20000; ++n) {
        const double x = -1.0 + 1e-4 * ((n * 7 + k) % 70000), y = 1e-4 * (n % 40000);
        if (std::fabs(t(x, y, 0.25) - Trilinear(x, y, 0.25)) > 1e-11) ++wrong[k];
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int k = 0; k < 4; ++k) EXPECT_EQ(wrong[k], 0) << "thread " << k;
}

TEST(AeroTable3D, ValidationMessagesNameTheRuleAndTheIndex) {
  const std::vector<double> v8(8, 0.0);
  ExpectInvalid(
      [&] {
        Table3D({0, 1}, {0, 1}, {0, 1, 2}, v8);
      },
      "Table3D: values must have one entry per grid point (x * y * z = 2 * 2 * 3 = 12): "
      "values has 8 entries");
  ExpectInvalid(
      [&] {
        Table3D({}, {0, 1}, {0, 1}, {});
      },
      "Table3D: at least 1 breakpoint required: x is empty");
  ExpectInvalid(
      [&] {
        Table3D({0, 1}, {0, 1}, {}, {});
      },
      "Table3D: at least 1 breakpoint required: z is empty");
  ExpectInvalid(
      [&] {
        Table3D({0, 1}, {2, 1}, {0, 1}, v8);
      },
      "Table3D: breakpoints must be strictly increasing: y[1] = 1 <= y[0] = 2");
  ExpectInvalid(
      [&] {
        Table3D({0, 1}, {0, 1}, {0.5, 0.5}, v8, "CY");
      },
      "CY: breakpoints must be strictly increasing: z[1] = 0.5 <= z[0] = 0.5");
  ExpectInvalid(
      [&] {
        Table3D({0, 1}, {0, 1}, {0, kInf}, v8);
      },
      "Table3D: breakpoints must be finite: z[1] = inf");
  std::vector<double> bad = v8;
  bad[5] = kNan;  // (i, j, k) = (1, 0, 1)
  ExpectInvalid(
      [&] {
        Table3D({0, 1}, {0, 1}, {0, 1}, bad, "Cm");
      },
      "Cm: values must be finite: v(1, 0, 1) = nan");
}

}  // namespace
}  // namespace rocketsim::dynamics
