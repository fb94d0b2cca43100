include(GoogleTest)

# rocketsim_test(NAME SOURCES a.cpp b.cpp LIBS lib1 lib2)
# One GoogleTest executable; every TEST becomes a ctest entry labelled `quick`: the unit and
# small integration tests of the edit-build-test loop (`ctest -L quick`, or
# `scripts/test.sh --quick`). Tests registered with add_test (the Python, plot, install and
# MPI tests) carry no label and run with the full suite.
function(rocketsim_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    ROCKETSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ROCKETSIM_NESC_DIR="${PROJECT_SOURCE_DIR}/tests/data/nesc"
    ROCKETSIM_BINARY="$<TARGET_FILE:rocketsim>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900 LABELS quick)
endfunction()

add_subdirectory(dynamics)
add_subdirectory(sensors)
add_subdirectory(fdi)
add_subdirectory(gnc)
add_subdirectory(scenarios)
add_subdirectory(output)
add_subdirectory(integration)
add_subdirectory(flight)
add_subdirectory(plots)
add_subdirectory(paper)
add_subdirectory(montecarlo)
add_subdirectory(replay)
add_subdirectory(apps)
add_subdirectory(install)
if(_rocketsim_python)
  add_subdirectory(python)
endif()
