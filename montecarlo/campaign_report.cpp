// The campaign report to and from summary.json.
#include "montecarlo/campaign_report.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "montecarlo/campaign_report_sizes.h"
#include "montecarlo/stats.h"

namespace rocketsim::montecarlo {

using nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* const kNotes =
    "rates with 95 % Wilson score intervals; per-sample false alarms treat samples as "
    "independent (they are correlated in time, so that interval is optimistic); the fault-free "
    "part of a run is the whole flight without a fault, else the time before the onset";
const char* const kWindowNotes =
    "; per_sample_windows: samples of one statistic per tick with no persistence, [onset + "
    "from_onset_s, onset + to_onset_s) of the run's drawn onset, counted as independent trials "
    "although they are not (the compensated statistic is correlated in time, the raw one through "
    "the motion-dependent parity error), so their Wilson intervals are optimistic; fault-free "
    "runs: both channels' samples, false alarms; faulty runs: after the onset the faulty "
    "channel's samples while the fault acts and its sensor is trusted, detections; before it "
    "both channels' samples, false alarms";
const char* const kMissionRule =
    "success: the guidance reached its target (orbit status reached: a commanded cut-off, the "
    "target inclination within reach) and |truth - target| of perigee altitude, apogee altitude "
    "and inclination, and the angle between the achieved and the target orbit plane when "
    "plane_angle_deg is given, are each within the tolerance";

json Number(double v) { return std::isnan(v) ? json(nullptr) : json(v); }

// A number written by Number: null is NaN, or `null_is` where the writer could only have
// written null for an infinity.
double ReadNumber(const json& j, double null_is = kNaN) {
  return j.is_null() ? null_is : j.get<double>();
}

// --- to JSON ---------------------------------------------------------------------------

json WindowsJson(const std::vector<WindowFigures>& windows) {
  json out = json::array();
  for (const WindowFigures& w : windows) {
    out.push_back(
        {{"name", w.name},
         {"from_onset_s", w.from_onset_s},
         {"to_onset_s", w.to_onset_s},
         {"faulty_runs_measure", w.detection ? "detection" : "false_alarm"},
         {"fault_free_runs",
          {{"raw", RateJson(w.fault_free_raw)}, {"compensated", RateJson(w.fault_free_comp)}}},
         {"faulty_runs",
          {{"raw", RateJson(w.faulty_raw)}, {"compensated", RateJson(w.faulty_comp)}}}});
  }
  return out;
}

json AbsErrorJson(const AbsErrorFigures& e) {
  if (e.n == 0)
    return {{"n", 0}, {"median_abs", nullptr}, {"p95_abs", nullptr}, {"max_abs", nullptr}};
  return {{"n", e.n}, {"median_abs", e.median_abs}, {"p95_abs", e.p95_abs}, {"max_abs", e.max_abs}};
}

json MissionJson(const MissionFigures& m) {
  return {{"flown_runs", m.flown_runs},
          {"success", RateJson(m.success)},
          {"success_faulty_runs", RateJson(m.success_faulty_runs)},
          {"success_fault_free_runs", RateJson(m.success_fault_free_runs)},
          {"not_inserted", m.not_inserted},
          {"orbit_status", m.orbit_status_runs},
          {"insertion_errors",
           {{"perigee_alt_m", AbsErrorJson(m.perigee_alt_m)},
            {"apogee_alt_m", AbsErrorJson(m.apogee_alt_m)},
            {"inclination_deg", AbsErrorJson(m.inclination_deg)},
            {"plane_angle_deg", AbsErrorJson(m.plane_angle_deg)}}}};
}

json SweepValueJson(const SweepValueFigures& b, bool has_windows) {
  json j = {{"value", b.value},
            {"runs", b.runs},
            {"faulty_runs", b.faulty_runs},
            {"excluded_at_onset", b.excluded_at_onset},
            {"per_sample_false_alarm", RateJson(b.per_sample_false_alarm)},
            {"per_sample_false_alarm_gyro", RateJson(b.per_sample_false_alarm_gyro)},
            {"per_sample_false_alarm_accel", RateJson(b.per_sample_false_alarm_accel)},
            {"per_mission_false_alarm", RateJson(b.per_mission_false_alarm)},
            {"missed_detection", RateJson(b.missed_detection)},
            {"correct_isolation", RateJson(b.correct_isolation)},
            {"detection_delay_median_s",
             b.detection_delay_median_s ? json(*b.detection_delay_median_s) : json(nullptr)}};
  if (has_windows) j["per_sample_windows"] = WindowsJson(b.per_sample_windows);
  return j;
}

json ConfigJson(const ConfigFigures& a, bool has_windows) {
  json roc = json::array();
  for (const RocFigure& p : a.roc) {
    roc.push_back({{"threshold_scale", p.threshold_scale},
                   {"false_alarm_rate", Number(p.false_alarm_rate)},
                   {"detection_rate", Number(p.detection_rate)}});
  }
  json delay = nullptr;
  if (const auto& d = a.detection_delay_s) {
    delay = {{"n", d->n},       {"median", d->median}, {"p95", d->p95},
             {"mean", d->mean}, {"min", d->min},       {"max", d->max}};
  }
  json sweep = json::array();
  for (const SweepValueFigures& b : a.by_sweep_value)
    sweep.push_back(SweepValueJson(b, has_windows));
  json j = {{"name", a.name},
            {"by_sweep_value", sweep},
            {"flies", a.flies},
            {"mission", a.mission ? MissionJson(*a.mission) : json(nullptr)},
            {"calibration", a.calibration ? CalibrationFiguresJson(*a.calibration) : json(nullptr)},
            {"runs", a.runs},
            {"failed_runs", a.failed_runs},
            {"faulty_runs", a.faulty_runs},
            {"excluded_at_onset", RateJson(a.excluded_at_onset)},
            {"faulty_runs_scored", a.faulty_runs_scored},
            {"per_sample_false_alarm", RateJson(a.per_sample_false_alarm)},
            {"per_sample_false_alarm_gyro", RateJson(a.per_sample_false_alarm_gyro)},
            {"per_sample_false_alarm_accel", RateJson(a.per_sample_false_alarm_accel)},
            {"per_mission_false_alarm", RateJson(a.per_mission_false_alarm)},
            {"missed_detection", RateJson(a.missed_detection)},
            {"correct_isolation", RateJson(a.correct_isolation)},
            {"wrong_isolation", RateJson(a.wrong_isolation)},
            {"detection_delay_s", delay},
            {"roc", roc}};
  if (has_windows) j["per_sample_windows"] = WindowsJson(a.per_sample_windows);
  j["by_fault_size"] = FaultSizesJson(a.by_fault_size);
  return j;
}

// --- from JSON -------------------------------------------------------------------------

Rate ReadRate(const json& j) {
  Rate r;
  r.k = j.at("k").get<long>();
  r.n = j.at("n").get<long>();
  r.rate = ReadNumber(j.at("rate"));
  r.lo = j.at("ci95").at(0).get<double>();
  r.hi = j.at("ci95").at(1).get<double>();
  return r;
}

std::vector<WindowFigures> ReadWindows(const json& j) {
  std::vector<WindowFigures> out;
  for (const json& w : j) {
    WindowFigures f;
    f.name = w.at("name").get<std::string>();
    f.from_onset_s = w.at("from_onset_s").get<double>();
    f.to_onset_s = w.at("to_onset_s").get<double>();
    f.detection = w.at("faulty_runs_measure") == "detection";
    f.fault_free_raw = ReadRate(w.at("fault_free_runs").at("raw"));
    f.fault_free_comp = ReadRate(w.at("fault_free_runs").at("compensated"));
    f.faulty_raw = ReadRate(w.at("faulty_runs").at("raw"));
    f.faulty_comp = ReadRate(w.at("faulty_runs").at("compensated"));
    out.push_back(std::move(f));
  }
  return out;
}

// Absolute errors are >= 0 and never NaN: a null beside n > 0 was an infinity.
AbsErrorFigures ReadAbsError(const json& j) {
  AbsErrorFigures e;
  e.n = j.at("n").get<long>();
  const double null_is = e.n > 0 ? HUGE_VAL : kNaN;
  e.median_abs = ReadNumber(j.at("median_abs"), null_is);
  e.p95_abs = ReadNumber(j.at("p95_abs"), null_is);
  e.max_abs = ReadNumber(j.at("max_abs"), null_is);
  return e;
}

MissionFigures ReadMission(const json& j) {
  MissionFigures m;
  m.flown_runs = j.at("flown_runs").get<long>();
  m.not_inserted = j.at("not_inserted").get<long>();
  m.success = ReadRate(j.at("success"));
  m.success_faulty_runs = ReadRate(j.at("success_faulty_runs"));
  m.success_fault_free_runs = ReadRate(j.at("success_fault_free_runs"));
  const json& e = j.at("insertion_errors");
  m.perigee_alt_m = ReadAbsError(e.at("perigee_alt_m"));
  m.apogee_alt_m = ReadAbsError(e.at("apogee_alt_m"));
  m.inclination_deg = ReadAbsError(e.at("inclination_deg"));
  // Absent from summaries written before the plane was scored.
  if (e.contains("plane_angle_deg")) m.plane_angle_deg = ReadAbsError(e.at("plane_angle_deg"));
  if (j.contains("orbit_status"))
    m.orbit_status_runs = j.at("orbit_status").get<std::map<std::string, long>>();
  return m;
}

SweepValueFigures ReadSweepValue(const json& j) {
  SweepValueFigures b;
  b.value = j.at("value").get<double>();
  b.runs = j.at("runs").get<long>();
  b.faulty_runs = j.at("faulty_runs").get<long>();
  b.excluded_at_onset = j.at("excluded_at_onset").get<long>();
  b.per_sample_false_alarm = ReadRate(j.at("per_sample_false_alarm"));
  b.per_sample_false_alarm_gyro = ReadRate(j.at("per_sample_false_alarm_gyro"));
  b.per_sample_false_alarm_accel = ReadRate(j.at("per_sample_false_alarm_accel"));
  b.per_mission_false_alarm = ReadRate(j.at("per_mission_false_alarm"));
  b.missed_detection = ReadRate(j.at("missed_detection"));
  b.correct_isolation = ReadRate(j.at("correct_isolation"));
  if (!j.at("detection_delay_median_s").is_null())
    b.detection_delay_median_s = j["detection_delay_median_s"].get<double>();
  if (j.contains("per_sample_windows")) b.per_sample_windows = ReadWindows(j["per_sample_windows"]);
  return b;
}

ConfigFigures ReadConfig(const json& j) {
  ConfigFigures a;
  a.name = j.at("name").get<std::string>();
  a.flies = j.at("flies").get<bool>();
  a.runs = j.at("runs").get<long>();
  a.failed_runs = j.at("failed_runs").get<long>();
  a.faulty_runs = j.at("faulty_runs").get<long>();
  a.faulty_runs_scored = j.at("faulty_runs_scored").get<long>();
  a.excluded_at_onset = ReadRate(j.at("excluded_at_onset"));
  a.per_sample_false_alarm = ReadRate(j.at("per_sample_false_alarm"));
  a.per_sample_false_alarm_gyro = ReadRate(j.at("per_sample_false_alarm_gyro"));
  a.per_sample_false_alarm_accel = ReadRate(j.at("per_sample_false_alarm_accel"));
  a.per_mission_false_alarm = ReadRate(j.at("per_mission_false_alarm"));
  a.missed_detection = ReadRate(j.at("missed_detection"));
  a.correct_isolation = ReadRate(j.at("correct_isolation"));
  a.wrong_isolation = ReadRate(j.at("wrong_isolation"));
  if (const json& d = j.at("detection_delay_s"); !d.is_null()) {
    a.detection_delay_s = DelayFigures{d.at("n").get<long>(),     d.at("median").get<double>(),
                                       d.at("p95").get<double>(), d.at("mean").get<double>(),
                                       d.at("min").get<double>(), d.at("max").get<double>()};
  }
  for (const json& p : j.at("roc")) {
    a.roc.push_back({p.at("threshold_scale").get<double>(), ReadNumber(p.at("false_alarm_rate")),
                     ReadNumber(p.at("detection_rate"))});
  }
  if (!j.at("mission").is_null()) a.mission = ReadMission(j["mission"]);
  if (j.contains("calibration") && !j["calibration"].is_null())
    a.calibration = CalibrationFiguresFromJson(j["calibration"]);
  if (j.contains("per_sample_windows")) a.per_sample_windows = ReadWindows(j["per_sample_windows"]);
  for (const json& b : j.at("by_sweep_value")) a.by_sweep_value.push_back(ReadSweepValue(b));
  if (j.contains("by_fault_size")) a.by_fault_size = ReadFaultSizes(j["by_fault_size"]);
  return a;
}

}  // namespace

