# Shared by tests and benchmarks: the heap-allocation counter (alloc_counter.h). An object
# library, so its replacement operator new is always linked into the executable.
add_library(rocketsim_alloc_counter OBJECT alloc_counter.cpp)
target_include_directories(rocketsim_alloc_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
