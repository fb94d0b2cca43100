#include "montecarlo/campaign_calibration.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "flight/closed_loop.h"
#include "montecarlo/campaign_draw.h"
#include "montecarlo/campaign_summary.h"

namespace rocketsim::montecarlo {

using nlohmann::json;

namespace {

const char* const kChannels[2] = {"gyro", "accel"};

bool PerSample(const CampaignConfig& k) {
  return k.budget.kind == FalseAlarmBudget::Kind::PerSample;
}

// A calibration spec of a channel: no isolation (the full set all flight); a plain GLT
// without its unread filter; disabled for an uncalibrated configuration.
flight::Scenario::FdiChannelSpec CalibrationSpec(flight::Scenario::FdiChannelSpec spec,
                                                 bool calibrated) {
  spec.enabled = spec.enabled && calibrated;
  spec.config.isolation_enabled = false;
  if (spec.config.decide == fdi::ChannelConfig::Decide::Raw) spec.config.compensate = false;
  return spec;
}

void AppendChannel(const flight::FdiMonitor* m, std::string* row) {
  const flight::LevelRecord* r = m ? m->scorer().alarm_levels() : nullptr;
  if (!r) {
    *row += ",,,";
    return;
  }
  *row += ',' + CsvNumber(r->peak) + ',' + std::to_string(r->samples) + ',' + r->HistogramText();
}

}  // namespace

std::string CalibrationHeader(const Campaign& c) {
  std::string h = "run,sweep_value,seed,status";
  for (const auto& k : c.configs) {
    if (!k.budget.Calibrates()) continue;
    for (const char* ch : kChannels)
      for (const char* col : {"_peak", "_samples", "_hist"}) h += "," + k.name + "_" + ch + col;
  }
  return h;
}

std::string FlyCalibrationRun(const Campaign& c, long index) {
  const RunDraw d = DrawCalibrationRun(c, index);
  flight::Scenario s = DrawScenario(c, index, d);
  s.name = c.name + "_calibration" + std::to_string(index);
  s.fdi_gyro.config.isolation_enabled = s.fdi_accel.config.isolation_enabled = false;
  const std::size_t v = c.SweepIndex(index);
  flight::ClosedLoop loop(s);
  loop.DisableShadowNavigation();
  std::vector<flight::Scenario::FdiChannelSpec> g, a;
  for (const auto& k : c.configs) {
    g.push_back(CalibrationSpec(k.scenarios[v].fdi_gyro, k.budget.Calibrates()));
    a.push_back(CalibrationSpec(k.scenarios[v].fdi_accel, k.budget.Calibrates()));
  }
  loop.AddMonitors(g, a);
  for (std::size_t k = 0; k < c.configs.size(); ++k) {
    for (flight::FdiMonitor* m : {loop.monitor_gyro(k), loop.monitor_accel(k)})
      if (m) m->scorer().KeepAlarmLevels(PerSample(c.configs[k]));
  }
  bool ok = true;
  try {
    std::vector<dynamics::SimEvent> events;
    while (!loop.finished()) {
      loop.Step(&events);
      events.clear();
    }
  } catch (const std::exception&) {
    ok = false;
  }
  std::string row = std::to_string(index) + ',' +
                    (c.sweep.values.empty() ? "" : CsvNumber(c.sweep.values[v])) + ',' +
                    std::to_string(d.seed) + ',' + (ok ? "ok" : "failed");
  for (std::size_t k = 0; k < c.configs.size(); ++k) {
    if (!c.configs[k].budget.Calibrates()) continue;
    AppendChannel(loop.monitor_gyro(k), &row);
    AppendChannel(loop.monitor_accel(k), &row);
  }
  return row + '\n';
}

namespace {

// One (configuration, sweep value, channel)'s calibration flights.
struct Pool {
  std::vector<double> peaks;
  flight::LevelRecord levels;
};

ChannelCalibration PerMission(Pool p, double a_channel, const std::string& what) {
  ChannelCalibration out;
  out.calibrated = true;
  const long n = static_cast<long>(p.peaks.size());
  out.flights = n;
  out.samples = p.levels.samples;
  std::sort(p.peaks.begin(), p.peaks.end());
  // r = ceil((1 - a)(N + 1)) = (N + 1) - floor(a (N + 1)).
  const long r = (n + 1) - static_cast<long>(std::floor(a_channel * static_cast<double>(n + 1)));
  if (n == 0 || r > n) {
    throw std::runtime_error(what + ": " + std::to_string(n) +
                             " calibration flights cannot bound a per-channel rate of " +
                             CsvNumber(a_channel));
  }
  out.threshold = p.peaks[static_cast<std::size_t>(r - 1)];
  out.exceed = static_cast<long>(
      std::count_if(p.peaks.begin(), p.peaks.end(), [&](double x) { return x > out.threshold; }));
  return out;
}

ChannelCalibration PerSampleRate(const Pool& p, double a, const std::string& what) {
  using flight::LevelRecord;
  ChannelCalibration out;
  out.calibrated = true;
  out.flights = static_cast<long>(p.peaks.size());
  out.samples = p.levels.samples;
  const long allowed = static_cast<long>(std::floor(a * static_cast<double>(out.samples)));
  long tail = p.levels.above;
  if (tail > allowed) {
    throw std::runtime_error(what + ": more than the budget's share of decision samples have " +
                             "alarm levels beyond " +
                             CsvNumber(LevelRecord::Edge(LevelRecord::kBins)));
  }
  int j = LevelRecord::kBins;
  while (j > 0 && tail + p.levels.bins[static_cast<std::size_t>(j - 1)] <= allowed)
    tail += p.levels.bins[static_cast<std::size_t>(--j)];
  out.threshold = LevelRecord::Edge(j);
  out.exceed = tail;
  return out;
}

// The rows of calibration.csv by run index (cells), checked against the header.
std::map<long, std::vector<std::string>> ReadRows(const Campaign& c, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::string line;
  std::getline(in, line);
  if (line != CalibrationHeader(c)) throw std::runtime_error(path + ": unexpected header");
  const std::size_t columns = SplitCsvLine(line).size();
  std::map<long, std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> cells = SplitCsvLine(line);
    if (cells.size() != columns) throw std::runtime_error(path + ": malformed row: " + line);
    if (cells[3] != "ok")
      throw std::runtime_error(path + ": calibration flight " + cells[0] + " failed");
    rows[std::stol(cells[0])] = std::move(cells);
  }
  for (long i = 0; i < c.calibration.runs; ++i)
    if (!rows.count(i))
      throw std::runtime_error(path + ": calibration flight " + std::to_string(i) + " missing");
  return rows;
}

}  // namespace