Rate Rate::Of(long k, long n) {
  const RateInterval w = WilsonInterval(k, n);
  return {k, n, w.rate, w.lo, w.hi};
}

Rate RateFromJson(const json& j) { return ReadRate(j); }

json RateJson(const Rate& r) {
  return {{"k", r.k},
          {"n", r.n},
          {"rate", r.Defined() ? json(r.rate) : json(nullptr)},
          {"ci95", {r.lo, r.hi}}};
}

json ReportJson(const CampaignReport& r) {
  json configs = json::array();
  for (const ConfigFigures& a : r.configurations) configs.push_back(ConfigJson(a, r.has_windows));
  json sweep = nullptr;
  if (r.sweep) {
    sweep = {{"name", r.sweep->name},
             {"keys", r.sweep->keys},
             {"base", r.sweep->base},
             {"values", r.sweep->values}};
  }
  json tolerances = nullptr;
  if (const auto& t = r.mission_tolerances) {
    tolerances = {
        {"perigee_alt_m", t->perigee_alt_m},
        {"apogee_alt_m", t->apogee_alt_m},
        {"inclination_deg", t->inclination_deg},
        {"plane_angle_deg", t->plane_angle_deg ? json(*t->plane_angle_deg) : json(nullptr)},
        {"rule", kMissionRule}};
  }
  return {{"campaign", r.campaign},
          {"file", r.file},
          {"scenario", r.scenario},
          {"seed", r.seed},
          {"sweep", sweep},
          {"fly", r.fly},
          {"mission_tolerances", tolerances},
          {"runs_planned", r.runs_planned},
          {"runs_completed", r.runs_completed},
          {"notes", std::string(kNotes) + (r.has_windows ? kWindowNotes : "")},
          {"configurations", configs},
          {"min_step", MinStepJson(r.min_step)},
          {"pairs", PairsJson(r.pairs)}};
}

