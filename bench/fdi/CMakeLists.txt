# One FDI tick for a gyro channel and an accelerometer channel (n = 6, compensation on),
# with heap allocations counted by a replaced global operator new.
add_executable(bench_fdi bench_fdi.cpp)
target_link_libraries(bench_fdi PRIVATE rocketsim_fdi benchmark::benchmark rocketsim_alloc_counter)
target_include_directories(bench_fdi PRIVATE ${PROJECT_SOURCE_DIR}/tests/fdi)
