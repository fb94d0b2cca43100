# Tests for the flight software (rocketsim_gnc): strapdown navigation against analytic truth.
rocketsim_test(test_navigation
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_navigation.cpp
  LIBS rocketsim_gnc rocketsim_dynamics rocketsim_alloc_counter)
# Closed-loop orbit guidance in vacuum from analytic initial states (suite OrbitGuidance).
rocketsim_test(test_orbit_guidance
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_orbit_guidance.cpp
  LIBS rocketsim_gnc rocketsim_dynamics)
rocketsim_test(test_coast_attitude
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_coast_attitude.cpp
  LIBS rocketsim_gnc rocketsim_dynamics)
