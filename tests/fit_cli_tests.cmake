# `drivesweep fit`: its bad input, one ctest case per row (exit 2, one "error: " line naming the
# file and line or the option, no --out folder made), and its good runs. The row functions are
# tests/cli_tests.cmake's; FIT is tests/data/fit.

set(FIT ${CMAKE_CURRENT_SOURCE_DIR}/data/fit)
set(FIT_TEMPLATE ${REFERENCE}/DrivetrainInputTemplate.txt)

# A bad fit: `fit ARGS... --out out` exits 2, writes nothing. ARGV1.. up to TEXT are the
# arguments, the rest the case's checks.
function(drivesweep_bad_fit NAME)
  drivesweep_cli_begin()
  drivesweep_cli_put(ARGS fit)
  drivesweep_cli_take(1 ${ARGC})
  drivesweep_cli_put(EXIT 2 ERROR_LINES 1 ABSENT out)
  drivesweep_cli_end(bad.fit.${NAME})
endfunction()

drivesweep_bad_fit(missing_log ${FIT}/bad/no_such.csv --design ${FIT_TEMPLATE} --out out
  TEXT "bad/no_such.csv: cannot open: no such file")
drivesweep_bad_fit(log_is_a_folder ${FIT}/bad --design ${FIT_TEMPLATE} --out out
  TEXT "fit/bad: is a directory, not a file")
drivesweep_bad_fit(empty_log ${FIT}/bad/empty.csv --design ${FIT_TEMPLATE} --out out
  TEXT "bad/empty.csv: no header: the first line must name the columns")
drivesweep_bad_fit(no_header ${FIT}/bad/no_header.csv --design ${FIT_TEMPLATE} --out out
  TEXT "bad/no_header.csv:1: no header: the first line must name the columns")
drivesweep_bad_fit(no_time_column ${FIT}/bad/no_time.csv --design ${FIT_TEMPLATE} --out out
  TEXT "bad/no_time.csv:1: no time column: the header needs time_s or time_ms")
drivesweep_bad_fit(no_motion_column ${FIT}/bad/no_motion.csv --design ${FIT_TEMPLATE} --out out
  TEXT "bad/no_motion.csv:1: no motion column: the header needs one of speed_mph, speed_m_s, distance_m, distance_ft, motor_erpm")
drivesweep_bad_fit(not_a_number ${FIT}/bad/not_a_number.csv --design ${FIT_TEMPLATE} --out out
  TEXT [[bad/not_a_number.csv:3: column speed_mph = "abc"; must be a number]])
drivesweep_bad_fit(infinite_cell ${FIT}/bad/infinite.csv --design ${FIT_TEMPLATE} --out out
  TEXT "bad/infinite.csv:3: column speed_mph = inf; must be a finite number")
drivesweep_bad_fit(nan_cell ${FIT}/bad/nan.csv --design ${FIT_TEMPLATE} --out out
  TEXT "bad/nan.csv:3: column speed_mph = nan; must be a finite number")
drivesweep_bad_fit(time_not_increasing ${FIT}/bad/time_not_increasing.csv --design ${FIT_TEMPLATE}
  --out out
  TEXT "bad/time_not_increasing.csv:4: column time_s = 0.1; time must increase (the row before has 0.1)")
drivesweep_bad_fit(too_short ${FIT}/bad/too_short.csv --design ${FIT_TEMPLATE} --out out
  TEXT "bad/too_short.csv: 4 samples of speed_mph; too short to fit: 3 free parameters need at least 5")
drivesweep_bad_fit(too_short_until ${FIT}/bad/too_short.csv --design ${FIT_TEMPLATE} --until 0.15
  --out out
  TEXT "bad/too_short.csv: 2 samples of speed_mph up to --until 0.15; too short to fit")
drivesweep_bad_fit(erpm_without_pole_pairs ${FIT}/bad/erpm.csv --design ${FIT_TEMPLATE} --out out
  TEXT "bad/erpm.csv:1: column motor_erpm: needs --pole-pairs N")
drivesweep_bad_fit(pole_pairs_not_whole ${FIT}/bad/erpm.csv --design ${FIT_TEMPLATE}
  --pole-pairs 6.5 --out out
  TEXT "--pole-pairs 6.5: must be a whole number")
drivesweep_bad_fit(unknown_free ${FIT}/bad/too_short.csv --design ${FIT_TEMPLATE}
  --free frction_coefficient --out out
  TEXT [[--free frction_coefficient: unknown parameter; did you mean "friction_coefficient"?]])
drivesweep_bad_fit(free_tooth_count ${FIT}/bad/too_short.csv --design ${FIT_TEMPLATE}
  --free front_pulley_teeth --out out
  TEXT "--free front_pulley_teeth: cannot be fitted: it is a whole number (a count, not fitted)")
