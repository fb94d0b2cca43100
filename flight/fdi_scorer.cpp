#include "flight/fdi_scorer.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace rocketsim::flight {

using nlohmann::json;

namespace {
int ArgMax(const sensors::VecN& v) {
  int best = -1;
  for (int j = 0; j < v.size(); ++j) {
    if (std::isnan(v[j])) continue;
    if (best < 0 || v[j] > v[best]) best = j;
  }
  return best;
}

json DetectionJson(double detected_s, int sensor, double onset_s) {
  if (detected_s < 0.0)
    return {{"detected_s", nullptr}, {"delay_s", nullptr}, {"isolated_sensor", nullptr}};
  return {{"detected_s", detected_s},
          {"delay_s", detected_s - onset_s},
          {"isolated_sensor", sensor > 0 ? json(sensor) : json(nullptr)}};
}
}  // namespace

bool FdiScorer::Persistence::Push(bool exceed, int m, int n) {
  history = (history << 1) | (exceed ? 1u : 0u);
  const uint64_t mask = n >= 64 ? ~0ULL : ((1ULL << n) - 1ULL);
  return std::popcount(history & mask) >= m;
}

FdiScorer::FdiScorer(sensors::SensorKind kind, const fdi::ChannelConfig& config,
                     const std::vector<sensors::FaultSpec>& faults)
    : kind_(kind),
      name_(sensors::ToString(kind)),
      decide_(config.decide),
      persistence_m_(config.persistence_m),
      persistence_n_(config.persistence_n),
      first_onset_s_(std::numeric_limits<double>::infinity()) {
  for (std::size_t i = 0; i < faults.size(); ++i) AddFault(static_cast<int>(i), faults[i]);
}

void FdiScorer::Absorption::Push(double t_s, double v, double threshold) {
  // On the moving average of the last kWindow samples (a single chi-square sample halves
  // by chance all the time). Armed when that average first exceeds the threshold after
  // the onset (a ramp starts inside the noise: its peak is the one it reaches once
  // visible). Frozen once it has fallen to half its peak: that is this fault's absorption
  // time; later peaks (the trajectory changing what is left unabsorbed) do not count.
  if (!active || std::isnan(v) || t_half_s >= 0.0) return;
  sum += v - ring[static_cast<std::size_t>(count % kWindow)];
  ring[static_cast<std::size_t>(count % kWindow)] = v;
  ++count;
  if (count < kWindow) return;
  const double m = sum / kWindow;
  if (!armed) {
    if (!(m > threshold)) return;
    armed = true;
  }
  if (m > peak) {
    peak = m;
    t_peak_s = t_s;
  } else if (m <= 0.5 * peak) {
    t_half_s = t_s;
  }
}

json FdiScorer::Absorption::Json() const {
  if (peak < 0.0) return nullptr;
  return {{"peak", peak},
          {"peak_s", t_peak_s},
          {"half_decay_s", t_half_s < 0.0 ? json(nullptr) : json(t_half_s - t_peak_s)},
          {"tracked_until", stopped_by.empty() ? "end" : stopped_by}};
}

void FdiScorer::AddFault(int index, const sensors::FaultSpec& f) {
  if (f.kind != kind_) return;
  FaultScore score;
  score.fault_index = index;
  score.spec = f;
  scores_.push_back(std::move(score));
  first_onset_s_ = std::min(first_onset_s_, f.onset_s);
}

void FdiScorer::AttachToNewDetections(const json& navigation_error) {
  for (FaultScore& f : scores_) {
    if (f.new_raw) f.nav_raw = navigation_error;
    if (f.new_comp) f.nav_comp = navigation_error;
  }
}

