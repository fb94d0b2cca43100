// The truth -> IMU chain through the runner: determinism of imu.csv, the ideal-sensor
// identity Z = H w on the logged truth, and fault events at the right tick.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "flight/runner.h"
#include "scenarios/loader.h"
#include "sensors/geometry.h"

namespace {

namespace fs = std::filesystem;
using rocketsim::flight::RunScenario;
using rocketsim::scenarios::LoadScenarioFile;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::vector<double>> ReadCsv(const std::string& path,
                                         std::vector<std::string>* header) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && line.rfind('#', 0) == 0) {  // the run id comment line
  }
  header->clear();
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) header->push_back(c);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) r.push_back(std::stod(c));
    rows.push_back(r);
  }
  return rows;
}

std::string RunFlight(const std::vector<std::string>& sets, const std::string& tag) {
  const std::string dir = (fs::temp_directory_path() / ("rocketsim_imu_chain_" + tag)).string();
  fs::remove_all(dir);
  auto s = LoadScenarioFile("ascent_nominal", sets);
  rocketsim::flight::RunOptions o;
  o.out_dir = dir;
  const auto r = RunScenario(s, o);
  EXPECT_TRUE(r.ok) << r.reason;
  return dir;
}

TEST(ImuChain, SameSeedByteIdenticalOtherSeedDiffers) {
  const std::vector<std::string> base = {"duration_s=20", "imu.csv=true", "output.kml=false"};
  auto with_seed = [&](int seed) {
    auto v = base;
    v.push_back("seed=" + std::to_string(seed));
    return v;
  };
  const std::string a = ReadFile(RunFlight(with_seed(7), "a") + "/imu.csv");
  const std::string b = ReadFile(RunFlight(with_seed(7), "b") + "/imu.csv");
  const std::string c = ReadFile(RunFlight(with_seed(8), "c") + "/imu.csv");
  ASSERT_GT(a.size(), 10000u);
  // Byte-identical after the first line, the run id (which holds the start time).
  const auto body = [](const std::string& t) { return t.substr(t.find('\n') + 1); };
  ASSERT_EQ(a.rfind("# rocketsim run_id=", 0), 0u);
  EXPECT_EQ(body(a), body(b));
  EXPECT_NE(body(a), body(c));
}

TEST(ImuChain, IdealSensorsReproduceHTimesTruth) {
  // With every error off the outputs are H w exactly; the CSV keeps 12 significant digits,
  // so the identity holds to ~1e-11 relative of |w| and |f|.
  const std::string dir = RunFlight({"duration_s=30", "imu.csv=true", "output.kml=false",
                                     "imu.gyro.model=ideal", "imu.accel.model=ideal"},
                                    "ideal");
  std::vector<std::string> h;
  const auto rows = ReadCsv(dir + "/imu.csv", &h);
  ASSERT_EQ(h[7], "gyro_1_rad_s");
  ASSERT_EQ(h[13], "accel_1_m_s2");
  ASSERT_EQ(rows.size(), 3000u);  // one sample per tick after t = 0
  const auto H = rocketsim::sensors::DodecahedronAxes();
  double max_g = 0.0, max_a = 0.0;
  for (const auto& r : rows) {
    const Eigen::Vector3d w(r[1], r[2], r[3]), f(r[4], r[5], r[6]);
    for (int i = 0; i < 6; ++i) {
      max_g = std::max(max_g, std::abs(r[7 + i] - H.row(i).dot(w)) / (w.norm() + 1e-12));
      max_a = std::max(max_a, std::abs(r[13 + i] - H.row(i).dot(f)) / f.norm());
    }
  }
  EXPECT_LT(max_g, 1e-10);
  EXPECT_LT(max_a, 1e-10);
}

TEST(ImuChain, FaultEventsAndFlagsOnTheOnsetTick) {
  const std::string dir =
      RunFlight({"duration_s=12", "imu.csv=true", "output.kml=false",
                 "imu.faults=[{channel: accel, sensor: 2, type: step, onset_s: 5.005, "
                 "end_s: 8, bias_mg: 0.5}]"},
                "fault");
  const std::string ev = ReadFile(dir + "/events.csv");
  // Onset 5.005 s at 100 Hz: the first tick at or after it is t = 5.01 s.
  EXPECT_NE(ev.find("5.01,fault_start,accel 2 step"), std::string::npos) << ev;
  EXPECT_NE(ev.find("8,fault_end,accel 2 step"), std::string::npos) << ev;
  std::vector<std::string> h;
  const auto rows = ReadCsv(dir + "/imu.csv", &h);
  int col = -1;
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (h[i] == "accel_2_fault") col = static_cast<int>(i);
  }
  ASSERT_GE(col, 0);
  for (const auto& r : rows) {
    const bool expect = r[0] > 5.005 - 1e-9 && r[0] < 8.0 - 1e-9;
    EXPECT_EQ(r[static_cast<std::size_t>(col)] != 0.0, expect) << "t = " << r[0];
    EXPECT_EQ(r[static_cast<std::size_t>(col) - 1], 0.0);  // accel_1 untouched
  }
}

}  // namespace