drivesweep_bad_fit(free_not_in_the_sprint ${FIT}/bad/too_short.csv --design ${FIT_TEMPLATE}
  --free cog_to_front_contact_in --out out
  TEXT "--free cog_to_front_contact_in: cannot be fitted: it does not change the sprint's motion or currents")
drivesweep_bad_fit(free_not_in_the_model ${FIT}/bad/too_short.csv --design ${FIT}/fit-physical.json
  --free speed_factor --out out
  TEXT [[--free speed_factor: not used by "model": "physical"]])
drivesweep_bad_fit(bounds_outside_the_rule ${FIT}/bad/too_short.csv
  --design ${FIT}/fit-bounds-outside-rule.json --out out
  TEXT "fit-bounds-outside-rule.json: /parameters/friction_coefficient/from = -1; must be > 0")
drivesweep_bad_fit(interval_on_a_fixed_parameter ${FIT}/bad/too_short.csv
  --design ${FIT}/fit-interval-not-free.json --out out
  TEXT "fit-interval-not-free.json: /parameters/total_weight_lb = 25 to 35; only a --free parameter may be an interval (its bounds): give one value")

# The shipped example log (studies/logs, docs/fitting.md) fitted to the design
# it was made from: every output written, both plots drawn; the fitted design then simulates and
# runs as a study.
drivesweep_cli_case(good.fit.shipped_example
  ARGS fit ${STUDIES}/logs/shear-force-sprint.csv --design ${STUDIES}/shear-force.json --out out
  TEXT "1 empty cell skipped" "friction_coefficient" "Wrote out/fit.json, out/fitted-design.json, out/fit.md and 2 plots"
  REJECT "WARNING"
  PRESENT out/fit.json out/fitted-design.json out/fit.md out/log-1.png out/residuals-1.png
  FILE_MATCHES out/fit.md "!\\[the log and the fitted model\\]\\(log-1.png\\)"
  FIXTURE_SETUP cli_fit_example)
drivesweep_cli_case(good.fit.fitted_design_simulates
  ARGS simulate ${DRIVESWEEP_CLI_WORK}/good.fit.shipped_example/out/fitted-design.json
  TEXT "friction_coefficient" FIXTURE_REQUIRED cli_fit_example)
drivesweep_cli_case(good.fit.fitted_design_runs_as_a_study
  ARGS run ${DRIVESWEEP_CLI_WORK}/good.fit.shipped_example/out/fitted-design.json --out run --quiet
  PRESENT run/results.csv FIXTURE_REQUIRED cli_fit_example)

# The same seed gives the same bytes.
drivesweep_cli_case(good.fit.same_seed_same_fit_json
  ARGS fit ${STUDIES}/logs/shear-force-sprint.csv --design ${STUDIES}/shear-force.json --seed 3
       --no-plots --out @VARIANT@
  VARIANTS a b IDENTICAL @VARIANT@/fit.json @VARIANT@/fitted-design.json)

# The spec calculator's CSV of its template, fitted with its Euler loop at its step.
drivesweep_cli_case(good.fit.spec_calculator_csv
  ARGS fit ${REFERENCE}/default-design-euler-dt0.02.csv --design ${FIT_TEMPLATE} --no-plots
       --out out
  FILE_MATCHES out/fit.json "\"method\": \"euler\",\n  \"time_step_s\": 0.02"
  FILE_MATCHES out/fitted-design.json "\"speed_factor\": 0\\.(8499999|8500000)")

# A design file's {"from", "to"} on a free parameter bounds its fit; fitted-design.json holds the
# fitted value in its place.
drivesweep_cli_case(good.fit.bounds_from_the_design_file
  ARGS fit ${STUDIES}/logs/shear-force-sprint.csv --design ${FIT}/fit-bounded.json --no-plots
       --out out
  FILE_MATCHES out/fit.json "\"friction_coefficient\": {\n      \"value\": 0\\.8[0-9]*,\n[^}]*\"lower\": 0\\.5,\n      \"upper\": 0\\.9,\n      \"at_bound\": null,\n"
  FILE_MATCHES out/fitted-design.json "\"friction_coefficient\": 0\\.8[0-9]*,\n")

