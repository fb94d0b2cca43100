#include "fdi/design.h"

#include <Eigen/Dense>
#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/non_central_chi_squared.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace rocketsim::fdi {

namespace {

void Subsets(int n, int remove, int start, std::vector<int>* cur,
             std::vector<std::vector<int>>* out) {
  if (remove == 0) {
    out->push_back(*cur);
    return;
  }
  for (int j = start; j < n; ++j) {
    cur->push_back(j);
    Subsets(n, remove - 1, j + 1, cur, out);
    cur->pop_back();
  }
}

SetDesign Design(const DesignInput& in, const std::vector<int>& trusted, std::uint64_t seed) {
  const int nt = static_cast<int>(trusted.size());
  Eigen::MatrixXd H(nt, 3);
  for (int i = 0; i < nt; ++i) H.row(i) = in.H.row(trusted[static_cast<std::size_t>(i)]);
  const Eigen::MatrixXd Q =
      Eigen::MatrixXd::Identity(nt, nt) - H * (H.transpose() * H).inverse() * H.transpose();
  SetDesign d;
  for (int i : trusted) d.sensors.push_back(i + 1);
  d.dof = nt - 3;
  const boost::math::chi_squared chi(d.dof);
  d.threshold = boost::math::quantile(boost::math::complement(chi, in.pfa));
  // lambda with P(chi'^2 > T) = pd: the survival function grows with lambda; bisection on
  // a log scale (find_non_centrality's default bracketing is fragile in the far tail).
  const auto survival = [&](double lambda) {
    return boost::math::cdf(
        boost::math::complement(boost::math::non_central_chi_squared(d.dof, lambda), d.threshold));
  };
  double lo = 1e-9, hi = 1.0;
  while (survival(hi) < in.pd) hi *= 2.0;
  for (int it = 0; it < 200 && hi - lo > 1e-12 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (survival(mid) < in.pd ? lo : hi) = mid;
  }
  const double lambda = 0.5 * (lo + hi);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::VectorXd z(nt), qz(nt);
  for (int j = 0; j < nt; ++j) {
    SensorDesign r;
    r.sensor = trusted[static_cast<std::size_t>(j)] + 1;
    r.vtv = Q(j, j);
    if (!(r.vtv > 1e-12))
      throw std::invalid_argument("sensor " + std::to_string(r.sensor) +
                                  " has no parity (v_j = 0)");
    r.min_step = in.noise_sigma * std::sqrt(lambda / r.vtv);
    long iso = 0, both = 0;
    for (int s = 0; s < in.mc_samples; ++s) {
      for (int i = 0; i < nt; ++i) z[i] = normal(rng);  // in units of sigma
      z[j] += r.min_step / in.noise_sigma;
      qz = Q * z;
      int best = 0;
      double v_best = -1.0;
      for (int i = 0; i < nt; ++i) {
        const double fi = qz[i] * qz[i] / Q(i, i);
        if (fi > v_best) v_best = fi, best = i;
      }
      // |V z|^2 = z^T Q z (V^T V = Q, Q idempotent).
      const bool detected = z.dot(qz) > d.threshold;
      iso += best == j;
      both += best == j && detected;
    }
    // With 4 sensors (one parity equation) every FI_i is the same number: the GLT detects but
    // cannot isolate (detect-only), whatever a tie-break would pick.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    r.p_isolate = d.dof >= 2 ? static_cast<double>(iso) / in.mc_samples : nan;
    r.p_detect_isolate = d.dof >= 2 ? static_cast<double>(both) / in.mc_samples : nan;
    d.rows.push_back(r);
  }
  for (int i = 0; i < nt; ++i) {
    for (int j = i + 1; j < nt; ++j) {
      const double c = std::abs(Q(i, j)) / std::sqrt(Q(i, i) * Q(j, j));
      if (c > d.worst_cos)
        d.worst_cos = c, d.worst_i = d.sensors[static_cast<std::size_t>(i)],
        d.worst_j = d.sensors[static_cast<std::size_t>(j)];
    }
  }
  return d;
}

}  // namespace

std::vector<SetDesign> DesignTable(const DesignInput& in) {
  const int n = static_cast<int>(in.H.rows());
  if (n < 4)
    throw std::invalid_argument("needs at least 4 sensors (3 for the state, 1 for parity)");
  if (!(in.noise_sigma > 0.0) || !std::isfinite(in.noise_sigma))
    throw std::invalid_argument("noise sigma must be > 0");
  if (!(in.pfa > 0.0 && in.pfa < 1.0)) throw std::invalid_argument("pfa must be in (0, 1)");
  if (!(in.pd > 0.0 && in.pd < 1.0)) throw std::invalid_argument("pd must be in (0, 1)");
  if (in.mc_samples < 1) throw std::invalid_argument("mc_samples must be >= 1");
  Eigen::Matrix3d HtH = in.H.transpose() * in.H;
  if (!(std::abs(HtH.determinant()) > 1e-10))
    throw std::invalid_argument("the axes do not span 3 dimensions");
  std::vector<SetDesign> out;
  std::uint64_t seed = in.seed;
  for (int removed = 0; removed <= in.max_isolations && n - removed >= 4; ++removed) {
    std::vector<std::vector<int>> gone;
    std::vector<int> cur;
    Subsets(n, removed, 0, &cur, &gone);
    for (const auto& g : gone) {
      std::vector<int> trusted;
      for (int i = 0; i < n; ++i) {
        if (std::find(g.begin(), g.end(), i) == g.end()) trusted.push_back(i);
      }
      Eigen::MatrixXd Ht(trusted.size(), 3);
      for (std::size_t i = 0; i < trusted.size(); ++i)
        Ht.row(static_cast<Eigen::Index>(i)) = in.H.row(trusted[i]);
      if (!(std::abs((Ht.transpose() * Ht).determinant()) > 1e-10))
        continue;  // that set cannot navigate
      out.push_back(Design(in, trusted, seed++));
    }
  }
  return out;
}

}  // namespace rocketsim::fdi
