find_package(benchmark REQUIRED)
add_executable(drivesweep_bench model_bench.cpp)
target_link_libraries(drivesweep_bench PRIVATE drivesweep::core benchmark::benchmark drivesweep_warnings)
target_compile_definitions(drivesweep_bench PRIVATE DRIVESWEEP_STUDIES_DIR="${PROJECT_SOURCE_DIR}/studies")
