# Flight software: guidance (attitude programmes), the attitude autopilot, strapdown
# navigation and the onboard dynamics model.
add_library(rocketsim_gnc STATIC
  guidance.cpp
  orbit_guidance.cpp
  autopilot.cpp
  onboard_model.cpp
  navigation.cpp)
target_include_directories(rocketsim_gnc PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rocketsim_gnc PUBLIC rocketsim_dynamics)
