# libFuzzer targets (DRIVESWEEP_BUILD_FUZZERS, clang only). The top level instruments every
# target with -fsanitize=fuzzer-no-link,address,undefined; these add libFuzzer's main. Run them
# with scripts/fuzz.
foreach(target study_loader_fuzz template_reader_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE drivesweep::core drivesweep_warnings)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
