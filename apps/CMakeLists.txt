# The plot scripts and the helper modules they import are embedded so that `rocketsim plot`
# and `compare` work from any directory (apps/python_scripts.cpp feeds the modules first).
set(_scripts kPlotScript plot_run kCompareScript compare_runs kMonteCarloPlotScript plot_montecarlo
             kPlotCommonModule plot_common kPlotRunHelpersModule plot_run_helpers
             kPlotRunTrajectoryModule plot_run_trajectory kPlotRunFdiModule plot_run_fdi
             kPlotRunZoomModule plot_run_zoom)
set(_embedded "")
while(_scripts)
  list(POP_FRONT _scripts _symbol _name)
  rocketsim_embed_text(${_symbol} ${PROJECT_SOURCE_DIR}/plots/${_name}.py
                       ${CMAKE_CURRENT_BINARY_DIR}/embedded_${_name}.cpp)
  list(APPEND _embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_${_name}.cpp)
endwhile()

add_executable(rocketsim main.cpp check_cmd.cpp fdi_cmd.cpp montecarlo_cmd.cpp python_scripts.cpp stop_signals.cpp
  schema_cmd.cpp ${_embedded})
target_link_libraries(rocketsim PRIVATE rocketsim_scenarios rocketsim_montecarlo rocketsim_replay)
target_include_directories(rocketsim PRIVATE ${PROJECT_SOURCE_DIR})
if(TARGET CLI11::CLI11)
  target_link_libraries(rocketsim PRIVATE CLI11::CLI11)
endif()
target_compile_definitions(rocketsim PRIVATE ROCKETSIM_VERSION="${PROJECT_VERSION}"
  ROCKETSIM_SUNDIALS="SUNDIALS ${SUNDIALS_VERSION}, ${ROCKETSIM_SUNDIALS_BUILD}")

# cmake --install: the binary, and the plot scripts beside the shipped scenarios (the binary
# embeds both; the installed copies are for reading and for running the scripts directly).
include(GNUInstallDirs)
install(TARGETS rocketsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/plots/plot_run.py ${PROJECT_SOURCE_DIR}/plots/compare_runs.py
              ${PROJECT_SOURCE_DIR}/plots/plot_montecarlo.py
              ${PROJECT_SOURCE_DIR}/plots/plot_common.py
              ${PROJECT_SOURCE_DIR}/plots/plot_run_helpers.py
              ${PROJECT_SOURCE_DIR}/plots/plot_run_trajectory.py
              ${PROJECT_SOURCE_DIR}/plots/plot_run_fdi.py
              ${PROJECT_SOURCE_DIR}/plots/plot_run_zoom.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/rocketsim/plots)
