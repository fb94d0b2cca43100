#include "montecarlo/stats.h"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace rocketsim::montecarlo {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void RequireNoNaN(std::span<const double> x, const char* what) {
  if (std::ranges::any_of(x, [](double v) { return std::isnan(v); }))
    throw std::invalid_argument(std::string(what) + ": NaN in the sample");
}

std::vector<double> Sorted(std::span<const double> x, const char* what) {
  RequireNoNaN(x, what);
  std::vector<double> s(x.begin(), x.end());
  std::ranges::sort(s);
  return s;
}

// Type-7 percentile of an already sorted, non-empty sample.
double SortedPercentile(const std::vector<double>& s, double percent) {
  const double h = static_cast<double>(s.size() - 1) * percent / 100.0;
  const auto i = static_cast<std::size_t>(std::floor(h));
  const double frac = h - static_cast<double>(i);
  // Exact order statistic when h is integral (also keeps it finite next to an infinity).
  if (frac == 0 || i + 1 >= s.size()) return s[std::min(i, s.size() - 1)];
  return std::lerp(s[i], s[i + 1], frac);
}

void RequirePercent(double percent) {
  if (!(percent >= 0 && percent <= 100))
    throw std::invalid_argument("Percentile: percent must be in [0, 100], got " +
                                std::to_string(percent));
}

}  // namespace

RateInterval WilsonInterval(long k, long n, double confidence) {
  if (n < 0 || k < 0 || k > n)
    throw std::invalid_argument("WilsonInterval: need 0 <= k <= n, got k=" + std::to_string(k) +
                                " n=" + std::to_string(n));
  if (!(confidence > 0 && confidence < 1))
    throw std::invalid_argument("WilsonInterval: confidence must be in (0, 1)");
  if (n == 0) return {kNaN, 0.0, 1.0};
  const double z = boost::math::quantile(boost::math::normal_distribution<double>(0, 1),
                                         1 - (1 - confidence) / 2);
  const double nd = static_cast<double>(n), p = static_cast<double>(k) / nd, z2 = z * z;
  const double denom = 1 + z2 / nd;
  const double centre = (p + z2 / (2 * nd)) / denom;
  const double half = z / denom * std::sqrt(p * (1 - p) / nd + z2 / (4 * nd * nd));
  // Clamp rounding (e.g. hi = 1 - 1e-16 for k = n) so k = 0 / k = n give exactly 0 / 1.
  return {p, k == 0 ? 0.0 : centre - half, k == n ? 1.0 : centre + half};
}

double Percentile(std::span<const double> sample, double percent) {
  RequirePercent(percent);
  if (sample.empty()) return kNaN;
  return SortedPercentile(Sorted(sample, "Percentile"), percent);
}

double Median(std::span<const double> sample) { return Percentile(sample, 50); }

Summary Summarize(std::span<const double> sample) {
  if (sample.empty()) return {0, kNaN, kNaN, kNaN, kNaN, kNaN};
  const std::vector<double> s = Sorted(sample, "Summarize");
  const double n = static_cast<double>(s.size());
  return {static_cast<long>(s.size()),
          std::reduce(s.begin(), s.end()) / n,
          SortedPercentile(s, 50),
          SortedPercentile(s, 95),
          s.front(),
          s.back()};
}

Histogram MakeHistogram(std::span<const double> sample, std::span<const double> edges) {
  if (edges.size() < 2 || !std::ranges::all_of(edges, [](double e) { return std::isfinite(e); }) ||
      std::ranges::adjacent_find(edges, std::ranges::greater_equal{}) != edges.end())
    throw std::invalid_argument("MakeHistogram: need >= 2 finite, strictly increasing edges");
  RequireNoNaN(sample, "MakeHistogram");
  Histogram h{{edges.begin(), edges.end()}, std::vector<long>(edges.size() - 1, 0), 0, 0};
  for (double v : sample) {
    if (v < edges.front()) {
      ++h.below;
    } else if (v > edges.back()) {
      ++h.above;
    } else {
      // First edge > v, minus one, is v's bin; v == e_m falls in the last bin.
      const auto bin = std::ranges::upper_bound(edges, v) - edges.begin() - 1;
      ++h.counts[std::min<std::size_t>(bin, h.counts.size() - 1)];
    }
  }
  return h;
}

std::vector<RocPoint> Roc(std::span<const double> fault_free, std::span<const double> faulty,
                          std::span<const double> thresholds) {
  const std::vector<double> ff = Sorted(fault_free, "Roc"), f = Sorted(faulty, "Roc");
  RequireNoNaN(thresholds, "Roc (thresholds)");
  // Number of sorted values strictly above t.
  auto above = [](const std::vector<double>& s, double t) {
    return static_cast<long>(s.end() - std::ranges::upper_bound(s, t));
  };
  auto fraction = [](long k, std::size_t n) {
    return n == 0 ? kNaN : static_cast<double>(k) / static_cast<double>(n);
  };
  std::vector<RocPoint> out;
  out.reserve(thresholds.size());
  for (double t : thresholds) {
    const long fa = above(ff, t), det = above(f, t);
    out.push_back({t, fa, det, fraction(fa, ff.size()), fraction(det, f.size())});
  }
  return out;
}

double McNemarExactP(long b, long c) {
  if (b < 0 || c < 0) throw std::invalid_argument("McNemarExactP: negative count");
  const long n = b + c;
  if (n == 0) return 1.0;
  const boost::math::binomial_distribution<double> x(static_cast<double>(n), 0.5);
  return std::min(1.0, 2.0 * boost::math::cdf(x, static_cast<double>(std::min(b, c))));
}

}  // namespace rocketsim::montecarlo
