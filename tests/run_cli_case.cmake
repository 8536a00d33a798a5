# Runs one drivesweep command and checks what it did; `cmake -P` script, one ctest case per run.
#
#   cmake -DCASE_FILE=case.cmake [-DDRIVESWEEP=/path/to/drivesweep] -P run_cli_case.cmake
#   cmake -DWORK_DIR=dir -DEXPECTED_EXIT=2 -DEXPECT=regex [-DREJECT=regex] [-DABSENT=a;b]
#         [-DTEXT=fragment] [-DPRESENT=a;b] -P run_cli_case.cmake -- COMMAND ARG...
#
# CASE_FILE (written by cli_tests.cmake from tests/data/bad/cases.cmake) sets:
#   COMMAND_ARGS      the arguments; run after ${DRIVESWEEP} when DRIVESWEEP is set, else the
#                     whole command (then given after `--` without a CASE_FILE)
#   EXPECTED_EXIT     the exit code (a crash is reported as a text by execute_process: fails)
#   WORK_DIR          the case's own folder, emptied first; the command runs there, relative
#                     paths below are relative to it
#   EXPECT_COUNT, EXPECT_<i>              regexes that must match stdout + stderr
#   TEXT_COUNT, TEXT_<i>                  literal fragments that must appear in stdout + stderr
#   REJECT_COUNT, REJECT_<i>              regexes that must not match stdout + stderr
#   ABSENT            files that must not exist afterwards ("nothing written")
#   PRESENT           files that must exist afterwards
#   FILE_MATCH_COUNT, FILE_MATCH_FILE_<i>, FILE_MATCH_REGEX_<i>
#                     a file that must exist and whose content must match the regex
#   TOUCH_COUNT, TOUCH_FILE_<i>, TOUCH_TEXT_<i>
#                     files created before the command runs; they must be unchanged after it
#                     when the command fails (no output file is replaced or half-written)
#   SAME_OUTPUT_AS    arguments of a second run whose stdout must equal the first's
#   VARIANTS, IDENTICAL
#                     run the command once per variant ("@VARIANT@" in the arguments replaced
#                     by it), check each run, then the IDENTICAL files (paths with "@VARIANT@")
#                     must be byte-identical across the runs (SHA256)
#   ERROR_LINES       for exit 2 or 3: how many "error: " lines stderr must have
#   CHECK_ERROR_FORMAT  ON (default for exit 2 and 3): stdout empty, stderr non-empty and every line
#                     starts with "error: ", and the folder holds nothing new afterwards
#
# Regexes are CMake regexes matched against the whole text (`.` also matches a newline).

cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/check_script.cmake)

if(DEFINED CASE_FILE)
  include(${CASE_FILE})
else()
  # Standalone use: the command follows `--`; single-regex -D options.
  set(COMMAND_ARGS "")
  set(after_dashes OFF)
  math(EXPR last "${CMAKE_ARGC} - 1")
  foreach(i RANGE ${last})
    if(after_dashes)
      list(APPEND COMMAND_ARGS "${CMAKE_ARGV${i}}")
    elseif(CMAKE_ARGV${i} STREQUAL "--")
      set(after_dashes ON)
    endif()
  endforeach()
  foreach(kind EXPECT TEXT REJECT)
    if(DEFINED ${kind} AND NOT DEFINED ${kind}_COUNT)
      set(${kind}_COUNT 1)
      set(${kind}_1 "${${kind}}")
    endif()
  endforeach()
endif()


check_script_requires(WORK_DIR EXPECTED_EXIT)
foreach(kind EXPECT TEXT REJECT FILE_MATCH TOUCH)
  if(NOT DEFINED ${kind}_COUNT)
    set(${kind}_COUNT 0)
  endif()
endforeach()
if(NOT DEFINED CHECK_ERROR_FORMAT)
  if(EXPECTED_EXIT STREQUAL "2" OR EXPECTED_EXIT STREQUAL "3")
    set(CHECK_ERROR_FORMAT ON)
  else()
    set(CHECK_ERROR_FORMAT OFF)
  endif()
