rocketsim_test(test_closed_loop
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_closed_loop.cpp
  LIBS rocketsim_scenarios)
