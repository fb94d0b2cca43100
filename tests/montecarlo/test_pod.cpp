// The hit/miss POD fit (montecarlo/pod.h): on data drawn from a known logistic curve its a50
// and a90 intervals cover the truth at about their confidence; its estimate solves the score
// equations; degenerate data give no fit.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "montecarlo/pod.h"

namespace mc = rocketsim::montecarlo;

namespace {

// Hit/miss data at log-uniform sizes in [0.3, 30] from POD(a) = logistic(b0 + b1 ln a).
void Draw(std::uint64_t seed, int n, double b0, double b1, std::vector<double>* a,
          std::vector<bool>* y) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  a->clear(), y->clear();
  for (int i = 0; i < n; ++i) {
    const double size = 0.3 * std::pow(100.0, u(rng));
    const double p = 1.0 / (1.0 + std::exp(-(b0 + b1 * std::log(size))));
    a->push_back(size);
    y->push_back(u(rng) < p);
  }
}

// spans of bool need contiguous storage: std::vector<bool> has none.
std::vector<char> Bytes(const std::vector<bool>& y) { return {y.begin(), y.end()}; }

mc::PodFit Fit(const std::vector<double>& a, const std::vector<bool>& y) {
  const std::vector<char> b = Bytes(y);
  return mc::FitPod(a, std::span<const bool>(reinterpret_cast<const bool*>(b.data()), b.size()));
}

}  // namespace

// True curve: a50 = 2, slope 3 per ln unit, so a90 = 2 exp(ln 9 / 3) = 4.160. Over 40 seeds
// of 300 trials each, the 95 % likelihood-ratio intervals must cover the truth in at least 34 (if
// the coverage is 0.95, P(X <= 33) = 0.014 for X ~ Binomial(40, 0.95)); and not in all of them at a
// 50 % interval (an interval that covers always would be too wide). Over 1000 other seeds
// the 95 % and 50 % intervals covered the truth 950 and 490 times.
TEST(PodFit, RecoversA50AndA90OfAKnownCurveWithinTheirIntervals) {
  const double b1 = 3.0, b0 = -b1 * std::log(2.0), a90 = 2.0 * std::exp(std::log(9.0) / b1);
  int cover50 = 0, cover90 = 0, narrow = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    std::vector<double> a;
    std::vector<bool> y;
    Draw(seed, 300, b0, b1, &a, &y);
    const mc::PodFit f = Fit(a, y);
    ASSERT_TRUE(f.defined) << f.why;
    EXPECT_LT(f.a50_lo, f.a50);
    EXPECT_LT(f.a50, f.a50_hi);
    cover50 += f.a50_lo <= 2.0 && 2.0 <= f.a50_hi;
    cover90 += f.a90_lo <= a90 && a90 <= f.a90_hi;
    const std::vector<char> bytes = Bytes(y);
    const mc::PodFit half = mc::FitPod(
        a, std::span<const bool>(reinterpret_cast<const bool*>(bytes.data()), bytes.size()), 0.5);
    narrow += half.a50_lo <= 2.0 && 2.0 <= half.a50_hi;
  }
  EXPECT_GE(cover50, 34);
  EXPECT_GE(cover90, 34);
  EXPECT_LT(narrow, 40);
}

// For many trials the likelihood-ratio interval approaches the delta-method (Wald) one (both
// are asymptotically exact): with 20000 trials their ends agree within 3 % of the width.
TEST(PodFit, LikelihoodRatioIntervalApproachesTheWaldOneForManyTrials) {
  std::vector<double> a;
  std::vector<bool> y;
  Draw(3, 20000, -3.0 * std::log(2.0), 3.0, &a, &y);
  const mc::PodFit f = Fit(a, y);
  ASSERT_TRUE(f.defined);
  for (const double q : {0.5, 0.9}) {
    const mc::PodQuantile w = mc::PodSize(f, q);
    const double lr_lo = q == 0.5 ? f.a50_lo : f.a90_lo, lr_hi = q == 0.5 ? f.a50_hi : f.a90_hi;
    const double width = std::log(w.hi / w.lo);
    EXPECT_NEAR(std::log(lr_lo), std::log(w.lo), 0.03 * width) << q;
    EXPECT_NEAR(std::log(lr_hi), std::log(w.hi), 0.03 * width) << q;
  }
}

// In a small sample the profile interval is asymmetric in ln a (wider towards the sizes with
// few trials), where the Wald interval is symmetric by construction.
TEST(PodFit, LikelihoodRatioIntervalIsAsymmetricInSmallSamples) {
  std::vector<double> a;
  std::vector<bool> y;
  Draw(5, 60, -3.0 * std::log(2.0), 3.0, &a, &y);
  const mc::PodFit f = Fit(a, y);
  ASSERT_TRUE(f.defined) << f.why;
  const mc::PodQuantile w = mc::PodSize(f, 0.9);
  EXPECT_NEAR(std::log(w.hi / w.a), std::log(w.a / w.lo), 1e-9);
  EXPECT_GT(std::abs(std::log(f.a90_hi / f.a90) - std::log(f.a90 / f.a90_lo)),
            0.05 * std::log(f.a90_hi / f.a90_lo));
}

// At the maximum the score vanishes: sum (y - p) = 0 and sum ln a (y - p) = 0.
TEST(PodFit, EstimateSolvesTheScoreEquations) {
  std::vector<double> a;
  std::vector<bool> y;
  Draw(7, 200, -1.0, 2.0, &a, &y);
  const mc::PodFit f = Fit(a, y);
  ASSERT_TRUE(f.defined);
  double s0 = 0, s1 = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double r = (y[i] ? 1.0 : 0.0) - mc::PodAt(f, a[i]);
    s0 += r, s1 += r * std::log(a[i]);
  }
  EXPECT_NEAR(s0, 0.0, 1e-8);
  EXPECT_NEAR(s1, 0.0, 1e-8);
  EXPECT_NEAR(mc::PodAt(f, f.a50), 0.5, 1e-12);
  EXPECT_NEAR(mc::PodAt(f, f.a90), 0.9, 1e-12);
  EXPECT_EQ(f.n, 200);
}

TEST(PodFit, DegenerateDataHaveNoFit) {
  const std::vector<double> a = {0.5, 1, 2, 4};
  auto why = [&](const std::vector<bool>& y, const std::vector<double>& s) {
    const mc::PodFit f = Fit(s, y);
    EXPECT_FALSE(f.defined);
    EXPECT_TRUE(std::isnan(mc::PodAt(f, 1.0)));
    EXPECT_TRUE(std::isnan(mc::PodSize(f, 0.5).a));
    return f.why;
  };
  EXPECT_EQ(why({}, {}), "no trials");
  EXPECT_EQ(why({true, true, true, true}, a), "all hits");
  EXPECT_EQ(why({false, false, false, false}, a), "all misses");
  EXPECT_EQ(why({true, false, true}, {1, 1, 1}), "a single size");
  EXPECT_NE(why({false, false, true, true}, a).find("separation"), std::string::npos);
  // Quasi-complete: a tie at the boundary still leaves the likelihood unbounded.
  EXPECT_NE(why({false, true, false, true}, {0.5, 1, 1, 4}).find("separation"), std::string::npos);
  EXPECT_NE(why({true, true, false, false}, a).find("separation"), std::string::npos);
  // Overlapping but decreasing with size.
  EXPECT_NE(why({true, false, true, false, false}, {0.5, 1, 2, 3, 4}).find("slope"),
            std::string::npos);
  EXPECT_THROW(Fit({0.0, 1.0}, {true, false}), std::invalid_argument);
}