endif()

if(DEFINED DRIVESWEEP)
  set(command "${DRIVESWEEP}" ${COMMAND_ARGS})
else()
  set(command ${COMMAND_ARGS})
endif()
if(NOT command)
  message(FATAL_ERROR "run_cli_case.cmake: no command")
endif()

# A fresh folder per case: cases never share outputs and may run in parallel.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
if(TOUCH_COUNT GREATER 0)
  foreach(i RANGE 1 ${TOUCH_COUNT})
    file(WRITE "${WORK_DIR}/${TOUCH_FILE_${i}}" "${TOUCH_TEXT_${i}}")
  endforeach()
endif()
file(GLOB_RECURSE entries_before LIST_DIRECTORIES true RELATIVE "${WORK_DIR}" "${WORK_DIR}/*")

# With VARIANTS the command runs once per variant, "@VARIANT@" in its arguments replaced; every
# run is checked, and the IDENTICAL files (also with "@VARIANT@") must be byte-identical.
if(NOT DEFINED VARIANTS)
  set(VARIANTS "")
  set(runs "-")
else()
  set(runs ${VARIANTS})
endif()
set(first_variant "")
foreach(variant IN LISTS runs)
  set(run_command "")
  foreach(arg IN LISTS command)
    string(REPLACE "@VARIANT@" "${variant}" arg "${arg}")
    list(APPEND run_command "${arg}")
  endforeach()
  if(NOT VARIANTS STREQUAL "")
    set(tag "[run ${variant}] ")
  else()
    set(tag "")
  endif()
  execute_process(
    COMMAND ${run_command}
    WORKING_DIRECTORY "${WORK_DIR}"
    RESULT_VARIABLE exit_code
    OUTPUT_VARIABLE out
    ERROR_VARIABLE err
    TIMEOUT 120)
  set(all "${out}${err}")

  if(NOT exit_code STREQUAL EXPECTED_EXIT)
    fail("${tag}exit code: expected ${EXPECTED_EXIT}, got ${exit_code}")
  endif()

  if(EXPECT_COUNT GREATER 0)
    foreach(i RANGE 1 ${EXPECT_COUNT})
      if(NOT all MATCHES "${EXPECT_${i}}")
        fail("${tag}output does not match: ${EXPECT_${i}}")
      endif()
    endforeach()
  endif()
  if(TEXT_COUNT GREATER 0)
    foreach(i RANGE 1 ${TEXT_COUNT})
      string(FIND "${all}" "${TEXT_${i}}" at)
      if(at EQUAL -1)
        fail("${tag}output does not contain: ${TEXT_${i}}")
      endif()
    endforeach()
  endif()
  if(REJECT_COUNT GREATER 0)
    foreach(i RANGE 1 ${REJECT_COUNT})
      if(all MATCHES "${REJECT_${i}}")
        fail("${tag}output matches what it must not: ${REJECT_${i}}")
      endif()
    endforeach()
  endif()

  foreach(f IN LISTS ABSENT)
    if(EXISTS "${WORK_DIR}/${f}")
      fail("${tag}${f} exists; it must not be written")
    endif()
  endforeach()
  foreach(f IN LISTS PRESENT)
    if(NOT EXISTS "${WORK_DIR}/${f}")
      fail("${tag}${f} was not written")
    endif()
  endforeach()
  if(FILE_MATCH_COUNT GREATER 0)
    foreach(i RANGE 1 ${FILE_MATCH_COUNT})
      set(f "${FILE_MATCH_FILE_${i}}")
      if(NOT EXISTS "${WORK_DIR}/${f}")
        fail("${tag}${f} was not written")
      else()
        file(READ "${WORK_DIR}/${f}" content)
        if(NOT content MATCHES "${FILE_MATCH_REGEX_${i}}")
          fail("${tag}${f} does not match: ${FILE_MATCH_REGEX_${i}}")
        endif()
      endif()
    endforeach()
  endif()
  if(NOT exit_code STREQUAL "0" AND TOUCH_COUNT GREATER 0)
    foreach(i RANGE 1 ${TOUCH_COUNT})
      set(f "${TOUCH_FILE_${i}}")
      if(NOT EXISTS "${WORK_DIR}/${f}")
        fail("${tag}${f} existed before the failed command and is gone")
      else()
        file(READ "${WORK_DIR}/${f}" content)
        if(NOT content STREQUAL "${TOUCH_TEXT_${i}}")
          fail("${tag}${f} was changed by the failed command")
        endif()
      endif()
    endforeach()
  endif()
  if(first_variant STREQUAL "")
    set(first_variant "${variant}")
  endif()
