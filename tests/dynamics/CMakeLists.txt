include(${CMAKE_CURRENT_SOURCE_DIR}/environment.cmake OPTIONAL)
# Verification of the truth dynamics: NESC check cases 01/02/06, analytic cases, convergence.
rocketsim_test(test_dynamics_verification
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/test_nesc.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_analytic.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_boosters.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_table_flight.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_mass_table.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_convergence.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_liftoff_impact.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/nesc_csv.cpp
  LIBS rocketsim_scenarios rocketsim_dynamics nlohmann_json::nlohmann_json)
# Aerodynamics: Table3D, wind-axis and 3-D coefficients, reference lengths, damping rates.
rocketsim_test(test_aero
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/test_table3d.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_aero.cpp
  LIBS rocketsim_dynamics rocketsim_alloc_counter)
# Osculating orbital elements <-> inertial state (suite OrbitElements).
rocketsim_test(test_orbit_elements
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/test_orbit_elements.cpp
  LIBS rocketsim_dynamics)
# The CVODE wrapper: closed forms, roots, error paths, handle ownership (suite CvodeIntegrator).
rocketsim_test(test_cvode_integrator
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/test_cvode_integrator.cpp
  LIBS rocketsim_dynamics)
