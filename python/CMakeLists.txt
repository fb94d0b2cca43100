# The Python module `rocketsim` (pybind11, Debian's python3-pybind11 / pybind11-dev and
# python3-numpy for Debian's /usr/bin/python3). Built into ${PROJECT_BINARY_DIR}/python:
#   PYTHONPATH=build/python /usr/bin/python3 -c "import rocketsim"
set(_pkg ${PROJECT_BINARY_DIR}/python/rocketsim)
pybind11_add_module(_rocketsim rocketsim_module.cpp)
target_link_libraries(_rocketsim PRIVATE rocketsim_montecarlo)
target_include_directories(_rocketsim PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(_rocketsim PRIVATE rocketsim_montecarlo)
# The program string of campaign.json, as the command line writes it (so that either can
# --resume the other's campaign).
target_compile_definitions(_rocketsim PRIVATE ROCKETSIM_VERSION="${PROJECT_VERSION}"
  ROCKETSIM_SUNDIALS="SUNDIALS ${SUNDIALS_VERSION}, ${ROCKETSIM_SUNDIALS_BUILD}")
set_target_properties(_rocketsim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${_pkg})
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/rocketsim/__init__.py ${_pkg}/__init__.py COPYONLY)

include(GNUInstallDirs)
set(ROCKETSIM_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where cmake --install puts the Python package (relative to the prefix)")
install(TARGETS _rocketsim LIBRARY DESTINATION ${ROCKETSIM_PYTHON_INSTALL_DIR}/rocketsim)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/rocketsim/__init__.py DESTINATION ${ROCKETSIM_PYTHON_INSTALL_DIR}/rocketsim)
