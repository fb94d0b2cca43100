# The rocketsim command line (exit statuses, error messages, outputs, warnings, the reference
# and schema commands), run against the real binary.
rocketsim_test(test_apps
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.cpp ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_user.cpp
  LIBS rocketsim_scenarios)
add_dependencies(test_apps rocketsim)
