# Tests for the sensors module (rocketsim_sensors).
rocketsim_test(test_sensors
  SOURCES test_random.cpp test_geometry.cpp test_imu.cpp test_imu_stats.cpp test_faults.cpp
          test_alloc.cpp
  LIBS rocketsim_sensors Boost::headers rocketsim_alloc_counter)
