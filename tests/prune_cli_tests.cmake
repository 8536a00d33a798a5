# Command-line checks that the pruned sweep and `drivesweep run --no-prune` (every raw design)
# agree: one ctest case "cli.prune.NAME" per study, run both ways by prune_cli_compare.cmake,
# which compares results.json, results.csv, report.md and the console output byte for byte.
#
#   drivesweep_prune_case(NAME STUDY [EXIT code] [JOBS n])

set(DRIVESWEEP_PRUNE_COMPARE ${CMAKE_CURRENT_SOURCE_DIR}/prune_cli_compare.cmake)
set(DRIVESWEEP_PRUNE_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data/prune)

function(drivesweep_prune_case NAME STUDY)
  cmake_parse_arguments(PARSE_ARGV 2 P "" "EXIT;JOBS" "")
  set(extra "")
  if(DEFINED P_EXIT)
    list(APPEND extra -DEXPECTED_EXIT=${P_EXIT})
  endif()
  if(DEFINED P_JOBS)
    list(APPEND extra -DJOBS=${P_JOBS})
  endif()
  add_test(NAME cli.prune.${NAME}
           COMMAND ${CMAKE_COMMAND} -DDRIVESWEEP=$<TARGET_FILE:drivesweep> -DSTUDY=${STUDY}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/prune_cli_work/${NAME} ${extra}
                   -P ${DRIVESWEEP_PRUNE_COMPARE})
  set_tests_properties(cli.prune.${NAME} PROPERTIES TIMEOUT 1200)
endfunction()

# The spec author's study as shipped (about 10^6 raw designs).
drivesweep_prune_case(shear_force_sweep ${PROJECT_SOURCE_DIR}/studies/shear-force-sweep.json)
# A slice of studies/shear-force-wide.json: independent motor pulleys, about 5 * 10^7 designs.
drivesweep_prune_case(wide_slice ${DRIVESWEEP_PRUNE_DATA}/wide-slice.json)
# The same on one thread for the pruned run.
drivesweep_prune_case(sweep_one_thread ${PROJECT_SOURCE_DIR}/studies/shear-force-sweep.json JOBS 1)
# An outer parameter linked to a rear one: the pruned plan falls back to the plain enumeration.
drivesweep_prune_case(linked_fallback ${DRIVESWEEP_PRUNE_DATA}/linked-fallback.json)
# Nothing feasible: both exit 1 with the same message and files.
drivesweep_prune_case(nothing_feasible ${DRIVESWEEP_PRUNE_DATA}/nothing-feasible.json EXIT 1)
# A rear pulley inertia: the motion then depends on the rear belt within one group.
drivesweep_prune_case(rear_pulley_inertia ${DRIVESWEEP_PRUNE_DATA}/rear-pulley-inertia.json)
