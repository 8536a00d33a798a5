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
