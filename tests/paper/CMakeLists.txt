# The reference paper's findings (method.md "What the paper found") as integration tests on
# the shipped paper_* scenarios; the figures are reported in docs/verification/paper_reproduction.md.
rocketsim_test(test_paper
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/paper_support.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/test_paper_accel.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/test_paper_gyro.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/test_paper_ehat.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/test_paper_reconfiguration.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/test_paper_boosters.cpp
  LIBS rocketsim_scenarios)
