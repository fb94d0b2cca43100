#include "montecarlo/campaign_summary.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "montecarlo/campaign_mission.h"
#include "montecarlo/campaign_run.h"
#include "montecarlo/campaign_windows.h"
#include "montecarlo/stats.h"

namespace rocketsim::montecarlo {

using nlohmann::json;

namespace {

json Rate(long k, long n) { return RateJson(k, n); }

}  // namespace

json RateJson(long k, long n) {
  const auto w = montecarlo::WilsonInterval(k, n);
  return {
      {"k", k}, {"n", n}, {"rate", n > 0 ? json(w.rate) : json(nullptr)}, {"ci95", {w.lo, w.hi}}};
}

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

json SummarizeCampaign(const Campaign& c, const std::string& runs_csv_path) {
  std::ifstream in(runs_csv_path);
  if (!in) throw std::runtime_error(runs_csv_path + ": cannot read");
  std::string line;
  std::getline(in, line);
  if (line != CampaignRunsHeader(c))
    throw std::runtime_error(runs_csv_path + ": unexpected header");
  std::vector<std::string> head = SplitCsvLine(line);
  std::map<std::string, int> col;
  for (std::size_t i = 0; i < head.size(); ++i) col[head[i]] = static_cast<int>(i);
  struct Acc {
    // faulty: all runs with a fault; excluded: of those, faults on a sensor the configuration
    // had already excluded at the onset (nothing left to detect). Detection and isolation
    // rates are over the others (faulty - excluded).
    long runs = 0, failed = 0, faulty = 0, excluded = 0, detected = 0, correct = 0, wrong = 0,
         mission_fa = 0;
    long fa_samples = 0, samples = 0;
    long fa_g = 0, n_g = 0, fa_a = 0, n_a = 0;
    std::vector<double> delays, peak_ff, peak_after;
    SampleWindowTotals windows;
    MissionTotals mission;  // over flown rows
  };
  std::map<std::string, Acc> acc;
  std::map<std::pair<std::string, std::string>, Acc> by_value;  // (config, sweep value)
  std::set<long> run_ids;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto v = SplitCsvLine(line);
    if (v.size() != head.size())
      throw std::runtime_error(runs_csv_path + ": malformed row: " + line);
    auto get = [&](const char* k) -> const std::string& {
      return v[static_cast<std::size_t>(col.at(k))];
    };
    run_ids.insert(std::stol(get("run")));
    for (Acc* ap : {&acc[get("config")], &by_value[{get("config"), get("sweep_value")}]}) {
      Acc& a = *ap;
      ++a.runs;
      if (get("status") != "ok") {
        ++a.failed;
        continue;
      }
      a.fa_samples += std::stol(get("fa_samples"));
      a.samples += std::stol(get("samples"));
      a.fa_g += std::stol(get("fa_samples_gyro"));
      a.n_g += std::stol(get("samples_gyro"));
      a.fa_a += std::stol(get("fa_samples_accel"));
      a.n_a += std::stol(get("samples_accel"));
      a.mission_fa += std::stol(get("mission_false_alarm"));
      a.peak_ff.push_back(std::stod(get("peak_fault_free")));
      if (!c.sample_windows.empty()) {
        try {
          a.windows.Add(c, get("fault") == "1",
                        [&](const std::string& k) -> const std::string& { return get(k.c_str()); });
        } catch (const std::runtime_error& e) {
          throw std::runtime_error(runs_csv_path + ": " + e.what() + " in row: " + line);
        }
      }
      if (c.mission.enabled && get("flown") == "1") {
        try {
          a.mission.Add(get("fault") == "1",
                        [&](const std::string& k) -> const std::string& { return get(k.c_str()); });
        } catch (const std::runtime_error& e) {
          throw std::runtime_error(runs_csv_path + ": " + e.what() + " in row: " + line);
        }
      }
      if (get("fault") == "1") {
        ++a.faulty;
        if (get("excluded_at_onset") == "1") {
          ++a.excluded;
          continue;
        }
        if (get("detected") == "1") {
          ++a.detected;
          a.delays.push_back(std::stod(get("delay_s")));
        }
        if (get("isolation_correct") == "1")
          ++a.correct;
        else if (get("isolated_sensor") != "0")
          ++a.wrong;
        a.peak_after.push_back(
            get("peak_after_fault").empty() ? 0.0 : std::stod(get("peak_after_fault")));
      }
    }
  }
  std::vector<double> scales;
  for (int e = -8; e <= 40; ++e) scales.push_back(std::pow(10.0, e / 8.0));  // 0.1 .. 1e5
  json configs = json::array();
  for (std::size_t ci = 0; ci < c.configs.size(); ++ci) {
    const CampaignConfig& cc = c.configs[ci];
    const Acc& a = acc[cc.name];
    const long ok = a.runs - a.failed;
    const long at = a.faulty - a.excluded;  // faults the configuration could still see
    json roc = json::array();
    for (const auto& p : montecarlo::Roc(a.peak_ff, a.peak_after, scales)) {
      roc.push_back({{"threshold_scale", p.threshold},
                     {"false_alarm_rate",
                      std::isnan(p.false_alarm_rate) ? json(nullptr) : json(p.false_alarm_rate)},
                     {"detection_rate",
                      std::isnan(p.detection_rate) ? json(nullptr) : json(p.detection_rate)}});
    }
    json delay = nullptr;
    if (!a.delays.empty()) {
      const auto s = montecarlo::Summarize(a.delays);
      delay = {{"n", s.n},       {"median", s.median}, {"p95", s.p95},
               {"mean", s.mean}, {"min", s.min},       {"max", s.max}};
    }
    json sweep = json::array();
    for (const double v : c.sweep.values) {
      const Acc& b = by_value[{cc.name, CsvNumber(v)}];
      json dl = nullptr;
      if (!b.delays.empty()) dl = montecarlo::Median(b.delays);
      const long bt = b.faulty - b.excluded;
      sweep.push_back({{"value", v},
                       {"runs", b.runs},
                       {"faulty_runs", b.faulty},
                       {"excluded_at_onset", b.excluded},
                       {"per_sample_false_alarm", Rate(b.fa_samples, b.samples)},
                       {"per_sample_false_alarm_gyro", Rate(b.fa_g, b.n_g)},
                       {"per_sample_false_alarm_accel", Rate(b.fa_a, b.n_a)},
                       {"per_mission_false_alarm", Rate(b.mission_fa, b.runs - b.failed)},
                       {"missed_detection", Rate(bt - b.detected, bt)},
                       {"correct_isolation", Rate(b.correct, bt)},
                       {"detection_delay_median_s", dl}});
      if (!c.sample_windows.empty()) sweep.back()["per_sample_windows"] = b.windows.Json(c);
    }
    configs.push_back(
        {{"name", cc.name},
         {"by_sweep_value", sweep},
         {"flies", c.Flies(ci)},
         {"mission", c.mission.enabled && c.Flies(ci) ? a.mission.Json() : json(nullptr)},
         {"runs", a.runs},
         {"failed_runs", a.failed},
         {"faulty_runs", a.faulty},
         {"excluded_at_onset", Rate(a.excluded, a.faulty)},
         {"faulty_runs_scored", a.faulty - a.excluded},
         {"per_sample_false_alarm", Rate(a.fa_samples, a.samples)},
         {"per_sample_false_alarm_gyro", Rate(a.fa_g, a.n_g)},
         {"per_sample_false_alarm_accel", Rate(a.fa_a, a.n_a)},
         {"per_mission_false_alarm", Rate(a.mission_fa, ok)},
         {"missed_detection", Rate(at - a.detected, at)},
         {"correct_isolation", Rate(a.correct, at)},
         {"wrong_isolation", Rate(a.wrong, at)},
         {"detection_delay_s", delay},
         {"roc", roc}});
    if (!c.sample_windows.empty()) configs.back()["per_sample_windows"] = a.windows.Json(c);
  }
  std::string notes =
      "rates with 95 % Wilson score intervals; per-sample false alarms treat samples as "
      "independent (they are correlated in time, so that interval is optimistic); the fault-free "
      "part of a run is the whole flight without a fault, else the time before the onset";
  if (!c.sample_windows.empty()) {
    notes +=
        "; per_sample_windows: samples of one statistic per tick with no persistence, [onset + "
        "from_onset_s, "
        "onset + to_onset_s) of the run's drawn onset, counted as independent trials although they "
        "are not (the "
        "compensated statistic is correlated in time, the raw one through the motion-dependent "
        "parity error), so "
        "their Wilson intervals are optimistic; fault-free runs: both channels' samples, false "
        "alarms; faulty "
        "runs: after the onset the faulty channel's samples while the fault acts and its sensor is "
        "trusted, "
        "detections; before it both channels' samples, false alarms";
  }
  return {
      {"campaign", c.name},
      {"file", c.file},
      {"scenario", c.scenario},
      {"seed", c.seed},
      {"sweep", c.sweep.values.empty() ? json(nullptr)
                                       : json({{"name", c.sweep.name},
                                               {"keys", c.sweep.keys},
                                               {"base", c.sweep.base},
                                               {"values", c.sweep.values}})},
      {"fly", c.fly_each ? std::string("each") : c.configs[static_cast<std::size_t>(c.fly)].name},
      {"mission_tolerances", MissionTolerancesJson(c)},
      {"runs_planned", c.runs},
      {"runs_completed", static_cast<long>(run_ids.size())},
      {"notes", notes},
      {"configurations", configs}};
}

