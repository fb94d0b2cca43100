// The mission outcome of a campaign's runs (the campaign key `mission`): each flying
// configuration's orbit insertion, its errors against the scenario's target and a pass/fail
// against stated insertion tolerances; per configuration, the probability of mission success
// with a 95 % Wilson interval (docs/montecarlo.md).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "flight/orbit_report.h"
#include "input/yaml_reader.h"
#include "montecarlo/campaign.h"
#include "montecarlo/campaign_report.h"

namespace rocketsim::montecarlo {

// The campaign's optional `mission` section under `root` ({} when absent), validated
// (InputError naming file, line, key and rule).
CampaignMission ReadMission(const input::Node& root);

// Whether a run meets the tolerances: its guidance reached its target (orbit status
// "reached": a commanded cut-off to a reachable target) and every insertion error is within its
// tolerance (the plane angle only when the mission states a tolerance for it).
bool MissionSuccess(const CampaignMission& m, const flight::Insertion& ins);

// The runs.csv columns, each with its leading comma ("" without `mission`):
// inserted, insertion_by, orbit_status, perigee_err_m, apogee_err_m, inclination_err_deg,
// plane_angle_deg, raan_err_deg, margin_dv_m_s, mission_success.
std::string MissionColumns(const Campaign& c);

// A row's cells for MissionColumns, each with its leading comma: empty cells for a row that
// did not fly (a monitor) or whose flight failed (`ins` null).
std::string MissionCells(const Campaign& c, const flight::Insertion* ins);

// One configuration's mission figures over its flown rows, for the campaign report.
class MissionTotals {
 public:
  // One flown row whose flight completed; `cell` returns the text of a column of that row.
  // Throws std::runtime_error on a malformed cell.
  void Add(bool faulty_run, const std::function<const std::string&(const std::string&)>& cell);
  // The rows so far: success rates (all, faulty, fault-free runs) and insertion errors.
  MissionFigures Figures() const;

 private:
  long n_ = 0, k_ = 0, n_faulty_ = 0, k_faulty_ = 0, not_inserted_ = 0;
  std::vector<double> perigee_, apogee_, inclination_, plane_;  // |errors| of the inserted runs
  std::map<std::string, long> status_;                          // runs per orbit status
};

}  // namespace rocketsim::montecarlo
