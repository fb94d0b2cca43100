// The alarm level of the m-of-N rule against its definition (alarm at threshold T iff at
// least m of the last N samples exceed T), and the level record's grid and text.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "flight/alarm_level.h"

namespace {

using rocketsim::flight::LevelRecord;
using rocketsim::flight::PersistedLevel;

// For random statistics and random thresholds, L_t > T exactly when the rule alarms at T.
TEST(AlarmLevel, LevelAboveThresholdIsTheMofNAlarm) {
  std::mt19937_64 rng(5);
  std::exponential_distribution<double> stat(0.2);
  std::uniform_real_distribution<double> thr(0.0, 20.0);
  for (const auto& [m, n] :
       std::vector<std::pair<int, int>>{{1, 1}, {1, 4}, {3, 5}, {5, 5}, {2, 64}}) {
    SCOPED_TRACE(std::to_string(m) + " of " + std::to_string(n));
    PersistedLevel level(m, n);
    std::vector<double> history;
    for (int t = 0; t < 2000; ++t) {
      // Every 7th sample is a non-decision one (pushed as 0).
      const double s = t % 7 == 3 ? 0.0 : stat(rng);
      history.push_back(s);
      const double l = level.Push(s);
      for (int k = 0; k < 3; ++k) {
        const double T = thr(rng);
        int over = 0;
        for (int i = std::max(0, t - n + 1); i <= t; ++i)
          over += history[static_cast<std::size_t>(i)] > T;
        ASSERT_EQ(l > T, over >= m) << "t " << t << " T " << T << " level " << l;
      }
    }
  }
}

TEST(AlarmLevel, RecordBinsOnTheGridAndRoundTripsItsText) {
  LevelRecord r;
  r.bins.assign(LevelRecord::kBins, 0);
  // An edge itself falls in the bin it opens; 10^(1/50) is the grid's ratio.
  EXPECT_NEAR(LevelRecord::Edge(LevelRecord::kPerDecade) / LevelRecord::Edge(0), 10.0, 1e-9);
  r.Add(1.0);                     // 10^0: bin 2 * 50 = 100
  r.Add(1.0 * 1.02);              // still bin 100 (the next edge is 1.0471)
  r.Add(LevelRecord::Edge(101));  // bin 101
  r.Add(1e-3);                    // below
  r.Add(1e11);                    // above
  EXPECT_EQ(r.bins[100], 2);
  EXPECT_EQ(r.bins[101], 1);
  EXPECT_EQ(r.below, 1);
  EXPECT_EQ(r.above, 1);
  EXPECT_EQ(r.samples, 5);
  EXPECT_DOUBLE_EQ(r.peak, 1e11);
  EXPECT_EQ(r.HistogramText(), "-1:1;100:2;101:1;600:1");
  LevelRecord back;
  back.AddHistogramText(r.HistogramText());
  EXPECT_EQ(back.bins, r.bins);
  EXPECT_EQ(back.below, 1);
  EXPECT_EQ(back.above, 1);
  EXPECT_EQ(back.samples, 5);
  EXPECT_THROW(back.AddHistogramText("7"), std::invalid_argument);
  EXPECT_THROW(back.AddHistogramText("601:2"), std::invalid_argument);
}

}  // namespace
