# Command-line tests of the match model (docs/match-model.md): the shipped studies/match-sweep.json
# (its report section and plot, the same bytes for any --jobs, pruned and --no-prune alike),
# simulate's match series and headlines. Included from tests/CMakeLists.txt after cli_tests.cmake
# and prune_cli_tests.cmake, whose functions run each case. The bad input is in
# tests/data/bad/cases.cmake (cli.bad.match_*).

set(MATCH_TABLES results.csv results.json report.md pareto.csv plot-data.json)

# The shipped study: designs rejected by the match's limits, report.md's "Over the match" for the
# best designs and the baseline, and match_temperature.png beside the other plots.
drivesweep_cli_case(match.sweep
  ARGS run ${STUDIES}/match-sweep.json --out out --quiet --jobs 2
  TEXT "Plotted speed_time.png distance_time.png match_temperature.png"
       "match_peak_winding_temperature_c <= 120: "
  REJECT "warning"
  PRESENT out/report.md out/match_temperature.png out/plot-data.json
  FILE_MATCHES
    out/report.md "## Ranked designs.*## Baseline.*## Over the match\n\nEach design below runs the match: 150 s of sprint 16 ft, push 3 s, turn 180 deg, rest 2 s, repeated"
    out/report.md "\n\\| #1 \\| [0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\| [^|]+ \\| [0-9.]+ \\| [0-9.]+ % \\| [0-9]+ \\|"
    out/report.md "\n\\| baseline \\| "
    out/report.md "!\\[Temperatures over the match\\]\\(match_temperature\\.png\\)"
    out/results.csv "^rank,[^\n]*,match_peak_winding_temperature_c,[^\n]*,match_battery_used_fraction,"
    out/plot-data.json [["kind":"match","file":"match_temperature\.png".*"limit":{"y":120\.0]]
  FIXTURE_SETUP match_sweep)
drivesweep_cli_files_check(match.sweep_png match_sweep ${CMAKE_CURRENT_SOURCE_DIR}/check_png.cmake
                           ${DRIVESWEEP_CLI_WORK}/match.sweep/out "match_temperature.png")

# The same bytes on one thread and on two.
set(identical "")
foreach(f IN LISTS MATCH_TABLES)
  list(APPEND identical out@VARIANT@/${f})
endforeach()
drivesweep_cli_case(match.determinism
  ARGS run ${STUDIES}/match-sweep.json --jobs @VARIANT@ --out out@VARIANT@ --quiet
  VARIANTS 1 2
  IDENTICAL ${identical})

# The pruned sweep and every raw design agree on a match study.
drivesweep_prune_case(match_sweep ${PROJECT_SOURCE_DIR}/studies/match-sweep.json)

# simulate --match-csv: the match's series, every segment's ends among its rows, and the match's
# metrics among the headlines.
drivesweep_cli_case(match.simulate_series
  ARGS simulate ${GOOD}/match_design.json --match-csv match.csv
  TEXT "Wrote match.csv" "match_peak_winding_temperature_c" "push_phase_current_a"
       "pivot_180_time_s" "match_battery_used_fraction"
  PRESENT match.csv
  FILE_MATCHES
    match.csv "^segment,kind,time_s,winding_temperature_c,case_temperature_c,pack_current_a,charge_mah\n0,sprint,0,25,25,"
    match.csv "\n1,push,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+\n"
    match.csv "\n2,turn,"
    match.csv "\n3,rest,[0-9.]+,[0-9.]+,[0-9.]+,0,"
    match.csv "\n[0-9]+,[a-z]+,20,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+\n$")
# --json lists the match model's metrics with the others.
drivesweep_cli_case(match.simulate_json
  ARGS simulate ${GOOD}/match_design.json --json
  TEXT [["match_sprints": ]] [["push_battery_current_a": ]] [["turn_force_ratio": ]])

# An uncertain match study: at 20 A the robot cannot pivot at friction 1.1 (the pivot's scrub
# grows with the friction, the current-limited torque does not: turn_force_ratio 1.07 at 1.0,
# 1.07 / 1.1 < 1 at 1.1), so in that scenario its match is unreachable and the design counts as
# unreachable, as it would at the nominal values, not as failing the limit on the match's peak
# winding temperature; the 30 and 40 A designs pivot in both scenarios.
drivesweep_cli_case(match.uncertain_unreachable
  ARGS run ${GOOD}/match_uncertain.json --out out --quiet
  TEXT "Designs: 3 raw, 2 feasible; rejected by ride_height 0, wheel_speed_match 0, limits 0 (match_peak_winding_temperature_c <= 120: 0), unreachable 1"
  FILE_MATCHES
    out/results.json "\"limits\": 0,[ \n]*\"unreachable\": 1")
set(identical "")
foreach(f IN LISTS MATCH_TABLES)
  if(NOT f STREQUAL "pareto.csv" AND NOT f STREQUAL "plot-data.json")
    list(APPEND identical out@VARIANT@/${f})
  endif()
endforeach()
drivesweep_cli_case(match.uncertain_determinism
  ARGS run ${GOOD}/match_uncertain.json --jobs @VARIANT@ --out out@VARIANT@ --quiet
  VARIANTS 1 2
  IDENTICAL ${identical})
drivesweep_prune_case(match_uncertain ${GOOD}/match_uncertain.json)
