# Runs `drivesweep run STUDY` pruned and with --no-prune and checks that both give the same
# exit code and byte-identical results.json, results.csv and report.md, and the same console
# output (up to the output folder's name); `cmake -P` script, one ctest case per study.
#
#   cmake -DDRIVESWEEP=/path/to/drivesweep -DSTUDY=study.json -DWORK_DIR=dir
#         [-DEXPECTED_EXIT=0] [-DJOBS=n] -P prune_cli_compare.cmake
#
# WORK_DIR is emptied first; the runs write WORK_DIR/pruned and WORK_DIR/plain. JOBS, when set,
# is passed as --jobs to the pruned run only (results never depend on the number of threads).

cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/check_script.cmake)

check_script_requires(DRIVESWEEP STUDY WORK_DIR)
if(NOT DEFINED EXPECTED_EXIT)
  set(EXPECTED_EXIT 0)
endif()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")


set(pruned_args "")
if(DEFINED JOBS)
  set(pruned_args --jobs ${JOBS})
endif()

foreach(run pruned plain)
  if(run STREQUAL "plain")
    set(args run "${STUDY}" --quiet --no-prune --out plain)
  else()
    set(args run "${STUDY}" --quiet ${pruned_args} --out pruned)
  endif()
  execute_process(
    COMMAND "${DRIVESWEEP}" ${args}
    WORKING_DIRECTORY "${WORK_DIR}"
    RESULT_VARIABLE exit_${run}
    OUTPUT_VARIABLE out_${run}
    ERROR_VARIABLE err_${run}
    TIMEOUT 600)
  if(NOT exit_${run} STREQUAL EXPECTED_EXIT)
    fail("${run} run: exit code ${exit_${run}}, expected ${EXPECTED_EXIT}")
  endif()
  # The output folder is named in the console output; the rest must be identical.
  string(REPLACE "${run}/" "OUT/" out_${run} "${out_${run}}")
endforeach()

foreach(f results.json results.csv report.md)
  set(a "${WORK_DIR}/plain/${f}")
  set(b "${WORK_DIR}/pruned/${f}")
  if(NOT EXISTS "${a}" OR NOT EXISTS "${b}")
    fail("${f} was not written by both runs")
    continue()
  endif()
  file(SHA256 "${a}" hash_a)
  file(SHA256 "${b}" hash_b)
  if(NOT hash_a STREQUAL hash_b)
    fail("pruned/${f} differs from plain/${f} (run: diff ${a} ${b})")
  endif()
endforeach()
if(NOT out_plain STREQUAL out_pruned)
  fail("stdout differs\n--- --no-prune:\n${out_plain}\n--- pruned:\n${out_pruned}")
endif()
if(NOT err_plain STREQUAL err_pruned)
  fail("stderr differs\n--- --no-prune:\n${err_plain}\n--- pruned:\n${err_pruned}")
endif()

if(NOT failures STREQUAL "")
  message(FATAL_ERROR "pruned and --no-prune runs of ${STUDY} disagree\n"
                      "in: ${WORK_DIR}\n"
                      "--- failed checks:\n${failures}")
endif()
