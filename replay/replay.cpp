#include "replay/replay.h"

#include <chrono>
#include <cmath>
#include <memory>

#include "flight/closed_loop.h"
#include "flight/fdi_monitor.h"
#include "flight/flight_report.h"
#include "flight/runner.h"
#include "output/writers.h"
#include "sensors/imu.h"

namespace rocketsim::replay {

using nlohmann::json;

namespace {

// What one channel did over the data, besides what FdiMonitor scores: the decision alarm's
// intervals, the isolations and every change of the trusted set.
struct Timeline {
  long samples = 0, alarm_raw = 0, alarm_comp = 0, alarm = 0;
  json alarms = json::array(), isolations = json::array(), trusted_sets = json::array();
  bool alarm_on = false;
  uint32_t mask = 0;
  int state = -1;

  void Push(double t_s, const fdi::ChannelOutput& o) {
    ++samples;
    alarm_raw += o.alarm_raw;
    alarm_comp += o.alarm_comp;
    alarm += o.alarm;
    if (o.alarm && !alarm_on) alarms.push_back({{"start_s", t_s}, {"end_s", nullptr}});
    if (!o.alarm && alarm_on) alarms.back()["end_s"] = t_s;
    alarm_on = o.alarm;
    if (o.isolated_sensor >= 0)
      isolations.push_back({{"t_s", t_s}, {"sensor", o.isolated_sensor + 1}});
    if (o.trusted_mask != mask || static_cast<int>(o.state) != state) {
      json trusted = json::array();
      for (int j = 0; j < 32; ++j) {
        if ((o.trusted_mask >> j) & 1u) trusted.push_back(j + 1);
      }
      trusted_sets.push_back({{"from_s", t_s},
                              {"trusted_mask", o.trusted_mask},
                              {"trusted", trusted},
                              {"n_trusted", o.n_trusted},
                              {"state", fdi::ToString(o.state)}});
      mask = o.trusted_mask;
      state = static_cast<int>(o.state);
    }
  }
  json Json() const {
    return {
        {"samples", samples},
        {"alarm_samples", {{"raw", alarm_raw}, {"compensated", alarm_comp}, {"decision", alarm}}},
        {"alarms", alarms},
        {"isolations", isolations},
        {"trusted_sets", trusted_sets}};
  }
};

// The configured faults' activity by sample time (when the data has no fault columns).
uint32_t ConfiguredFaultMask(const sensors::ImuConfig& imu, sensors::SensorKind kind, double t_s) {
  const int64_t k = std::llround(t_s * imu.rate_hz);
  uint32_t mask = 0;
  for (const auto& f : imu.faults) {
    if (f.kind != kind) continue;
    if (k >= sensors::FirstTickAtOrAfter(f.onset_s, imu.rate_hz) &&
        k < sensors::FirstTickAtOrAfter(f.end_s, imu.rate_hz)) {
      mask |= 1u << f.sensor_index;
    }
  }
  return mask;
}

}  // namespace

ReplayResult RunReplay(const ReplayConfig& c, const ReplayData& d, const ReplayOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  ReplayResult result;
  const bool files = options.write_files;
  if (files) {
    output::CreateDirectories(options.out_dir);
    result.removed_files = output::RemoveRunFiles(options.out_dir);
  }
  // A replay draws nothing: seed 0.
  result.run_id = output::RunId::Start(c.name, 0, c.resolved_json);
  const std::string id_line = result.run_id.Line();
  const std::string dir = options.out_dir + "/";
  std::unique_ptr<output::ReservedJsonFile> summary_file;
  std::unique_ptr<output::EventWriter> events_out;
  if (files) {
    summary_file = std::make_unique<output::ReservedJsonFile>(dir + "summary.json", 128 * 1024);
    events_out = std::make_unique<output::EventWriter>(dir + "events.csv", id_line);
  }
  // The channel configuration completed from the sensors exactly as a flight completes it.
  const sensors::Imu imu(c.imu, 0);
  struct Channel {
    sensors::SensorKind kind;
    const ChannelData* data;
    std::unique_ptr<flight::FdiMonitor> monitor;
    Timeline timeline;
  };
  std::vector<Channel> channels;
  for (const auto kind : {sensors::SensorKind::Gyro, sensors::SensorKind::Accel}) {
    const bool gyro = kind == sensors::SensorKind::Gyro;
    const auto& spec = gyro ? c.gyro : c.accel;
    if (!spec.enabled) continue;
    const std::string name = sensors::ToString(kind);
    channels.push_back(
        {kind,
         gyro ? &d.gyro : &d.accel,
         std::make_unique<flight::FdiMonitor>(
             kind, flight::MakeChannelConfig(spec.config, kind, imu, c.imu), c.imu.faults,
             files && c.fdi_csv ? dir + "fdi_" + name + ".csv" : "", id_line),
         {}});
  }
  json events = json::array();
  std::vector<dynamics::SimEvent> tick_events;
  long replayed = 0;
  try {
    for (long r = 0; r < d.rows(); ++r) {
      const double t = d.t_s[static_cast<std::size_t>(r)];
      for (Channel& ch : channels) {
        const int n = ch.data->n;
        const sensors::VecN z = Eigen::Map<const Eigen::VectorXd>(ch.data->z.data() + r * n, n);
        const uint32_t mask = ch.data->has_fault_columns
                                  ? ch.data->fault_mask[static_cast<std::size_t>(r)]
                                  : ConfiguredFaultMask(c.imu, ch.kind, t);
        ch.timeline.Push(t, ch.monitor->Update(t, z, nullptr, &tick_events, mask));
      }
      for (const auto& e : tick_events) {
        if (events_out) events_out->Write(e.t_s, e.type, e.detail);
        events.push_back({{"t_s", e.t_s}, {"event", e.type}, {"detail", e.detail}});
      }
      tick_events.clear();
      ++replayed;
    }
  } catch (const std::runtime_error& e) {
    result.ok = false;
    result.reason = e.what();
  }
  for (Channel& ch : channels) ch.monitor->table().Flush();

  json summary;
  summary["run"] = result.run_id.Json();
  summary["status"] = result.ok ? "ok" : "failed";
  if (!result.ok) {
    summary["failure"] = {
        {"t_s",
         replayed < d.rows() ? json(d.t_s[static_cast<std::size_t>(replayed)]) : json(nullptr)},
        {"reason", result.reason}};
  }
  summary["config"] = {{"name", c.name},
                       {"source", c.file},
                       {"from_scenario", c.from_scenario},
                       {"samples", c.samples == SampleForm::Rate ? "rate" : "increment"},
                       {"rate_hz", c.imu.rate_hz}};
  summary["data"] = {{"file", d.file},
                     {"rows", d.rows()},
                     {"replayed_rows", replayed},
                     {"t_first_s", d.t_s.front()},
                     {"t_last_s", d.t_s.back()},
                     {"ignored_columns", d.ignored_columns},
                     {"fault_columns",
                      {{"gyro", d.gyro.has_fault_columns}, {"accel", d.accel.has_fault_columns}}}};
  // The faults known to be in the data, where a run's summary has them (rocketsim plot
  // marks them).
  summary["imu"] = {{"rate_hz", c.imu.rate_hz}, {"faults", flight::FaultListJson(c.imu.faults)}};
  json faults = json::array(), fa = json::object(), fin = json::object(),
       timelines = json::object();
  for (const Channel& ch : channels) {
    const std::string name = sensors::ToString(ch.kind);
    // As a flight's, with navigation_error_at_detection null (a replay has no navigation).
    for (const auto& f : ch.monitor->scorer().FaultResults()) faults.push_back(f);
    fa[name] = ch.monitor->scorer().FalseAlarms();
    fin[name] = ch.monitor->loop().FinalState();
    timelines[name] = ch.timeline.Json();
  }
  summary["faults"] = faults;
  summary["false_alarms"] = fa;
  summary["fdi"] = fin;
  summary["channels"] = timelines;
  summary["events"] = events;
  summary["wall_time_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (summary_file) summary_file->Write(summary, {"run", "status", "failure", "config", "data"});
  result.summary = std::move(summary);
  return result;
}

}  // namespace rocketsim::replay
