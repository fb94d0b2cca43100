// Statistics on synthetic inputs with answers worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "montecarlo/stats.h"

namespace mc = rocketsim::montecarlo;

namespace {

// Independent form of the Wilson interval: the bounds are the roots p of
//   (p_hat - p)^2 = z^2 p (1 - p) / n,  i.e.  (n + z^2) p^2 - (2k + z^2) p + k^2 / n = 0,
//   p = (2k + z^2 -+ z sqrt(z^2 + 4 k (n - k) / n)) / (2 (n + z^2)),
// with z typed in from tables (not from Boost, which the implementation uses).
std::pair<double, double> WilsonRoots(double k, double n, double z) {
  const double root = z * std::sqrt(z * z + 4 * k * (n - k) / n);
  const double den = 2 * (n + z * z);
  return {(2 * k + z * z - root) / den, (2 * k + z * z + root) / den};
}
constexpr double kZ95 = 1.959963984540054;  // Phi^-1(0.975)
constexpr double kZ99 = 2.575829303548901;  // Phi^-1(0.995)

}  // namespace

TEST(Wilson, MatchesQuadraticRoots) {
  for (const auto& [k, n] : std::vector<std::pair<long, long>>{{81, 263}, {1, 2}, {7, 1000}}) {
    const auto [lo95, hi95] = WilsonRoots(k, n, kZ95);
    const mc::RateInterval w95 = mc::WilsonInterval(k, n);
    EXPECT_DOUBLE_EQ(w95.rate, static_cast<double>(k) / n);
    EXPECT_NEAR(w95.lo, lo95, 1e-13) << k << "/" << n;
    EXPECT_NEAR(w95.hi, hi95, 1e-13) << k << "/" << n;
    const auto [lo99, hi99] = WilsonRoots(k, n, kZ99);
    const mc::RateInterval w99 = mc::WilsonInterval(k, n, 0.99);
    EXPECT_NEAR(w99.lo, lo99, 1e-13);
    EXPECT_NEAR(w99.hi, hi99, 1e-13);
  }
}

// Worked examples of Newcombe (1998), Statistics in Medicine 17:857-872, method 3 (Wilson score
// without continuity correction), 95 %, published to 4 decimals. The values also follow from
// WilsonRoots: 81/263 -> 0.255289, 0.366210; 15/148 -> 0.062386, 0.160487;
// 0/20 -> 0, 0.161130; 1/29 -> 0.006113, 0.171755.
TEST(Wilson, NewcombeExamples) {
  struct Case {
    long k, n;
    double lo, hi;
  };
  for (const Case& c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605},
                        Case{0, 20, 0.0, 0.1611}, Case{1, 29, 0.0061, 0.1718}}) {
    const mc::RateInterval w = mc::WilsonInterval(c.k, c.n);
    EXPECT_NEAR(w.lo, c.lo, 5e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(w.hi, c.hi, 5e-5) << c.k << "/" << c.n;
  }
}

TEST(Wilson, EdgeCases) {
  const mc::RateInterval empty = mc::WilsonInterval(0, 0);
  EXPECT_TRUE(std::isnan(empty.rate));
  EXPECT_EQ(empty.lo, 0.0);
  EXPECT_EQ(empty.hi, 1.0);
  // k = 0: lo exactly 0, hi = z^2 / (n + z^2); k = n: the mirror image, hi exactly 1.
  const mc::RateInterval none = mc::WilsonInterval(0, 10), all = mc::WilsonInterval(10, 10);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, kZ95 * kZ95 / (10 + kZ95 * kZ95), 1e-14);
  EXPECT_EQ(all.hi, 1.0);
  EXPECT_NEAR(all.lo, 1 - none.hi, 1e-14);
  // Symmetry k <-> n - k.
  const mc::RateInterval a = mc::WilsonInterval(3, 17), b = mc::WilsonInterval(14, 17);
  EXPECT_NEAR(a.lo, 1 - b.hi, 1e-14);
  EXPECT_NEAR(a.hi, 1 - b.lo, 1e-14);
  EXPECT_THROW(mc::WilsonInterval(-1, 5), std::invalid_argument);
  EXPECT_THROW(mc::WilsonInterval(6, 5), std::invalid_argument);
  EXPECT_THROW(mc::WilsonInterval(1, 5, 1.0), std::invalid_argument);
  EXPECT_THROW(mc::WilsonInterval(1, 5, 0.0), std::invalid_argument);
}

