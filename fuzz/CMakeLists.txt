# The input fuzzer (fuzz_input.cpp). fuzz_replay runs the same entry point over files without
# libFuzzer, so that ctest replays the shipped scenarios and campaigns and every regression
# input found so far (tests/fuzz/regressions) in the normal test run; with ROCKETSIM_FUZZ
# (clang) the libFuzzer binary fuzz_input is built too (scripts/fuzz.sh).
add_library(rocketsim_fuzz_target OBJECT fuzz_input.cpp)
target_link_libraries(rocketsim_fuzz_target PUBLIC rocketsim_montecarlo rocketsim_dynamics)

add_executable(fuzz_replay replay_main.cpp)
target_link_libraries(fuzz_replay PRIVATE rocketsim_fuzz_target)
if(ROCKETSIM_BUILD_TESTS)
  add_test(NAME Fuzz.ReplayShippedFilesAndRegressions
           COMMAND fuzz_replay --scenarios ${PROJECT_SOURCE_DIR}/scenarios/data
                   --campaigns ${PROJECT_SOURCE_DIR}/scenarios/campaigns
                   ${PROJECT_SOURCE_DIR}/tests/fuzz/regressions
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/data)
endif()

if(ROCKETSIM_FUZZ)
  add_executable(fuzz_input $<TARGET_OBJECTS:rocketsim_fuzz_target>)
  target_link_libraries(fuzz_input PRIVATE rocketsim_montecarlo rocketsim_dynamics)
  target_link_options(fuzz_input PRIVATE -fsanitize=fuzzer)
endif()
