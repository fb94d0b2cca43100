#include "montecarlo/pod.h"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace rocketsim::montecarlo {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Logistic(double t) {
  return t >= 0 ? 1.0 / (1.0 + std::exp(-t)) : std::exp(t) / (1.0 + std::exp(t));
}

// log(1 + exp(t)) without overflow.
double Softplus(double t) { return t > 0 ? t + std::log1p(std::exp(-t)) : std::log1p(std::exp(t)); }

double LogLikelihood(const std::vector<double>& x, std::span<const bool> y, double b0, double b1) {
  double l = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = b0 + b1 * x[i];
    l += y[i] ? -Softplus(-t) : -Softplus(t);
  }
  return l;
}

// Why the maximum likelihood estimate does not exist or is useless; "" when it exists.
std::string Degenerate(const std::vector<double>& x, std::span<const bool> y, long hits) {
  const long n = static_cast<long>(x.size());
  if (n == 0) return "no trials";
  if (hits == n) return "all hits";
  if (hits == 0) return "all misses";
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  if (*lo == *hi) return "a single size";
  double max_miss = -HUGE_VAL, min_hit = HUGE_VAL, max_hit = -HUGE_VAL, min_miss = HUGE_VAL;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (y[i]) {
      max_hit = std::max(max_hit, x[i]);
      min_hit = std::min(min_hit, x[i]);
    } else {
      max_miss = std::max(max_miss, x[i]);
      min_miss = std::min(min_miss, x[i]);
    }
  }
  if (max_miss <= min_hit) return "perfect separation (every miss at a size <= every hit's)";
  if (max_hit <= min_miss) return "perfect separation (every hit at a size <= every miss's)";
  return "";
}

// The profile log-likelihood at g = ln a_q: max over b1 of l(lq - b1 g, b1), lq = logit q,
// by Newton on the concave one-parameter problem (covariate x - g, offset lq).
double Profile(const std::vector<double>& x, std::span<const bool> y, double lq, double g,
               double b1) {
  auto l = [&](double b) { return LogLikelihood(x, y, lq - b * g, b); };
  double lb = l(b1);
  for (int it = 0; it < 100; ++it) {
    double score = 0.0, info = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double u = x[i] - g, p = Logistic(lq + b1 * u);
      score += ((y[i] ? 1.0 : 0.0) - p) * u;
      info += p * (1.0 - p) * u * u;
    }
    if (!(info > 0.0)) break;
    double step = score / info, l_new = l(b1 + step);
    while (l_new < lb && std::abs(step) > 1e-14) {
      step *= 0.5;
      l_new = l(b1 + step);
    }
    b1 += step;
    lb = std::max(lb, l_new);
    if (std::abs(step) < 1e-12 * (1.0 + std::abs(b1))) break;
  }
  return lb;
}

std::vector<double> Logs(std::span<const double> sizes) {
  std::vector<double> x;
  for (const double a : sizes) x.push_back(std::log(a));
  return x;
}

}  // namespace

