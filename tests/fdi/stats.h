// Confidence intervals for the statistical fdi tests (Boost.Math).
#pragma once

#include <boost/math/distributions/beta.hpp>
#include <boost/math/distributions/normal.hpp>
#include <utility>

namespace rocketsim::fdi::testing {

inline constexpr double kConfidence = 0.999;

// Clopper-Pearson (exact) two-sided interval for a binomial proportion k / n.
inline std::pair<double, double> ClopperPearson(long k, long n, double confidence = kConfidence) {
  const double a = 1.0 - confidence;
  const double lo =
      k == 0 ? 0.0
             : boost::math::quantile(boost::math::beta_distribution<double>(k, n - k + 1), a / 2);
  const double hi = k == n ? 1.0
                           : boost::math::quantile(
                                 boost::math::beta_distribution<double>(k + 1, n - k), 1 - a / 2);
  return {lo, hi};
}

// Two-sided standard-normal quantile for the confidence (3.29 for 99.9 %).
inline double ZTwoSided(double confidence = kConfidence) {
  return boost::math::quantile(boost::math::normal_distribution<double>(0, 1),
                               1 - (1 - confidence) / 2);
}

}  // namespace rocketsim::fdi::testing
