#include "flight/fdi_monitor.h"

#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>

namespace rocketsim::flight {

using nlohmann::json;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int ArgMax(const sensors::VecN& v) {
  int best = -1;
  for (int j = 0; j < v.size(); ++j) {
    if (std::isnan(v[j])) continue;
    if (best < 0 || v[j] > v[best]) best = j;
  }
  return best;
}

const char* RegressorName(fdi::ChannelConfig::RegressorSource r) {
  switch (r) {
    case fdi::ChannelConfig::RegressorSource::Ls:
      return "ls";
    case fdi::ChannelConfig::RegressorSource::Truth:
      return "truth";
    case fdi::ChannelConfig::RegressorSource::Model:
      return "model";
  }
  return "?";
}

json DetectionJson(double detected_s, int sensor, double onset_s) {
  if (detected_s < 0.0)
    return {{"detected_s", nullptr}, {"delay_s", nullptr}, {"isolated_sensor", nullptr}};
  return {{"detected_s", detected_s},
          {"delay_s", detected_s - onset_s},
          {"isolated_sensor", sensor > 0 ? json(sensor) : json(nullptr)}};
}
}  // namespace

bool FdiMonitor::Persistence::Push(bool exceed, int m, int n) {
  history = (history << 1) | (exceed ? 1u : 0u);
  const uint64_t mask = n >= 64 ? ~0ULL : ((1ULL << n) - 1ULL);
  return std::popcount(history & mask) >= m;
}

FdiMonitor::FdiMonitor(sensors::SensorKind kind, const fdi::ChannelConfig& config,
                       const std::vector<sensors::FaultSpec>& faults, const std::string& csv_path,
                       const std::string& csv_comment)
    : kind_(kind),
      name_(sensors::ToString(kind)),
      channel_(config),
      first_onset_s_(std::numeric_limits<double>::infinity()) {
  for (std::size_t i = 0; i < faults.size(); ++i) {
    if (faults[i].kind != kind) continue;
    FaultScore score;
    score.fault_index = static_cast<int>(i);
    score.spec = faults[i];
    scores_.push_back(std::move(score));
    first_onset_s_ = std::min(first_onset_s_, faults[i].onset_s);
  }
  {
    const int n = channel_.n_sensors();
    std::vector<std::string>& cols = columns_;
    cols = {"t_s"};
    for (int i = 1; i <= n - 3; ++i) cols.push_back("p_" + std::to_string(i));
    for (int i = 1; i <= n - 3; ++i) cols.push_back("p_star_" + std::to_string(i));
    for (const char* c : {"fd", "fd_star", "threshold"}) cols.emplace_back(c);
    for (int i = 1; i <= n; ++i) cols.push_back("fi_" + std::to_string(i));
    for (int i = 1; i <= n; ++i) cols.push_back("fi_star_" + std::to_string(i));
    for (const char* c :
         {"alarm_raw", "alarm_comp", "alarm", "isolated_sensor", "n_trusted", "trusted_mask",
          "e_hat_norm", "state", "settling", "filter_updated", "w_ls_x", "w_ls_y", "w_ls_z",
          "fault_active", "trusted_mask_start", "argmax_fi", "argmax_fi_star"}) {
      cols.emplace_back(c);
    }
    row_.reserve(cols.size());
  }
  if (!csv_path.empty()) {
    csv_ = std::make_unique<output::CsvWriter>(csv_path, columns_, 512, csv_comment);
    tables_.push_back(csv_.get());
  }
}

