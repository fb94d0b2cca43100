#include "flight/fdi_table.h"

#include <cmath>
#include <limits>

namespace rocketsim::flight {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The sensor an isolation function points at (1-based; 0 when none is finite).
int ArgMaxFinite(const sensors::VecN& v, int n) {
  int best = -1;
  for (int i = 0; i < n; ++i) {
    if (std::isfinite(v[i]) && (best < 0 || v[i] > v[best])) best = i;
  }
  return best + 1;
}

std::vector<std::string> Columns(int n, bool analytic) {
  std::vector<std::string> cols = {"t_s"};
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
  if (!analytic) return cols;
  for (int i = 1; i <= n; ++i) cols.push_back("model_nu_" + std::to_string(i));
  for (const char* c : {"model_t_max", "model_threshold", "model_alarm", "decided_by"})
    cols.emplace_back(c);
  return cols;
}
}  // namespace

FdiTable::FdiTable(int n_sensors, const std::string& csv_path, const std::string& csv_comment,
                   bool analytic)
    : n_(n_sensors), analytic_(analytic), columns_(Columns(n_sensors, analytic)) {
  row_.reserve(columns_.size());
  if (!csv_path.empty()) {
    csv_ = std::make_unique<output::CsvWriter>(csv_path, columns_, 512, csv_comment);
    sinks_.push_back(csv_.get());
  }
}

void FdiTable::Row(const FdiTick& tick, std::uint32_t fault_mask) {
  if (sinks_.empty()) return;
  const fdi::ChannelOutput& o = *tick.out;
  const int n = n_;
  row_.clear();
  row_.push_back(tick.t_s);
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
  row_.push_back(tick.trusted_before);
  // Whether or not the channel isolates: per-sample isolation studies.
  row_.push_back(ArgMaxFinite(o.fi, n));
  row_.push_back(ArgMaxFinite(o.fi_star, n));
  if (analytic_) {
    const fdi::ModelResiduals* m = tick.model;
    for (int i = 0; i < n; ++i) row_.push_back(m ? m->normalised()[i] : kNaN);
    row_.push_back(m ? m->MaxStatistic(tick.trusted_before) : kNaN);
    row_.push_back(m ? m->threshold() : kNaN);
    row_.push_back(tick.model_alarm);
    row_.push_back(static_cast<double>(tick.decided_by));
  }
  for (output::TableSink* t : sinks_) t->Row(row_);
}

void FdiTable::Flush() {
  if (csv_) csv_->Flush();
}

}  // namespace rocketsim::flight
