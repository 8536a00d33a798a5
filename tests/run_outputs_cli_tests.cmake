# Command-line tests of what `drivesweep run` leaves behind, with the helpers of
# tests/cli_tests.cmake (drivesweep_cli_case: see there). The bad-input corpus itself is in
# tests/data/bad/cases.cmake; these are the cases a table row cannot express:
#
#   cli.signal.*            Ctrl-C / SIGTERM during `run` (a sweep, an NLopt search, the
#                           plotting): exit 130 within 1 s, the results so far marked
#                           "interrupted": true, no temporary file (signal_and_permission_cases.sh)
#   cli.unreadable_*        a study / template of mode 000, read as an unprivileged user
#   cli.out_*               --out that cannot be used: an error before any work
#   cli.kept_results.*      a failed run leaves the earlier results byte for byte, a run whose
#                           writing fails half-way included (check_kept_results.cmake)
#   cli.progress.*          an NLopt search on a terminal shows its progress line, and writes
#                           the same files as without one (search_progress_check.sh)
#   cli.determinism.*       every shipped study: the same bytes for --jobs 1, 2 and 8
#   cli.numbers.*           no NaN, infinity or -0 in any output file; what cannot be computed
#                           is null / empty / "-", and report.md says why
#                           (check_finite_outputs.cmake)
#   cli.output_folder.*     a run removes what the previous run wrote in its folder, and nothing
#                           else (the folder's manifest, .drivesweep-files)

set(SIGNAL_AND_PERMISSION_CASES ${CMAKE_CURRENT_SOURCE_DIR}/signal_and_permission_cases.sh)
set(KEPT_RESULTS_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/check_kept_results.cmake)
set(FINITE_OUTPUTS_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/check_finite_outputs.cmake)
set(RUN_OUTPUTS_WORK ${CMAKE_CURRENT_BINARY_DIR}/run_outputs_work)
# A study that sweeps for hours without pruning (1.4e11 raw designs): an error that comes after
# the sweep started would time the case out instead of passing.
set(LONG_SWEEP_STUDY ${STUDIES}/shear-force-wide.json)
find_program(DRIVESWEEP_BASH bash)

