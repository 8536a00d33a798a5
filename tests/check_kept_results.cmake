# A failed run leaves the results of an earlier run in its folder byte for byte as they were;
# `cmake -P` script, one ctest case per failing command (tests/run_outputs_cli_tests.cmake).
#
#   cmake -DDRIVESWEEP=exe -DWORK_DIR=dir -DGOOD_STUDY=study.json -DEXPECTED_EXIT=2
#         -DFAILING_ARGS="run;bad.json;--out;out;--quiet" [-DFRAGMENT=text]
#         [-DFILE_SIZE_LIMIT_KB=n -DBASH=bash [-DXFSZ_DEFAULT=ON]] -P check_kept_results.cmake
#
# In a fresh WORK_DIR: `run GOOD_STUDY --out out --quiet` (must exit 0), the SHA256 of every
# file in out/, then drivesweep FAILING_ARGS (in WORK_DIR): it must exit EXPECTED_EXIT, print
# FRAGMENT, and leave out/ holding the same files with the same bytes (no temporary file).
# FILE_SIZE_LIMIT_KB runs the failing command under `ulimit -f` with SIGXFSZ ignored: a write
# past the limit fails (EFBIG) as a write to a full disk does (ENOSPC). With XFSZ_DEFAULT the
# shell leaves SIGXFSZ at its default (it kills a process that does not ignore it).

cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/check_script.cmake)
check_script_requires(DRIVESWEEP WORK_DIR GOOD_STUDY EXPECTED_EXIT FAILING_ARGS)

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

execute_process(COMMAND "${DRIVESWEEP}" run "${GOOD_STUDY}" --out out --quiet
                WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE code
                OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT code STREQUAL "0")
  message(FATAL_ERROR "the earlier run of ${GOOD_STUDY} exited ${code}, not 0\n${out}${err}")
endif()

function(snapshot var)
  file(GLOB_RECURSE files LIST_DIRECTORIES true RELATIVE "${WORK_DIR}/out" "${WORK_DIR}/out/*")
  list(SORT files)
  set(lines "")
  foreach(f IN LISTS files)
    if(IS_DIRECTORY "${WORK_DIR}/out/${f}")
      string(APPEND lines "${f}/\n")
    else()
      file(SHA256 "${WORK_DIR}/out/${f}" hash)
      string(APPEND lines "${f} ${hash}\n")
    endif()
  endforeach()
  set(${var} "${lines}" PARENT_SCOPE)
endfunction()

snapshot(before)
if(before STREQUAL "")
  message(FATAL_ERROR "the earlier run wrote nothing into out/")
endif()

set(command "${DRIVESWEEP}" ${FAILING_ARGS})
if(DEFINED FILE_SIZE_LIMIT_KB)
  # && rather than ; : a ; would split the list when ${command} is expanded.
  set(ignore_xfsz "trap '' XFSZ && ")
  if(XFSZ_DEFAULT)
    set(ignore_xfsz "")
  endif()
  set(command "${BASH}" -c "${ignore_xfsz}ulimit -f ${FILE_SIZE_LIMIT_KB} && exec \"\$@\""
              limited ${command})
endif()
execute_process(COMMAND ${command}
                WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE code
                OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT code STREQUAL EXPECTED_EXIT)
  fail("exit code ${code}, expected ${EXPECTED_EXIT}")
endif()
if(DEFINED FRAGMENT)
  string(FIND "${out}${err}" "${FRAGMENT}" at)
  if(at EQUAL -1)
    fail("the output does not contain: ${FRAGMENT}")
  endif()
endif()
snapshot(after)
if(NOT after STREQUAL before)
  string(APPEND failures "  - out/ changed\n--- before:\n${before}--- after:\n${after}")
endif()

if(NOT failures STREQUAL "")
  string(REPLACE ";" " " shown "${FAILING_ARGS}")
  message(FATAL_ERROR "a failed run touched the earlier results\n"
                      "command: drivesweep ${shown}\nin: ${WORK_DIR}\n"
                      "--- stdout:\n${out}\n--- stderr:\n${err}\n--- failed checks:\n${failures}")
endif()
message(STATUS "out/ unchanged:\n${after}")
