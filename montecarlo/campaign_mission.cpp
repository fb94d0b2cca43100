#include "montecarlo/campaign_mission.h"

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
        "must be a map of insertion tolerances {perigee_alt_km, apogee_alt_km, inclination_deg}");
  // Tolerances on |truth - target|: positive, at most 10,000 km and 180 deg.
  m.enabled = true;
  m.perigee_alt_m = n->Number("perigee_alt_km") * 1e3;
  m.apogee_alt_m = n->Number("apogee_alt_km") * 1e3;
  m.inclination_rad = n->Number("inclination_deg") * dynamics::kDegToRad;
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

MissionFigures MissionTotals::Figures() const {
  return {n_,
          n_ - static_cast<long>(perigee_.size()),
          Rate::Of(k_, n_),
          Rate::Of(k_faulty_, n_faulty_),
          Rate::Of(k_ - k_faulty_, n_ - n_faulty_),
          AbsStats(perigee_),
          AbsStats(apogee_),
          AbsStats(inclination_)};
}

}  // namespace rocketsim::montecarlo
