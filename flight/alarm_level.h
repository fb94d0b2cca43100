// The alarm level of an FDI channel's decision: per decision sample, the smallest threshold
// at which the channel's m-of-N persistence rule would NOT alarm, and the records of these
// levels over a fault-free flight from which a campaign sets thresholds to a false-alarm
// budget (montecarlo/campaign_calibration.h).
//
// The channel alarms at sample t when at least m of its last N samples have the decision
// statistic s (FD or FD*) strictly above the threshold T (fdi/channel.h). With L_t the m-th
// largest of s over those N samples (a sample where no decision is made, e.g. while the
// compensation settles, counts as s = 0), that is exactly L_t > T:
//   alarm_t(T)  <=>  L_t > T.
// So the flight has an alarm at T iff max_t L_t > T, and the share of its samples in alarm
// at T is the share of L_t above T. Statistics are dimensionless.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace rocketsim::flight {

// L_t of the m-of-N rule (1 <= m <= N <= 64) over the values pushed so far.
class PersistedLevel {
 public:
  PersistedLevel(int m, int n) : m_(m), n_(n) {}
  // Pushes one sample's statistic (NaN or a non-decision sample: pass 0) and returns L_t
  // (0 until m samples were pushed).
  double Push(double s);

 private:
  int m_, n_;
  std::array<double, 64> ring_{};
  int pos_ = 0, count_ = 0;
};

// The levels of one flight's decision samples: their maximum (exact) and their counts on a
// logarithmic grid of kPerDecade bins per decade from 10^kMinDecade to 10^kMaxDecade (bin b
// holds the levels in [e_b, e_{b+1}), e_b = 10^(kMinDecade + b / kPerDecade)); levels below
// e_0 count in `below`, levels at or above the last edge in `above`.
struct LevelRecord {
  static constexpr int kPerDecade = 50, kMinDecade = -2, kMaxDecade = 10;
  static constexpr int kBins = (kMaxDecade - kMinDecade) * kPerDecade;
  static double Edge(int b);  // e_b, 0 <= b <= kBins
  double peak = 0.0;
  long samples = 0, below = 0, above = 0;
  std::vector<long> bins;  // kBins counts, once histograms are kept (else empty)
  void Add(double level);
  // Sparse text "b:count;b:count;..." (bins with a count; -1 below, kBins above).
  std::string HistogramText() const;
  // Adds the counts of a HistogramText(); std::invalid_argument on a malformed text.
  void AddHistogramText(const std::string& text);
};

}  // namespace rocketsim::flight
