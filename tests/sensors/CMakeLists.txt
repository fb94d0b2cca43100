# Tests for the sensors module (rocketsim_sensors).
rocketsim_test(test_sensors
  SOURCES test_random.cpp test_geometry.cpp test_imu.cpp test_imu_stats.cpp test_faults.cpp
          test_alloc.cpp test_imu_extras.cpp
  LIBS rocketsim_sensors Boost::headers rocketsim_alloc_counter)

# The scenario keys of the IMU errors beyond Eq. 1 (needs the scenario loader).
rocketsim_test(test_sensors_input
  SOURCES test_imu_extras_input.cpp
  LIBS rocketsim_scenarios)
