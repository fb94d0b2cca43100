// The summary.json parts and campaign-table blocks of the figures by fault size in min_step
// (by_fault_size, min_step) and of the paired comparisons (pairs): campaign_report.h's types
// written and read back, and printed. Keys: docs/montecarlo.md.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "montecarlo/campaign_report.h"

namespace rocketsim::montecarlo {

nlohmann::json FaultSizesJson(const std::vector<FaultSizeFigures>& sizes);
std::vector<FaultSizeFigures> ReadFaultSizes(const nlohmann::json& j);
nlohmann::json MinStepJson(const std::optional<MinStepInfo>& m);
std::optional<MinStepInfo> ReadMinStep(const nlohmann::json& j);
nlohmann::json PairsJson(const std::vector<PairFigures>& pairs);
std::vector<PairFigures> ReadPairs(const nlohmann::json& j);

// The table's block of size bins (one line per configuration, fault type and bin with
// trials, and its POD fit) and of the pairs (one line per pair and outcome); "" without.
std::string SizeBinLines(const CampaignReport& r);
std::string PairLines(const CampaignReport& r);

}  // namespace rocketsim::montecarlo