endforeach()
foreach(f IN LISTS IDENTICAL)
  string(REPLACE "@VARIANT@" "${first_variant}" first_file "${WORK_DIR}/${f}")
  if(NOT EXISTS "${first_file}")
    fail("${first_file} was not written")
    continue()
  endif()
  file(SHA256 "${first_file}" first_hash)
  foreach(variant IN LISTS VARIANTS)
    string(REPLACE "@VARIANT@" "${variant}" other "${WORK_DIR}/${f}")
    if(NOT EXISTS "${other}")
      fail("${other} was not written")
    else()
      file(SHA256 "${other}" hash)
      if(NOT hash STREQUAL first_hash)
        fail("${other} differs from ${first_file} (SHA256 ${hash} vs ${first_hash})")
      endif()
    endif()
  endforeach()
endforeach()

if(CHECK_ERROR_FORMAT)
  # Bad input (exit 2) or an output that cannot be written (exit 3): one line per problem, each
  # starting with "error: ", and nothing else printed.
  if(NOT out STREQUAL "")
    fail("stdout is not empty for bad input")
  endif()
  if(NOT err MATCHES "^(error: [^\n]*\n)+$")
    fail("stderr is not one or more lines each starting with \"error: \"")
  endif()
  # Nothing written, not even a temporary file.
  file(GLOB_RECURSE entries_after LIST_DIRECTORIES true RELATIVE "${WORK_DIR}" "${WORK_DIR}/*")
  if(entries_before)
    list(REMOVE_ITEM entries_after ${entries_before})
  endif()
  if(entries_after)
    fail("bad input left files behind: ${entries_after}")
  endif()
endif()
if(DEFINED ERROR_LINES)
  string(REGEX MATCHALL "\nerror: " error_lines "\n${err}")
  list(LENGTH error_lines n)
  if(NOT n EQUAL ERROR_LINES)
    fail("expected ${ERROR_LINES} \"error: \" lines on stderr, got ${n}")
  endif()
endif()

if(DEFINED SAME_OUTPUT_AS)
  if(DEFINED DRIVESWEEP)
    set(second "${DRIVESWEEP}" ${SAME_OUTPUT_AS})
  else()
    set(second ${SAME_OUTPUT_AS})
  endif()
  execute_process(
    COMMAND ${second}
    WORKING_DIRECTORY "${WORK_DIR}"
    RESULT_VARIABLE second_exit
    OUTPUT_VARIABLE second_out
    ERROR_VARIABLE second_err
    TIMEOUT 120)
  if(NOT second_exit STREQUAL exit_code)
    fail("second command (${SAME_OUTPUT_AS}) exited ${second_exit}, the first ${exit_code}")
  endif()
  if(NOT second_out STREQUAL out)
    fail("stdout differs from that of: ${SAME_OUTPUT_AS}\n--- its stdout:\n${second_out}")
  endif()
endif()

if(NOT failures STREQUAL "")
  string(REPLACE ";" " " shown "${command}")
  message(FATAL_ERROR "CLI case failed\n"
                      "command: ${shown}\n"
                      "in: ${WORK_DIR}\n"
                      "exit code: ${exit_code}\n"
                      "--- stdout:\n${out}\n"
                      "--- stderr:\n${err}\n"
                      "--- failed checks:\n${failures}")
endif()
