# Monte Carlo building blocks: statistics, parallel executor, runs.csv resume support.
rocketsim_test(test_montecarlo
  SOURCES test_stats.cpp test_executor.cpp test_runs_file.cpp test_pod.cpp
  LIBS rocketsim_montecarlo)

# MPI layer: the single-process path (inactive context) is always tested.
rocketsim_test(test_mpi_runner
  SOURCES test_mpi_runner.cpp
  LIBS rocketsim_montecarlo)

# With MPI: mpi_smoke under mpiexec with 2 and 3 ranks, compared byte for byte with the single
# process run, plus a work failure on a non-zero rank and on rank 0 (must fail cleanly on every
# rank, never hang: TIMEOUT) and a cancellation on rank 0 (stops every rank). As root in a
# container Open MPI needs --allow-run-as-root, and --oversubscribe lets it start more ranks
# than cores (montecarlo/CMakeLists.txt adds both only for Open MPI).
get_property(rocketsim_mpi GLOBAL PROPERTY ROCKETSIM_MPI_ENABLED)
get_property(rocketsim_mpiexec_flags GLOBAL PROPERTY ROCKETSIM_MPIEXEC_TEST_FLAGS)
if(rocketsim_mpi AND MPIEXEC_EXECUTABLE)
  add_executable(mpi_smoke mpi_smoke.cpp)
  target_link_libraries(mpi_smoke PRIVATE rocketsim_montecarlo)
  set(smoke_dir ${CMAKE_CURRENT_BINARY_DIR}/mpi_smoke_out)
  file(MAKE_DIRECTORY ${smoke_dir})
  function(rocketsim_mpi_smoke name ranks)
    add_test(NAME ${name}
      COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} ${MPIEXEC_PREFLAGS}
              ${rocketsim_mpiexec_flags} $<TARGET_FILE:mpi_smoke> ${MPIEXEC_POSTFLAGS}
              --expect-ranks ${ranks} ${ARGN})
    set_tests_properties(${name} PROPERTIES TIMEOUT 120 PROCESSORS ${ranks})
    if(ROCKETSIM_SANITIZE)  # Open MPI's own allocations would fail LeakSanitizer
      set_tests_properties(${name} PROPERTIES ENVIRONMENT ASAN_OPTIONS=detect_leaks=0)
    endif()
  endfunction()
  add_test(NAME mpi_smoke_serial
    COMMAND mpi_smoke --expect-ranks 1 ${smoke_dir}/serial.txt)
  rocketsim_mpi_smoke(mpi_smoke_np2 2 ${smoke_dir}/np2.txt)
  rocketsim_mpi_smoke(mpi_smoke_np3 3 ${smoke_dir}/np3.txt)
  rocketsim_mpi_smoke(mpi_smoke_fail_rank1 2 --fail-at 7 ${smoke_dir}/fail1.txt)
  rocketsim_mpi_smoke(mpi_smoke_fail_rank0 2 --fail-at 6 ${smoke_dir}/fail0.txt)
  rocketsim_mpi_smoke(mpi_smoke_cancel 2 --cancel-after 6 ${smoke_dir}/cancel.txt)
  set_tests_properties(mpi_smoke_serial PROPERTIES FIXTURES_SETUP mpi_smoke_serial)
  set_tests_properties(mpi_smoke_np2 PROPERTIES FIXTURES_SETUP mpi_smoke_np2)
  set_tests_properties(mpi_smoke_np3 PROPERTIES FIXTURES_SETUP mpi_smoke_np3)
  foreach(ranks 2 3)
    add_test(NAME mpi_smoke_compare_np${ranks}
      COMMAND ${CMAKE_COMMAND} -E compare_files ${smoke_dir}/serial.txt
              ${smoke_dir}/np${ranks}.txt)
    set_tests_properties(mpi_smoke_compare_np${ranks} PROPERTIES
      FIXTURES_REQUIRED "mpi_smoke_serial;mpi_smoke_np${ranks}")
  endforeach()
endif()

# Campaigns: files, draws, rows, windows, mission scoring, summaries, interruption.
rocketsim_test(test_campaign
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign.cpp ${CMAKE_CURRENT_SOURCE_DIR}/test_interrupt.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign_windows.cpp ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign_mission.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign_report.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign_calibration.cpp ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign_sizes.cpp
  LIBS rocketsim_montecarlo Boost::headers)

# With MPI: the same campaign on 2 ranks and on 2 threads gives the same files.
get_property(rocketsim_mpi GLOBAL PROPERTY ROCKETSIM_MPI_ENABLED)
get_property(rocketsim_mpiexec_flags GLOBAL PROPERTY ROCKETSIM_MPIEXEC_TEST_FLAGS)
if(rocketsim_mpi)
  string(REPLACE ";" " " _flags "${rocketsim_mpiexec_flags}")
  add_test(NAME CampaignMpi.TwoRanksEqualTwoThreads
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_vs_threads.sh ${MPIEXEC_EXECUTABLE} "${_flags}"
                   $<TARGET_FILE:rocketsim> ${CMAKE_CURRENT_SOURCE_DIR}/data/small.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_vs_threads)
  add_test(NAME CampaignMpi.CalibratedTwoRanksEqualTwoThreads
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_vs_threads.sh ${MPIEXEC_EXECUTABLE} "${_flags}"
                   $<TARGET_FILE:rocketsim> ${CMAKE_CURRENT_SOURCE_DIR}/data/small_calibrated.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_vs_threads_calibrated)
  set_tests_properties(CampaignMpi.TwoRanksEqualTwoThreads CampaignMpi.CalibratedTwoRanksEqualTwoThreads
                       PROPERTIES TIMEOUT 300 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()
