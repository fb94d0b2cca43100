// Readers of the scenario sections that other inputs share: the `imu` section and one
// channel of the `fdi` section (`rocketsim fdi replay` reads the same keys from its
// configuration file as a scenario does, with the same rules and messages), and the
// `dispersions` section (a campaign's `dispersions` gives the 1-sigma of the same keys).
#pragma once

#include "input/yaml_reader.h"
#include "scenarios/loader.h"

namespace rocketsim::scenarios {

// Flight: every key of a scenario's imu section. Replay: the sensors only (no lever arm
// `position_m`, no `csv`: recorded data has no vehicle and writes no imu.csv); `csv` is
// then not written.
enum class ImuSectionUse { Flight, Replay };

// The imu section (sample rate tick_rate_hz unless it gives rate_hz, which must equal it).
sensors::ImuConfig ReadImu(const input::Node& n, double tick_rate_hz, bool* csv, ImuSectionUse use);

// fdi.gyro (gyro true) or fdi.accel of a configuration whose IMU is `imu`.
flight::Scenario::FdiChannelSpec ReadFdiChannel(const input::Node& n, const sensors::ImuConfig& imu,
                                                bool gyro, double tick_rate_hz);

// A `dispersions` section: each key read through the declarations of the node's document
// (a scenario's values or a campaign's 1-sigma, each with its own ranges).
dynamics::Dispersions ReadDispersions(const input::Node& n);

}  // namespace rocketsim::scenarios
