// Detectability and isolability of a redundant sensor layout from its geometry alone, for
// the raw GLT on white noise (method.md): with V the parity matrix of the trusted set
// (V H = 0, V V^T = I), Q = V^T V = I - H (H^T H)^-1 H^T and a step b on sensor j,
//   FD = |V z|^2 / sigma^2 ~ chi'^2(n_t - 3, lambda),  lambda = b^2 Q_jj / sigma^2,
// so the smallest step detected with probability P_D on one sample is
//   b_min = sigma sqrt(lambda_D / Q_jj),  P(chi'^2(n_t - 3, lambda_D) > T) = P_D,
// T the chi^2(n_t - 3) quantile of 1 - pfa (Boost.Math non-central chi-square). The
// isolation function FI_i = (Q z)_i^2 / (sigma^2 Q_ii) picks sensor argmax_i FI_i; its
// per-sample probability of being j at b_min has no closed form and is estimated by Monte
// Carlo over the noise (a fixed seed: the table is a pure function of its inputs). Sensors
// i, j are hard to tell apart when |cos(v_i, v_j)| = |Q_ij| / sqrt(Q_ii Q_jj) is near 1.
#pragma once

#include <cstdint>
#include <vector>

#include "fdi/types.h"

namespace rocketsim::fdi {

struct SensorDesign {
  int sensor = 0;                 // 1-based
  double vtv = 0.0;               // v_j^T v_j = Q_jj
  double min_step = 0.0;          // in the unit of the noise sigma
  double p_isolate = 0.0;         // P(argmax FI = j) per sample at min_step; NaN with 4 sensors
                                  // (one parity equation: detection only)
  double p_detect_isolate = 0.0;  // P(FD > T and argmax FI = j) per sample at min_step
};

struct SetDesign {
  std::vector<int> sensors;  // trusted, 1-based
  int dof = 0;
  double threshold = 0.0;
  std::vector<SensorDesign> rows;
  int worst_i = 0, worst_j = 0;  // the pair hardest to tell apart (1-based)
  double worst_cos = 0.0;        // |cos(v_i, v_j)| of that pair
};

struct DesignInput {
  MatN3 H;                   // unit axes, one row per sensor
  double noise_sigma = 1.0;  // per-sample, any unit (the steps come out in it)
  double pfa = 1e-6;         // per-sample false-alarm probability
  double pd = 0.5;           // detection probability per sample
  int max_isolations = 2;    // reduced sets: every set with up to this many sensors out
  int mc_samples = 20000;    // per sensor and set, for the isolation probabilities
  std::uint64_t seed = 1;
};

// The full set first, then every set with 1, ..., max_isolations sensors removed that keeps
// at least 4 (lexicographic order). Throws std::invalid_argument for bad input.
std::vector<SetDesign> DesignTable(const DesignInput& in);

}  // namespace rocketsim::fdi