CampaignReport ReportFromJson(const json& s) {
  try {
    CampaignReport r;
    r.campaign = s.at("campaign").get<std::string>();
    r.file = s.at("file").get<std::string>();
    r.scenario = s.at("scenario").get<std::string>();
    r.fly = s.at("fly").get<std::string>();
    r.seed = s.at("seed").get<std::uint64_t>();
    r.runs_planned = s.at("runs_planned").get<long>();
    r.runs_completed = s.at("runs_completed").get<long>();
    if (const json& w = s.at("sweep"); !w.is_null()) {
      r.sweep = SweepInfo{
          w.at("name").get<std::string>(), w.at("keys").get<std::vector<std::string>>(),
          w.at("base").get<std::vector<double>>(), w.at("values").get<std::vector<double>>()};
    }
    if (const json& t = s.at("mission_tolerances"); !t.is_null()) {
      r.mission_tolerances =
          MissionTolerances{t.at("perigee_alt_m").get<double>(), t.at("apogee_alt_m").get<double>(),
                            t.at("inclination_deg").get<double>(), std::nullopt};
      if (t.contains("plane_angle_deg") && !t.at("plane_angle_deg").is_null())
        r.mission_tolerances->plane_angle_deg = t.at("plane_angle_deg").get<double>();
    }
    for (const json& c : s.at("configurations")) {
      r.configurations.push_back(ReadConfig(c));
      if (c.contains("per_sample_windows")) r.has_windows = true;
    }
    if (s.contains("min_step")) r.min_step = ReadMinStep(s["min_step"]);
    if (s.contains("pairs")) r.pairs = ReadPairs(s["pairs"]);
    return r;
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("not a campaign summary: ") + e.what());
  }
}

}  // namespace rocketsim::montecarlo
