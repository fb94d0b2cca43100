#include "montecarlo/campaign_report_sizes.h"

#include <fmt/format.h>

#include <cmath>
#include <iterator>

namespace rocketsim::montecarlo {

using nlohmann::json;

namespace {

json Interval(double lo, double hi) { return json::array({lo, hi}); }
// A POD interval: an end the data do not bound (0 or +inf) is null.
json PodInterval(double lo, double hi) {
  return json::array(
      {lo > 0.0 ? json(lo) : json(nullptr), std::isfinite(hi) ? json(hi) : json(nullptr)});
}
double End(const json& j, double null_is) { return j.is_null() ? null_is : j.get<double>(); }

json PodJson(const PodFigures& p) {
  json j = {{"defined", p.defined}, {"n", p.n}, {"hits", p.hits}};
  if (!p.defined) {
    j["why"] = p.why;
    for (const char* k :
         {"b0", "b1", "a50_min_step", "a50_ci95_min_step", "a90_min_step", "a90_ci95_min_step"})
      j[k] = nullptr;
    return j;
  }
  j["why"] = nullptr;
  j["b0"] = p.b0;
  j["b1"] = p.b1;
  j["a50_min_step"] = p.a50;
  j["a50_ci95_min_step"] = PodInterval(p.a50_lo, p.a50_hi);
  j["a90_min_step"] = p.a90;
  j["a90_ci95_min_step"] = PodInterval(p.a90_lo, p.a90_hi);
  return j;
}

PodFigures ReadPod(const json& j) {
  PodFigures p;
  p.defined = j.at("defined").get<bool>();
  p.n = j.at("n").get<long>();
  p.hits = j.at("hits").get<long>();
  if (!p.defined) {
    p.why = j.at("why").get<std::string>();
    return p;
  }
  p.b0 = j.at("b0").get<double>();
  p.b1 = j.at("b1").get<double>();
  p.a50 = j.at("a50_min_step").get<double>();
  p.a50_lo = End(j.at("a50_ci95_min_step").at(0), 0.0);
  p.a50_hi = End(j.at("a50_ci95_min_step").at(1), HUGE_VAL);
  p.a90 = j.at("a90_min_step").get<double>();
  p.a90_lo = End(j.at("a90_ci95_min_step").at(0), 0.0);
  p.a90_hi = End(j.at("a90_ci95_min_step").at(1), HUGE_VAL);
  return p;
}

std::string Fraction(const Rate& r) { return r.Defined() ? fmt::format("{:.3f}", r.rate) : "-"; }
std::string Ci(const Rate& r) {
  return r.Defined() ? fmt::format("[{:.2f},{:.2f}]", r.lo, r.hi) : "-";
}

}  // namespace

json FaultSizesJson(const std::vector<FaultSizeFigures>& sizes) {
  json out = json::array();
  for (const FaultSizeFigures& f : sizes) {
    json bins = json::array();
    for (const SizeBinFigures& b : f.bins) {
      bins.push_back(
          {{"size_min_step", Interval(b.lo_min_step, b.hi_min_step)},
           {"detected", RateJson(b.detected)},
           {"correct_isolation", RateJson(b.correct_isolation)},
           {"mission_success", b.mission_success ? RateJson(*b.mission_success) : json(nullptr)},
           {"detection_delay_median_s",
            b.detection_delay_median_s ? json(*b.detection_delay_median_s) : json(nullptr)}});
    }
    out.push_back({{"channel", f.channel},
                   {"fault_type", f.fault_type},
                   {"bins", bins},
                   {"below_bins", f.below},
                   {"above_bins", f.above},
                   {"pod", PodJson(f.pod)}});
  }
  return out;
}

std::vector<FaultSizeFigures> ReadFaultSizes(const json& j) {
  std::vector<FaultSizeFigures> out;
  for (const json& f : j) {
    FaultSizeFigures s;
    s.fault_type = f.at("fault_type").get<std::string>();
    s.channel = f.value("channel", std::string("all"));
    s.below = f.at("below_bins").get<long>();
    s.above = f.at("above_bins").get<long>();
    s.pod = ReadPod(f.at("pod"));
    for (const json& b : f.at("bins")) {
      SizeBinFigures x;
      x.lo_min_step = b.at("size_min_step").at(0).get<double>();
      x.hi_min_step = b.at("size_min_step").at(1).get<double>();
      x.detected = RateFromJson(b.at("detected"));
      x.correct_isolation = RateFromJson(b.at("correct_isolation"));
      if (!b.at("mission_success").is_null())
        x.mission_success = RateFromJson(b.at("mission_success"));
      if (!b.at("detection_delay_median_s").is_null())
        x.detection_delay_median_s = b.at("detection_delay_median_s").get<double>();
      s.bins.push_back(std::move(x));
    }
    out.push_back(std::move(s));
  }
  return out;
}

json MinStepJson(const std::optional<MinStepInfo>& m) {
  if (!m) return nullptr;
  return {{"size_unit", m->unit},
          {"pfa", m->pfa},
          {"pd", m->pd},
          {"ramp_time_s", m->ramp_time_s},
          {"gyro_deg_h", m->gyro_deg_h},
          {"accel_mg", m->accel_mg},
          {"size_bins_min_step", m->size_bins_min_step}};
}

std::optional<MinStepInfo> ReadMinStep(const json& j) {
  if (j.is_null()) return std::nullopt;
  MinStepInfo m;
  m.unit = j.at("size_unit").get<std::string>();
  m.pfa = j.at("pfa").get<double>();
  m.pd = j.at("pd").get<double>();
  m.ramp_time_s = j.at("ramp_time_s").get<double>();
  m.gyro_deg_h = j.at("gyro_deg_h").get<std::vector<double>>();
  m.accel_mg = j.at("accel_mg").get<std::vector<double>>();
  m.size_bins_min_step = j.at("size_bins_min_step").get<std::vector<double>>();
  return m;
}

json PairsJson(const std::vector<PairFigures>& pairs) {
  json out = json::array();
  for (const PairFigures& p : pairs) {
    json outcomes = json::array();
    for (const PairedOutcome& o : p.outcomes) {
      outcomes.push_back({{"outcome", o.outcome},
                          {"n", o.n},
                          {"a_only", o.a_only},
                          {"b_only", o.b_only},
                          {"mcnemar_p", o.p_value}});
    }
    out.push_back({{"a", p.a}, {"b", p.b}, {"outcomes", outcomes}});
  }
  return out;
}

std::vector<PairFigures> ReadPairs(const json& j) {
  std::vector<PairFigures> out;
  for (const json& p : j) {
    PairFigures f{p.at("a").get<std::string>(), p.at("b").get<std::string>(), {}};
    for (const json& o : p.at("outcomes")) {
      f.outcomes.push_back({o.at("outcome").get<std::string>(), o.at("n").get<long>(),
                            o.at("a_only").get<long>(), o.at("b_only").get<long>(),
                            o.at("mcnemar_p").get<double>()});
    }
    out.push_back(std::move(f));
  }
  return out;
}

std::string SizeBinLines(const CampaignReport& r) {
  bool any = false;
  for (const ConfigFigures& c : r.configurations) any = any || !c.by_fault_size.empty();
  if (!any) return "";
  std::string o =
      "\nby fault size in min_step (P_det, P_iso: scored faulty runs; P_succ: flown):\n";
  constexpr const char* kLine = "{:<12} {:<5} {:>13} {:>5} {:>6} {:>11} {:>6} {:>6} {:>9}\n";
  fmt::format_to(std::back_inserter(o), kLine, "config", "type", "size_min_step", "n", "P_det",
                 "ci95", "P_iso", "P_succ", "delay_med");
  for (const ConfigFigures& c : r.configurations) {
    for (const FaultSizeFigures& f : c.by_fault_size) {
      if (f.channel != "all") continue;  // per channel: summary.json
      for (const SizeBinFigures& b : f.bins) {
        if (b.detected.n == 0 && (!b.mission_success || b.mission_success->n == 0)) continue;
        fmt::format_to(
            std::back_inserter(o), kLine, c.name, f.fault_type,
            fmt::format("{:g}-{:g}", b.lo_min_step, b.hi_min_step), b.detected.n,
            Fraction(b.detected), Ci(b.detected), Fraction(b.correct_isolation),
            b.mission_success ? Fraction(*b.mission_success) : "-",
            b.detection_delay_median_s ? fmt::format("{:.2f}", *b.detection_delay_median_s) : "-");
      }
      const PodFigures& p = f.pod;
      if (p.defined) {
        fmt::format_to(std::back_inserter(o),
                       "{:<12} {:<5} POD fit (n {}): a50 {:.3g} [{:.3g}, {:.3g}], a90 {:.3g} "
                       "[{:.3g}, {:.3g}] min_step\n",
                       c.name, f.fault_type, p.n, p.a50, p.a50_lo, p.a50_hi, p.a90, p.a90_lo,
                       p.a90_hi);
      } else {
        fmt::format_to(std::back_inserter(o), "{:<12} {:<5} POD fit (n {}): none ({})\n", c.name,
                       f.fault_type, p.n, p.why);
      }
    }
  }
  o += "(bins [lo, hi) of fault_size_min_step; POD: logistic fit of detected on ln size, a50 / "
       "a90 with\n95 % likelihood-ratio intervals; stuck outputs have no size; over both channels' "
       "faults, per\nchannel in summary.json)\n";
  return o;
}

std::string PairLines(const CampaignReport& r) {
  if (r.pairs.empty()) return "";
  std::string o = "\npaired comparisons (same draws; exact McNemar test of the discordant runs):\n";
  constexpr const char* kLine = "{:<12} {:<12} {:<20} {:>6} {:>6} {:>6} {:>9}\n";
  fmt::format_to(std::back_inserter(o), kLine, "A", "B", "outcome", "n", "A_only", "B_only", "p");
  for (const PairFigures& p : r.pairs) {
    for (const PairedOutcome& x : p.outcomes) {
      fmt::format_to(std::back_inserter(o), kLine, p.a, p.b, x.outcome, x.n, x.a_only, x.b_only,
                     fmt::format("{:.3g}", x.p_value));
    }
  }
  o += "(A_only: runs where A says yes and B no; p: two-sided, not adjusted for the number of "
       "comparisons)\n";
  return o;
}

}  // namespace rocketsim::montecarlo
