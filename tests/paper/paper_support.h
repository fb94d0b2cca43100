// Support for the paper-reproduction tests (docs/verification/paper_reproduction.md): running a
// shipped scenario through the runner and reading its outputs back, simple statistics, and a
// white-box flight that mirrors scenarios/runner.cpp's closed-loop tick but keeps the truth
// (drawn sensor errors, true rate / specific force) next to any number of FDI channels.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fdi/channel.h"
#include "scenarios/loader.h"
#include "sensors/imu.h"

namespace rocketsim::paper {

// ---- Runner flights ---------------------------------------------------------------------
struct Csv {
  std::vector<std::string> header;
  std::map<std::string, int> index;
  std::vector<std::vector<double>> rows;
  // Column by name (ADD_FAILURE and empty if missing).
  std::vector<double> Col(const std::string& name) const;
};
Csv ReadCsv(const std::string& path);

struct Flight {
  std::string dir;
  nlohmann::json summary;
  Csv accel, gyro;  // fdi_accel.csv / fdi_gyro.csv
};

// Runs a shipped scenario with the given --set overrides (plus output.kml=false) into
// <tmp>/rocketsim_paper_<tag> and reads its outputs back. EXPECTs the run to succeed.
Flight RunFlight(const std::string& scenario, const std::vector<std::string>& overrides,
                 const std::string& tag);

// ---- Statistics ---------------------------------------------------------------------------
double Mean(const std::vector<double>& v);
double Quantile(std::vector<double> v, double q);  // linear interpolation, q in [0, 1]
double Median(const std::vector<double>& v);
// Elements of v whose time t[i] lies in [t0, t1).
std::vector<double> Window(const std::vector<double>& t, const std::vector<double>& v, double t0,
                           double t1);
// Means of consecutive windows of `width` samples (a last partial window is dropped).
std::vector<double> BlockMeans(const std::vector<double>& v, std::size_t width);

// ---- White-box flight ---------------------------------------------------------------------
// One FDI channel riding on a white-box IMU; per decision tick (after the channel's own
// settling) it records the statistics together with the true error terms.
struct ProbeChannel {
  sensors::SensorKind kind = sensors::SensorKind::Accel;
  fdi::ChannelConfig config;  // H, noise and error sigmas are filled from the IMU
  std::string label;
  // Filled by the flight:
  std::unique_ptr<fdi::Channel> channel;
  std::vector<double> t, fd, fd_star;
  std::vector<double> motion2;  // |V H_e w|^2 with the true w (trusted set at tick start)
  std::vector<double> bias2;    // |V b|^2
  std::vector<double> total2;   // |V H_e w + V b|^2
  long alarms_comp = 0, alarms_raw = 0, samples = 0;
};

struct ProbeImu {
  sensors::ImuConfig config;
  std::string label;
  std::vector<ProbeChannel> channels;
  std::unique_ptr<sensors::Imu> imu;  // built by the flight (same seed as the runner's)
};

// Flies scenario `s` as RunScenario does (same truth, guidance, autopilot, IMU seed
// DeriveSeed(s.seed, 0x1AB5)) but on truth feedback, sampling every probe IMU on the same truth
// every tick and feeding its channels (truth-regressor channels get the true interval average, as
// the runner's monitors do). Returns the number of IMU ticks.
long FlyWhiteBox(const flight::Scenario& s, std::vector<ProbeImu>* probes);

// The channel configuration of scenario spec `spec` for `kind`, filled from `imu` the way
// runner.cpp's make_monitor does.
fdi::ChannelConfig FilledConfig(const fdi::ChannelConfig& spec, sensors::SensorKind kind,
                                const sensors::Imu& imu, const sensors::ImuConfig& imu_config);

// True A = V H_e and b1 = V b for the channel's current trusted set.
fdi::MatP3 TrueA(const fdi::Channel& ch, const sensors::Imu& imu, sensors::SensorKind kind);
fdi::VecN TrueB1(const fdi::Channel& ch, const sensors::Imu& imu, sensors::SensorKind kind);

}  // namespace rocketsim::paper
