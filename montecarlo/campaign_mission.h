// The mission outcome of a campaign's runs (the campaign key `mission`): each flying
// configuration's orbit insertion, its errors against the scenario's target and a pass/fail
// against stated insertion tolerances; per configuration, the probability of mission success
// with a 95 % Wilson interval (docs/montecarlo.md).
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "flight/orbit_report.h"
#include "montecarlo/campaign.h"
#include "scenarios/yaml_reader.h"

namespace rocketsim::montecarlo {

// The campaign's optional `mission` section under `root` ({} when absent), validated
// (InputError naming file, line, key and rule).
CampaignMission ReadMission(const scenarios::Node& root);

// Whether a run meets the tolerances: its guided stage's thrust ended (by a commanded
// cut-off or by depletion) and every insertion error is within its tolerance.
bool MissionSuccess(const CampaignMission& m, const flight::Insertion& ins);

// The runs.csv columns, each with its leading comma ("" without `mission`):
// inserted, insertion_by, perigee_err_m, apogee_err_m, inclination_err_deg, margin_dv_m_s,
// mission_success.
std::string MissionColumns(const Campaign& c);

// A row's cells for MissionColumns, each with its leading comma: empty cells for a row that
// did not fly (a monitor) or whose flight failed (`ins` null).
std::string MissionCells(const Campaign& c, const flight::Insertion* ins);

// One configuration's mission figures over its flown rows, for summary.json.
class MissionTotals {
 public:
  // One flown row whose flight completed; `cell` returns the text of a column of that row.
  // Throws std::runtime_error on a malformed cell.
  void Add(bool faulty_run, const std::function<const std::string&(const std::string&)>& cell);
  // {flown_runs, success, success_faulty_runs, success_fault_free_runs (each {k, n, rate,
  // ci95}), not_inserted, insertion_errors: {perigee_alt_m, apogee_alt_m, inclination_deg:
  // {n, median_abs, p95_abs, max_abs}}}.
  nlohmann::json Json() const;

 private:
  long n_ = 0, k_ = 0, n_faulty_ = 0, k_faulty_ = 0, not_inserted_ = 0;
  std::vector<double> perigee_, apogee_, inclination_;  // |errors| of the inserted runs
};

// The summary's `mission_tolerances` (null without `mission`).
nlohmann::json MissionTolerancesJson(const Campaign& c);

// The table's lines on the mission outcome ("" when the summary has none).
std::string MissionTable(const nlohmann::json& summary);

}  // namespace rocketsim::montecarlo
