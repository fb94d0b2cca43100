# FDI replay of recorded samples: a flight's imu.csv against the flight's own FDI, synthetic
# white noise against the chi-square false-alarm rate, refusals of bad data.
rocketsim_test(test_replay
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_replay.cpp
  LIBS rocketsim_replay)
add_dependencies(test_replay rocketsim)