void FdiMonitor::Absorption::Push(double t_s, double v, double threshold) {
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

json FdiMonitor::Absorption::Json() const {
  if (peak < 0.0) return nullptr;
  return {{"peak", peak},
          {"peak_s", t_peak_s},
          {"half_decay_s", t_half_s < 0.0 ? json(nullptr) : json(t_half_s - t_peak_s)},
          {"tracked_until", stopped_by.empty() ? "end" : stopped_by}};
}

void FdiMonitor::AddFault(int index, const sensors::FaultSpec& f) {
  if (f.kind != kind_) return;
  FaultScore score;
  score.fault_index = index;
  score.spec = f;
  scores_.push_back(std::move(score));
  first_onset_s_ = std::min(first_onset_s_, f.onset_s);
}

void FdiMonitor::AttachToNewDetections(const json& navigation_error) {
  for (FaultScore& f : scores_) {
    if (f.new_raw) f.nav_raw = navigation_error;
    if (f.new_comp) f.nav_comp = navigation_error;
  }
}

const fdi::ChannelOutput& FdiMonitor::UpdateChannel(double t_s, const sensors::VecN& z,
                                                    const Eigen::Vector3d* regressor) {
  try {
    return channel_.Update(z, regressor);
  } catch (const std::runtime_error& e) {
    // Only a run can tell (the filter's conditioning depends on the flight's rates): say
    // which keys decide it.
    const bool gyro = kind_ == sensors::SensorKind::Gyro;
    const std::string imu = gyro ? "imu.gyro" : "imu.accel";
    char t[32];
    std::snprintf(t, sizeof t, "%.9g", t_s);
    throw std::runtime_error(
        std::string(e.what()) + " at t = " + t + " s in the " + (gyro ? "gyro" : "accelerometer") +
        " FDI channel: its sensor noise is too small against the errors its compensation "
        "filter estimates; raise " +
        imu + (gyro ? ".noise_1sigma_deg_h" : ".noise_1sigma_g") + ", lower " + imu +
        (gyro ? ".bias_1sigma_deg_h" : ".bias_1sigma_g") + ", " + imu + ".scale_factor_3sigma or " +
        imu +
        ".misalignment_3sigma_arcsec, "
        "or set fdi." +
        (gyro ? "gyro" : "accel") + ".decide: raw (no compensation filter)");
  }
}

const fdi::ChannelOutput& FdiMonitor::Update(double t_s, const sensors::VecN& z,
                                             const Eigen::Vector3d* regressor,
                                             std::vector<dynamics::SimEvent>* events,
                                             uint32_t fault_mask) {
  const uint32_t trusted_before = channel_.trusted_mask();  // the set this tick's data meets
  const fdi::ChannelOutput& o = UpdateChannel(t_s, z, regressor);
  const fdi::ChannelConfig& cfg = channel_.config();

  // Scoring, each statistic with the channel's persistence rule on its own. The
  // compensated statistic is not scored while its filter settles (after the start and
  // after each reset), whichever statistic makes the channel's decisions.
  const bool comp_settling = ticks_since_reset_ < cfg.settle_ticks;
  ++ticks_since_reset_;
  if (o.reconfigured && cfg.reset_on_reconfiguration) ticks_since_reset_ = 0;
  const bool raw_alarm = raw_p_.Push(o.alarm_raw, cfg.persistence_m, cfg.persistence_n);
  const bool comp_alarm =
      comp_p_.Push(o.alarm_comp && !comp_settling, cfg.persistence_m, cfg.persistence_n);
  {
    const bool raw = cfg.decide == fdi::ChannelConfig::Decide::Raw;
    const double stat = raw ? o.fd : o.fd_star;
    if (!std::isnan(stat) && (raw || !comp_settling) && o.threshold > 0.0) {
      const double r = stat / o.threshold;
      if (t_s < first_onset_s_ - 1e-9) {
        if (t_s >= ref_t0_ - 1e-9 && t_s < ref_t1_ - 1e-9) peak_ff_ = std::max(peak_ff_, r);
      } else if (after_open_ && t_s <= first_onset_s_ + 10.0 + 1e-9) {
        peak_after_ = std::max(peak_after_, r);
      }
    }
    if (t_s >= first_onset_s_ - 1e-9 && o.reconfigured) after_open_ = false;
  }
  if (t_s < first_onset_s_ - 1e-9) {
    if (!std::isnan(o.fd)) {
      ++fa_samples_raw_;
      if (o.alarm_raw) ++fa_raw_;
      if (!comp_settling) {
        ++fa_samples_comp_;
        if (o.alarm_comp) ++fa_comp_;
      }
    }
  }
  if (!windows_.empty()) CountWindows(t_s, o, trusted_before, fault_mask, comp_settling);
  detected_this_tick_ = false;
  for (FaultScore& f : scores_) {
    f.new_raw = f.new_comp = false;
    if (t_s < f.spec.onset_s - 1e-9) continue;
    if (!f.onset_seen) {
      f.onset_seen = true;
      f.excluded_at_onset = !((trusted_before >> f.spec.sensor_index) & 1u);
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
    if (!comp_settling) f.abs_comp.Push(t_s, o.fd_star, o.threshold);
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

  // Events: decision alarm onsets, isolations, reconfigurations and state changes.
  if (o.alarm && !prev_alarm_) {
    const char* stat = cfg.decide == fdi::ChannelConfig::Decide::Raw ? "FD" : "FD*";
    const double v = cfg.decide == fdi::ChannelConfig::Decide::Raw ? o.fd : o.fd_star;
    events->push_back(
        {t_s, "fdi_alarm",
         name_ + " " + stat + " = " + std::to_string(v) + " > " + std::to_string(o.threshold)});
  }
  prev_alarm_ = o.alarm;
  if (o.isolated_sensor >= 0) {
    events->push_back(
        {t_s, "fdi_isolation", name_ + " sensor " + std::to_string(o.isolated_sensor + 1)});
  }
  if (o.reconfigured || o.state != prev_state_) {
    events->push_back({t_s, "fdi_reconfiguration",
                       name_ + " " + std::to_string(o.n_trusted) + " sensors trusted, " +
                           fdi::ToString(o.state)});
  }
  prev_state_ = o.state;

  if (!tables_.empty()) {
    const int n = channel_.n_sensors();
    row_.clear();
    row_.push_back(t_s);
    for (int i = 0; i < n - 3; ++i) row_.push_back(i < o.p.size() ? o.p[i] : kNaN);
    for (int i = 0; i < n - 3; ++i) row_.push_back(i < o.p_star.size() ? o.p_star[i] : kNaN);
    row_.push_back(o.fd);
    row_.push_back(o.fd_star);
    row_.push_back(o.threshold);
    for (int i = 0; i < n; ++i) row_.push_back(o.fi[i]);
    for (int i = 0; i < n; ++i) row_.push_back(o.fi_star[i]);
    row_.push_back(o.alarm_raw);
    row_.push_back(o.alarm_comp);
    row_.push_back(o.alarm);
    row_.push_back(o.isolated_sensor + 1);
    row_.push_back(o.n_trusted);
    row_.push_back(o.trusted_mask);
    row_.push_back(o.e_hat_norm);
    row_.push_back(static_cast<double>(o.state));
    row_.push_back(o.settling);
    row_.push_back(o.filter_updated);
    row_.push_back(o.w_ls.x());
    row_.push_back(o.w_ls.y());
    row_.push_back(o.w_ls.z());
    row_.push_back(fault_mask);
    row_.push_back(trusted_before);
    // The sensor each isolation function points at on this tick (1-based; 0 when none is
    // finite), whether or not the channel isolates: per-sample isolation studies.
    const auto argmax = [n](const sensors::VecN& v) {
      int best = -1;
      for (int i = 0; i < n; ++i) {
        if (std::isfinite(v[i]) && (best < 0 || v[i] > v[best])) best = i;
      }
      return best + 1;
    };
    row_.push_back(argmax(o.fi));
    row_.push_back(argmax(o.fi_star));
    for (output::TableSink* t : tables_) t->Row(row_);
  }
  return o;
}

void FdiMonitor::CountWindows(double t_s, const fdi::ChannelOutput& o, uint32_t trusted_before,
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

void FdiMonitor::Flush() {
  if (csv_) csv_->Flush();
}

json FdiMonitor::FalseAlarms() const {
  return {{"raw", fa_raw_},
          {"compensated", fa_comp_},
          {"samples_raw", fa_samples_raw_},
          {"samples_compensated", fa_samples_comp_},
          {"rate_raw", fa_samples_raw_ > 0 ? static_cast<double>(fa_raw_) / fa_samples_raw_ : 0.0},
          {"rate_compensated",
           fa_samples_comp_ > 0 ? static_cast<double>(fa_comp_) / fa_samples_comp_ : 0.0}};
}

json FdiMonitor::FaultResults() const {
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

FdiMonitor::CampaignFigures FdiMonitor::Figures() const {
  CampaignFigures f;
  const bool raw = channel_.config().decide == fdi::ChannelConfig::Decide::Raw;
  f.fa_samples = raw ? fa_raw_ : fa_comp_;
  f.samples = raw ? fa_samples_raw_ : fa_samples_comp_;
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

json FdiMonitor::FinalState() const {
  const auto& o = channel_.output();
  json excluded = json::array();
  for (int j = 0; j < channel_.n_sensors(); ++j) {
    if (!((o.trusted_mask >> j) & 1u)) excluded.push_back(j + 1);
  }
  return {{"state", fdi::ToString(o.state)},
          {"n_trusted", o.n_trusted},
          {"excluded_sensors", excluded},
          {"decide",
           channel_.config().decide == fdi::ChannelConfig::Decide::Raw ? "raw" : "compensated"},
          {"regressor", RegressorName(channel_.config().regressor)}};
}

}  // namespace rocketsim::flight
