// The campaign report from runs.csv: the rows summed per configuration and per sweep value,
// then turned into rates, delays, ROC points, window and mission figures.
#include "montecarlo/campaign_summary.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "dynamics/vehicle.h"
#include "montecarlo/campaign_mission.h"
#include "montecarlo/campaign_pairs.h"
#include "montecarlo/campaign_run.h"
#include "montecarlo/campaign_sizes.h"
#include "montecarlo/campaign_windows.h"
#include "montecarlo/stats.h"

namespace rocketsim::montecarlo {

namespace {

// One runs.csv line, its cells by column name.
class Row {
 public:
  Row(const std::map<std::string, std::size_t>& columns, std::vector<std::string> cells)
      : columns_(columns), cells_(std::move(cells)) {}
  const std::string& operator()(const std::string& column) const {
    return cells_[columns_.at(column)];
  }
  long Count(const char* column) const { return std::stol((*this)(column)); }
  bool Flag(const char* column) const { return (*this)(column) == "1"; }

 private:
  const std::map<std::string, std::size_t>& columns_;
  std::vector<std::string> cells_;
};

// The counts of one configuration's rows (or of its rows with one sweep value).
struct Totals {
  // faulty: all runs with a fault; excluded: of those, faults on a sensor the configuration
  // had already excluded at the onset (nothing left to detect). Detection and isolation
  // rates are over the others (faulty - excluded).
  long runs = 0, failed = 0, faulty = 0, excluded = 0, detected = 0, correct = 0, wrong = 0,
       mission_fa = 0;
  long fa_samples = 0, samples = 0;
  long fa_g = 0, n_g = 0, fa_a = 0, n_a = 0;
  // Fault-free runs, those with any decision alarm (persistence applied), and each channel's
  // decision samples in alarm over the fault-free parts.
  long ff_runs = 0, ff_alarm_runs = 0, ff_alarm_g = 0, ff_alarm_a = 0;
  std::vector<double> delays, peak_ff, peak_after;
  SampleWindowTotals windows;
  MissionTotals mission;  // over flown rows

  long Ok() const { return runs - failed; }
  long Scored() const { return faulty - excluded; }  // faults the configuration could still see

  void Add(const Campaign& c, const Row& row) {
    ++runs;
    if (row("status") != "ok") {
      ++failed;
      return;
    }
    fa_samples += row.Count("fa_samples");
    samples += row.Count("samples");
    fa_g += row.Count("fa_samples_gyro");
    n_g += row.Count("samples_gyro");
    fa_a += row.Count("fa_samples_accel");
    n_a += row.Count("samples_accel");
    mission_fa += row.Count("mission_false_alarm");
    peak_ff.push_back(std::stod(row("peak_fault_free")));
    const bool fault = row.Flag("fault");
    const long alarms_g = row.Count("ff_alarm_samples_gyro"),
               alarms_a = row.Count("ff_alarm_samples_accel");
    ff_alarm_g += alarms_g;
    ff_alarm_a += alarms_a;
    if (!fault) {
      ++ff_runs;
      if (alarms_g + alarms_a > 0) ++ff_alarm_runs;
    }
    if (!c.sample_windows.empty()) windows.Add(c, fault, std::cref(row));
    if (c.mission.enabled && row.Flag("flown")) mission.Add(fault, std::cref(row));
    if (fault) AddFault(row);
  }

