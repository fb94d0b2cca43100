// The campaign report from runs.csv (rates with Wilson intervals, delays, ROC points, window
// and mission figures; campaign_report.h) and the runs.csv cell formats it shares with the
// rows.
#pragma once

#include <string>
#include <vector>

#include "montecarlo/campaign.h"
#include "montecarlo/campaign_calibration.h"
#include "montecarlo/campaign_report.h"

namespace rocketsim::montecarlo {

// Figures per configuration from the rows of runs.csv (any order): rates with 95 % Wilson
// intervals, detection delays, ROC points. Throws std::runtime_error on a malformed file.
// summary.json is ReportJson of it, the printed table CampaignTable. `calibration`: the
// thresholds the runs flew at, for a campaign that calibrates them (null: none).
CampaignReport SummarizeCampaign(const Campaign& c, const std::string& runs_csv_path,
                                 const Calibration* calibration = nullptr);

// A number as runs.csv writes it: shortest round-trip form, "" for NaN.
std::string CsvNumber(double v);
// The cells of one runs.csv line (no quoting: no cell holds a comma); a trailing comma is a
// last, empty cell.
std::vector<std::string> SplitCsvLine(const std::string& line);

}  // namespace rocketsim::montecarlo
