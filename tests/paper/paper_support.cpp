#include "paper_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include "dynamics/truth_simulation.h"
#include "flight/closed_loop.h"
#include "flight/runner.h"
#include "sensors/random.h"

namespace rocketsim::paper {

namespace fs = std::filesystem;

std::vector<double> Csv::Col(const std::string& name) const {
  const auto it = index.find(name);
  if (it == index.end()) {
    ADD_FAILURE() << "no column " << name;
    return {};
  }
  std::vector<double> v;
  v.reserve(rows.size());
  for (const auto& r : rows) v.push_back(r[static_cast<std::size_t>(it->second)]);
  return v;
}

Csv ReadCsv(const std::string& path) {
  Csv c;
  std::ifstream in(path);
  if (!in) return c;
  std::string line;
  while (std::getline(in, line) && line.rfind('#', 0) == 0) {  // the run id comment line
  }
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) {
    c.index[h] = static_cast<int>(c.header.size());
    c.header.push_back(h);
  }
  while (std::getline(in, line)) {
    std::vector<double> r;
    r.reserve(c.header.size());
    const char* p = line.c_str();
    while (*p) {
      char* end = nullptr;
      r.push_back(std::strtod(p, &end));  // "nan" parses as NaN
      p = end;
      if (*p == ',')
        ++p;
      else
        break;
    }
    c.rows.push_back(std::move(r));
  }
  return c;
}

Flight RunFlight(const std::string& scenario, const std::vector<std::string>& overrides,
                 const std::string& tag) {
  Flight f;
  f.dir = (fs::temp_directory_path() / ("rocketsim_paper_" + tag)).string();
  fs::remove_all(f.dir);
  std::vector<std::string> sets = overrides;
  sets.push_back("output.kml=false");
  const flight::Scenario s = scenarios::LoadScenarioFile(scenario, sets);
  flight::RunOptions o;
  o.out_dir = f.dir;
  const flight::RunResult r = flight::RunScenario(s, o);
  EXPECT_TRUE(r.ok) << scenario << ": " << r.reason;
  std::ifstream js(f.dir + "/summary.json");
  f.summary = nlohmann::json::parse(js);
  f.accel = ReadCsv(f.dir + "/fdi_accel.csv");
  f.gyro = ReadCsv(f.dir + "/fdi_gyro.csv");
  return f;
}

double Mean(const std::vector<double>& v) {
  if (v.empty()) return std::nan("");
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double x = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(x));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (x - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

double Median(const std::vector<double>& v) { return Quantile(v, 0.5); }

std::vector<double> Window(const std::vector<double>& t, const std::vector<double>& v, double t0,
                           double t1) {
  std::vector<double> out;
  for (std::size_t i = 0; i < t.size() && i < v.size(); ++i) {
    if (t[i] >= t0 - 1e-9 && t[i] < t1 - 1e-9) out.push_back(v[i]);
  }
  return out;
}

std::vector<double> BlockMeans(const std::vector<double>& v, std::size_t width) {
  std::vector<double> out;
  for (std::size_t i = 0; i + width <= v.size(); i += width) {
    out.push_back(std::accumulate(v.begin() + static_cast<long>(i),
                                  v.begin() + static_cast<long>(i + width), 0.0) /
                  static_cast<double>(width));
  }
  return out;
}

fdi::ChannelConfig FilledConfig(const fdi::ChannelConfig& spec, sensors::SensorKind kind,
                                const sensors::Imu& imu, const sensors::ImuConfig& imu_config) {
  return flight::MakeChannelConfig(spec, kind, imu, imu_config);
}

namespace {

sensors::MatN3 TrustedRows(const fdi::Channel& ch, const sensors::MatN3& M) {
  sensors::MatN3 out(ch.n_trusted(), 3);
  for (int i = 0; i < ch.n_trusted(); ++i) out.row(i) = M.row(ch.trusted()[i]);
  return out;
}

fdi::VecN TrustedEntries(const fdi::Channel& ch, const sensors::VecN& v) {
  fdi::VecN out(ch.n_trusted());
  for (int i = 0; i < ch.n_trusted(); ++i) out(i) = v(ch.trusted()[i]);
  return out;
}

}  // namespace

fdi::MatP3 TrueA(const fdi::Channel& ch, const sensors::Imu& imu, sensors::SensorKind kind) {
  return ch.V() * TrustedRows(ch, imu.error_matrix_body(kind));
}

fdi::VecN TrueB1(const fdi::Channel& ch, const sensors::Imu& imu, sensors::SensorKind kind) {
  return ch.V() * TrustedEntries(ch, imu.errors(kind).bias);
}

long FlyWhiteBox(const flight::Scenario& s, std::vector<ProbeImu>* probes) {
  // The flight's own closed loop (the same tick as the runner's), without its IMU and so
  // flown on truth (the runner's flight on navigation differs by the navigation errors
  // only): the probe IMUs sample the same truth with their own configurations.
  flight::Scenario flight = s;
  flight.imu.reset();
  flight.feedback = flight::Scenario::Feedback::Truth;
  flight::ClosedLoop loop(flight);
  for (ProbeImu& p : *probes) {
    p.imu = std::make_unique<sensors::Imu>(p.config, flight::ImuSeed(s.seed));
    for (ProbeChannel& c : p.channels) {
      c.config = FilledConfig(c.config, c.kind, *p.imu, p.config);
      c.channel = std::make_unique<fdi::Channel>(c.config);
    }
  }
  std::vector<dynamics::SimEvent> events;
  sensors::ImuSample sample;
  long imu_ticks = 0;
  while (!loop.finished()) {
    loop.Step(&events);
    events.clear();
    if (loop.truth().terminated()) continue;
    const long k = loop.tick() - 1;
    const Eigen::Vector3d w_avg = loop.w_avg(), f_avg = loop.f_avg();
    ++imu_ticks;
    for (ProbeImu& p : *probes) {
      p.imu->Sample(k + 1, w_avg, f_avg, sample);
      for (ProbeChannel& c : p.channels) {
        const bool gyro = c.kind == sensors::SensorKind::Gyro;
        const Eigen::Vector3d& x = gyro ? w_avg : f_avg;
        fdi::Channel& ch = *c.channel;
        if (ch.n_trusted() < 4) continue;
        // True error terms for the trusted set at the start of the tick.
        const fdi::MatP3 A = TrueA(ch, *p.imu, c.kind);
        const fdi::VecN b1 = TrueB1(ch, *p.imu, c.kind);
        const fdi::ChannelOutput& o = ch.Update(gyro ? sample.z_gyro : sample.z_accel, &x);
        if (o.settling || o.tick < c.config.settle_ticks) continue;
        c.t.push_back(sample.t_s);
        c.fd.push_back(o.fd);
        c.fd_star.push_back(o.fd_star);
        c.motion2.push_back((A * x).squaredNorm());
        c.bias2.push_back(b1.squaredNorm());
        c.total2.push_back((A * x + b1).squaredNorm());
        ++c.samples;
        if (o.alarm_comp) ++c.alarms_comp;
        if (o.alarm_raw) ++c.alarms_raw;
      }
    }
  }
  return imu_ticks;
}

}  // namespace rocketsim::paper