  void AddFault(const Row& row) {
    ++faulty;
    if (row.Flag("excluded_at_onset")) {
      ++excluded;
      return;
    }
    if (row.Flag("detected")) {
      ++detected;
      delays.push_back(std::stod(row("delay_s")));
    }
    if (row.Flag("isolation_correct"))
      ++correct;
    else if (row("isolated_sensor") != "0")
      ++wrong;
    const std::string& peak = row("peak_after_fault");
    peak_after.push_back(peak.empty() ? 0.0 : std::stod(peak));
  }
};

// The totals of every configuration and of every (configuration, sweep value).
struct CampaignTotals {
  std::map<std::string, Totals> by_config;
  std::map<std::pair<std::string, std::string>, Totals> by_value;
  std::set<long> run_ids;
  std::map<std::string, FaultSizeTotals> sizes;  // per configuration
  PairTotals pairs;
};

CampaignTotals ReadTotals(const Campaign& c, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::string line;
  std::getline(in, line);
  if (line != CampaignRunsHeader(c)) throw std::runtime_error(path + ": unexpected header");
  const std::vector<std::string> head = SplitCsvLine(line);
  std::map<std::string, std::size_t> columns;
  for (std::size_t i = 0; i < head.size(); ++i) columns[head[i]] = i;
  CampaignTotals t;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> cells = SplitCsvLine(line);
    if (cells.size() != head.size()) throw std::runtime_error(path + ": malformed row: " + line);
    const Row row(columns, std::move(cells));
    t.run_ids.insert(std::stol(row("run")));
    try {
      t.by_config[row("config")].Add(c, row);
      t.by_value[{row("config"), row("sweep_value")}].Add(c, row);
      t.sizes[row("config")].Add(c, std::cref(row));
      t.pairs.Add(c, std::cref(row));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(path + ": " + e.what() + " in row: " + line);
    }
  }
  return t;
}

// The per-run ROC at threshold scales 0.1 .. 1e5, eight a decade.
std::vector<RocFigure> RocFigures(const Totals& a) {
  std::vector<double> scales;
  for (int e = -8; e <= 40; ++e) scales.push_back(std::pow(10.0, e / 8.0));
  std::vector<RocFigure> out;
  for (const auto& p : Roc(a.peak_ff, a.peak_after, scales))
    out.push_back({p.threshold, p.false_alarm_rate, p.detection_rate});
  return out;
}

SweepValueFigures SweepValue(const Campaign& c, double value, const Totals& b) {
  SweepValueFigures f;
  f.value = value;
  f.runs = b.runs;
  f.faulty_runs = b.faulty;
  f.excluded_at_onset = b.excluded;
  f.per_sample_false_alarm = Rate::Of(b.fa_samples, b.samples);
  f.per_sample_false_alarm_gyro = Rate::Of(b.fa_g, b.n_g);
  f.per_sample_false_alarm_accel = Rate::Of(b.fa_a, b.n_a);
  f.per_mission_false_alarm = Rate::Of(b.mission_fa, b.Ok());
  f.missed_detection = Rate::Of(b.Scored() - b.detected, b.Scored());
  f.correct_isolation = Rate::Of(b.correct, b.Scored());
  if (!b.delays.empty()) f.detection_delay_median_s = Median(b.delays);
  f.per_sample_windows = b.windows.Figures(c);
  return f;
}

// A calibrated configuration's thresholds and the false-alarm rates its runs achieved.
CalibrationFigures CalibrationOf(const Campaign& c, std::size_t ci, const ConfigCalibration& cal,
                                 const Totals& a) {
  const CampaignConfig& k = c.configs[ci];
  CalibrationFigures f;
  f.budget = k.budget.kind == FalseAlarmBudget::Kind::PerSample ? "per_sample" : "per_mission";
  f.budget_value = k.budget.value;
  f.flights = c.calibration.runs;
  for (std::size_t v = 0; v < cal.by_value.size(); ++v) {
    for (std::size_t ch = 0; ch < 2; ++ch) {
      const ChannelCalibration& x = cal.by_value[v][ch];
      if (!x.calibrated) continue;
      CalibratedThreshold t;
      t.channel = ch == 0 ? "gyro" : "accel";
      if (!c.sweep.values.empty()) t.sweep_value = c.sweep.values[v];
      t.threshold = x.threshold;
      t.flights = x.flights;
      t.samples = x.samples;
      t.exceed = x.exceed;
      f.thresholds.push_back(t);
    }
  }
  f.achieved_per_mission = Rate::Of(a.ff_alarm_runs, a.ff_runs);
  f.achieved_per_sample_gyro = Rate::Of(a.ff_alarm_g, a.n_g);
  f.achieved_per_sample_accel = Rate::Of(a.ff_alarm_a, a.n_a);
  return f;
}

ConfigFigures Config(const Campaign& c, std::size_t ci, const CampaignTotals& t,
                     const Calibration* cal) {
  static const Totals kNone;
  const std::string& name = c.configs[ci].name;
  auto totals = [&](const auto& map, const auto& key) -> const Totals& {
    const auto it = map.find(key);
    return it == map.end() ? kNone : it->second;
  };
  const Totals& a = totals(t.by_config, name);
  ConfigFigures f;
  f.name = name;
  f.flies = c.Flies(ci);
  f.runs = a.runs;
  f.failed_runs = a.failed;
  f.faulty_runs = a.faulty;
  f.faulty_runs_scored = a.Scored();
  f.excluded_at_onset = Rate::Of(a.excluded, a.faulty);
  f.per_sample_false_alarm = Rate::Of(a.fa_samples, a.samples);
  f.per_sample_false_alarm_gyro = Rate::Of(a.fa_g, a.n_g);
  f.per_sample_false_alarm_accel = Rate::Of(a.fa_a, a.n_a);
  f.per_mission_false_alarm = Rate::Of(a.mission_fa, a.Ok());
  f.missed_detection = Rate::Of(a.Scored() - a.detected, a.Scored());
  f.correct_isolation = Rate::Of(a.correct, a.Scored());
  f.wrong_isolation = Rate::Of(a.wrong, a.Scored());
  if (!a.delays.empty()) {
    const Summary s = Summarize(a.delays);
    f.detection_delay_s = DelayFigures{s.n, s.median, s.p95, s.mean, s.min, s.max};
  }
  f.roc = RocFigures(a);
  if (c.mission.enabled && f.flies) f.mission = a.mission.Figures();
  f.per_sample_windows = a.windows.Figures(c);
  if (cal && ci < cal->configs.size() && !cal->configs[ci].by_value.empty())
    f.calibration = CalibrationOf(c, ci, cal->configs[ci], a);
  for (const double v : c.sweep.values)
    f.by_sweep_value.push_back(SweepValue(c, v, totals(t.by_value, std::pair(name, CsvNumber(v)))));
  if (const auto it = t.sizes.find(name); it != t.sizes.end())
    f.by_fault_size = it->second.Figures(c, f.flies);
  else if (!c.faults.channels.empty())
    f.by_fault_size = FaultSizeTotals().Figures(c, f.flies);
  return f;
}

}  // namespace

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string CsvNumber(double v) {
  if (std::isnan(v)) return "";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

CampaignReport SummarizeCampaign(const Campaign& c, const std::string& runs_csv_path,
                                 const Calibration* calibration) {
  const CampaignTotals t = ReadTotals(c, runs_csv_path);
  CampaignReport r;
  r.campaign = c.name;
  r.file = c.file;
  r.scenario = c.scenario;
  r.seed = c.seed;
  r.fly = c.fly_each ? std::string("each") : c.configs[static_cast<std::size_t>(c.fly)].name;
  r.runs_planned = c.runs;
  r.runs_completed = static_cast<long>(t.run_ids.size());
  if (!c.sweep.values.empty())
    r.sweep = SweepInfo{c.sweep.name, c.sweep.keys, c.sweep.base, c.sweep.values};
  if (c.mission.enabled) {
    r.mission_tolerances =
        MissionTolerances{c.mission.perigee_alt_m, c.mission.apogee_alt_m,
                          c.mission.inclination_rad * dynamics::kRadToDeg, std::nullopt};
    if (c.mission.plane_angle_rad)
      r.mission_tolerances->plane_angle_deg = *c.mission.plane_angle_rad * dynamics::kRadToDeg;
  }
  r.has_windows = !c.sample_windows.empty();
  for (std::size_t ci = 0; ci < c.configs.size(); ++ci)
    r.configurations.push_back(Config(c, ci, t, calibration));
  if (!c.faults.channels.empty()) r.min_step = MinStepInfoOf(c);
  r.pairs = t.pairs.Figures(c);
  return r;
}

}  // namespace rocketsim::montecarlo
