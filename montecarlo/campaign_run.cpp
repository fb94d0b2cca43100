#include "montecarlo/campaign_run.h"

#include <sstream>

#include "flight/closed_loop.h"
#include "flight/orbit_report.h"
#include "montecarlo/campaign_draw.h"
#include "montecarlo/campaign_mission.h"
#include "montecarlo/campaign_summary.h"
#include "montecarlo/campaign_windows.h"

namespace rocketsim::montecarlo {

using nlohmann::json;

namespace {
std::string Number(double v) { return CsvNumber(v); }
}  // namespace

std::string CampaignRunsHeader(const Campaign& c) {
  return "run,config,sweep_value,seed,flown,fault,fault_channel,fault_sensor,fault_type,fault_size,"
         "fault_unit,"
         "onset_s,detected,detected_s,delay_s,isolated_sensor,isolation_correct,fa_samples,samples,"
         "mission_false_alarm,peak_fault_free,peak_after_fault,nav_error_end_m,status,"
         "fa_samples_gyro,samples_gyro,fa_samples_accel,samples_accel,excluded_at_onset,"
         "ff_alarm_samples_gyro,ff_alarm_samples_accel,fault_size_min_step" +
         SampleWindowColumns(c) + MissionColumns(c);
}

namespace {

// Flies a loop to its end; false when the flight failed (an exception).
bool FlyToEnd(flight::ClosedLoop& loop, flight::OrbitReport* orbit) {
  try {
    std::vector<dynamics::SimEvent> events;
    while (!loop.finished()) {
      loop.Step(&events);
      if (orbit) orbit->AfterTick(loop, events);
      events.clear();
    }
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

void SetWindows(const Campaign& c, const RunDraw& d, flight::FdiMonitor* m) {
  if (!m) return;
  m->scorer().SetReferenceWindow(d.reference_start_s, d.reference_start_s + 10.0);
  if (!c.sample_windows.empty()) m->scorer().SetSampleWindows(SampleWindowTimes(c, d));
}

// A channel's figures; a channel without FDI (a configuration flying without it) never
// alarms, detects or isolates and has no decision samples.
flight::FdiScorer::CampaignFigures FiguresOf(const Campaign& c, const flight::FdiMonitor* m) {
  if (m) return m->scorer().Figures();
  flight::FdiScorer::CampaignFigures f;
  f.windows.resize(c.sample_windows.size());
  return f;
}

// One runs.csv row of configuration k. `ins`: the flown row's insertion (null: a monitor's
// row, or a failed flight).
std::string RunRow(const Campaign& c, long index, const RunDraw& d, std::size_t k, bool flown,
                   const flight::FdiScorer::CampaignFigures& fg,
                   const flight::FdiScorer::CampaignFigures& fa, double nav_end, bool ok,
                   const flight::Insertion* ins) {
  const bool g = d.spec.kind == sensors::SensorKind::Gyro;
  const flight::FdiScorer::CampaignFigures& ff = g ? fg : fa;  // the faulty channel's
  std::ostringstream r;
  r << index << ',' << c.configs[k].name << ','
    << (c.sweep.values.empty() ? "" : Number(c.sweep.values[c.SweepIndex(index)])) << ',' << d.seed
    << ',' << (flown ? 1 : 0) << ',' << (d.fault ? 1 : 0) << ',';
  if (d.fault) {
    const bool detected = ff.detected_s >= 0.0;
    r << sensors::ToString(d.spec.kind) << ',' << d.spec.sensor_index + 1 << ','
      << sensors::ToString(d.spec.type) << ',' << Number(d.size) << ',' << d.unit << ','
      << Number(d.spec.onset_s) << ',' << (detected ? 1 : 0) << ','
      << (detected ? Number(ff.detected_s) : "") << ','
      << (detected ? Number(ff.detected_s - d.spec.onset_s) : "") << ',' << ff.isolated_sensor
      << ',' << (ff.isolated_sensor == d.spec.sensor_index + 1 ? 1 : 0) << ',';
  } else {
    r << ",0,,0,,,0,,,0,0,";
  }
  const long fa_samples = fg.fa_samples + fa.fa_samples, samples = fg.samples + fa.samples;
  r << fa_samples << ',' << samples << ',' << (fa_samples > 0 ? 1 : 0) << ','
    << Number(std::max(fg.peak_fault_free, fa.peak_fault_free)) << ','
    << (d.fault && ff.peak_after_fault >= 0.0 ? Number(ff.peak_after_fault) : "") << ','
    << Number(nav_end) << ',' << (ok ? "ok" : "failed") << ',' << fg.fa_samples << ',' << fg.samples
    << ',' << fa.fa_samples << ',' << fa.samples << ',' << (d.fault && ff.excluded_at_onset ? 1 : 0)
    << ',' << fg.ff_alarm_samples << ',' << fa.ff_alarm_samples << ',' << Number(d.size_min_step)
    << SampleWindowCells(c, d, fg, fa) << MissionCells(c, ok ? ins : nullptr) << '\n';
  return r.str();
}

// `fly: each`: every configuration flies its own vehicle on the run's draws.
std::string FlyEach(const Campaign& c, long index) {
  std::string rows;
  for (std::size_t k = 0; k < c.configs.size(); ++k) {
    RunDraw d;
    const flight::Scenario s = CampaignRunScenario(c, index, &d, static_cast<int>(k));
    flight::ClosedLoop loop(s);
    loop.DisableShadowNavigation();
    SetWindows(c, d, loop.fdi_gyro());
    SetWindows(c, d, loop.fdi_accel());
    flight::OrbitReport orbit(s);
    const bool ok = FlyToEnd(loop, c.mission.enabled ? &orbit : nullptr);
    rows +=
        RunRow(c, index, d, k, true, FiguresOf(c, loop.fdi_gyro()), FiguresOf(c, loop.fdi_accel()),
               loop.nav_error().position_ned_m.norm(), ok, &orbit.insertion());
  }
  return rows;
}

}  // namespace

std::string FlyCampaignRun(const Campaign& c, long index) {
  if (c.fly_each) return FlyEach(c, index);
  RunDraw d;
  const flight::Scenario s = CampaignRunScenario(c, index, &d);
  flight::ClosedLoop loop(s);
  loop.DisableShadowNavigation();  // runs.csv has no end_error_without_fdi
  std::vector<flight::Scenario::FdiChannelSpec> g, a;
  for (std::size_t k = 0; k < c.configs.size(); ++k) {
    g.push_back(c.configs[k].scenarios[c.SweepIndex(index)].fdi_gyro);
    a.push_back(c.configs[k].scenarios[c.SweepIndex(index)].fdi_accel);
    if (static_cast<int>(k) == c.fly)
      g.back().enabled = a.back().enabled = false;  // the loop's own
    // A plain GLT's row uses only FD: its compensation filter would never be read.
    for (flight::Scenario::FdiChannelSpec* spec : {&g.back(), &a.back()}) {
      if (spec->config.decide == fdi::ChannelConfig::Decide::Raw) spec->config.compensate = false;
    }
  }
  loop.AddMonitors(g, a);
  for (std::size_t k = 0; k < c.configs.size(); ++k) {
    const bool flown = static_cast<int>(k) == c.fly;
    SetWindows(c, d, flown ? loop.fdi_gyro() : loop.monitor_gyro(k));
    SetWindows(c, d, flown ? loop.fdi_accel() : loop.monitor_accel(k));
  }
  flight::OrbitReport orbit(s);
  const bool ok = FlyToEnd(loop, c.mission.enabled ? &orbit : nullptr);
  const double nav_end = loop.nav_error().position_ned_m.norm();
  std::string rows;
  for (std::size_t k = 0; k < c.configs.size(); ++k) {
    // The flying configuration's monitors are the loop's own.
    const bool flown = static_cast<int>(k) == c.fly;
    const flight::FdiMonitor* mg = flown ? loop.fdi_gyro() : loop.monitor_gyro(k);
    const flight::FdiMonitor* ma = flown ? loop.fdi_accel() : loop.monitor_accel(k);
    rows += RunRow(c, index, d, k, flown, FiguresOf(c, mg), FiguresOf(c, ma), nav_end, ok,
                   flown ? &orbit.insertion() : nullptr);
  }
  return rows;
}

}  // namespace rocketsim::montecarlo