void FdiScorer::Observe(const FdiTick& tick, std::uint32_t fault_mask) {
  const fdi::ChannelOutput& o = *tick.out;
  const double t_s = tick.t_s;
  // Each statistic with the channel's persistence rule on its own; the compensated one not
  // while its filter settles.
  const bool raw_alarm = raw_p_.Push(o.alarm_raw, persistence_m_, persistence_n_);
  const bool comp_alarm =
      comp_p_.Push(o.alarm_comp && !tick.comp_settling, persistence_m_, persistence_n_);
  TrackPeaks(tick);
  const bool raw = decide_ == fdi::ChannelConfig::Decide::Raw;
  if (t_s < first_onset_s_ - 1e-9 && (raw ? raw_alarm : comp_alarm)) ++ff_alarm_;
  if (level_ && t_s < first_onset_s_ - 1e-9) TrackLevel(o, tick.comp_settling);
  if (t_s < first_onset_s_ - 1e-9 && !std::isnan(o.fd)) {
    ++fa_samples_raw_;
    if (o.alarm_raw) ++fa_raw_;
    if (!tick.comp_settling) {
      ++fa_samples_comp_;
      if (o.alarm_comp) ++fa_comp_;
    }
  }
  if (!windows_.empty()) CountWindows(t_s, o, tick.trusted_before, fault_mask, tick.comp_settling);
  ScoreFaults(tick, raw_alarm, comp_alarm);
}

void FdiScorer::KeepAlarmLevels(bool histogram) {
  level_.emplace(persistence_m_, persistence_n_);
  levels_ = LevelRecord{};
  if (histogram) levels_.bins.assign(LevelRecord::kBins, 0);
}

// The decision statistic's alarm level on this tick (a decision sample's: FD finite and,
// compensated, not settling; the others count as 0 in the persistence window).
void FdiScorer::TrackLevel(const fdi::ChannelOutput& o, bool comp_settling) {
  const bool raw = decide_ == fdi::ChannelConfig::Decide::Raw;
  const double stat = raw ? o.fd : o.fd_star;
  const bool decision = !std::isnan(stat) && (raw || !comp_settling);
  const double level = level_->Push(decision ? stat : 0.0);
  if (decision) levels_.Add(level);
}

// The decision statistic's peaks over its threshold: fault-free (in the reference window)
// and in the 10 s after the first onset until the channel reconfigures.
void FdiScorer::TrackPeaks(const FdiTick& tick) {
  const fdi::ChannelOutput& o = *tick.out;
  const double t_s = tick.t_s;
  const bool raw = decide_ == fdi::ChannelConfig::Decide::Raw;
  const double stat = raw ? o.fd : o.fd_star;
  if (!std::isnan(stat) && (raw || !tick.comp_settling) && o.threshold > 0.0) {
    const double r = stat / o.threshold;
    if (t_s < first_onset_s_ - 1e-9) {
      if (t_s >= ref_t0_ - 1e-9 && t_s < ref_t1_ - 1e-9) peak_ff_ = std::max(peak_ff_, r);
    } else if (after_open_ && t_s <= first_onset_s_ + 10.0 + 1e-9) {
      peak_after_ = std::max(peak_after_, r);
    }
  }
  if (t_s >= first_onset_s_ - 1e-9 && o.reconfigured) after_open_ = false;
}

void FdiScorer::ScoreFaults(const FdiTick& tick, bool raw_alarm, bool comp_alarm) {
  const fdi::ChannelOutput& o = *tick.out;
  const double t_s = tick.t_s;
  detected_this_tick_ = false;
  for (FaultScore& f : scores_) {
    f.new_raw = f.new_comp = false;
    if (t_s < f.spec.onset_s - 1e-9) continue;
    if (!f.onset_seen) {
      f.onset_seen = true;
      f.excluded_at_onset = !((tick.trusted_before >> f.spec.sensor_index) & 1u);
    }
    if (f.raw.detected_s < 0.0 && raw_alarm) {
      f.raw.detected_s = t_s;
      f.raw.isolated_sensor = ArgMax(o.fi) + 1;
      f.new_raw = detected_this_tick_ = true;
    }
    if (f.comp.detected_s < 0.0 && comp_alarm) {
      f.comp.detected_s = t_s;
      f.comp.isolated_sensor = ArgMax(o.fi_star) + 1;
      f.new_comp = detected_this_tick_ = true;
    }
    // This tick's statistics still come from the sensor set at its start.
    f.abs_raw.Push(t_s, o.fd, o.threshold);
    if (!tick.comp_settling) f.abs_comp.Push(t_s, o.fd_star, o.threshold);
    for (Absorption* a : {&f.abs_raw, &f.abs_comp}) {
      if (!a->active) continue;
      if (o.reconfigured) {
        a->active = false;
        a->stopped_by = "isolation";
      } else if (t_s >= f.spec.end_s - 1e-9) {
        a->active = false;
        a->stopped_by = "fault_end";
      }
    }
    if (f.isolation_s < 0.0 && o.isolated_sensor >= 0) {
      f.isolation_s = t_s;
      f.isolation_sensor = o.isolated_sensor + 1;
    }
  }
}