# A fit that is not to be trusted. The shipped log's milliseconds labelled time_s (its header
# renamed, its times so a thousand times too long) pin friction and efficiency at their lower
# bounds: named on the console and in fit.md and fit.json, exit 1, no fitted-design.json, and a
# hint at the unit; --accept-bounds writes it all the same, still naming them, and exits 0.
file(READ ${STUDIES}/logs/shear-force-sprint.csv _fit_shipped_log)
string(REGEX REPLACE "^time_ms," "time_s," _fit_ms_as_s "${_fit_shipped_log}")
set(FIT_MS_AS_S ${CMAKE_CURRENT_BINARY_DIR}/fit-logs/ms-labelled-time_s.csv)
file(WRITE ${FIT_MS_AS_S} "${_fit_ms_as_s}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${STUDIES}/logs/shear-force-sprint.csv)
drivesweep_cli_case(good.fit.bound_pinned_is_not_trusted
  ARGS fit ${FIT_MS_AS_S} --design ${STUDIES}/shear-force.json --no-plots --out out
  EXIT 1
  TEXT "NOT TRUSTED: friction_coefficient = 0.001 is at its lower bound (0.001)"
       "drivetrain_efficiency = 0.001 is at its lower bound (0.001)"
       "fitted-design.json is not written: a fitted value is at its bound"
       "ms-labelled-time_s.csv: its time_s spans 3400 s, long for a sprint (0.25 to 120 s): if its times are milliseconds, name the column time_ms"
       "Wrote out/fit.json, out/fit.md"
  PRESENT out/fit.json out/fit.md
  ABSENT out/fitted-design.json
  FILE_MATCHES out/fit.json "\"at_bound\": \"lower\"" out/fit.json "\"trusted\": false"
               out/fit.json "\"fitted_design_written\": false"
               out/fit.md "## Trust\n\n- NOT TRUSTED: friction_coefficient = 0.001 is at its lower bound")
drivesweep_cli_case(good.fit.bound_pinned_accepted
  ARGS fit ${FIT_MS_AS_S} --design ${STUDIES}/shear-force.json --no-plots --accept-bounds
       --out out
  TEXT "NOT TRUSTED: friction_coefficient = 0.001 is at its lower bound (0.001)"
       "fitted-design.json is written all the same (--accept-bounds)"
       "Wrote out/fit.json, out/fitted-design.json, out/fit.md"
  PRESENT out/fit.json out/fit.md out/fitted-design.json
  FILE_MATCHES out/fit.json "\"trusted\": false" out/fit.json "\"fitted_design_written\": true")

# A robot that never moves (speed 0 throughout): its logs identify nothing, and every fitted
# value sits at its bound; fitted-design.json, written with --accept-bounds, keeps the design
# file's friction_coefficient (1.0), speed_factor and efficiency, and says so once; fit.json
# names them as held in the refit.
drivesweep_cli_case(good.fit.never_moving_is_not_trusted
  ARGS fit ${FIT}/never-moves.csv --design ${STUDIES}/shear-force.json --no-plots --out out
  EXIT 1
  TEXT "friction_coefficient is not identifiable from these logs"
  ABSENT out/fitted-design.json)
drivesweep_cli_case(good.fit.never_moving_keeps_the_design_values
  ARGS fit ${FIT}/never-moves.csv --design ${STUDIES}/shear-force.json --no-plots
       --accept-bounds --out out
  TEXT "fitted-design.json keeps the design file's friction_coefficient 1, speed_factor 0.85 and drivetrain_efficiency 0.8: the logs cannot identify them"
  REJECT "keeps the design file's.*keeps the design file's"
  FILE_MATCHES out/fitted-design.json "\"friction_coefficient\": 1\\.0,\n"
               out/fitted-design.json "\"speed_factor\": 0\\.85,\n"
               out/fitted-design.json "\"drivetrain_efficiency\": 0\\.8,\n"
               out/fit.json "\"in_fitted_design\": \"design value\""
               out/fit.json "\"held_refit\": {\n *\"held\": \\[\n *\"friction_coefficient\",")

# Ctrl-C and SIGTERM inside a long fit: exit 130 within half a second, nothing written.
find_program(DRIVESWEEP_BASH bash)
if(DRIVESWEEP_BASH)
  foreach(signal INT TERM)
    string(TOLOWER "sig${signal}" name)
    add_test(NAME cli.fit.signal.${name}
             COMMAND ${DRIVESWEEP_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/fit_signal_case.sh ${signal}
                     $<TARGET_FILE:drivesweep> ${STUDIES}/logs/shear-force-sprint.csv
                     ${STUDIES}/shear-force.json ${CMAKE_CURRENT_BINARY_DIR}/fit_signal_work/${name})
    set_tests_properties(cli.fit.signal.${name} PROPERTIES LABELS cli TIMEOUT 60)
  endforeach()
  # On a terminal: the progress line, and the same files as without one.
  find_program(DRIVESWEEP_SCRIPT script)
  if(DRIVESWEEP_SCRIPT)
    add_test(NAME cli.fit.progress_on_a_terminal
             COMMAND ${DRIVESWEEP_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/fit_progress_check.sh
                     $<TARGET_FILE:drivesweep> ${STUDIES}/logs/shear-force-sprint.csv
                     ${STUDIES}/shear-force.json ${CMAKE_CURRENT_BINARY_DIR}/fit_progress_work)
    set_tests_properties(cli.fit.progress_on_a_terminal PROPERTIES LABELS cli TIMEOUT 120)
  endif()
endif()
