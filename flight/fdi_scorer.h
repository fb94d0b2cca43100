// Scoring of one FDI channel against the faults injected into the flight: knowledge the
// flight software never has (fdi_loop.h makes the decisions, this compares them with the
// truth). For every injected fault of the channel: when the raw (FD) and the compensated (FD*)
// statistic first detected it (each with the channel's m-of-N persistence rule applied to it
// on its own) and which sensor its isolation function pointed at then, the channel's own
// isolation, the absorption of each statistic; the per-sample false alarms of each statistic
// before the first fault of the channel; and, over given time windows, per-sample alarm
// counts (SetSampleWindows), and the campaign figures of the decision statistic.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flight/alarm_level.h"
#include "flight/fdi_loop.h"
#include "sensors/imu.h"

namespace rocketsim::flight {

class FdiScorer {
 public:
  // faults: all faults of the run (those of other channels are ignored); config: the
  // channel's (its persistence rule and decision statistic).
  FdiScorer(sensors::SensorKind kind, const fdi::ChannelConfig& config,
            const std::vector<sensors::FaultSpec>& faults);
  // One tick of the channel; fault_mask: bit j set when an injected fault acts on sensor j.
  void Observe(const FdiTick& tick, std::uint32_t fault_mask);
  // Faults first detected (by either statistic) on the last Observe().
  bool detected_this_tick() const { return detected_this_tick_; }
  // Attaches a navigation-error record to the detections of the last Observe().
  void AttachToNewDetections(const nlohmann::json& navigation_error);
  // A fault injected during the run (index: its place in the IMU's fault list), scored like
  // the scenario's own from its onset on (ignored when it is of the other channel).
  void AddFault(int index, const sensors::FaultSpec& f);
  // summary.json's false_alarms.<channel>, faults[] entries of this channel.
  nlohmann::json FalseAlarms() const;
  nlohmann::json FaultResults() const;

  // Per-sample counts over time windows [t0_s, t1_s), both statistics, no persistence: n
  // samples, k of them with the statistic above the threshold (alarm_raw, alarm_comp). A raw
  // sample is a tick whose FD is finite (>= 4 sensors trusted at its start); a compensated
  // one, a tick whose FD* is finite and whose compensation is not settling (after the start
  // and after each reset). fault_free: ticks before the channel's first fault onset (every
  // tick without one); faulty: ticks on which the first fault acts on its sensor (the
  // fault_mask given to Update) and that sensor is still trusted at the tick's start.
  struct SampleCounts {
    long n_raw = 0, k_raw = 0, n_comp = 0, k_comp = 0;
    SampleCounts& operator+=(const SampleCounts& o) {
      n_raw += o.n_raw;
      k_raw += o.k_raw;
      n_comp += o.n_comp;
      k_comp += o.k_comp;
      return *this;
    }
  };
  struct WindowCounts {
    SampleCounts fault_free, faulty;
  };
  // Campaign figures of the channel's DECISION statistic (the configured one, persistence
  // applied for detection). Fault-free part: before the channel's first fault onset (the
  // whole flight without one), compensated decisions only once settled.
  struct CampaignFigures {
    long fa_samples = 0, samples = 0;   // alarm samples, decision samples (fault-free part)
    long ff_alarm_samples = 0;          // decision samples in alarm after the persistence rule
                                        // (fault-free part)
    double peak_fault_free = 0.0;       // max statistic / threshold in the reference window
                                        // (SetReferenceWindow; default: the fault-free part)
    double peak_after_fault = -1.0;     // max statistic / threshold in [onset, onset + 10 s]
                                        // until the channel reconfigures (-1: no fault)
    double detected_s = -1.0;           // first fault: decision detection time (-1: none)
    int isolated_sensor = 0;            // first fault: first isolation after onset (1-based)
    bool excluded_at_onset = false;     // first fault: its sensor was already excluded (by an
                                        // earlier isolation) when the fault started
    std::vector<WindowCounts> windows;  // one per SetSampleWindows() window
  };
  CampaignFigures Figures() const;
  // Keeps the decision statistic's alarm levels (alarm_level.h) of the fault-free part: their
  // peak and count, and with `histogram` their counts on the record's grid. Call before the
  // first Observe().
  void KeepAlarmLevels(bool histogram);
  // The levels kept (null unless KeepAlarmLevels()).
  const LevelRecord* alarm_levels() const { return level_ ? &levels_ : nullptr; }
  struct SampleWindow {
    double t0_s = 0.0, t1_s = 0.0;
  };
  // Replaces the windows (and clears their counts); call before the first Update().
  void SetSampleWindows(std::vector<SampleWindow> windows) {
    windows_ = std::move(windows);
    window_counts_.assign(windows_.size(), WindowCounts{});
  }
  // Restricts peak_fault_free to [t0_s, t1_s) (still fault-free only): a ROC compares it
  // with peak_after_fault, whose window is 10 s, so both must span the same time.
  void SetReferenceWindow(double t0_s, double t1_s) {
    ref_t0_ = t0_s;
    ref_t1_ = t1_s;
  }

