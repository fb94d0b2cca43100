# Monte Carlo campaigns (the campaign file, per-run draws, the runs' rows, per-sample windows,
# mission scoring, the summary) beside their engine: statistics (binomial intervals,
# percentiles, histograms, ROC), a deterministic parallel executor, resume support for a
# streamed runs.csv and the optional MPI layer that spreads the runs over `mpirun -np K` ranks.
add_library(rocketsim_montecarlo STATIC
  campaign_file.cpp
  campaign_draw.cpp
  campaign_run.cpp
  campaign_report.cpp
  calibration_report.cpp
  campaign_table.cpp
  campaign_summary.cpp
  campaign_mission.cpp
  campaign_windows.cpp
  campaign_calibration.cpp
  stats.cpp
  pod.cpp
  campaign_sizes.cpp
  campaign_pairs.cpp
  campaign_report_sizes.cpp
  executor.cpp
  runs_file.cpp
  mpi_runner.cpp)
target_include_directories(rocketsim_montecarlo PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rocketsim_montecarlo PUBLIC rocketsim_flight rocketsim_scenarios)
target_link_libraries(rocketsim_montecarlo PRIVATE Boost::headers fmt::fmt)

# MPI (Debian: libopenmpi-dev openmpi-bin). Only the C API is used, from C++. FindMPI's C
# component needs the C language, which the top-level project does not enable, so enable it
# here (this directory only; no C sources are compiled) when a C compiler exists.
option(ROCKETSIM_MPI "Distribute Monte Carlo runs over MPI ranks (if MPI is found)" ON)
set(ROCKETSIM_MPI_ENABLED OFF)
if(ROCKETSIM_MPI)
  include(CheckLanguage)
  check_language(C)
  if(CMAKE_C_COMPILER)
    enable_language(C)
    find_package(MPI COMPONENTS C)
  endif()
  if(MPI_C_FOUND)
    set(ROCKETSIM_MPI_ENABLED ON)
    message(STATUS "rocketsim: MPI ${MPI_C_VERSION} found, montecarlo built with MPI "
                   "(launcher ${MPIEXEC_EXECUTABLE})")
  else()
    message(STATUS "rocketsim: MPI not found, montecarlo built without MPI "
                   "(install libopenmpi-dev openmpi-bin for mpirun support)")
  endif()
else()
  message(STATUS "rocketsim: ROCKETSIM_MPI=OFF, montecarlo built without MPI")
endif()
if(ROCKETSIM_MPI_ENABLED)
  # Global so that targets in other directories that link rocketsim_montecarlo resolve it.
  set_target_properties(MPI::MPI_C PROPERTIES IMPORTED_GLOBAL TRUE)
  target_link_libraries(rocketsim_montecarlo PRIVATE MPI::MPI_C)
  target_compile_definitions(rocketsim_montecarlo PUBLIC ROCKETSIM_HAVE_MPI)
endif()
# Read by tests/montecarlo (the MPI smoke tests are registered only with MPI). Open MPI's
# mpiexec refuses to run as root (containers, CI) and to start more ranks than cores without
# these flags; other implementations do not know them.
set(mpiexec_test_flags "")
if(ROCKETSIM_MPI_ENABLED AND MPIEXEC_EXECUTABLE)
  execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE mpiexec_version
                  ERROR_QUIET RESULT_VARIABLE mpiexec_rc)
  if(MPI_C_LIBRARY_VERSION_STRING MATCHES "Open MPI" OR mpiexec_version MATCHES "Open MPI|OpenRTE")
    set(mpiexec_test_flags --allow-run-as-root --oversubscribe)
  endif()
endif()
set_property(GLOBAL PROPERTY ROCKETSIM_MPI_ENABLED ${ROCKETSIM_MPI_ENABLED})
set_property(GLOBAL PROPERTY ROCKETSIM_MPIEXEC_TEST_FLAGS "${mpiexec_test_flags}")
