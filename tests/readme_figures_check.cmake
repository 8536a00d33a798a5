# Checks that README.md shows what drivesweep prints today: the sweep's console block of
# `scripts/run --top 5`, the belted sweep's, the robust sweep's, its NLopt search's and the
# buildable sweep's (with its report.md's shopping list for the best design), the spec's design's
# rank among the feasible designs (which the console's baseline line must give too: the study's
# baseline is the spec's design), the model evaluations of shear-force-optimize.json in the NLopt
# cost table, and the worked example of `drivesweep fit`.
# `cmake -P` script:
#
#   cmake -DDRIVESWEEP=/path/to/drivesweep -DSOURCE_DIR=repo -DWORK_DIR=dir -P readme_figures_check.cmake

cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/check_script.cmake)

check_script_requires(DRIVESWEEP SOURCE_DIR WORK_DIR)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
file(READ "${SOURCE_DIR}/README.md" readme)

# A study's console block, everything `run --top 5 --quiet` prints before its "Wrote ..." line,
# must stand in README.md as printed, ending a code block (`before` is what must precede it).
function(check_console_block study before)
  execute_process(
    COMMAND "${DRIVESWEEP}" run "${SOURCE_DIR}/studies/${study}" --top 5 --quiet --out "${study}.out"
    WORKING_DIRECTORY "${WORK_DIR}" OUTPUT_VARIABLE out RESULT_VARIABLE rc TIMEOUT 600)
  string(FIND "${out}" "\n\nWrote " end)
  if(NOT rc EQUAL 0 OR end EQUAL -1)
    fail("${study}: exit ${rc}, output:\n${out}")
  else()
    string(SUBSTRING "${out}" 0 ${end} block)
    string(FIND "${readme}" "${before}${block}\n```" at)
    if(at EQUAL -1)
      fail("README.md does not show the console block of ${study} as printed:\n${block}")
    endif()
    set(block_${study} "${block}" PARENT_SCOPE)  # for checks of its lines below
  endif()
  set(failures "${failures}" PARENT_SCOPE)  # fail() appends to it
endfunction()
check_console_block(shear-force-sweep.json "```\n")
check_console_block(belted-sweep.json "--top 5 --quiet\n")
check_console_block(robust-sweep.json "--top 5 --quiet\n")
check_console_block(robust-sweep-optimize.json "--top 5 --quiet\n")
check_console_block(buildable-sweep.json "--top 5 --quiet\n")

# The buildable sweep's shopping list for its best design, as report.md gives it (the run above
# wrote it): from its "### Rank 1" heading to the next design's.
file(READ "${WORK_DIR}/buildable-sweep.json.out/report.md" report)
string(FIND "${report}" "### Rank 1\n" from)
string(FIND "${report}" "\n### Rank 2\n" to)
if(from EQUAL -1 OR to EQUAL -1)
  fail("buildable-sweep.json's report.md has no shopping list for ranks 1 and 2")
else()
  math(EXPR length "${to} - ${from} + 1")
  string(SUBSTRING "${report}" ${from} ${length} shopping)
  string(FIND "${readme}" "```markdown\n${shopping}```" at)
  if(at EQUAL -1)
    fail("README.md does not show buildable-sweep.json's shopping list as report.md gives it:\n${shopping}")
  endif()
endif()

# The spec's design (2.5 / 3.5 in wheels, 20 / 28 teeth, 80 A): its rank among all feasible ones.
execute_process(
  COMMAND "${DRIVESWEEP}" run "${SOURCE_DIR}/studies/shear-force-sweep.json" --top 1000 --quiet
          --out all
  WORKING_DIRECTORY "${WORK_DIR}" OUTPUT_QUIET RESULT_VARIABLE rc TIMEOUT 600)