 private:
  struct Detection {
    double detected_s = -1.0;
    int isolated_sensor = 0;  // 1-based; 0 none
  };
  // Absorption of one statistic after a fault's onset, on its 50-sample moving average:
  // from the first tick that average exceeds the threshold, its running peak, and the
  // first time after the peak at which it has fallen to half of it (then frozen). Tracked from the
  // onset until the fault ends or the channel reconfigures (after which the statistic no longer
  // sees the same sensor set).
  struct Absorption {
    double peak = -1.0, t_peak_s = -1.0, t_half_s = -1.0;
    static constexpr long kWindow = 50;  // moving-average length [samples]
    std::array<double, kWindow> ring{};
    double sum = 0.0;
    long count = 0;
    bool active = true, armed = false;
    std::string stopped_by;  // "", "isolation", "fault_end"
    void Push(double t_s, double v, double threshold);
    nlohmann::json Json() const;
  };
  struct FaultScore {
    int fault_index = -1;  // in the run's fault list
    sensors::FaultSpec spec;
    Detection raw, comp;
    double isolation_s = -1.0;  // the channel's own isolation after onset
    int isolation_sensor = 0;
    bool onset_seen = false;
    bool excluded_at_onset = false;  // the sensor was not trusted at the onset tick
    Absorption abs_raw, abs_comp;
    nlohmann::json nav_raw, nav_comp;  // navigation error at each detection
    bool new_raw = false, new_comp = false;
  };
  // m-of-N persistence of one statistic (same rule as the channel's decision).
  struct Persistence {
    uint64_t history = 0;
    bool Push(bool exceed, int m, int n);
  };

  void CountWindows(double t_s, const fdi::ChannelOutput& o, uint32_t trusted_before,
                    uint32_t fault_mask, bool comp_settling);
  void ScoreFaults(const FdiTick& tick, bool raw_alarm, bool comp_alarm);
  void TrackPeaks(const FdiTick& tick);
  void TrackLevel(const fdi::ChannelOutput& o, bool comp_settling);

  sensors::SensorKind kind_;
  std::string name_;
  fdi::ChannelConfig::Decide decide_;
  int persistence_m_, persistence_n_;
  std::vector<FaultScore> scores_;
  Persistence raw_p_, comp_p_;
  double first_onset_s_;
  long fa_raw_ = 0, fa_comp_ = 0, fa_samples_raw_ = 0, fa_samples_comp_ = 0;
  bool detected_this_tick_ = false;
  double peak_ff_ = 0.0, peak_after_ = -1.0;
  double ref_t0_ = -std::numeric_limits<double>::infinity(),
         ref_t1_ = std::numeric_limits<double>::infinity();
  bool after_open_ = true;
  long ff_alarm_ = 0;
  std::optional<PersistedLevel> level_;
  LevelRecord levels_;
  std::vector<SampleWindow> windows_;
  std::vector<WindowCounts> window_counts_;
};

}  // namespace rocketsim::flight
