// The per-tick tables of a run (columns: docs/outputs.md): trajectory.csv (truth, at the
// trajectory rate; the orbit columns follow, flight/orbit_report.h), navigation.csv (the flight
// software's navigation against the truth, at the trajectory rate) and imu.csv (the sensor
// outputs of every tick with the true interval-average rates and specific forces, and which
// sensors a fault acts on).
#pragma once

#include <string>
#include <vector>

#include "dynamics/rocket_model.h"
#include "flight/closed_loop.h"
#include "sensors/imu.h"

namespace rocketsim::flight {

const std::vector<std::string>& TrajectoryColumns();
// The truth columns of a trajectory row (o: OutputDetail::Full), replacing *row's contents.
void TrajectoryRow(const dynamics::ModelOutputs& o, std::vector<double>* row);

const std::vector<std::string>& NavigationColumns();
void NavigationRow(const ClosedLoop& loop, std::vector<double>* row);

std::vector<std::string> ImuColumns(const sensors::ImuConfig& c);
// The imu.csv row of the loop's last sample.
void ImuRow(const ClosedLoop& loop, std::vector<double>* row);

}  // namespace rocketsim::flight
