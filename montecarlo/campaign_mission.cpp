#include "montecarlo/campaign_mission.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "dynamics/vehicle.h"
#include "montecarlo/campaign_summary.h"
#include "montecarlo/stats.h"

namespace rocketsim::montecarlo {

namespace {

using nlohmann::json;

std::string Number(double v) { return CsvNumber(v); }

json Rate(long k, long n) { return RateJson(k, n); }

double Value(const std::string& text, const std::string& column) {
  double v = 0.0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size()) {
    throw std::runtime_error("column " + column + ": not a number: '" + text + "'");
  }
  return v;
}

json AbsStats(const std::vector<double>& v) {
  if (v.empty())
    return {{"n", 0}, {"median_abs", nullptr}, {"p95_abs", nullptr}, {"max_abs", nullptr}};
  const auto s = montecarlo::Summarize(v);
  return {{"n", s.n}, {"median_abs", s.median}, {"p95_abs", s.p95}, {"max_abs", s.max}};
}

}  // namespace

CampaignMission ReadMission(const scenarios::Node& root) {
  CampaignMission m;
  const auto n = root.OptionalChild("mission");
  if (!n) return m;
  if (!n->IsMap())
    n->Fail(
        "must be a map of insertion tolerances {perigee_alt_km, apogee_alt_km, inclination_deg}");
  // Tolerances on |truth - target|: positive, at most 10,000 km and 180 deg.
  m.enabled = true;
  m.perigee_alt_m = n->Number("perigee_alt_km", scenarios::Range::OpenClosed(0.0, 1e4)) * 1e3;
  m.apogee_alt_m = n->Number("apogee_alt_km", scenarios::Range::OpenClosed(0.0, 1e4)) * 1e3;
  m.inclination_rad =
      n->Number("inclination_deg", scenarios::Range::OpenClosed(0.0, 180.0)) * dynamics::kDegToRad;
  n->Finish();
  return m;
}

bool MissionSuccess(const CampaignMission& m, const flight::Insertion& ins) {
  return ins.reached && std::isfinite(ins.perigee_err_m) && std::isfinite(ins.apogee_err_m) &&
         std::abs(ins.perigee_err_m) <= m.perigee_alt_m &&
         std::abs(ins.apogee_err_m) <= m.apogee_alt_m &&
         std::abs(ins.inclination_err_rad) <= m.inclination_rad;
}

std::string MissionColumns(const Campaign& c) {
  if (!c.mission.enabled) return "";
  return ",inserted,insertion_by,perigee_err_m,apogee_err_m,inclination_err_deg,margin_dv_m_s,"
         "mission_success";
}

std::string MissionCells(const Campaign& c, const flight::Insertion* ins) {
  if (!c.mission.enabled) return "";
  if (!ins) return ",,,,,,,";
  if (!ins->reached) return ",0,,,,,,0";
  // An unbound orbit has no apogee: its error is written as inf (and fails).
  auto cell = [](double v) {
    return std::isfinite(v) ? Number(v) : std::string(v > 0 ? "inf" : "-inf");
  };
  return ",1," + ins->by + "," + cell(ins->perigee_err_m) + "," + cell(ins->apogee_err_m) + "," +
         Number(ins->inclination_err_rad * dynamics::kRadToDeg) + "," + Number(ins->margin_dv_m_s) +
         "," + (MissionSuccess(c.mission, *ins) ? "1" : "0");
}

void MissionTotals::Add(bool faulty_run,
                        const std::function<const std::string&(const std::string&)>& cell) {
  const std::string& ok = cell("mission_success");
  if (ok != "0" && ok != "1")
    throw std::runtime_error("column mission_success: not 0 or 1: '" + ok + "'");
  const bool success = ok == "1";
  ++n_;
  k_ += success ? 1 : 0;
  if (faulty_run) {
    ++n_faulty_;
    k_faulty_ += success ? 1 : 0;
  }
  if (cell("inserted") != "1") {
    ++not_inserted_;
    return;
  }
  auto abs_value = [&](const char* column) {
    const std::string& t = cell(column);
    if (t == "inf" || t == "-inf") return HUGE_VAL;
    return std::abs(Value(t, column));
  };
  perigee_.push_back(abs_value("perigee_err_m"));
  apogee_.push_back(abs_value("apogee_err_m"));
  inclination_.push_back(abs_value("inclination_err_deg"));
}

