// Statistics for Monte Carlo results: binomial rate intervals (Wilson score), sample
// percentiles (Hyndman & Fan type 7), summaries, histograms, ROC curves and the exact
// McNemar test of paired binary outcomes.
//
// All functions are pure. Sample values must not be NaN (std::invalid_argument otherwise):
// filter runs without a value (e.g. no detection) before calling. +-inf are ordinary values
// (a percentile interpolated towards one is infinite). Units are the caller's.
#pragma once

#include <span>
#include <vector>

namespace rocketsim::montecarlo {

// Binomial rate k / n with a two-sided confidence interval [lo, hi], all in [0, 1].
struct RateInterval {
  double rate = 0, lo = 0, hi = 0;
};

// Wilson score interval for k successes in n trials at the two-sided `confidence` (0 < c < 1),
// z = standard-normal quantile at 1 - (1 - c) / 2 (1.95996 for 0.95):
//   centre = (p + z^2/2n) / (1 + z^2/n),  half = z / (1 + z^2/n) * sqrt(p(1-p)/n + z^2/4n^2).
// n == 0 -> {NaN, 0, 1}. Requires 0 <= k <= n (std::invalid_argument otherwise).
RateInterval WilsonInterval(long k, long n, double confidence = 0.95);

// Percentile `percent` in [0, 100] of `sample` (any order) by linear interpolation between
// order statistics: with x sorted and h = (n - 1) percent / 100, x[floor h] + frac(h) (x[floor
// h + 1] - x[floor h]) (Hyndman & Fan type 7, default of R quantile() and numpy.percentile).
// Empty sample -> NaN. percent outside [0, 100] -> std::invalid_argument.
double Percentile(std::span<const double> sample, double percent);
double Median(std::span<const double> sample);  // Percentile(sample, 50)

struct Summary {
  long n = 0;
  double mean = 0, median = 0, p95 = 0, min = 0, max = 0;  // all NaN when n == 0
};
Summary Summarize(std::span<const double> sample);

// Counts per bin for bin edges e_0 < e_1 < ... < e_m (m >= 1, strictly increasing, finite):
// bin i is [e_i, e_{i+1}), the last bin also includes e_m (as numpy.histogram). Values below
// e_0 or above e_m are counted in `below` / `above`, not in a bin.
struct Histogram {
  std::vector<double> edges;
  std::vector<long> counts;  // edges.size() - 1 bins
  long below = 0, above = 0;
};
Histogram MakeHistogram(std::span<const double> sample, std::span<const double> edges);

// One ROC point. An alarm is raised when a statistic is strictly greater than the threshold
// (as fdi's `fd > threshold`). false_alarm_rate = false_alarms / fault_free.size(),
// detection_rate = detections / faulty.size(); NaN for an empty set. The counts allow
// WilsonInterval on either rate.
struct RocPoint {
  double threshold = 0;
  long false_alarms = 0, detections = 0;
  double false_alarm_rate = 0, detection_rate = 0;
};

// ROC at each threshold (output in the order of `thresholds`). `fault_free` and `faulty` hold
// one statistic per run (e.g. the peak test statistic of each run, so a rate is a per-run
// fraction) or per sample (a per-sample fraction); the function does not care which.
std::vector<RocPoint> Roc(std::span<const double> fault_free, std::span<const double> faulty,
                          std::span<const double> thresholds);

// Exact two-sided McNemar test of two paired binary outcomes A and B (the same trials scored
// both ways): of the discordant pairs, b had A yes / B no and c had A no / B yes. Under the
// null hypothesis P(A yes, B no) = P(A no, B yes), b ~ Binomial(b + c, 1/2), so
//   p = min(1, 2 P(X <= min(b, c))),  X ~ Binomial(b + c, 1/2)   (Boost.Math binomial),
// and p = 1 when b + c = 0 (no discordant pair: no evidence either way). The concordant pairs
// do not enter. Requires b, c >= 0 (std::invalid_argument otherwise).
double McNemarExactP(long b, long c);

}  // namespace rocketsim::montecarlo
