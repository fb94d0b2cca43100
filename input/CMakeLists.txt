# Strict, line-aware reading of YAML input files through key declarations: errors that name
# file, line, key and rule; overrides (--set, a campaign's configurations) with their sources.
add_library(rocketsim_input STATIC
  yaml_reader.cpp
  key_decl.cpp)
target_include_directories(rocketsim_input PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rocketsim_input PUBLIC yaml-cpp nlohmann_json::nlohmann_json Eigen3::Eigen)
