// A configuration's calibration figures (campaign_report.h) to and from summary.json.
#include <nlohmann/json.hpp>

#include "montecarlo/campaign_report.h"

namespace rocketsim::montecarlo {

using nlohmann::json;

json CalibrationFiguresJson(const CalibrationFigures& c) {
  json thresholds = json::array();
  for (const CalibratedThreshold& t : c.thresholds) {
    thresholds.push_back({{"channel", t.channel},
                          {"sweep_value", t.sweep_value ? json(*t.sweep_value) : json(nullptr)},
                          {"threshold", t.threshold},
                          {"calibration_flights", t.flights},
                          {"calibration_samples", t.samples},
                          {"calibration_exceed", t.exceed}});
  }
  return {{"budget", c.budget},
          {"budget_value", c.budget_value},
          {"calibration_flights", c.flights},
          {"thresholds", thresholds},
          {"achieved_per_mission", RateJson(c.achieved_per_mission)},
          {"achieved_per_sample_gyro", RateJson(c.achieved_per_sample_gyro)},
          {"achieved_per_sample_accel", RateJson(c.achieved_per_sample_accel)}};
}

CalibrationFigures CalibrationFiguresFromJson(const json& j) {
  CalibrationFigures c;
  c.budget = j.at("budget").get<std::string>();
  c.budget_value = j.at("budget_value").get<double>();
  c.flights = j.at("calibration_flights").get<long>();
  for (const json& t : j.at("thresholds")) {
    CalibratedThreshold x;
    x.channel = t.at("channel").get<std::string>();
    if (!t.at("sweep_value").is_null()) x.sweep_value = t["sweep_value"].get<double>();
    x.threshold = t.at("threshold").get<double>();
    x.flights = t.at("calibration_flights").get<long>();
    x.samples = t.at("calibration_samples").get<long>();
    x.exceed = t.at("calibration_exceed").get<long>();
    c.thresholds.push_back(std::move(x));
  }
  c.achieved_per_mission = RateFromJson(j.at("achieved_per_mission"));
  c.achieved_per_sample_gyro = RateFromJson(j.at("achieved_per_sample_gyro"));
  c.achieved_per_sample_accel = RateFromJson(j.at("achieved_per_sample_accel"));
  return c;
}

}  // namespace rocketsim::montecarlo
