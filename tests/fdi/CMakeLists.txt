# tests for fdi
rocketsim_test(test_fdi
  SOURCES test_parity.cpp test_glt.cpp test_compensator.cpp test_channel.cpp test_design.cpp test_model_residuals.cpp
  LIBS rocketsim_fdi)
target_include_directories(test_fdi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
