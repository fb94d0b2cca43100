// The campaign table (CampaignTable, campaign_report.h): the report's main figures per
// configuration, then its per-sample windows, mission outcome and sweep values.
#include <fmt/format.h>

#include <iterator>
#include <string>

#include "montecarlo/campaign_report.h"
#include "montecarlo/campaign_report_sizes.h"

namespace rocketsim::montecarlo {

namespace {

// A rate as a fraction with four decimals ("-" when it has no trials).
std::string Fraction(const Rate& r) { return r.Defined() ? fmt::format("{:.4f}", r.rate) : "-"; }
// The same in three significant digits (the tiny per-sample rates of the windows).
std::string Significant(const Rate& r) { return r.Defined() ? fmt::format("{:.3g}", r.rate) : "-"; }

void ConfigLines(const CampaignReport& r, std::string& o) {
  constexpr const char* kLine =
      "{:<12} {:>6} {:>6} {:>6} {:>5} {:>12} {:>12} {:>12} {:>12} {:>10} {:>10}\n";
  fmt::format_to(std::back_inserter(o), kLine, "config", "runs", "failed", "faulty", "excl",
                 "missed", "correct_iso", "mission_FA", "sample_FA", "delay_med", "delay_p95");
  for (const ConfigFigures& c : r.configurations) {
    const auto& d = c.detection_delay_s;
    fmt::format_to(std::back_inserter(o), kLine, c.name + (c.flies ? "*" : ""), c.runs,
                   c.failed_runs, c.faulty_runs, c.excluded_at_onset.k,
                   Fraction(c.missed_detection), Fraction(c.correct_isolation),
                   Fraction(c.per_mission_false_alarm), Fraction(c.per_sample_false_alarm),
                   d ? fmt::format("{:.2f}", d->median) : "-",
                   d ? fmt::format("{:.2f}", d->p95) : "-");
  }
  o += "(* flies the vehicle (with `fly: each`, every configuration its own); failed: flights that "
       "ended in an error (runs.csv status), left out of\n"
       "every rate; excl: faults on a sensor that configuration had already excluded at the "
       "onset,\n"
       "left out of missed and isolation rates; rates as fractions, 95 % Wilson intervals in\n"
       "summary.json)\n";
}

// The calibrated thresholds and the false-alarm rates achieved at them.
void CalibrationLines(const CampaignReport& r, std::string& o) {
  bool any = false;
  for (const ConfigFigures& c : r.configurations) any = any || c.calibration.has_value();
  if (!any) return;
  o +=
      "\nthresholds calibrated to a false-alarm budget on fault-free flights (seeds apart from the "
      "runs):\n";
  constexpr const char* kLine = "{:<12} {:<22} {:>8} {:>11} {:>11} {:>13} {:>17}\n";
  fmt::format_to(std::back_inserter(o), kLine, "config", "budget", "flights", "thr_gyro",
                 "thr_accel", "achieved_FA", "ci95");
  for (const ConfigFigures& c : r.configurations) {
    if (!c.calibration) continue;
    const CalibrationFigures& k = *c.calibration;
    std::string g = "-", a = "-";
    for (const CalibratedThreshold& t : k.thresholds) {
      if (t.sweep_value) continue;  // with a sweep: per value in summary.json
      (t.channel == "gyro" ? g : a) = fmt::format("{:.4g}", t.threshold);
    }
    const bool mission = k.budget == "per_mission";
    const Rate& got = mission ? k.achieved_per_mission
                              : (k.achieved_per_sample_gyro.rate > k.achieved_per_sample_accel.rate
                                     ? k.achieved_per_sample_gyro
                                     : k.achieved_per_sample_accel);
    fmt::format_to(std::back_inserter(o), kLine, c.name,
                   fmt::format("{} {:g}", mission ? "per mission" : "per sample", k.budget_value),
                   k.flights, g, a, Significant(got),
                   fmt::format("[{:.3g}, {:.3g}]", got.lo, got.hi));
  }
  o += "(achieved_FA: per mission, the fault-free runs with any alarm after persistence; per "
       "sample, the\n"
       "channel with the higher share of decision samples in alarm; 95 % Wilson intervals)\n";
}

void WindowLines(const CampaignReport& r, std::string& o) {
  bool any = false;
  for (const ConfigFigures& c : r.configurations) any = any || !c.per_sample_windows.empty();
  if (!any) return;
  constexpr const char* kHead = "{:<12} {:<20} {:>8} {:>8} {:>10} {:>10} {:>10} {:>10} {:>8}\n";
  constexpr const char* kLine = "{:<12} {:<20} {:8g} {:8g} {:>10} {:>10} {:>10} {:>10} {:>8}\n";
  o += "\nper-sample rates in the windows (from_s, to_s after the onset), no persistence:\n";
  fmt::format_to(std::back_inserter(o), kHead, "config", "window", "from_s", "to_s", "ff_raw",
                 "ff_comp", "faulty_raw", "faulty_comp", "faulty");
  for (const ConfigFigures& c : r.configurations) {
    for (const WindowFigures& w : c.per_sample_windows) {
      fmt::format_to(std::back_inserter(o), kLine, c.name, w.name, w.from_onset_s, w.to_onset_s,
                     Significant(w.fault_free_raw), Significant(w.fault_free_comp),
                     Significant(w.faulty_raw), Significant(w.faulty_comp),
                     w.detection ? "detect" : "FA");
    }
  }
  o += "(ff: fault-free runs, false alarms per sample on both channels; faulty: faulty runs, per\n"
       "sample detections on the faulty channel (detect) or false alarms on both channels before "
       "the\n"
       "onset (FA); 95 % Wilson intervals in summary.json)\n";
}

void MissionLines(const CampaignReport& r, std::string& o) {
  if (!r.mission_tolerances) return;
  const MissionTolerances& t = *r.mission_tolerances;
  fmt::format_to(
      std::back_inserter(o),
      "\nmission outcome (success: orbit reached, |perigee err| <= {:g} km, |apogee err| "
      "<= {:g} km, |incl err| <= {:g} deg{}):\n",
      t.perigee_alt_m / 1e3, t.apogee_alt_m / 1e3, t.inclination_deg,
      t.plane_angle_deg ? fmt::format(", plane angle <= {:g} deg", *t.plane_angle_deg)
                        : std::string());
  constexpr const char* kLine =
      "{:<12} {:>6} {:>8} {:>17} {:>8} {:>8} {:>12} {:>12} {:>12} {:>11}\n";
  fmt::format_to(std::back_inserter(o), kLine, "config", "flown", "P_succ", "ci95", "faulty",
                 "no_fault", "perigee_p95", "apogee_p95", "plane_p95", "not_reached");
  auto km = [](const AbsErrorFigures& e) {
    return e.n > 0 ? fmt::format("{:.2f} km", e.p95_abs / 1e3) : std::string("-");
  };
  auto deg = [](const AbsErrorFigures& e) {
    return e.n > 0 ? fmt::format("{:.4f} deg", e.p95_abs) : std::string("-");
  };
  for (const ConfigFigures& c : r.configurations) {
    if (!c.mission) continue;
    const MissionFigures& m = *c.mission;
    long not_reached = 0;
    for (const auto& [status, n] : m.orbit_status_runs) not_reached += status == "reached" ? 0 : n;
    fmt::format_to(std::back_inserter(o), kLine, c.name, m.flown_runs, Fraction(m.success),
                   fmt::format("[{:.4f}, {:.4f}]", m.success.lo, m.success.hi),
                   Fraction(m.success_faulty_runs), Fraction(m.success_fault_free_runs),
                   km(m.perigee_alt_m), km(m.apogee_alt_m), deg(m.plane_angle_deg),
                   m.orbit_status_runs.empty() ? std::string("-") : std::to_string(not_reached));
  }
  o += "(P_succ over the configuration's flown runs that completed, 95 % Wilson interval; faulty / "
       "no_fault: the\n"
       "same over the runs with / without a fault; p95: 95th percentile of |truth - target| over "
       "inserted runs, the plane's\n"
       "the angle between the achieved and the target orbit plane; not_reached: runs whose orbit "
       "status is not reached)\n";
}

void SweepLines(const CampaignReport& r, std::string& o) {
  if (!r.sweep) return;
  fmt::format_to(std::back_inserter(o), "\nby {}:\n", r.sweep->name);
  fmt::format_to(std::back_inserter(o), "{:<12} {:>10} {:>6} {:>12} {:>12} {:>12} {:>12}\n",
                 "config", "value", "runs", "gyro_smp_FA", "accel_smp_FA", "mission_FA", "missed");
  for (const ConfigFigures& c : r.configurations) {
    for (const SweepValueFigures& v : c.by_sweep_value) {
      fmt::format_to(std::back_inserter(o), "{:<12} {:10g} {:6} {:>12} {:>12} {:>12} {:>12}\n",
                     c.name, v.value, v.runs, Fraction(v.per_sample_false_alarm_gyro),
                     Fraction(v.per_sample_false_alarm_accel), Fraction(v.per_mission_false_alarm),
                     Fraction(v.missed_detection));
    }
  }
}

}  // namespace

std::string CampaignTable(const CampaignReport& r) {
  std::string o;
  ConfigLines(r, o);
  CalibrationLines(r, o);
  WindowLines(r, o);
  MissionLines(r, o);
  SweepLines(r, o);
  o += SizeBinLines(r);
  o += PairLines(r);
  return o;
}

}  // namespace rocketsim::montecarlo
