# rocketsim_fdi: parity matrix, GLT detection/isolation, Kalman parity compensation,
# reconfiguration. Depends on nothing else in the project.
add_library(rocketsim_fdi STATIC
  parity.cpp
  glt.cpp
  compensator.cpp
  channel.cpp
  design.cpp
  model_residuals.cpp
)
target_include_directories(rocketsim_fdi PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rocketsim_fdi PUBLIC Eigen3::Eigen Boost::headers)
target_compile_features(rocketsim_fdi PUBLIC cxx_std_20)
