// fdi::DesignTable (rocketsim fdi design) against an independent Monte Carlo of the raw GLT:
// the real Channel (decide raw, no compensation, isolation off so that every sample meets
// the same set) on white-noise sensors with a step of the table's minimum size. Detection
// and isolation rates must fall in the 99.9 % Clopper-Pearson interval of the table's value
// (the table's isolation figure is itself a Monte Carlo estimate: its own +-3.29 sigma are
// added to the interval).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fdi/channel.h"
#include "fdi/design.h"
#include "stats.h"
#include "synthetic.h"

namespace rocketsim::fdi {
namespace {

using testing::ClopperPearson;
using testing::Rng;

struct Rates {
  double detect, isolate;
  long n;
};

// Per-sample detection and argmax-FI rates of the raw GLT with a step `b` on sensor j.
Rates Simulate(const MatN3& H, const std::vector<int>& excluded, int j, double b, double pfa,
               long n, Rng& rng) {
  ChannelConfig c;
  c.H = H;
  c.noise_sigma = 1.0;
  c.pfa = pfa;
  c.decide = ChannelConfig::Decide::Raw;
  c.compensate = false;
  c.isolation_enabled = false;
  c.excluded_at_start = excluded;
  Channel ch(c);
  long det = 0, iso = 0;
  for (long k = 0; k < n; ++k) {
    const Eigen::Vector3d w(testing::Normal(rng), testing::Normal(rng),
                            testing::Normal(rng));  // any motion
    VecN z = H * w;
    for (int i = 0; i < z.size(); ++i) z[i] += testing::Normal(rng);
    z[j] += b;
    const ChannelOutput& o = ch.Update(z);
    det += o.alarm_raw;
    int best = -1;
    for (int i = 0; i < o.fi.size(); ++i) {
      if (std::isfinite(o.fi[i]) && (best < 0 || o.fi[i] > o.fi[best])) best = i;
    }
    iso += best == j;
  }
  return {static_cast<double>(det), static_cast<double>(iso), n};
}

void ExpectWithin(double k, long n, double expected, double extra, const char* what) {
  const auto [lo, hi] = ClopperPearson(static_cast<long>(k), n);
  EXPECT_GE(expected, lo - extra) << what << ": " << k / n << " of " << n;
  EXPECT_LE(expected, hi + extra) << what << ": " << k / n << " of " << n;
}

TEST(FdiDesign, DodecahedronTableMatchesTheRawGltOnNoise) {
  DesignInput in;
  in.H = testing::Dodecahedron();
  in.noise_sigma = 1.0;
  in.pfa = 1e-3;
  in.pd = 0.5;
  in.mc_samples = 40000;
  const auto table = DesignTable(in);
  // Full set, 6 sets of 5, 15 of 4.
  ASSERT_EQ(table.size(), 1u + 6u + 15u);
  // v_j'v_j = (n - 3) / n for the dodecahedron's full set, (n_t - 3) / n_t for 5 of its axes.
  for (const auto& r : table[0].rows) EXPECT_NEAR(r.vtv, 0.5, 1e-12);
  for (const auto& r : table[1].rows) EXPECT_NEAR(r.vtv, 0.4, 1e-12);
  EXPECT_NEAR(table[0].worst_cos, 1.0 / std::sqrt(5.0), 1e-12);  // the dodecahedron's 63.4 deg
  Rng rng(20261218);
  const double mc_extra = 3.29 * 0.5 / std::sqrt(static_cast<double>(in.mc_samples));
  for (const std::size_t set : {std::size_t{0}, std::size_t{1}, std::size_t{7}}) {
    const SetDesign& s = table[set];
    std::vector<int> excluded;
    for (int i = 0; i < 6; ++i) {
      if (std::find(s.sensors.begin(), s.sensors.end(), i + 1) == s.sensors.end())
        excluded.push_back(i);
    }
    const SensorDesign& r = s.rows.front();
    const Rates m = Simulate(in.H, excluded, r.sensor - 1, r.min_step, in.pfa, 40000, rng);
    SCOPED_TRACE("set " + std::to_string(set));
    ExpectWithin(m.detect, m.n, in.pd, 0.0, "detection at the minimum step");
    if (s.dof >= 2) {
      ExpectWithin(m.isolate, m.n, r.p_isolate, mc_extra, "isolation at the minimum step");
    } else {
      EXPECT_TRUE(std::isnan(r.p_isolate)) << "4 sensors cannot isolate";
    }
  }
  // No fault: the false-alarm rate is pfa.
  const Rates h0 = Simulate(in.H, {}, 0, 0.0, 0.01, 40000, rng);
  ExpectWithin(h0.detect, h0.n, 0.01, 0.0, "false alarms");
}

TEST(FdiDesign, RefusesLayoutsWithoutParityOrSpan) {
  DesignInput in;
  in.H = MatN3(3, 3);
  in.H << 1, 0, 0, 0, 1, 0, 0, 0, 1;
  EXPECT_THROW(DesignTable(in), std::invalid_argument);
  in.H = MatN3(4, 3);
  in.H << 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0;  // no z axis
  EXPECT_THROW(DesignTable(in), std::invalid_argument);
}

}  // namespace
}  // namespace rocketsim::fdi
