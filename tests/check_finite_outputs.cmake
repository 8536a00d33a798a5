# No NaN, infinity or negative zero in a run's text output files; `cmake -P` script, one ctest
# case (tests/run_outputs_cli_tests.cmake), run after the case that wrote the files.
#
#   cmake -DDIR=folder -DFILES="results.csv;results.json" [-DJSON="results.json"]
#         -P check_finite_outputs.cmake
#
# Each of FILES must exist and hold no token nan, inf or infinity (any case, with or without a
# sign; "infeasible" and "information" are words, not tokens) and no number -0 / -0.0 (a "-0"
# input is 0). Each of JSON must also be read by Python's json module (which would take NaN
# and Infinity, so the token check is what keeps them out), when a python3 is there.

cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/check_script.cmake)
check_script_requires(DIR FILES)

set(nonfinite "(^|[^A-Za-z0-9_])[-+]?([Nn][Aa][Nn]|[Ii][Nn][Ff]([Ii][Nn][Ii][Tt][Yy])?)([^A-Za-z0-9_]|$)")
set(minus_zero "(^|[^A-Za-z0-9_.eE])-0(\\.0+)?([^0-9.eE]|$)")

foreach(name IN LISTS FILES)
  set(f "${DIR}/${name}")
  if(NOT EXISTS "${f}")
    fail("${name} was not written")
    continue()
  endif()
  file(READ "${f}" content)
  if(content MATCHES "${nonfinite}")
    fail("${name} holds a non-finite number: \"${CMAKE_MATCH_0}\"")
  endif()
  if(content MATCHES "${minus_zero}")
    fail("${name} holds a negative zero: \"${CMAKE_MATCH_0}\"")
  endif()
endforeach()

find_program(python NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT python)
  find_program(python NAMES python3)
endif()
foreach(name IN LISTS JSON)
  if(NOT python OR NOT EXISTS "${DIR}/${name}")
    continue()
  endif()
  execute_process(COMMAND "${python}" -c "import json, sys; json.load(open(sys.argv[1]))"
                          "${DIR}/${name}"
                  RESULT_VARIABLE code ERROR_VARIABLE err)
  if(NOT code STREQUAL "0")
    fail("${name} is not valid JSON: ${err}")
  endif()
endforeach()

if(NOT failures STREQUAL "")
  message(FATAL_ERROR "output files in ${DIR}:\n${failures}")
endif()
list(JOIN FILES ", " shown)
message(STATUS "${shown}: no nan, inf or -0")
