find_package(benchmark REQUIRED)
add_executable(drivesweep_bench model_bench.cpp)
target_link_libraries(drivesweep_bench PRIVATE drivesweep::core benchmark::benchmark drivesweep_warnings)