// Type 7: sorted x, h = (n - 1) p / 100, x[floor h] + frac(h) (x[floor h + 1] - x[floor h]).
TEST(Percentile, OddSampleByHand) {
  const std::vector<double> x{3, 1, 4, 1, 5};  // sorted 1 1 3 4 5, n - 1 = 4
  EXPECT_DOUBLE_EQ(mc::Percentile(x, 0), 1);
  EXPECT_DOUBLE_EQ(mc::Percentile(x, 10), 1);    // h = 0.4: 1 + 0.4 (1 - 1)
  EXPECT_DOUBLE_EQ(mc::Percentile(x, 25), 1);    // h = 1
  EXPECT_DOUBLE_EQ(mc::Percentile(x, 30), 1.4);  // h = 1.2: 1 + 0.2 (3 - 1)
  EXPECT_DOUBLE_EQ(mc::Percentile(x, 50), 3);    // h = 2
  EXPECT_DOUBLE_EQ(mc::Percentile(x, 75), 4);    // h = 3
  EXPECT_DOUBLE_EQ(mc::Percentile(x, 90), 4.6);  // h = 3.6: 4 + 0.6 (5 - 4)
  EXPECT_DOUBLE_EQ(mc::Percentile(x, 95), 4.8);  // h = 3.8
  EXPECT_DOUBLE_EQ(mc::Percentile(x, 100), 5);
  EXPECT_DOUBLE_EQ(mc::Median(x), 3);
}

TEST(Percentile, EvenSampleByHand) {
  const std::vector<double> x{40, 10, 30, 20};           // sorted 10 20 30 40, n - 1 = 3
  EXPECT_DOUBLE_EQ(mc::Median(x), 25);                   // h = 1.5
  EXPECT_DOUBLE_EQ(mc::Percentile(x, 95), 38.5);         // h = 2.85: 30 + 0.85 * 10
  EXPECT_DOUBLE_EQ(mc::Percentile(x, 5), 11.5);          // h = 0.15: 10 + 0.15 * 10
  EXPECT_NEAR(mc::Percentile(x, 100.0 / 3), 20, 1e-12);  // h = 1
}