json MissionTotals::Json() const {
  return {{"flown_runs", n_},
          {"success", Rate(k_, n_)},
          {"success_faulty_runs", Rate(k_faulty_, n_faulty_)},
          {"success_fault_free_runs", Rate(k_ - k_faulty_, n_ - n_faulty_)},
          {"not_inserted", n_ - static_cast<long>(perigee_.size())},
          {"insertion_errors",
           {{"perigee_alt_m", AbsStats(perigee_)},
            {"apogee_alt_m", AbsStats(apogee_)},
            {"inclination_deg", AbsStats(inclination_)}}}};
}

json MissionTolerancesJson(const Campaign& c) {
  if (!c.mission.enabled) return nullptr;
  return {{"perigee_alt_m", c.mission.perigee_alt_m},
          {"apogee_alt_m", c.mission.apogee_alt_m},
          {"inclination_deg", c.mission.inclination_rad * dynamics::kRadToDeg},
          {"rule",
           "success: the guided stage's thrust ended (commanded cut-off or depletion) and |truth - "
           "target| "
           "of perigee altitude, apogee altitude and inclination are each within the tolerance"}};
}

std::string MissionTable(const json& summary) {
  if (!summary.contains("mission_tolerances") || summary["mission_tolerances"].is_null()) return "";
  std::string o;
  char buf[256];
  const json& t = summary["mission_tolerances"];
  std::snprintf(buf, sizeof buf,
                "\nmission outcome (success: |perigee err| <= %g km, |apogee err| <= %g km, |incl "
                "err| <= %g deg):\n",
                t["perigee_alt_m"].get<double>() / 1e3, t["apogee_alt_m"].get<double>() / 1e3,
                t["inclination_deg"].get<double>());
  o += buf;
  std::snprintf(buf, sizeof buf, "%-12s %6s %8s %17s %8s %8s %12s %12s\n", "config", "flown",
                "P_succ", "ci95", "faulty", "no_fault", "perigee_p95", "apogee_p95");
  o += buf;
  auto rate = [](const json& r) {
    char b[32];
    if (r["rate"].is_null()) return std::string("-");
    std::snprintf(b, sizeof b, "%.4f", r["rate"].get<double>());
    return std::string(b);
  };
  auto km = [](const json& s) {
    char b[32];
    if (s["p95_abs"].is_null()) return std::string("-");
    std::snprintf(b, sizeof b, "%.2f km", s["p95_abs"].get<double>() / 1e3);
    return std::string(b);
  };
  for (const auto& c : summary["configurations"]) {
    if (!c.contains("mission") || c["mission"].is_null()) continue;
    const json& m = c["mission"];
    char ci[48];
    std::snprintf(ci, sizeof ci, "[%.4f, %.4f]", m["success"]["ci95"][0].get<double>(),
                  m["success"]["ci95"][1].get<double>());
    std::snprintf(buf, sizeof buf, "%-12s %6ld %8s %17s %8s %8s %12s %12s\n",
                  c["name"].get<std::string>().c_str(), m["flown_runs"].get<long>(),
                  rate(m["success"]).c_str(), ci, rate(m["success_faulty_runs"]).c_str(),
                  rate(m["success_fault_free_runs"]).c_str(),
                  km(m["insertion_errors"]["perigee_alt_m"]).c_str(),
                  km(m["insertion_errors"]["apogee_alt_m"]).c_str());
    o += buf;
  }
  o += "(P_succ over the configuration's flown runs that completed, 95 % Wilson interval; faulty / "
       "no_fault: the\n"
       "same over the runs with / without a fault; p95: 95th percentile of |truth - target| over "
       "inserted runs)\n";
  return o;
}

}  // namespace rocketsim::montecarlo
