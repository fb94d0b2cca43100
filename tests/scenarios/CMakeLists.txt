# Scenario loaders (strict validation of YAML input and --set overrides through the key
# declarations) and the declarations themselves.
rocketsim_test(test_scenarios
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_loader.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_aero_loader.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_mass_table_loader.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_hostile_input.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_schema.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_burn_time.cpp
  LIBS rocketsim_scenarios)
add_dependencies(test_scenarios rocketsim)

# The JSON Schema of `rocketsim schema` against the shipped scenarios and campaigns (each
# validates, as given and resolved) and bad files (each is refused), with Debian's
# python3-jsonschema and PyYAML.
add_test(NAME EditorSchema
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_editor_schema.py)
set_tests_properties(EditorSchema PROPERTIES ENVIRONMENT "ROCKETSIM_BINARY=$<TARGET_FILE:rocketsim>" TIMEOUT 300)
