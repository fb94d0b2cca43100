#include "montecarlo/campaign_sizes.h"

#include <algorithm>
#include <stdexcept>

#include "montecarlo/pod.h"
#include "montecarlo/stats.h"
#include "sensors/imu.h"

namespace rocketsim::montecarlo {

namespace {

double Cell(const RowCell& cell, const char* column) {
  const std::string& v = cell(column);
  try {
    return std::stod(v);
  } catch (const std::exception&) {
    throw std::runtime_error(std::string("not a number in ") + column + ": '" + v + "'");
  }
}

PodFigures PodOf(const std::vector<double>& sizes, const std::vector<char>& hits) {
  const PodFit f =
      FitPod(sizes, std::span<const bool>(reinterpret_cast<const bool*>(hits.data()), hits.size()));
  PodFigures p;
  p.defined = f.defined;
  p.why = f.why;
  p.n = f.n;
  p.hits = f.hits;
  p.b0 = f.b0;
  p.b1 = f.b1;
  p.a50 = f.a50, p.a50_lo = f.a50_lo, p.a50_hi = f.a50_hi;
  p.a90 = f.a90, p.a90_lo = f.a90_lo, p.a90_hi = f.a90_hi;
  return p;
}

}  // namespace

MinStepInfo MinStepInfoOf(const Campaign& c) {
  const CampaignFaults& f = c.faults;
  MinStepInfo m;
  m.unit = f.size_in_min_step ? "min_step" : "physical";
  m.pfa = f.min_step.pfa;
  m.pd = f.min_step.pd;
  m.ramp_time_s = f.min_step.ramp_time_s;
  for (const double v : f.min_step.gyro) m.gyro_deg_h.push_back(v / sensors::kDegPerHourToRadPerS);
  for (const double v : f.min_step.accel) m.accel_mg.push_back(v / (1e-3 * dynamics::kG0));
  m.size_bins_min_step = f.size_bins_min_step;
  return m;
}

void FaultSizeTotals::Add(const Campaign& c, const RowCell& cell) {
  if (cell("status") != "ok" || cell("fault") != "1") return;
  const std::string& type = cell("fault_type");
  if ((type != "step" && type != "ramp") || cell("fault_size_min_step").empty()) return;
  Trial t;
  t.size_min_step = Cell(cell, "fault_size_min_step");
  t.scored = cell("excluded_at_onset") != "1";
  t.detected = cell("detected") == "1";
  t.correct = cell("isolation_correct") == "1";
  if (t.detected) t.delay_s = Cell(cell, "delay_s");
  if (c.mission.enabled && cell("flown") == "1" && !cell("mission_success").empty())
    t.mission = cell("mission_success") == "1" ? 1 : 0;
  by_type_[type].push_back(t);
  by_type_[cell("fault_channel") + " " + type].push_back(t);
}

SizeBinFigures FaultSizeTotals::Bin(const std::vector<Trial>& trials, double lo, double hi,
                                    bool last, bool mission) const {
  long n = 0, detected = 0, correct = 0, n_mission = 0, success = 0;
  std::vector<double> delays;
  for (const Trial& t : trials) {
    if (t.size_min_step < lo || t.size_min_step > hi || (!last && t.size_min_step == hi)) continue;
    if (t.mission >= 0) ++n_mission, success += t.mission;
    if (!t.scored) continue;
    ++n;
    detected += t.detected;
    correct += t.correct;
    if (t.detected) delays.push_back(t.delay_s);
  }
  SizeBinFigures b;
  b.lo_min_step = lo;
  b.hi_min_step = hi;
  b.detected = Rate::Of(detected, n);
  b.correct_isolation = Rate::Of(correct, n);
  if (mission) b.mission_success = Rate::Of(success, n_mission);
  if (!delays.empty()) b.detection_delay_median_s = Median(delays);
  return b;
}

FaultSizeFigures FaultSizeTotals::TypeFigures(const Campaign& c, bool flies,
                                              const std::string& channel,
                                              const std::string& type) const {
  const std::vector<double>& e = c.faults.size_bins_min_step;
  static const std::vector<Trial> kNone;
  FaultSizeFigures f;
  f.channel = channel;
  f.fault_type = type;
  const auto it = by_type_.find(channel == "all" ? type : channel + " " + type);
  const std::vector<Trial>& trials = it == by_type_.end() ? kNone : it->second;
  for (std::size_t i = 0; i + 1 < e.size(); ++i)
    f.bins.push_back(Bin(trials, e[i], e[i + 1], i + 2 == e.size(), c.mission.enabled && flies));
  std::vector<double> sizes;
  std::vector<char> hits;
  for (const Trial& t : trials) {
    if (!t.scored) continue;
    f.below += t.size_min_step < e.front();
    f.above += t.size_min_step > e.back();
    if (t.size_min_step > 0.0) sizes.push_back(t.size_min_step), hits.push_back(t.detected);
  }
  f.pod = PodOf(sizes, hits);
  return f;
}

std::vector<FaultSizeFigures> FaultSizeTotals::Figures(const Campaign& c, bool flies) const {
  std::vector<std::string> types;
  for (const sensors::FaultType type : {sensors::FaultType::Step, sensors::FaultType::Ramp}) {
    if (std::find(c.faults.types.begin(), c.faults.types.end(), type) != c.faults.types.end())
      types.push_back(sensors::ToString(type));
  }
  std::vector<FaultSizeFigures> out;
  for (const std::string& type : types) out.push_back(TypeFigures(c, flies, "all", type));
  if (c.faults.channels.size() < 2) return out;
  for (const sensors::SensorKind ch : c.faults.channels)
    for (const std::string& type : types)
      out.push_back(TypeFigures(c, flies, sensors::ToString(ch), type));
  return out;
}

}  // namespace rocketsim::montecarlo
