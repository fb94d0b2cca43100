# The Python module (pytest, Debian's python3-pytest) against the command line.
add_test(NAME PythonModule
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(PythonModule PROPERTIES
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ROCKETSIM_BINARY=$<TARGET_FILE:rocketsim>;ROCKETSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg"
  TIMEOUT 600)