PodFit FitPod(std::span<const double> sizes, std::span<const bool> hits, double confidence) {
  if (sizes.size() != hits.size()) throw std::invalid_argument("FitPod: sizes and hits differ");
  if (!(confidence > 0.0 && confidence < 1.0))
    throw std::invalid_argument("FitPod: confidence must be in (0, 1)");
  PodFit f;
  f.confidence = confidence;
  std::vector<double> x;
  for (const double a : sizes) {
    if (!(a > 0.0) || !std::isfinite(a)) throw std::invalid_argument("FitPod: sizes must be > 0");
    x.push_back(std::log(a));
  }
  f.n = static_cast<long>(x.size());
  f.hits = static_cast<long>(std::count(hits.begin(), hits.end(), true));
  f.why = Degenerate(x, hits, f.hits);
  if (!f.why.empty()) return f;
  // Start: the intercept of the hit fraction, slope 0 (the likelihood is concave).
  const double frac = static_cast<double>(f.hits) / static_cast<double>(f.n);
  double b0 = std::log(frac / (1.0 - frac)), b1 = 0.0, l = LogLikelihood(x, hits, b0, b1);
  double i00 = 0, i01 = 0, i11 = 0;
  for (f.iterations = 1; f.iterations <= 200; ++f.iterations) {
    double g0 = 0, g1 = 0;
    i00 = i01 = i11 = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double p = Logistic(b0 + b1 * x[i]), w = p * (1.0 - p), r = (hits[i] ? 1.0 : 0.0) - p;
      g0 += r, g1 += r * x[i];
      i00 += w, i01 += w * x[i], i11 += w * x[i] * x[i];
    }
    const double det = i00 * i11 - i01 * i01;
    if (!(det > 0.0)) break;
    double d0 = (i11 * g0 - i01 * g1) / det, d1 = (i00 * g1 - i01 * g0) / det;
    double step = 1.0, l_new = LogLikelihood(x, hits, b0 + d0, b1 + d1);
    while (l_new < l && step > 1e-10) {
      step *= 0.5;
      l_new = LogLikelihood(x, hits, b0 + step * d0, b1 + step * d1);
    }
    b0 += step * d0, b1 += step * d1, l = l_new;
    if (std::abs(step * d0) + std::abs(step * d1) < 1e-12 * (1.0 + std::abs(b0) + std::abs(b1)))
      break;
  }
  // The information at the estimate.
  i00 = i01 = i11 = 0;
  for (const double xi : x) {
    const double p = Logistic(b0 + b1 * xi), w = p * (1.0 - p);
    i00 += w, i01 += w * xi, i11 += w * xi * xi;
  }
  const double det = i00 * i11 - i01 * i01;
  f.b0 = b0, f.b1 = b1;
  if (!(det > 0.0) || !std::isfinite(b0) || !std::isfinite(b1)) {
    f.why = "singular information (no finite estimate)";
    return f;
  }
  f.s00 = i11 / det, f.s01 = -i01 / det, f.s11 = i00 / det;
  if (!(b1 > 0.0)) {
    f.why = "the POD does not increase with size (slope <= 0)";
    return f;
  }
  f.defined = true;
  const PodQuantile q50 = PodSizeLikelihoodRatio(f, sizes, hits, 0.5),
                    q90 = PodSizeLikelihoodRatio(f, sizes, hits, 0.9);
  f.a50 = q50.a, f.a50_lo = q50.lo, f.a50_hi = q50.hi;
  f.a90 = q90.a, f.a90_lo = q90.lo, f.a90_hi = q90.hi;
  return f;
}

double PodAt(const PodFit& f, double a) {
  if (!f.defined || !(a > 0.0)) return kNaN;
  return Logistic(f.b0 + f.b1 * std::log(a));
}

PodQuantile PodSize(const PodFit& f, double q) {
  if (!f.defined || !(q > 0.0 && q < 1.0)) return {kNaN, kNaN, kNaN};
  const double g = (std::log(q / (1.0 - q)) - f.b0) / f.b1;
  const double var = (f.s00 + 2.0 * g * f.s01 + g * g * f.s11) / (f.b1 * f.b1);
  const double z =
      boost::math::quantile(boost::math::normal_distribution<double>(), 0.5 + 0.5 * f.confidence);
  const double sd = std::sqrt(std::max(0.0, var));
  return {std::exp(g), std::exp(g - z * sd), std::exp(g + z * sd)};
}

PodQuantile PodSizeLikelihoodRatio(const PodFit& f, std::span<const double> sizes,
                                   std::span<const bool> hits, double q) {
  if (!f.defined || !(q > 0.0 && q < 1.0)) return {kNaN, kNaN, kNaN};
  const std::vector<double> x = Logs(sizes);
  const double lq = std::log(q / (1.0 - q)), g_hat = (lq - f.b0) / f.b1;
  const double l_max = LogLikelihood(x, hits, f.b0, f.b1);
  const double crit =
      boost::math::quantile(boost::math::chi_squared_distribution<double>(1), f.confidence);
  // Deviance above the level: > 0 outside the interval.
  auto excess = [&](double g) { return 2.0 * (l_max - Profile(x, hits, lq, g, f.b1)) - crit; };
  const double wald = std::log(PodSize(f, q).hi) - g_hat;
  const double start = wald > 0.0 && std::isfinite(wald) ? 0.5 * wald : 0.1;
  auto end = [&](double dir) {
    double inside = 0.0, d = start;
    while (excess(g_hat + dir * d) <= 0.0) {
      inside = d;
      d *= 2.0;
      if (d > 30.0) return dir * HUGE_VAL;  // not bounded by the data
    }
    double outside = d;
    for (int it = 0; it < 100 && outside - inside > 1e-10 * (1.0 + outside); ++it) {
      const double mid = 0.5 * (inside + outside);
      (excess(g_hat + dir * mid) <= 0.0 ? inside : outside) = mid;
    }
    return dir * 0.5 * (inside + outside);
  };
  return {std::exp(g_hat), std::exp(g_hat + end(-1.0)), std::exp(g_hat + end(1.0))};
}

}  // namespace rocketsim::montecarlo