Calibration CalibrateThresholds(const Campaign& c, const std::string& csv_path) {
  const auto rows = ReadRows(c, csv_path);
  const std::size_t values = std::max<std::size_t>(1, c.sweep.values.size());
  Calibration cal;
  cal.configs.resize(c.configs.size());
  std::size_t col = 4;  // the first configuration's columns
  for (std::size_t k = 0; k < c.configs.size(); ++k) {
    const CampaignConfig& cfg = c.configs[k];
    if (!cfg.budget.Calibrates()) continue;
    std::vector<std::array<Pool, 2>> pools(values);
    for (long i = 0; i < c.calibration.runs; ++i) {
      const std::vector<std::string>& cells = rows.at(i);
      for (int ch = 0; ch < 2; ++ch) {
        const std::size_t at = col + 3 * static_cast<std::size_t>(ch);
        if (cells[at].empty()) continue;  // no FDI on the channel
        Pool& p = pools[c.SweepIndex(i)][static_cast<std::size_t>(ch)];
        p.peaks.push_back(std::stod(cells[at]));
        if (PerSample(cfg)) {
          p.levels.AddHistogramText(cells[at + 2]);
        } else {
          p.levels.samples += std::stol(cells[at + 1]);
        }
      }
    }
    col += 6;
    const flight::Scenario& s = cfg.scenarios.front();
    const int channels = (s.fdi_gyro.enabled ? 1 : 0) + (s.fdi_accel.enabled ? 1 : 0);
    cal.configs[k].by_value.resize(values);
    for (std::size_t v = 0; v < values; ++v) {
      for (int ch = 0; ch < 2; ++ch) {
        const Pool& p = pools[v][static_cast<std::size_t>(ch)];
        if (p.peaks.empty()) continue;
        const std::string what =
            csv_path + ": configuration " + cfg.name + ", " + kChannels[ch] +
            (c.sweep.values.empty() ? "" : ", sweep value " + CsvNumber(c.sweep.values[v]));
        ChannelCalibration& out = cal.configs[k].by_value[v][static_cast<std::size_t>(ch)];
        out = PerSample(cfg) ? PerSampleRate(p, cfg.budget.value, what)
                             : PerMission(p, cfg.budget.value / channels, what);
        if (!(out.threshold > 0.0))
          throw std::runtime_error(what + ": the calibrated threshold is not positive");
      }
    }
  }
  return cal;
}

void ApplyCalibration(const Calibration& cal, Campaign* c) {
  for (std::size_t k = 0; k < cal.configs.size(); ++k) {
    const auto& by_value = cal.configs[k].by_value;
    for (std::size_t v = 0; v < by_value.size(); ++v) {
      flight::Scenario& s = c->configs[k].scenarios[v];
      if (by_value[v][0].calibrated) s.fdi_gyro.config.threshold = by_value[v][0].threshold;
      if (by_value[v][1].calibrated) s.fdi_accel.config.threshold = by_value[v][1].threshold;
    }
  }
}

json CalibrationJson(const Calibration& cal) {
  json configs = json::array();
  for (const auto& k : cal.configs) {
    json values = json::array();
    for (const auto& v : k.by_value) {
      json chs = json::array();
      for (const ChannelCalibration& ch : v) {
        chs.push_back({{"calibrated", ch.calibrated},
                       {"threshold", ch.threshold},
                       {"flights", ch.flights},
                       {"samples", ch.samples},
                       {"exceed", ch.exceed}});
      }
      values.push_back(std::move(chs));
    }
    configs.push_back(std::move(values));
  }
  return configs;
}

Calibration CalibrationFromJson(const json& j) {
  Calibration cal;
  for (const json& k : j) {
    ConfigCalibration cc;
    for (const json& v : k) {
      std::array<ChannelCalibration, 2> chs;
      for (std::size_t i = 0; i < 2; ++i) {
        const json& x = v.at(i);
        chs[i] = {x.at("calibrated").get<bool>(), x.at("threshold").get<double>(),
                  x.at("flights").get<long>(), x.at("samples").get<long>(),
                  x.at("exceed").get<long>()};
      }
      cc.by_value.push_back(chs);
    }
    cal.configs.push_back(std::move(cc));
  }
  return cal;
}

}  // namespace rocketsim::montecarlo
