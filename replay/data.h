// DATA.csv of an FDI replay: recorded redundant-IMU samples, read and checked whole before
// anything is replayed (a bad file gives no output at all).
//
// Format: comma-separated, one header line, one row per sample; lines starting with '#'
// are comments (a flight's imu.csv starts with its run id line). Columns, by name, in any
// order: `t_s` (strictly increasing, spaced 1 / imu.rate_hz), and for each replayed channel
// one column per configured sensor (replay/config.h SensorColumn: gyro_<i>_rad_s and
// accel_<i>_m_s2 for rates, gyro_<i>_rad and accel_<i>_m_s for increments); optionally
// gyro_<i>_fault / accel_<i>_fault (0 or 1: a fault known to act on the sensor, for the
// fault_active column and for scoring). Other columns (imu.csv's true w_* and f_*) are
// ignored and listed as such.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "replay/config.h"

namespace rocketsim::replay {

struct ChannelData {
  int n = 0;              // sensors (0: the channel is not replayed)
  std::vector<double> z;  // rows x n, row-major, in rad/s or m/s^2 (increments
                          // already divided by the interval)
  bool has_fault_columns = false;
  std::vector<std::uint32_t> fault_mask;  // per row (empty without fault columns)
};

struct ReplayData {
  std::string file;
  std::vector<double> t_s;
  ChannelData gyro, accel;
  std::vector<std::string> ignored_columns;
  long rows() const { return static_cast<long>(t_s.size()); }
};

// Reads and checks DATA.csv against the configuration. Throws input::InputError naming
// the file, the line, the column and the rule (exit status 2 at the command line).
ReplayData ReadReplayData(const std::string& path, const ReplayConfig& config);

}  // namespace rocketsim::replay