std::string CampaignTable(const json& summary) {
  std::ostringstream o;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-12s %6s %6s %6s %5s %12s %12s %12s %12s %10s %10s\n", "config",
                "runs", "failed", "faulty", "excl", "missed", "correct_iso", "mission_FA",
                "sample_FA", "delay_med", "delay_p95");
  o << buf;
  auto rate = [](const json& r) {
    char b[32];
    if (r["rate"].is_null()) return std::string("-");
    std::snprintf(b, sizeof b, "%.4f", r["rate"].get<double>());
    return std::string(b);
  };
  for (const auto& c : summary["configurations"]) {
    const json& d = c["detection_delay_s"];
    char dm[32] = "-", dp[32] = "-";
    if (!d.is_null()) {
      std::snprintf(dm, sizeof dm, "%.2f", d["median"].get<double>());
      std::snprintf(dp, sizeof dp, "%.2f", d["p95"].get<double>());
    }
    std::snprintf(buf, sizeof buf, "%-12s %6ld %6ld %6ld %5ld %12s %12s %12s %12s %10s %10s\n",
                  (c["name"].get<std::string>() + (c["flies"].get<bool>() ? "*" : "")).c_str(),
                  c["runs"].get<long>(), c["failed_runs"].get<long>(), c["faulty_runs"].get<long>(),
                  c["excluded_at_onset"]["k"].get<long>(), rate(c["missed_detection"]).c_str(),
                  rate(c["correct_isolation"]).c_str(), rate(c["per_mission_false_alarm"]).c_str(),
                  rate(c["per_sample_false_alarm"]).c_str(), dm, dp);
    o << buf;
  }
  o << "(* flies the vehicle (with `fly: each`, every configuration its own); failed: flights that "
       "ended in an error (runs.csv status), left out of\n"
       "every rate; excl: faults on a sensor that configuration had already excluded at the "
       "onset,\n"
       "left out of missed and isolation rates; rates as fractions, 95 % Wilson intervals in\n"
       "summary.json)\n";
  o << SampleWindowTable(summary);
  o << MissionTable(summary);
  if (!summary["sweep"].is_null()) {
    o << "\nby " << summary["sweep"]["name"].get<std::string>() << ":\n";
    std::snprintf(buf, sizeof buf, "%-12s %10s %6s %12s %12s %12s %12s\n", "config", "value",
                  "runs", "gyro_smp_FA", "accel_smp_FA", "mission_FA", "missed");
    o << buf;
    for (const auto& c : summary["configurations"]) {
      for (const auto& v : c["by_sweep_value"]) {
        std::snprintf(buf, sizeof buf, "%-12s %10g %6ld %12s %12s %12s %12s\n",
                      c["name"].get<std::string>().c_str(), v["value"].get<double>(),
                      v["runs"].get<long>(), rate(v["per_sample_false_alarm_gyro"]).c_str(),
                      rate(v["per_sample_false_alarm_accel"]).c_str(),
                      rate(v["per_mission_false_alarm"]).c_str(),
                      rate(v["missed_detection"]).c_str());
        o << buf;
      }
    }
  }
  return o.str();
}

}  // namespace rocketsim::montecarlo