file(READ "${WORK_DIR}/all/results.json" results)
string(JSON feasible GET "${results}" counts feasible)
string(JSON n LENGTH "${results}" candidates)
set(spec_rank "")
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON p GET "${results}" candidates ${i} parameters)
  string(JSON fw GET "${p}" front_wheel_diameter_in)
  string(JSON rw GET "${p}" rear_wheel_diameter_in)
  string(JSON ft GET "${p}" front_pulley_teeth)
  string(JSON rt GET "${p}" rear_pulley_teeth)
  string(JSON a GET "${p}" current_limit_a)
  if(fw EQUAL 2.5 AND rw EQUAL 3.5 AND ft EQUAL 20 AND rt EQUAL 28 AND a EQUAL 80)
    string(JSON spec_rank GET "${results}" candidates ${i} rank)
  endif()
endforeach()
if(spec_rank STREQUAL "")
  fail("the spec's design is not among the feasible designs")
else()
  math(EXPR tens "${spec_rank} % 100 / 10")
  math(EXPR ones "${spec_rank} % 10")
  set(suffix th)
  if(NOT tens EQUAL 1 AND ones EQUAL 1)
    set(suffix st)
  elseif(NOT tens EQUAL 1 AND ones EQUAL 2)
    set(suffix nd)
  elseif(NOT tens EQUAL 1 AND ones EQUAL 3)
    set(suffix rd)
  endif()
  string(FIND "${readme}" "ranks\n${spec_rank}${suffix} of the ${feasible}" at)
  if(at EQUAL -1)
    string(FIND "${readme}" "ranks ${spec_rank}${suffix} of the ${feasible}" at)
  endif()
  if(at EQUAL -1)
    fail("README.md does not say the spec's design ranks ${spec_rank}${suffix} of the ${feasible}")
  endif()
  # The study's baseline is the spec's design: the console ranks it where the candidates do.
  string(FIND "${block_shear-force-sweep.json}"
         "\nBaseline (shear-force.json): feasible; ranks ${spec_rank}${suffix} of the ${feasible} feasible designs\n"
         at)
  if(at EQUAL -1)
    fail("the console does not rank the baseline ${spec_rank}${suffix} of the ${feasible}")
  endif()
endif()

# The NLopt cost table's model evaluations.
execute_process(
  COMMAND "${DRIVESWEEP}" run "${SOURCE_DIR}/studies/shear-force-optimize.json" --quiet --out opt
  WORKING_DIRECTORY "${WORK_DIR}" OUTPUT_VARIABLE out RESULT_VARIABLE rc TIMEOUT 600)
if(NOT out MATCHES "Cost: ([0-9]+) model evaluations")
  fail("shear-force-optimize.json printed no cost line:\n${out}")
else()
  set(evaluations ${CMAKE_MATCH_1})
  string(FIND "${readme}" "| `shear-force-optimize.json` (minimise time over 16 ft) | ${evaluations} |" at)
  if(at EQUAL -1)
    fail("README.md's cost table does not give shear-force-optimize.json's ${evaluations} model evaluations")
  endif()
endif()

# The worked fit example, run as README.md shows it from the repository's root (the log and the
# design copied so the printed paths are the README's), stdout and stderr as they interleave.
set(fit_command fit studies/logs/shear-force-sprint.csv --design studies/shear-force.json --out fit-example)
file(COPY "${SOURCE_DIR}/studies/logs/shear-force-sprint.csv" DESTINATION "${WORK_DIR}/studies/logs")
file(COPY "${SOURCE_DIR}/studies/shear-force.json" DESTINATION "${WORK_DIR}/studies")
execute_process(
  COMMAND "${DRIVESWEEP}" ${fit_command}
  WORKING_DIRECTORY "${WORK_DIR}" OUTPUT_VARIABLE out ERROR_VARIABLE out RESULT_VARIABLE rc TIMEOUT 600)
list(JOIN fit_command " " fit_line)
string(FIND "${readme}" "```\n$ drivesweep ${fit_line}\n${out}```" at)
if(NOT rc EQUAL 0 OR at EQUAL -1)
  fail("README.md does not show `drivesweep ${fit_line}` as printed (exit ${rc}):\n${out}")
endif()

if(NOT failures STREQUAL "")
  message(FATAL_ERROR "README.md has drifted from what drivesweep prints:\n${failures}")
endif()
