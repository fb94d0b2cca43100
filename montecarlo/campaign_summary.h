// The campaign summary from runs.csv (rates with Wilson intervals, delays, ROC points), its
// table, and the runs.csv cell formats it shares with the rows.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "montecarlo/campaign.h"

namespace rocketsim::montecarlo {

// Statistics per configuration from the rows of runs.csv (any order): rates with 95 %
// Wilson intervals, detection delays, ROC points. Throws std::runtime_error on a malformed
// file.
nlohmann::json SummarizeCampaign(const Campaign& c, const std::string& runs_csv_path);

// A fixed-width table of the summary's main figures, one line per configuration.
std::string CampaignTable(const nlohmann::json& summary);

// A rate as the campaign summary gives it: {k, n, rate (null when n = 0), ci95: [lo, hi]}
// with the 95 % Wilson score interval.
nlohmann::json RateJson(long k, long n);
// A number as runs.csv writes it: shortest round-trip form, "" for NaN.
std::string CsvNumber(double v);
// The cells of one runs.csv line (no quoting: no cell holds a comma); a trailing comma is a
// last, empty cell.
std::vector<std::string> SplitCsvLine(const std::string& line);

}  // namespace rocketsim::montecarlo
