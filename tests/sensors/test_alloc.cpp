// Imu::Sample does not allocate: count global operator new calls around it.
#include <gtest/gtest.h>

#include "alloc_counter.h"  // tests/support
#include "sensors/imu.h"

namespace rocketsim::sensors {
namespace {

TEST(ImuAlloc, SampleDoesNotAllocate) {
  ImuConfig c;  // Table 1, noise on
  c.gyro_axes.resize(12, 3);
  c.gyro_axes << DodecahedronAxes(), -DodecahedronAxes();
  c.gyro.gm_sigma = 1e-6;
  c.gyro.gm_tau_s = 100;
  c.accel.quantum = 1e-4;
  c.accel.saturation = 200;
  c.faults = {{SensorKind::Gyro, 11, FaultType::Stuck, 0.1, 0.2},
              {SensorKind::Accel, 1, FaultType::Ramp, 0.05}};
  Imu imu(c, 3);
  ImuSample out;
  imu.Sample(0, Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(9, 1, 2), out);
  ASSERT_TRUE(rocketsim::support::CountsAllocations());
  const long before = rocketsim::support::AllocationCount();
  for (int k = 1; k < 1000; ++k) {
    imu.Sample(2 * k - 1, Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(9, 1, 2), out);
    const ImuSample s = imu.Sample(2 * k, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    ASSERT_EQ(s.z_gyro.size(), 12);
  }
  EXPECT_EQ(rocketsim::support::AllocationCount() - before, 0);
}

}  // namespace
}  // namespace rocketsim::sensors
