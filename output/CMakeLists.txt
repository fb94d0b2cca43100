# Output writers (CSV, events, KML, JSON) and plot scripts.

# output/plots/compare_runs.py is embedded so that `rocketsim compare` works from any
# directory (plot_run.py for `rocketsim plot` is embedded by apps/CMakeLists.txt).
set(_compare_src ${CMAKE_CURRENT_SOURCE_DIR}/plots/compare_runs.py)
file(READ ${_compare_src} _compare_text)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_compare_src})
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/embedded_compare.cpp.in
"// Generated from output/plots/compare_runs.py by output/CMakeLists.txt. Do not edit.
extern const char* const kCompareScript;
const char* const kCompareScript = R\"rocketsim_py(${_compare_text})rocketsim_py\";
")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/embedded_compare.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/embedded_compare.cpp COPYONLY)

add_library(rocketsim_output STATIC
  writers.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_compare.cpp)
target_include_directories(rocketsim_output PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rocketsim_output PUBLIC nlohmann_json::nlohmann_json)