# --- interruption ---------------------------------------------------------------------------
if(DRIVESWEEP_BASH)
  foreach(signal INT TERM)
    string(TOLOWER "sig${signal}" name)
    add_test(NAME cli.signal.${name}
             COMMAND ${DRIVESWEEP_BASH} ${SIGNAL_AND_PERMISSION_CASES} signal ${signal}
                     $<TARGET_FILE:drivesweep> ${LONG_SWEEP_STUDY}
                     ${RUN_OUTPUTS_WORK}/signal.${name})
    set_tests_properties(cli.signal.${name} PROPERTIES LABELS cli TIMEOUT 90)
  endforeach()
  # The same during an NLopt search (minutes long: the Euler loop at a 0.1 ms step).
  add_test(NAME cli.signal.search_sigint
           COMMAND ${DRIVESWEEP_BASH} ${SIGNAL_AND_PERMISSION_CASES} signal INT
                   $<TARGET_FILE:drivesweep> ${CMAKE_CURRENT_SOURCE_DIR}/data/search/long_search.json
                   ${RUN_OUTPUTS_WORK}/signal.search_sigint)
  set_tests_properties(cli.signal.search_sigint PROPERTIES LABELS cli TIMEOUT 90)
  # An NLopt search on a terminal: the progress line (search_progress_check.sh).
  find_program(DRIVESWEEP_SCRIPT script)
  if(DRIVESWEEP_SCRIPT)
    add_test(NAME cli.progress.search_on_a_terminal
             COMMAND ${DRIVESWEEP_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/search_progress_check.sh
                     $<TARGET_FILE:drivesweep>
                     ${CMAKE_CURRENT_SOURCE_DIR}/data/search/progress_search.json
                     ${RUN_OUTPUTS_WORK}/progress.search_on_a_terminal)
    set_tests_properties(cli.progress.search_on_a_terminal PROPERTIES LABELS cli TIMEOUT 120)
  endif()
  # And while the plots are drawn, after a complete sweep.
  add_test(NAME cli.signal.while_plotting
           COMMAND ${DRIVESWEEP_BASH} ${SIGNAL_AND_PERMISSION_CASES} signal_while_plotting
                   $<TARGET_FILE:drivesweep> ${STUDIES}/shear-force-sweep.json
                   ${RUN_OUTPUTS_WORK}/signal.while_plotting)
  set_tests_properties(cli.signal.while_plotting PROPERTIES LABELS cli TIMEOUT 90)

  # --- unreadable input, unwritable output (as an unprivileged user when root) --------------
  add_test(NAME cli.unreadable_study
           COMMAND ${DRIVESWEEP_BASH} ${SIGNAL_AND_PERMISSION_CASES} unreadable_study
                   $<TARGET_FILE:drivesweep> ${RUN_OUTPUTS_WORK}/unreadable_study)
  add_test(NAME cli.unreadable_template
           COMMAND ${DRIVESWEEP_BASH} ${SIGNAL_AND_PERMISSION_CASES} unreadable_template
                   $<TARGET_FILE:drivesweep> ${REFERENCE}/DrivetrainInputTemplate.txt
                   ${RUN_OUTPUTS_WORK}/unreadable_template)
  add_test(NAME cli.out_not_writable
           COMMAND ${DRIVESWEEP_BASH} ${SIGNAL_AND_PERMISSION_CASES} unwritable_out
                   $<TARGET_FILE:drivesweep> ${LONG_SWEEP_STUDY}
                   ${RUN_OUTPUTS_WORK}/out_not_writable)
  set_tests_properties(cli.unreadable_study cli.unreadable_template
                       cli.out_not_writable
                       PROPERTIES LABELS cli TIMEOUT 60 SKIP_RETURN_CODE 77)
endif()

# --- output safety: --out errors come before any work ---------------------------------------
# /proc takes no new folder, even from root.
drivesweep_cli_case(out_cannot_be_created
  ARGS run ${LONG_SWEEP_STUDY} --no-prune --out /proc/drivesweep-out --quiet
  EXIT 3 ERROR_LINES 1
  TEXT "/proc/drivesweep-out: cannot create the output folder: ")
drivesweep_cli_case(out_is_a_file_before_work
  ARGS run ${LONG_SWEEP_STUDY} --no-prune --out taken --quiet
  EXIT 3 ERROR_LINES 1 TOUCH taken "a file, not a folder\n"
  TEXT "taken: exists and is not a folder; give --out a folder")
# Without --out the folder is the study's name: the same check.
drivesweep_cli_case(default_out_is_a_file
  ARGS run ${STUDIES}/shear-force.json --quiet
  EXIT 3 ERROR_LINES 1 TOUCH shear-force "a file, not a folder\n"
  TEXT "shear-force: exists and is not a folder; give --out a folder")
set_tests_properties(cli.out_cannot_be_created cli.out_is_a_file_before_work
                     PROPERTIES TIMEOUT 30)
# A missing parent is made, as the default folder is (no error is asked for).
drivesweep_cli_case(out_parents_created
  ARGS run ${STUDIES}/shear-force.json --out new/nested/out --quiet
  TEXT "Wrote new/nested/out/results.csv, results.json, report.md"
  PRESENT new/nested/out/results.csv new/nested/out/results.json new/nested/out/report.md)

# An output that cannot be written exits 3, and a fit not to be trusted 1, as `--help` says.
drivesweep_cli_case(help_lists_the_write_failure_exit_code
  ARGS --help
  TEXT "Exit codes: 0 success, 1 nothing feasible (fit: no fit to be trusted), 2 bad input or"
       "usage, 3 an output folder or file could not be written")

# A failed run leaves the earlier results in DIR byte for byte, and no temporary file.
function(kept_results_case NAME EXPECTED_EXIT FRAGMENT)
  add_test(NAME cli.kept_results.${NAME}
           COMMAND ${CMAKE_COMMAND} -DDRIVESWEEP=$<TARGET_FILE:drivesweep>
                   -DWORK_DIR=${RUN_OUTPUTS_WORK}/kept_results.${NAME}
                   -DGOOD_STUDY=${GOOD}/small_sweep.json -DEXPECTED_EXIT=${EXPECTED_EXIT}
                   "-DFRAGMENT=${FRAGMENT}" "-DFAILING_ARGS=${ARGN}" -P ${KEPT_RESULTS_CHECK})
  set_tests_properties(cli.kept_results.${NAME} PROPERTIES LABELS cli TIMEOUT 120)
endfunction()
kept_results_case(bad_study 2 "speed_factor_above_one.json: /parameters/speed_factor = 1.2"
                    run ${BAD}/speed_factor_above_one.json --out out --quiet)
kept_results_case(bad_file 2 "binary.json:1:8: a NUL byte"
                    run ${BAD}/binary.json --out out --quiet)
kept_results_case(grid_too_large 2 "more than --max-designs (100)"
                    run ${GOOD}/small_sweep.json --max-designs 100 --out out --quiet)
kept_results_case(bad_search 2 "not an NLopt algorithm"
                    run ${CMAKE_CURRENT_SOURCE_DIR}/data/search/unknown_algorithm.json --out out
                    --quiet)
kept_results_case(usage_error 2 "--jobs"
                    run ${GOOD}/small_sweep.json --jobs 0 --out out --quiet)

# A write that fails half-way through a run's files (results.csv, 6 KB, fits under the 8 KB
# limit; results.json, 93 KB, does not): none of them replaces the earlier run's.
if(DRIVESWEEP_BASH)
  add_test(NAME cli.kept_results.write_fails_midway
           COMMAND ${CMAKE_COMMAND} -DDRIVESWEEP=$<TARGET_FILE:drivesweep>
                   -DWORK_DIR=${RUN_OUTPUTS_WORK}/kept_results.write_fails_midway
                   -DGOOD_STUDY=${GOOD}/small_sweep.json -DEXPECTED_EXIT=3
                   "-DFRAGMENT=out/results.json: cannot write: file too large"
                   -DFILE_SIZE_LIMIT_KB=8 -DBASH=${DRIVESWEEP_BASH}
                   "-DFAILING_ARGS=run;${STUDIES}/shear-force-sweep.json;--out;out;--quiet"
                   -P ${KEPT_RESULTS_CHECK})
  set_tests_properties(cli.kept_results.write_fails_midway
                       PROPERTIES LABELS cli TIMEOUT 120)
  # The same with SIGXFSZ at its default, as a user's shell has it: the run is not killed
  # mid-write, it reports the write and exits 3.
  add_test(NAME cli.kept_results.write_past_file_size_limit
           COMMAND ${CMAKE_COMMAND} -DDRIVESWEEP=$<TARGET_FILE:drivesweep>
                   -DWORK_DIR=${RUN_OUTPUTS_WORK}/kept_results.write_past_file_size_limit
                   -DGOOD_STUDY=${GOOD}/small_sweep.json -DEXPECTED_EXIT=3
                   "-DFRAGMENT=out/results.json: cannot write: file too large"
                   -DFILE_SIZE_LIMIT_KB=8 -DBASH=${DRIVESWEEP_BASH} -DXFSZ_DEFAULT=ON
                   "-DFAILING_ARGS=run;${STUDIES}/shear-force-sweep.json;--out;out;--quiet"
                   -P ${KEPT_RESULTS_CHECK})
  set_tests_properties(cli.kept_results.write_past_file_size_limit
                       PROPERTIES LABELS cli TIMEOUT 120)
endif()

# Nothing feasible (exit 1): the files are written whole, saying so.
drivesweep_cli_case(infeasible_files_complete
  ARGS run ${BAD}/never_holds_limit.json --out out --quiet
  EXIT 1 TEXT "no feasible design: traction_ratio >= 1e+06 removed the last designs standing"
  FILE_MATCHES
    out/results.json "^{\n  \"study\": \"never_holds_limit\",.*\"interrupted\": false,.*\"feasible\": 0,.*\"limits\": 8,.*\"candidates\": \\[\\]\n}\n$"
    out/results.csv "^rank,[^\n]*,speed_at_end_mph\n$"
    out/report.md "\\| \\*\\*feasible\\*\\* \\| \\*\\*0\\*\\* \\|.*No design meets every constraint: traction_ratio >= 1e\\+06 removed the last designs standing: it rejected the 8 that met every constraint applied before it\\.\n$"
  FIXTURE_SETUP run_outputs_infeasible)
drivesweep_cli_files_check(infeasible_files_parse run_outputs_infeasible ${FINITE_OUTPUTS_CHECK}
                           ${DRIVESWEEP_CLI_WORK}/infeasible_files_complete/out
                           "results.json;results.csv;report.md" results.json)

# --- determinism: every shipped study, the same bytes whatever --jobs -------------------------
# An NLopt search does not use --jobs, so its three runs are three runs with the same seed.
# Covered elsewhere: shear-force-sweep.json (cli.determinism.jobs_1_2_8, with its plots in
# cli.report.*), shear-force-optimize.json (cli.search.determinism.cobyla).
file(GLOB shipped_studies ${STUDIES}/*.json)
foreach(study IN LISTS shipped_studies)
  get_filename_component(stem ${study} NAME_WE)
  if(stem STREQUAL "shear-force-sweep" OR stem STREQUAL "shear-force-optimize")
    continue()
  endif()
  drivesweep_cli_case(determinism.${stem}
    ARGS run ${study} --jobs @VARIANT@ --out out@VARIANT@ --quiet
    VARIANTS 1 2 8
    IDENTICAL out@VARIANT@/results.json out@VARIANT@/results.csv out@VARIANT@/report.md)
endforeach()

# --- numerical safety ----------------------------------------------------------------------
# A distance no design covers in the simulated time, ranked by another metric: null in JSON,
# an empty CSV field (time_to_distance_s is the 28th of 29 columns), "-" and a reason in report.md.
string(REPEAT "[^,\n]*," 26 csv_fields_2_to_27)  # CMake regexes have no {n}
drivesweep_cli_case(numbers.unreachable_distance
  ARGS run ${GOOD}/unreachable_distance.json --out out --quiet
  TEXT "Designs: 4 raw, 4 feasible"
  FILE_MATCHES
    out/results.json [["time_to_distance_s": null,]]
    out/results.csv ",time_to_distance_s,speed_at_end_mph\n1,${csv_fields_2_to_27},[^,\n]+\n"
    out/report.md "\\| 1 \\| 0 \\| 15 \\| 19\\.648 \\| - \\|"
    out/report.md "`time_to_distance_s` \\(2 of 4 designs\\): the design does not cover 1000 ft \\(304\\.8 m\\) within the 2 s simulated"
    out/report.md "`time_to_distance_s` \\(2 of 4 designs\\): the design does not move"
  FIXTURE_SETUP run_outputs_unreachable)
drivesweep_cli_files_check(numbers.unreachable_distance_scan run_outputs_unreachable
                           ${FINITE_OUTPUTS_CHECK}
                           ${DRIVESWEEP_CLI_WORK}/numbers.unreachable_distance/out
                           "results.json;results.csv;report.md" results.json)

# Valid inputs at the extremes (each parameter's hard bounds, minus zero) through every output:
# the tables, the Pareto front, the sensitivity table and the plot data. No constraint: every
# design is feasible.
drivesweep_cli_case(numbers.extreme_values
  ARGS run ${GOOD}/extreme_values.json --out out --quiet --jobs 2
  TEXT "Designs: 162 raw, 162 feasible" "Wrote pareto.csv"
  REJECT "(^|[^A-Za-z])([Nn][Aa][Nn]|[Ii][Nn][Ff])([^A-Za-z]|$)"
  FILE_MATCHES
    out/results.json [["front_pulley_teeth": 10000,]]
    out/report.md "\\*\\*Values that cannot be computed\\*\\*.*`time_to_distance_s` \\([0-9]+ of 162 designs\\): the design does not move"
  FIXTURE_SETUP run_outputs_extreme)
drivesweep_cli_files_check(numbers.extreme_values_scan run_outputs_extreme ${FINITE_OUTPUTS_CHECK}
                           ${DRIVESWEEP_CLI_WORK}/numbers.extreme_values/out
                           "results.json;results.csv;report.md;pareto.csv;plot-data.json"
                           "results.json;plot-data.json")

# The calculator's CSV and console on a design that never moves (a 0 A current limit) at the
# hard bounds of its wheels and gearbox: what cannot be computed is "-" or empty.
drivesweep_cli_case(numbers.simulate_csv
  ARGS simulate --set front_wheel_diameter_in=0.001 --set rear_wheel_diameter_in=10000
       --set gearbox_reduction=100000 --set current_limit_a=0 --method exact --csv out.csv
  TEXT "Wrote out.csv" EXPECT "\ntime_to_distance_s \\(16 ft\\) +not reached"
  REJECT "(^|[^A-Za-z])([Nn][Aa][Nn]|[Ii][Nn][Ff])([^A-Za-z]|$)"
  FILE_MATCHES out.csv "\nTime\\(s\\),Speed\\(mph\\),Accel\\(g\\),Force\\(N\\),Torque\\(Nm\\),Status,Distance\\(m\\)\n0,0,0,0,0,LIMIT,0\n"
  FIXTURE_SETUP run_outputs_simulate_csv)
# Past a hard bound (1e-308 in, which once made the motion uncomputable): an error.
drivesweep_cli_case(numbers.simulate_past_hard_bound
  ARGS simulate --set front_wheel_diameter_in=1e-308 --csv out.csv
  EXIT 2 ABSENT out.csv
  TEXT "--set front_wheel_diameter_in=1e-308: front_wheel_diameter_in must be >= 0.001 in: below that the model's arithmetic is meaningless")
drivesweep_cli_files_check(numbers.simulate_csv_scan run_outputs_simulate_csv
                           ${FINITE_OUTPUTS_CHECK} ${DRIVESWEEP_CLI_WORK}/numbers.simulate_csv
                           out.csv)
# "-0" on the command line is 0.
drivesweep_cli_case(numbers.minus_zero_set
  ARGS simulate --set current_limit_a=-0 --json
  TEXT [["current_limit_a": 0.0,]]
  REJECT [[-0\.0]])

# --- the output folder ------------------------------------------------------------------------
# A run removes every file the previous run wrote in its folder and does not write again, and
# nothing else: a study with a Pareto front and plots, then one without, into the same folder
# (pareto.csv and plot-data.json were left beside the second run's results).
drivesweep_cli_case(output_folder.first_run
  ARGS run ${REPORT_DATA}/review_sweep.json --out out --quiet
  TOUCH out/notes.txt "the user's own notes"
  PRESENT out/pareto.csv out/plot-data.json out/speed_time.png out/notes.txt
  FIXTURE_SETUP output_folder_first_run)
drivesweep_cli_case(output_folder.second_run_removes_the_first_runs_files
  ARGS run ${GOOD}/small_sweep.json --out ${DRIVESWEEP_CLI_WORK}/output_folder.first_run/out --quiet
  PRESENT ../output_folder.first_run/out/results.json ../output_folder.first_run/out/notes.txt
  ABSENT ../output_folder.first_run/out/pareto.csv ../output_folder.first_run/out/plot-data.json
         ../output_folder.first_run/out/speed_time.png
  FILE_MATCHES ../output_folder.first_run/out/.drivesweep-files "^results.csv\nresults.json\nreport.md\n$"
               ../output_folder.first_run/out/notes.txt "^the user's own notes$"
  FIXTURE_REQUIRED output_folder_first_run)

# The docs (README.md and docs/*.md) show what the code prints: every block of output is a marked
# command's output (tests/check_docs_console.py, which also checks the spec's design's rank and
# the NLopt cost table), every relative link resolves inside the repository, and the study
# format's parameter and metric tables and keys are `list`'s and `schema`'s. Python 3 is
# required (scripts/common.sh installs it with python3-matplotlib).
add_test(NAME docs.console_blocks
         COMMAND ${DRIVESWEEP_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs_console.py
                 $<TARGET_FILE:drivesweep> ${PROJECT_SOURCE_DIR} ${RUN_OUTPUTS_WORK}/docs_console)
add_test(NAME docs.links
         COMMAND ${DRIVESWEEP_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs_links.py
                 ${PROJECT_SOURCE_DIR})
add_test(NAME docs.study_format_tables
         COMMAND ${DRIVESWEEP_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs_tables.py
                 $<TARGET_FILE:drivesweep> ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.console_blocks docs.links docs.study_format_tables
                     PROPERTIES LABELS "cli;docs" TIMEOUT 600)

# A study's baseline: validate shows it, and run puts it on the console, in report.md's
# "Baseline" section and in results.json's "baseline" (its rank is tested against a brute force
# in baseline_test.cpp, and the shipped sweep's by docs.console_blocks).
drivesweep_cli_case(baseline.validate_shows_it
  ARGS validate ${STUDIES}/shear-force-sweep.json
  TEXT "Baseline: shear-force.json: current_limit_a = 80, front_wheel_diameter_in = 2.5, front_pulley_teeth = 20, rear_wheel_diameter_in = 3.5, rear_pulley_teeth = 28\n")
drivesweep_cli_case(baseline.off_the_grid
  ARGS run ${GOOD}/baseline_off_grid.json --out out --quiet
  EXPECT "Baseline \\(the study's parameters\\): feasible; not a design of the grid; it would rank [0-9]+th, between #[0-9]+ and #[0-9]+ of the [0-9]+ feasible designs\n"
         "\nbaseline +70 +2.5 +20 +3.5 +28 "
  FILE_MATCHES out/report.md "## Baseline\n\nThe baseline \\(the study's parameters, the study's current design\\) is feasible; not a design of the grid"
               out/results.json "\"baseline\": {\n +\"source\": \"parameters\",\n +\"grid_index\": null,\n +\"feasible\": true,")
