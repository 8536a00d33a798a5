find_package(GTest REQUIRED)
include(GoogleTest)
# Debian's GTest config exports no gmock target; its libgmock.a sits beside libgtest.a.
if(TARGET GTest::gmock)
  set(DRIVESWEEP_GMOCK GTest::gmock)
else()
  find_library(DRIVESWEEP_GMOCK gmock REQUIRED)
endif()

# What the tests share (tests/support/): closeness with messages, studies written from their
# sections, the problems of bad input, where the reference, test data and studies are, and the
# values the tests compute by hand. Included as "support/NAME.hpp".
file(GLOB DRIVESWEEP_TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(drivesweep_test_support STATIC ${DRIVESWEEP_TEST_SUPPORT_SOURCES})
target_include_directories(drivesweep_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(drivesweep_test_support PUBLIC drivesweep::core GTest::gtest
                      PRIVATE drivesweep_warnings)
target_compile_definitions(drivesweep_test_support PRIVATE
  DRIVESWEEP_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/reference"
  DRIVESWEEP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  DRIVESWEEP_STUDIES_DIR="${PROJECT_SOURCE_DIR}/studies")

file(GLOB DRIVESWEEP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(drivesweep_tests ${DRIVESWEEP_TEST_SOURCES})
set_source_files_properties(portable_exp_test.cpp PROPERTIES COMPILE_OPTIONS "${DRIVESWEEP_NO_PSABI}")
target_link_libraries(drivesweep_tests PRIVATE drivesweep_test_support GTest::gtest_main
                      ${DRIVESWEEP_GMOCK} drivesweep_warnings)
target_include_directories(drivesweep_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
gtest_discover_tests(drivesweep_tests DISCOVERY_TIMEOUT 60)

# Command-line tests: run the real executable and check exit code and output.
include(${CMAKE_CURRENT_SOURCE_DIR}/cli_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/search_cli_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/prune_cli_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/report_cli_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/report_html_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/run_outputs_cli_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/write_target_cli_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/fit_cli_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/init_cli_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/match_cli_tests.cmake)

# No file includes a header of a layer above its own (docs/architecture.md).
add_test(NAME build.includes_go_down_the_layers
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layer_includes_check.cmake)

# No file names a folder outside the repository (tests/stands_alone_check.sh).
add_test(NAME build.repository_stands_alone
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/stands_alone_check.sh ${PROJECT_SOURCE_DIR})

# The AVX2 and AVX-512 builds of the batch kernel share no code with the rest of the program.
if(DRIVESWEEP_X86)
  add_test(NAME build.lane_kernels_share_no_code
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
                   "-DOBJECTS=$<TARGET_OBJECTS:drivesweep_core>"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/lane_objects_check.cmake)
endif()

# Every shipped study gives the same results.csv and results.json under each batch kernel this
# CPU runs (DRIVESWEEP_LANES; tests/lanes_same_results_check.sh).
add_test(NAME lanes.every_kernel_gives_the_same_study_results
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lanes_same_results_check.sh $<TARGET_FILE:drivesweep>
                 ${PROJECT_SOURCE_DIR}/studies)
set_tests_properties(lanes.every_kernel_gives_the_same_study_results PROPERTIES TIMEOUT 600)
# DRIVESWEEP_LANES: a name that is no kernel's is refused for any command, in one line naming the
# kernels this CPU runs; validate shows the kernel in use.
add_test(NAME cli.lanes_unknown_kernel_is_refused
         COMMAND ${CMAKE_COMMAND} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/lanes_unknown_kernel
                 -DEXPECTED_EXIT=2 -DERROR_LINES=1
                 "-DTEXT=error: DRIVESWEEP_LANES=sse9: not a kernel's name; the kernels this CPU runs are baseline"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_case.cmake --
                 $<TARGET_FILE:drivesweep> validate ${PROJECT_SOURCE_DIR}/studies/shear-force.json)
set_tests_properties(cli.lanes_unknown_kernel_is_refused PROPERTIES ENVIRONMENT DRIVESWEEP_LANES=sse9)
add_test(NAME cli.lanes_validate_shows_the_kernel_in_use
         COMMAND ${CMAKE_COMMAND} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/lanes_validate
                 -DEXPECTED_EXIT=0
                 "-DTEXT=Lanes: baseline (DRIVESWEEP_LANES; this CPU has baseline"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_case.cmake --
                 $<TARGET_FILE:drivesweep> validate ${PROJECT_SOURCE_DIR}/studies/shear-force.json)
set_tests_properties(cli.lanes_validate_shows_the_kernel_in_use PROPERTIES
                     ENVIRONMENT DRIVESWEEP_LANES=baseline)

# cmake --install into a temporary prefix, and the installed program runs a shipped study with
# its plots drawn by the installed plot.py (tests/install_check.sh).
add_test(NAME install.installed_program_runs_a_shipped_study
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_check.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR})
set_tests_properties(install.installed_program_runs_a_shipped_study PROPERTIES TIMEOUT 600)

# The bash completion the build wrote, driven as bash drives it (tests/completion_check.sh).
add_test(NAME completion.bash_completes_commands_options_and_names
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/completion_check.sh
                 ${PROJECT_BINARY_DIR}/drivesweep.bash $<TARGET_FILE:drivesweep>)

# cpack -G DEB, dpkg -x into a temporary root, and the unpacked program on the shipped examples
# (tests/package_check.sh). Not for a sanitizer build, whose program needs the sanitizers'
# libraries that the package does not depend on.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  add_test(NAME package.deb_unpacked_runs_a_shipped_study
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_check.sh ${CMAKE_CPACK_COMMAND}
                   ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(package.deb_unpacked_runs_a_shipped_study PROPERTIES TIMEOUT 600)
endif()
