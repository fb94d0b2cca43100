# rocketsim_replay: the FDI on recorded sensor samples (`rocketsim fdi replay`): its
# configuration, its data file, and the replay through the flight's FDI channel code.
add_library(rocketsim_replay STATIC
  config.cpp
  data.cpp
  replay.cpp
)
target_include_directories(rocketsim_replay PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rocketsim_replay PUBLIC rocketsim_scenarios)
target_compile_features(rocketsim_replay PUBLIC cxx_std_20)
