# Output writers (CSV, events, KML, JSON, run ids). The plot scripts (top-level plots/) are
# embedded into the command line by apps/CMakeLists.txt.
add_library(rocketsim_output STATIC
  csv_writer.cpp
  writers.cpp
  run_id.cpp)
target_include_directories(rocketsim_output PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rocketsim_output PUBLIC nlohmann_json::nlohmann_json)
find_package(Threads REQUIRED)
target_link_libraries(rocketsim_output PUBLIC Threads::Threads)
target_link_libraries(rocketsim_output PRIVATE Boost::boost)
target_compile_definitions(rocketsim_output PRIVATE ROCKETSIM_VERSION="${PROJECT_VERSION}")
