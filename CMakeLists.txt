cmake_minimum_required(VERSION 3.25)
project(drivesweep VERSION 0.1.0 LANGUAGES CXX)

option(DRIVESWEEP_BUILD_TESTS "Build the test suite" ON)
option(DRIVESWEEP_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" OFF)
option(DRIVESWEEP_BUILD_FUZZERS "Build the libFuzzer targets (needs clang; instruments every target)"
       OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(nlohmann_json 3.10 REQUIRED CONFIG)
find_package(CLI11 2.1 REQUIRED CONFIG)
# Debian ships two NLopt configs; the C++ build (nlopt_cxx) is the one the -cxx-dev package adds.
find_package(NLopt REQUIRED CONFIG NAMES NLopt PATH_SUFFIXES nlopt_cxx nlopt)
find_package(Threads REQUIRED)
if(TARGET NLopt::nlopt_cxx)
  set(DRIVESWEEP_NLOPT_TARGET NLopt::nlopt_cxx)
else()
  set(DRIVESWEEP_NLOPT_TARGET NLopt::nlopt)
endif()

# The fuzz tree (scripts/fuzz, build/fuzz): every target, the library included, gets the
# sanitizers and libFuzzer's coverage instrumentation; fuzz/ links the libFuzzer driver.
if(DRIVESWEEP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DRIVESWEEP_BUILD_FUZZERS needs clang (libFuzzer), not "
                        "${CMAKE_CXX_COMPILER_ID}: configure a fresh build directory with "
                        "CXX=clang++, or run scripts/fuzz")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# No fused multiply-add unless the source writes one: the scalar model and its vectorised batch
# form must round alike on every instruction set, and results must not change with -march.
add_compile_options(-ffp-contract=off)

# Warnings for the project's own code only; not exported to users of the library.
add_library(drivesweep_warnings INTERFACE)
target_compile_options(drivesweep_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
  # GCC 12 at -O2 flags `"literal" + std::string` with a false -Wrestrict (GCC bug 105329).
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)

file(GLOB_RECURSE DRIVESWEEP_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/model/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/study/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sweep/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/report/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/search/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/fit/*.cpp)
# The batch evaluator's kernel has one build per instruction set (src/model/metrics_lanes_*.cpp);
# compute_metrics_batch runs the fastest the CPU supports. Off x86-64 only the baseline is built.
set(DRIVESWEEP_X86 OFF)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(DRIVESWEEP_X86 ON)
else()
  list(FILTER DRIVESWEEP_CORE_SOURCES EXCLUDE REGEX "metrics_lanes_avx")
endif()
add_library(drivesweep_core STATIC ${DRIVESWEEP_CORE_SOURCES})
# For the files that include include/drivesweep/model/detail/lanes.hpp (the kernel, and through
# portable_exp.hpp and the shared formulas both models' exact motion, the physical curve and its
# sprint integrals, their tests and benchmark): lanes.hpp passes eight-double vectors by value
# between inline functions, never across an ABI boundary, and GCC and Clang note that their ABI
# differs with and without AVX-512.
set(DRIVESWEEP_NO_PSABI "$<$<CXX_COMPILER_ID:GNU,Clang>:-Wno-psabi>")
set_source_files_properties(src/model/exact_motion.cpp src/model/physical_motion.cpp
                            src/model/physical_curve.cpp src/model/sprint_integrals.cpp
                            PROPERTIES COMPILE_OPTIONS "${DRIVESWEEP_NO_PSABI}")
# The kernels hold their lanes in native registers (detail/native_lanes.hpp): GCC's note that a
# vector operation is lowered piecewise, or lane by lane, is an error in them, on x86-64 and
# aarch64 (elsewhere the baseline's 128-bit vectors are the compiler's to lower).
set(DRIVESWEEP_LANE_KERNEL_OPTIONS "${DRIVESWEEP_NO_PSABI}")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND
   (DRIVESWEEP_X86 OR CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64|ARM64)$"))
  list(APPEND DRIVESWEEP_LANE_KERNEL_OPTIONS "-Werror=vector-operation-performance")
endif()
set_source_files_properties(src/model/metrics_lanes_baseline.cpp PROPERTIES COMPILE_OPTIONS
                            "${DRIVESWEEP_LANE_KERNEL_OPTIONS}")
if(DRIVESWEEP_X86)
  target_compile_definitions(drivesweep_core PRIVATE DRIVESWEEP_LANE_KERNELS_X86=1)
  set_source_files_properties(src/model/metrics_lanes_avx2.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx2;${DRIVESWEEP_LANE_KERNEL_OPTIONS}")
  set_source_files_properties(src/model/metrics_lanes_avx512.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx512f;-mavx512dq;-mavx512bw;-mavx512vl;-mavx512cd;${DRIVESWEEP_LANE_KERNEL_OPTIONS}")
endif()
add_library(drivesweep::core ALIAS drivesweep_core)
target_include_directories(drivesweep_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(drivesweep_core PUBLIC cxx_std_20)
target_compile_definitions(drivesweep_core PUBLIC DRIVESWEEP_VERSION="${PROJECT_VERSION}")
# Where `drivesweep run` finds scripts/plot.py when no installed copy is beside it.
target_compile_definitions(drivesweep_core PRIVATE DRIVESWEEP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(drivesweep_core
  PUBLIC nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE ${DRIVESWEEP_NLOPT_TARGET} drivesweep_warnings)

file(GLOB DRIVESWEEP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(drivesweep ${DRIVESWEEP_CLI_SOURCES})
target_link_libraries(drivesweep PRIVATE drivesweep::core CLI11::CLI11 drivesweep_warnings)
target_include_directories(drivesweep PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

# The man page, written from the help text (cmake/man_page.cmake).
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/drivesweep.1
  COMMAND ${CMAKE_COMMAND} -DDRIVESWEEP=$<TARGET_FILE:drivesweep> -DVERSION=${PROJECT_VERSION}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/drivesweep.1 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/man_page.cmake
  DEPENDS drivesweep ${CMAKE_CURRENT_SOURCE_DIR}/cmake/man_page.cmake
          ${CMAKE_CURRENT_SOURCE_DIR}/cmake/help_text.cmake
          ${CMAKE_CURRENT_SOURCE_DIR}/cmake/man_page_sections.roff
  COMMENT "Writing the man page drivesweep.1 from drivesweep's help")
add_custom_target(drivesweep_man_page ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/drivesweep.1)

# The bash completion, written from the program's help and lists (cmake/bash_completion.cmake).
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/drivesweep.bash
  COMMAND ${CMAKE_COMMAND} -DDRIVESWEEP=$<TARGET_FILE:drivesweep>
          -DDRIVESWEEP_VERSION=${PROJECT_VERSION}
          -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/cmake/drivesweep.bash.in
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/drivesweep.bash
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/bash_completion.cmake
  DEPENDS drivesweep ${CMAKE_CURRENT_SOURCE_DIR}/cmake/bash_completion.cmake
          ${CMAKE_CURRENT_SOURCE_DIR}/cmake/help_text.cmake
          ${CMAKE_CURRENT_SOURCE_DIR}/cmake/drivesweep.bash.in
  COMMENT "Writing the bash completion drivesweep.bash from drivesweep's help and lists")
add_custom_target(drivesweep_bash_completion ALL
                  DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/drivesweep.bash)

# cmake --install: the program, plot.py where the installed program looks for it
# (<bin>/../share/drivesweep, src/report/plot_runner.cpp), the schema, the studies and their
# example logs and the calculator's template as examples, the parts files, the man page and the
# bash completion.
include(GNUInstallDirs)
install(TARGETS drivesweep RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS scripts/plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/drivesweep)
install(FILES schema/study.schema.json DESTINATION ${CMAKE_INSTALL_DATADIR}/drivesweep)
install(DIRECTORY studies/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples FILES_MATCHING PATTERN "*.json"
        PATTERN "*.csv")
# The old calculator's input template as an example for `simulate` and `import` (the tests' copy).
install(FILES tests/data/reference/DrivetrainInputTemplate.txt
        DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)
# The parts files beside the examples, where a study's "../parts/..." finds them.
install(DIRECTORY parts/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/parts FILES_MATCHING PATTERN "*.json")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/drivesweep.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
# Where bash-completion loads a command's completion from when it is first completed.
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/drivesweep.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME drivesweep)
include(cmake/package.cmake)

if(DRIVESWEEP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DRIVESWEEP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(DRIVESWEEP_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
