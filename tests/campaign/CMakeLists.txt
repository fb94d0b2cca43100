rocketsim_test(test_campaign
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign.cpp ${CMAKE_CURRENT_SOURCE_DIR}/test_interrupt.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign_windows.cpp ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign_mission.cpp
  LIBS rocketsim_scenarios rocketsim_montecarlo)

# With MPI: the same campaign on 2 ranks and on 2 threads gives the same files.
get_property(rocketsim_mpi GLOBAL PROPERTY ROCKETSIM_MPI_ENABLED)
get_property(rocketsim_mpiexec_flags GLOBAL PROPERTY ROCKETSIM_MPIEXEC_TEST_FLAGS)
if(rocketsim_mpi)
  string(REPLACE ";" " " _flags "${rocketsim_mpiexec_flags}")
  add_test(NAME CampaignMpi.TwoRanksEqualTwoThreads
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_vs_threads.sh ${MPIEXEC_EXECUTABLE} "${_flags}"
                   $<TARGET_FILE:rocketsim> ${CMAKE_CURRENT_SOURCE_DIR}/data/small.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_vs_threads)
  set_tests_properties(CampaignMpi.TwoRanksEqualTwoThreads PROPERTIES TIMEOUT 300
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()
