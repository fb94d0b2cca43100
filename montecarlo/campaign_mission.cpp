#include "montecarlo/campaign_mission.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "dynamics/vehicle.h"
#include "montecarlo/campaign_summary.h"
#include "montecarlo/stats.h"

namespace rocketsim::montecarlo {

namespace {

std::string Number(double v) { return CsvNumber(v); }

double Value(const std::string& text, const std::string& column) {
  double v = 0.0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size()) {
    throw std::runtime_error("column " + column + ": not a number: '" + text + "'");
  }
  return v;
}

AbsErrorFigures AbsStats(const std::vector<double>& v) {
  if (v.empty()) return {0, NAN, NAN, NAN};
  const auto s = montecarlo::Summarize(v);
  return {s.n, s.median, s.p95, s.max};
}

}  // namespace

CampaignMission ReadMission(const input::Node& root) {
  CampaignMission m;
  const auto n = root.OptionalChild("mission");
  if (!n) return m;
  if (!n->IsMap())
    n->Fail(
        "must be a map of insertion tolerances {perigee_alt_km, apogee_alt_km, inclination_deg, "
        "plane_angle_deg (optional)}");
  // Tolerances on |truth - target|: positive, at most 10,000 km and 180 deg.
  m.enabled = true;
  m.perigee_alt_m = n->Number("perigee_alt_km") * 1e3;
  m.apogee_alt_m = n->Number("apogee_alt_km") * 1e3;
  m.inclination_rad = n->Number("inclination_deg") * dynamics::kDegToRad;
  if (n->Has("plane_angle_deg"))
    m.plane_angle_rad = n->Number("plane_angle_deg") * dynamics::kDegToRad;
  n->Finish();
  return m;
}

bool MissionSuccess(const CampaignMission& m, const flight::Insertion& ins) {
  return ins.reached && ins.status == "reached" && std::isfinite(ins.perigee_err_m) &&
         std::isfinite(ins.apogee_err_m) && std::abs(ins.perigee_err_m) <= m.perigee_alt_m &&
         std::abs(ins.apogee_err_m) <= m.apogee_alt_m &&
         std::abs(ins.inclination_err_rad) <= m.inclination_rad &&
         (!m.plane_angle_rad || ins.plane_angle_rad <= *m.plane_angle_rad);
}

std::string MissionColumns(const Campaign& c) {
  if (!c.mission.enabled) return "";
  return ",inserted,insertion_by,orbit_status,perigee_err_m,apogee_err_m,inclination_err_deg,"
         "plane_angle_deg,raan_err_deg,margin_dv_m_s,mission_success";
}

std::string MissionCells(const Campaign& c, const flight::Insertion* ins) {
  if (!c.mission.enabled) return "";
  if (!ins) return ",,,,,,,,,,";
  if (!ins->reached) return ",0,,not_inserted,,,,,,,0";
  // An unbound orbit has no apogee: its error is written as inf (and fails). An undefined
  // RAAN error (an equatorial plane) is an empty cell.
  auto cell = [](double v) {
    return std::isfinite(v) ? Number(v) : std::string(v > 0 ? "inf" : "-inf");
  };
  constexpr double deg = dynamics::kRadToDeg;
  return ",1," + ins->by + "," + ins->status + "," + cell(ins->perigee_err_m) + "," +
         cell(ins->apogee_err_m) + "," + Number(ins->inclination_err_rad * deg) + "," +
         Number(ins->plane_angle_rad * deg) + "," + Number(ins->raan_err_rad * deg) + "," +
         Number(ins->margin_dv_m_s) + "," + (MissionSuccess(c.mission, *ins) ? "1" : "0");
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
  const std::string& status = cell("orbit_status");
  if (std::find(flight::OrbitStatuses().begin(), flight::OrbitStatuses().end(), status) ==
      flight::OrbitStatuses().end())
    throw std::runtime_error("column orbit_status: not an orbit status: '" + status + "'");
  ++status_[status];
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
  plane_.push_back(abs_value("plane_angle_deg"));
}

MissionFigures MissionTotals::Figures() const {
  MissionFigures f{n_,
                   n_ - static_cast<long>(perigee_.size()),
                   Rate::Of(k_, n_),
                   Rate::Of(k_faulty_, n_faulty_),
                   Rate::Of(k_ - k_faulty_, n_ - n_faulty_),
                   AbsStats(perigee_),
                   AbsStats(apogee_),
                   AbsStats(inclination_)};
  f.plane_angle_deg = AbsStats(plane_);
  for (const std::string& s : flight::OrbitStatuses()) {
    const auto it = status_.find(s);
    f.orbit_status_runs[s] = it == status_.end() ? 0 : it->second;
  }
  return f;
}

}  // namespace rocketsim::montecarlo
