# The plot script is embedded so that `rocketsim plot` works from any directory.
set(_plot_src ${PROJECT_SOURCE_DIR}/output/plots/plot_run.py)
file(READ ${_plot_src} _plot_text)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_plot_src})
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/embedded_plot.cpp.in
"// Generated from output/plots/plot_run.py by apps/CMakeLists.txt. Do not edit.
extern const char* const kPlotScript;
const char* const kPlotScript = R\"rocketsim_py(${_plot_text})rocketsim_py\";
")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/embedded_plot.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/embedded_plot.cpp COPYONLY)

set(_mcplot_src ${PROJECT_SOURCE_DIR}/output/plots/plot_montecarlo.py)
file(READ ${_mcplot_src} _mcplot_text)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_mcplot_src})
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/embedded_mcplot.cpp.in
"// Generated from output/plots/plot_montecarlo.py by apps/CMakeLists.txt. Do not edit.
extern const char* const kMonteCarloPlotScript;
const char* const kMonteCarloPlotScript = R\"rocketsim_py(${_mcplot_text})rocketsim_py\";
")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/embedded_mcplot.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/embedded_mcplot.cpp COPYONLY)

add_executable(rocketsim main.cpp montecarlo_cmd.cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_plot.cpp
               ${CMAKE_CURRENT_BINARY_DIR}/embedded_mcplot.cpp)
target_link_libraries(rocketsim PRIVATE rocketsim_scenarios rocketsim_montecarlo)
target_include_directories(rocketsim PRIVATE ${PROJECT_SOURCE_DIR})
if(TARGET CLI11::CLI11)
  target_link_libraries(rocketsim PRIVATE CLI11::CLI11)
endif()
target_compile_definitions(rocketsim PRIVATE ROCKETSIM_VERSION="${PROJECT_VERSION}")
