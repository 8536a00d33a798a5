find_package(benchmark REQUIRED)
add_executable(drivesweep_bench model_bench.cpp)
set_source_files_properties(model_bench.cpp PROPERTIES COMPILE_OPTIONS "${DRIVESWEEP_NO_PSABI}")
target_link_libraries(drivesweep_bench PRIVATE drivesweep::core benchmark::benchmark drivesweep_warnings)
target_compile_definitions(drivesweep_bench PRIVATE DRIVESWEEP_STUDIES_DIR="${PROJECT_SOURCE_DIR}/studies")

# The match model's cost against a physical sprint's (docs/match-model.md).
add_executable(drivesweep_match_bench match_bench.cpp)
target_link_libraries(drivesweep_match_bench PRIVATE drivesweep::core benchmark::benchmark drivesweep_warnings)
