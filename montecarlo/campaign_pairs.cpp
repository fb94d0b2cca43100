#include "montecarlo/campaign_pairs.h"

#include <functional>
#include <stdexcept>
#include <string>

#include "montecarlo/stats.h"

namespace rocketsim::montecarlo {

void PairTotals::Add(const Campaign& c, const RowCell& cell) {
  std::size_t k = 0;
  while (k < c.configs.size() && c.configs[k].name != cell("config")) ++k;
  if (k == c.configs.size()) throw std::runtime_error("unknown configuration " + cell("config"));
  std::vector<Outcome>& run = runs_[std::stol(cell("run"))];
  run.resize(c.configs.size());
  Outcome& o = run[k];
  o.seen = true;
  o.ok = cell("status") == "ok";
  o.fault = cell("fault") == "1";
  o.scored = o.fault && cell("excluded_at_onset") != "1";
  o.detected = cell("detected") == "1";
  o.correct = cell("isolation_correct") == "1";
  o.mission_fa = cell("mission_false_alarm") == "1";
  o.channel = o.fault ? cell("fault_channel") : std::string();
  if (c.mission.enabled && cell("flown") == "1" && o.ok && !cell("mission_success").empty())
    o.mission = cell("mission_success") == "1" ? 1 : 0;
}

std::vector<PairFigures> PairTotals::Figures(const Campaign& c) const {
  using Pick = std::function<bool(const Outcome&)>;   // the outcome's yes
  using Trial = std::function<bool(const Outcome&)>;  // the row is a trial of it
  struct Kind {
    std::string name;
    Trial trial;
    Pick yes;
  };
  std::vector<Kind> kinds = {
      {"detected", [](const Outcome& o) { return o.ok && o.scored; },
       [](const Outcome& o) { return o.detected; }},
      {"correct_isolation", [](const Outcome& o) { return o.ok && o.scored; },
       [](const Outcome& o) { return o.correct; }},
      {"mission_false_alarm", [](const Outcome& o) { return o.ok && !o.fault; },
       [](const Outcome& o) { return o.mission_fa; }},
      {"mission_success", [](const Outcome& o) { return o.mission >= 0; },
       [](const Outcome& o) { return o.mission == 1; }},
  };
  const Pick success = [](const Outcome& o) { return o.mission == 1; };
  if (c.mission.enabled && c.faults.probability > 0.0) {
    kinds.push_back({"mission_success_fault_free",
                     [](const Outcome& o) { return o.mission >= 0 && !o.fault; }, success});
    for (const sensors::SensorKind ch : c.faults.channels) {
      const std::string name = sensors::ToString(ch);
      kinds.push_back({"mission_success_" + name + "_faults",
                       [name](const Outcome& o) { return o.mission >= 0 && o.channel == name; },
                       success});
    }
  }
  std::vector<PairFigures> out;
  for (std::size_t i = 0; i < c.configs.size(); ++i) {
    for (std::size_t j = i + 1; j < c.configs.size(); ++j) {
      PairFigures p{c.configs[i].name, c.configs[j].name, {}};
      for (const Kind& kind : kinds) {
        const bool mission = kind.name.rfind("mission_success", 0) == 0;
        if (mission && !(c.mission.enabled && c.Flies(i) && c.Flies(j))) continue;
        PairedOutcome po;
        po.outcome = kind.name;
        for (const auto& [run, r] : runs_) {
          const Outcome &a = r[i], &b = r[j];
          if (!a.seen || !b.seen || !kind.trial(a) || !kind.trial(b)) continue;
          ++po.n;
          po.a_only += kind.yes(a) && !kind.yes(b);
          po.b_only += !kind.yes(a) && kind.yes(b);
        }
        po.p_value = McNemarExactP(po.a_only, po.b_only);
        p.outcomes.push_back(po);
      }
      out.push_back(std::move(p));
    }
  }
  return out;
}

}  // namespace rocketsim::montecarlo
