# Truth world: Earth, gravity, atmosphere, wind, vehicle, 6-DOF equations, CVODE wrapper.
set(ROCKETSIM_ENV_SOURCES "")
include(${CMAKE_CURRENT_SOURCE_DIR}/environment.cmake OPTIONAL)
set(ROCKETSIM_DYNAMICS_CORE_SOURCES
  cvode_integrator.cpp
  vehicle.cpp
  aero.cpp
  mass_properties.cpp
  dispersions.cpp
  rocket_model.cpp
  truth_simulation.cpp
  orbit_elements.cpp)
if(ROCKETSIM_ENV_SOURCES OR ROCKETSIM_DYNAMICS_CORE_SOURCES)
  add_library(rocketsim_dynamics STATIC ${ROCKETSIM_ENV_SOURCES} ${ROCKETSIM_DYNAMICS_CORE_SOURCES})
  target_include_directories(rocketsim_dynamics PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(rocketsim_dynamics PUBLIC Eigen3::Eigen GeographicLib::GeographicLib
                        SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                        SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared
                        SUNDIALS::sunnonlinsolfixedpoint_shared SUNDIALS::sunnonlinsolnewton_shared)
else()
  add_library(rocketsim_dynamics INTERFACE)
endif()
