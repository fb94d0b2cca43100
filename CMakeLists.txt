cmake_minimum_required(VERSION 3.20)
project(rocketsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROCKETSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROCKETSIM_BUILD_TESTS "Build the tests" ON)
option(ROCKETSIM_BUILD_BENCH "Build the benchmarks" ON)
# The Python module (python/): on when Debian's pybind11 and NumPy for /usr/bin/python3 are
# found; not with the sanitizers (the interpreter would need the sanitizer runtimes preloaded).
option(ROCKETSIM_PYTHON "Build the Python module rocketsim (pybind11)" ON)
# libFuzzer build of the input fuzzer (clang only; scripts/fuzz.sh sets it up).
option(ROCKETSIM_FUZZ "Build the libFuzzer target fuzz/fuzz_input (needs clang)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
set(_rocketsim_python OFF)
if(ROCKETSIM_PYTHON AND NOT ROCKETSIM_SANITIZE AND NOT ROCKETSIM_FUZZ)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
  find_package(pybind11 CONFIG QUIET)
  if(Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND)
    set(_rocketsim_python ON)
    # The libraries go into a shared module too. Without semantic interposition the
    # compiler still inlines and calls directly as in a plain executable.
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    add_compile_options(-fno-semantic-interposition)
    message(STATUS "Python module: on (${Python3_EXECUTABLE}, pybind11 ${pybind11_VERSION})")
  else()
    message(STATUS "Python module: off (needs pybind11-dev, python3-dev, python3-numpy)")
  endif()
endif()
if(ROCKETSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ROCKETSIM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for libFuzzer everywhere
endif()

# Dependencies (all from Debian 12; scripts/install_deps.sh installs them).
# SUNDIALS: the -O2 build of Debian's own source package in .deps/sundials/ when
# scripts/build_sundials.sh has made it (Debian's binary libraries are unoptimised and
# CVODE's per-step work dominates a flight), else the system package (also with
# -DROCKETSIM_SYSTEM_SUNDIALS=ON). -DSUNDIALS_DIR=... outside /usr chooses another.
option(ROCKETSIM_SYSTEM_SUNDIALS "Use the system SUNDIALS even if .deps/sundials exists" OFF)
set(_rocketsim_sundials_local "${PROJECT_SOURCE_DIR}/.deps/sundials/lib/cmake/sundials")
if(NOT ROCKETSIM_SYSTEM_SUNDIALS AND (NOT SUNDIALS_DIR OR SUNDIALS_DIR MATCHES "^/usr/")
   AND EXISTS "${_rocketsim_sundials_local}/SUNDIALSConfig.cmake")
  set(SUNDIALS_DIR "${_rocketsim_sundials_local}" CACHE PATH "SUNDIALS CMake package" FORCE)
endif()
if(ROCKETSIM_SYSTEM_SUNDIALS AND SUNDIALS_DIR STREQUAL _rocketsim_sundials_local)
  unset(SUNDIALS_DIR CACHE)
endif()
find_package(SUNDIALS 6 REQUIRED)
if(SUNDIALS_DIR STREQUAL _rocketsim_sundials_local OR SUNDIALS_DIR STREQUAL "${_rocketsim_sundials_local}")
  set(ROCKETSIM_SUNDIALS_BUILD "optimised build in .deps/sundials")
  message(STATUS "SUNDIALS ${SUNDIALS_VERSION}: the optimised (-O2) build in .deps/sundials")
elseif(SUNDIALS_DIR MATCHES "^/usr/")
  set(ROCKETSIM_SUNDIALS_BUILD "system package")
  message(STATUS "SUNDIALS ${SUNDIALS_VERSION}: the system package (Debian's libraries are "
                 "built without optimisation; scripts/build_sundials.sh makes a faster build)")
else()
  set(ROCKETSIM_SUNDIALS_BUILD "${SUNDIALS_DIR}")
  message(STATUS "SUNDIALS ${SUNDIALS_VERSION}: from ${SUNDIALS_DIR}")
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 QUIET CONFIG)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)  # libfmt-dev: the campaign tables
find_package(Boost 1.74 REQUIRED)

add_library(GeographicLib::GeographicLib INTERFACE IMPORTED)
set_target_properties(GeographicLib::GeographicLib PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${GeographicLib_INCLUDE_DIRS}"
  INTERFACE_LINK_LIBRARIES "${GeographicLib_LIBRARIES}")

# rocketsim_embed_text(SYMBOL FILE OUT_CPP): writes OUT_CPP defining
# `const char* const SYMBOL` with FILE's text (re-configured when FILE changes), so that
# scripts such as the plot scripts work from any directory.
function(rocketsim_embed_text symbol file out)
  file(READ ${file} _text)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(RELATIVE_PATH _rel ${PROJECT_SOURCE_DIR} ${file})
  file(WRITE ${out}.in "// Generated from ${_rel} by rocketsim_embed_text (CMakeLists.txt). Do not edit.
extern const char* const ${symbol};
const char* const ${symbol} = R\"rocketsim_text(${_text})rocketsim_text\";
")
  configure_file(${out}.in ${out} COPYONLY)
endfunction()

add_subdirectory(dynamics)
add_subdirectory(sensors)
add_subdirectory(fdi)
add_subdirectory(gnc)
add_subdirectory(output)
add_subdirectory(flight)
add_subdirectory(input)
add_subdirectory(scenarios)
add_subdirectory(montecarlo)
add_subdirectory(replay)
add_subdirectory(apps)
if(_rocketsim_python)
  add_subdirectory(python)
endif()
# cmake --install also puts the licence, the README and the manual under share/doc/rocketsim.
include(GNUInstallDirs)
install(FILES LICENSE README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)

if(ROCKETSIM_BUILD_TESTS OR ROCKETSIM_BUILD_BENCH)
  add_subdirectory(tests/support)
endif()
if(ROCKETSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
add_subdirectory(fuzz)
if(ROCKETSIM_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
