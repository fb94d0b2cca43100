# Benchmarks: Google Benchmark micro-benchmarks and whole-flight timing.
# Build with the project (Release); run them by hand, see bench/README.md.
foreach(sub dynamics sensors fdi gnc montecarlo)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
