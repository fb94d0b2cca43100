// Probability of detection against fault size from hit/miss data (MIL-HDBK-1823A, the
// hit/miss model): a logistic regression of the outcome (hit = detected) on the logarithm of
// the size a,
//   POD(a) = 1 / (1 + exp(-(b0 + b1 x))),   x = ln a,
// fitted by maximum likelihood with Newton iterations (iteratively reweighted least
// squares; step halving when the log-likelihood would not increase):
//   l(b) = sum_i [y_i ln p_i + (1 - y_i) ln(1 - p_i)],  grad = X^T (y - p),
//   I(b) = X^T W X,  W = diag(p_i (1 - p_i)),  b <- b + I(b)^-1 X^T (y - p),
// X the rows [1, x_i]. The covariance of the estimate is I(b)^-1 at the maximum. The size
// detected with probability q is
//   a_q = exp(g_q),  g_q = (logit q - b0) / b1,  logit q = ln(q / (1 - q)),
// Its confidence interval is the likelihood-ratio (profile likelihood) interval of
// MIL-HDBK-1823A: with g = ln a_q fixed, b0 = logit q - b1 g and the profile
//   l_p(g) = max over b1 of l(logit q - b1 g, b1)
// (a one-parameter logistic fit with offset logit q and covariate x - g, Newton again),
// the interval is {g : 2 (l_max - l_p(g)) <= chi^2_1 quantile of the confidence}, its ends
// found by bracketing outward from g_q and bisection; an end the deviance never reaches
// within 30 ln units of g_q (the data do not bound it) is 0 or +inf. (PodSize gives the
// delta-method (Wald) interval instead, on the log scale:
//   var g_q = (S00 + 2 g_q S01 + g_q^2 S11) / b1^2,   a_q in exp(g_q -+ z sqrt(var g_q)),
// S = I(b)^-1, z the standard-normal quantile of the two-sided confidence; it is
// symmetric in ln a and too narrow in small samples, which the profile is not.)
// Sizes in any unit (the campaign's min_step); a_q comes out in it.
//
// The fit is not defined (defined = false, `why` says which, the a_q absent) when there is
// no finite maximum or it says nothing about size: no trial, all hits, all misses, fewer than
// two distinct sizes, separation (every miss at a size <= every hit's, or the reverse: the
// likelihood grows without bound as b1 -> +-inf), or a slope b1 <= 0 (a POD that does not
// increase with size, whose a_q are meaningless).
#pragma once

#include <span>
#include <string>

namespace rocketsim::montecarlo {

struct PodFit {
  bool defined = false;
  std::string why;  // when not defined
  long n = 0, hits = 0;
  double b0 = 0.0, b1 = 0.0;               // logit POD = b0 + b1 ln a
  double s00 = 0.0, s01 = 0.0, s11 = 0.0;  // covariance of (b0, b1)
  int iterations = 0;
  double confidence = 0.95;
  // a_50 and a_90 with their likelihood-ratio confidence intervals [lo, hi], in the unit of
  // the sizes.
  double a50 = 0.0, a50_lo = 0.0, a50_hi = 0.0, a90 = 0.0, a90_lo = 0.0, a90_hi = 0.0;
};

// The fit of hits[i] (true: detected) at sizes[i] (> 0, finite; std::invalid_argument
// otherwise, or when the spans differ in length) at the two-sided `confidence` (0 < c < 1).
PodFit FitPod(std::span<const double> sizes, std::span<const bool> hits, double confidence = 0.95);

// The fitted POD at size a (NaN when the fit is not defined).
double PodAt(const PodFit& f, double a);

// The size detected with probability q in (0, 1) and its delta-method (Wald) interval
// [lo, hi] (NaN when not defined).
struct PodQuantile {
  double a = 0.0, lo = 0.0, hi = 0.0;
};
PodQuantile PodSize(const PodFit& f, double q);
// The same with the likelihood-ratio interval, from the data the fit was made on.
PodQuantile PodSizeLikelihoodRatio(const PodFit& f, std::span<const double> sizes,
                                   std::span<const bool> hits, double q);

}  // namespace rocketsim::montecarlo