void FdiScorer::CountWindows(double t_s, const fdi::ChannelOutput& o, uint32_t trusted_before,
                             uint32_t fault_mask, bool comp_settling) {
  const bool fault_free = t_s < first_onset_s_ - 1e-9;
  bool faulty = false;
  if (!fault_free && !scores_.empty()) {
    const int j = scores_.front().spec.sensor_index;
    faulty = ((fault_mask >> j) & 1u) && ((trusted_before >> j) & 1u);
  }
  if (!fault_free && !faulty) return;
  const bool raw = !std::isnan(o.fd);
  const bool comp = !std::isnan(o.fd_star) && !comp_settling;
  for (std::size_t w = 0; w < windows_.size(); ++w) {
    if (t_s < windows_[w].t0_s - 1e-9 || t_s >= windows_[w].t1_s - 1e-9) continue;
    SampleCounts& c = fault_free ? window_counts_[w].fault_free : window_counts_[w].faulty;
    if (raw) {
      ++c.n_raw;
      if (o.alarm_raw) ++c.k_raw;
    }
    if (comp) {
      ++c.n_comp;
      if (o.alarm_comp) ++c.k_comp;
    }
  }
}

json FdiScorer::FalseAlarms() const {
  return {{"raw", fa_raw_},
          {"compensated", fa_comp_},
          {"samples_raw", fa_samples_raw_},
          {"samples_compensated", fa_samples_comp_},
          {"rate_raw", fa_samples_raw_ > 0 ? static_cast<double>(fa_raw_) / fa_samples_raw_ : 0.0},
          {"rate_compensated",
           fa_samples_comp_ > 0 ? static_cast<double>(fa_comp_) / fa_samples_comp_ : 0.0}};
}

json FdiScorer::FaultResults() const {
  json out = json::array();
  for (const FaultScore& f : scores_) {
    out.push_back(
        {{"channel", name_},
         {"sensor", f.spec.sensor_index + 1},
         {"type", sensors::ToString(f.spec.type)},
         {"onset_s", f.spec.onset_s},
         {"excluded_at_onset", f.onset_seen ? json(f.excluded_at_onset) : json(nullptr)},
         {"raw", DetectionJson(f.raw.detected_s, f.raw.isolated_sensor, f.spec.onset_s)},
         {"compensated", DetectionJson(f.comp.detected_s, f.comp.isolated_sensor, f.spec.onset_s)},
         {"isolation", f.isolation_s < 0.0
                           ? json(nullptr)
                           : json({{"t_s", f.isolation_s}, {"sensor", f.isolation_sensor}})},
         {"absorption", {{"raw", f.abs_raw.Json()}, {"compensated", f.abs_comp.Json()}}},
         {"navigation_error_at_detection",
          {{"raw", f.nav_raw.is_null() ? json(nullptr) : f.nav_raw},
           {"compensated", f.nav_comp.is_null() ? json(nullptr) : f.nav_comp}}}});
  }
  return out;
}

FdiScorer::CampaignFigures FdiScorer::Figures() const {
  CampaignFigures f;
  const bool raw = decide_ == fdi::ChannelConfig::Decide::Raw;
  f.fa_samples = raw ? fa_raw_ : fa_comp_;
  f.samples = raw ? fa_samples_raw_ : fa_samples_comp_;
  f.ff_alarm_samples = ff_alarm_;
  f.peak_fault_free = peak_ff_;
  f.peak_after_fault = peak_after_;
  f.windows = window_counts_;
  if (!scores_.empty()) {
    const FaultScore& s = scores_.front();
    f.detected_s = raw ? s.raw.detected_s : s.comp.detected_s;
    f.isolated_sensor = s.isolation_sensor;
    f.excluded_at_onset = s.excluded_at_onset;
  }
  return f;
}

}  // namespace rocketsim::flight