TEST(Percentile, EdgeCases) {
  EXPECT_TRUE(std::isnan(mc::Percentile(std::vector<double>{}, 50)));
  EXPECT_TRUE(std::isnan(mc::Median(std::vector<double>{})));
  const std::vector<double> one{7};
  EXPECT_EQ(mc::Percentile(one, 0), 7);
  EXPECT_EQ(mc::Percentile(one, 63), 7);
  EXPECT_EQ(mc::Percentile(one, 100), 7);
  const std::vector<double> x{1, 2};
  EXPECT_THROW(mc::Percentile(x, -1), std::invalid_argument);
  EXPECT_THROW(mc::Percentile(x, 100.5), std::invalid_argument);
  EXPECT_THROW(mc::Percentile(x, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  const std::vector<double> with_nan{1, std::numeric_limits<double>::quiet_NaN()};
  EXPECT_THROW(mc::Percentile(with_nan, 50), std::invalid_argument);
  // Infinite values are ordinary order statistics.
  const std::vector<double> inf{1, 2, std::numeric_limits<double>::infinity()};
  EXPECT_EQ(mc::Median(inf), 2);
}

TEST(Summary, ByHand) {
  const mc::Summary s = mc::Summarize(std::vector<double>{100, 2, 4, 1, 3});
  EXPECT_EQ(s.n, 5);
  EXPECT_DOUBLE_EQ(s.mean, 22);  // 110 / 5
  EXPECT_DOUBLE_EQ(s.median, 3);
  EXPECT_DOUBLE_EQ(s.p95, 80.8);  // h = 3.8: 4 + 0.8 (100 - 4)
  EXPECT_EQ(s.min, 1);
  EXPECT_EQ(s.max, 100);
  const mc::Summary e = mc::Summarize(std::vector<double>{});
  EXPECT_EQ(e.n, 0);
  for (double v : {e.mean, e.median, e.p95, e.min, e.max}) EXPECT_TRUE(std::isnan(v));
}

TEST(Histogram, BinsAndOutside) {
  const std::vector<double> edges{0, 1, 2, 3};
  const mc::Histogram h =
      mc::MakeHistogram(std::vector<double>{-1, 0, 0.5, 1, 1.999, 2, 3, 3.5}, edges);
  EXPECT_EQ(h.edges, edges);
  EXPECT_EQ(h.counts, (std::vector<long>{2, 2, 2}));  // [0,1): 0 0.5; [1,2): 1 1.999; [2,3]: 2 3
  EXPECT_EQ(h.below, 1);
  EXPECT_EQ(h.above, 1);
  const mc::Histogram empty = mc::MakeHistogram(std::vector<double>{}, edges);
  EXPECT_EQ(empty.counts, (std::vector<long>{0, 0, 0}));
  const double inf = std::numeric_limits<double>::infinity();
  for (const std::vector<double>& bad : {std::vector<double>{1}, std::vector<double>{0, 0},
                                         std::vector<double>{1, 0}, std::vector<double>{0, inf}})
    EXPECT_THROW(mc::MakeHistogram(std::vector<double>{0.5}, bad), std::invalid_argument);
  EXPECT_THROW(mc::MakeHistogram(std::vector<double>{std::nan("")}, edges), std::invalid_argument);
}

TEST(Roc, StrictThresholdByHand) {
  const std::vector<double> fault_free{0.4, 0.1, 0.3, 0.2}, faulty{0.7, 0.3, 0.5};
  const std::vector<mc::RocPoint> roc =
      mc::Roc(fault_free, faulty, std::vector<double>{1.0, 0.3, 0.0, 0.6});
  ASSERT_EQ(roc.size(), 4u);
  // Thresholds in input order; alarm iff statistic > threshold (0.3 itself does not alarm).
  struct Expect {
    double t;
    long fa, det;
  };
  const Expect expect[] = {{1.0, 0, 0}, {0.3, 1, 2}, {0.0, 4, 3}, {0.6, 0, 1}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(roc[i].threshold, expect[i].t);
    EXPECT_EQ(roc[i].false_alarms, expect[i].fa) << i;
    EXPECT_EQ(roc[i].detections, expect[i].det) << i;
    EXPECT_DOUBLE_EQ(roc[i].false_alarm_rate, expect[i].fa / 4.0) << i;
    EXPECT_DOUBLE_EQ(roc[i].detection_rate, expect[i].det / 3.0) << i;
  }
}

TEST(Roc, EmptySetsGiveNaN) {
  const std::vector<mc::RocPoint> roc =
      mc::Roc(std::vector<double>{1, 2}, std::vector<double>{}, std::vector<double>{1.5});
  ASSERT_EQ(roc.size(), 1u);
  EXPECT_DOUBLE_EQ(roc[0].false_alarm_rate, 0.5);
  EXPECT_EQ(roc[0].detections, 0);
  EXPECT_TRUE(std::isnan(roc[0].detection_rate));
  EXPECT_TRUE(mc::Roc(std::vector<double>{}, std::vector<double>{}, std::vector<double>{}).empty());
}

// Exact McNemar p-values computed by hand from the binomial(b + c, 1/2) tail:
// b=1, c=9: 2 (1 + 10) / 2^10 = 0.021484375; b=2, c=8: 2 (1 + 10 + 45) / 2^10 = 0.109375;
// b=0, c=5: 2 / 2^5 = 0.0625; b=3, c=0: 2 / 2^3 = 0.25; b = c and b + c = 0: 1.
TEST(McNemar, ExactPValuesOfHandComputedCases) {
  EXPECT_DOUBLE_EQ(mc::McNemarExactP(1, 9), 0.021484375);
  EXPECT_DOUBLE_EQ(mc::McNemarExactP(9, 1), 0.021484375);
  EXPECT_DOUBLE_EQ(mc::McNemarExactP(2, 8), 0.109375);
  EXPECT_DOUBLE_EQ(mc::McNemarExactP(0, 5), 0.0625);
  EXPECT_DOUBLE_EQ(mc::McNemarExactP(3, 0), 0.25);
  EXPECT_DOUBLE_EQ(mc::McNemarExactP(5, 5), 1.0);
  EXPECT_DOUBLE_EQ(mc::McNemarExactP(40, 40), 1.0);
  EXPECT_DOUBLE_EQ(mc::McNemarExactP(0, 0), 1.0);
  // 0 vs 20: 2 / 2^20.
  EXPECT_NEAR(mc::McNemarExactP(0, 20), 2.0 / 1048576.0, 1e-18);
  EXPECT_THROW(mc::McNemarExactP(-1, 2), std::invalid_argument);
}
