# Command-line tests of the design-review output: the "report" block's bad input, the Pareto,
# sensitivity and plot files of a run, the PNGs themselves, a missing plotting tool, and
# determinism across --jobs. Included from tests/CMakeLists.txt after cli_tests.cmake, whose
# drivesweep_cli_case() runs each case (see there for its arguments).
#
# The missing tool is simulated through DRIVESWEEP_PYTHON, the interpreter drivesweep runs
# scripts/plot.py with (include/drivesweep/report/plot_runner.hpp): a path that does not exist
# (no python3), and tests/data/report/python_without_matplotlib (a python3 whose
# `import matplotlib` fails).

set(REPORT_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data/report)
set(REPORT_PNGS speed_time.png distance_time.png pareto_front.png objective_heatmap.png)
set(REPORT_TABLES results.csv results.json report.md pareto.csv)

# A bad "report" block: validate and run both exit 2 with the message; run writes nothing.
# The rows after FILE (TEXT ..., ERROR_LINES n) are forwarded whole by drivesweep_cli_take.
function(report_bad_study NAME FILE)
  drivesweep_cli_begin()
  drivesweep_cli_put(ARGS validate ${REPORT_DATA}/${FILE} EXIT 2)
  drivesweep_cli_take(2 ${ARGC})
  drivesweep_cli_end(report.bad.${NAME}.validate)
  drivesweep_cli_begin()
  drivesweep_cli_put(ARGS run ${REPORT_DATA}/${FILE} --out out --quiet --plots EXIT 2 ABSENT out)
  drivesweep_cli_take(2 ${ARGC})
  drivesweep_cli_end(report.bad.${NAME}.run)
endfunction()

report_bad_study(pareto_unknown_metric bad_pareto_unknown_metric.json ERROR_LINES 1
  TEXT [[bad_pareto_unknown_metric.json: /report/pareto/1/maximize = "top_sped_mph"; not a metric; did you mean "top_speed_mph"?]])
report_bad_study(pareto_one_metric bad_pareto_one_metric.json ERROR_LINES 1
  TEXT [[bad_pareto_one_metric.json: /report/pareto = [{"minimize":"time_to_distance_s"}]; needs at least two metrics]])
report_bad_study(sensitivity_range bad_sensitivity_range.json ERROR_LINES 2
  TEXT "bad_sensitivity_range.json: /report/sensitivity/drivetrain_efficiency/1 = 1.2; must be in (0, 1] (the physical range of drivetrain_efficiency)"
       "bad_sensitivity_range.json: /report/sensitivity/speed_factor = [0.9,0.8]; low must be < high")
report_bad_study(unknown_key bad_report_key.json ERROR_LINES 1
  TEXT [[bad_report_key.json: /report/plot: unknown key; did you mean "plots"?]])

# A run that asks for everything: the tables, pareto.csv, the plot data and four PNGs, and a
# report.md that reads as a review page (question, assumptions, counts, ranked designs, Pareto
# front, sensitivity, plots) with the PNGs linked relatively.
set(report_files "")
foreach(f IN LISTS REPORT_TABLES REPORT_PNGS)
  list(APPEND report_files out/${f})
endforeach()
drivesweep_cli_case(report.plots
  ARGS run ${REPORT_DATA}/review_sweep.json --out out --quiet --jobs 2
  TEXT "Wrote pareto.csv"
       "Plotted speed_time.png distance_time.png pareto_front.png objective_heatmap.png"
  REJECT "warning"
  PRESENT ${report_files} out/plot-data.json
  FILE_MATCHES
    out/report.md "## Question.*## Assumptions never measured.*## Counts.*## Ranked designs.*## Pareto front.*## Sensitivity to the assumptions.*## Plots"
    out/report.md "\\| friction_coefficient \\| 1 \\| 0\\.7 to 1\\.1 \\|"
    out/report.md "\\*\\*knee\\*\\*"
    out/report.md "!\\[Speed against time\\]\\(speed_time\\.png\\).*!\\[Distance against time\\]\\(distance_time\\.png\\).*!\\[Pareto front\\]\\(pareto_front\\.png\\).*!\\[Heat map of the objective\\]\\(objective_heatmap\\.png\\)"
    out/results.json [["pareto": {.*"complete": true.*"front": \[]]
    out/results.json [["sensitivity": {.*"worst_case": {]]
    out/pareto.csv "^rank,total_weight_lb,friction_coefficient,"
  FIXTURE_SETUP report_plots)
drivesweep_cli_files_check(report.plots_are_valid_pngs report_plots ${CMAKE_CURRENT_SOURCE_DIR}/check_png.cmake
                           ${DRIVESWEEP_CLI_WORK}/report.plots/out "${REPORT_PNGS}")

# The default study (studies/shear-force-sweep.json, what scripts/run runs) with its plots.
drivesweep_cli_case(report.default_study
  ARGS run ${STUDIES}/shear-force-sweep.json --out out --quiet
  TEXT "Wrote pareto.csv" "Plotted speed_time.png"
  REJECT "warning"
  PRESENT out/pareto.csv out/report.md
  FILE_MATCHES out/report.md "## Sensitivity to the assumptions.*mu = 0\\.7.*## Plots.*objective_heatmap\\.png"
               # Its baseline (studies/shear-force.json) drawn in each plot of designs, the dots
               # where each line covers 16 ft in both motion plots.
               out/plot-data.json [["label":"baseline \(rank 98\): 1\.0998 s to 16 ft, top 15\.5 mph".*"label":"baseline \(rank 98\): 1\.0998 s]]
               out/plot-data.json [["label":"baseline \(rank 98\)","style":"baseline"]]
               out/plot-data.json [["kind":"heatmap".*"baseline":{"x":80\.0,"y":28\.0]]
               out/plot-data.json [["mark_label":"dots: where each line has covered 16 ft"]]
  FIXTURE_SETUP report_default_plots)
drivesweep_cli_files_check(report.default_study_pngs report_default_plots ${CMAKE_CURRENT_SOURCE_DIR}/check_png.cmake
                           ${DRIVESWEEP_CLI_WORK}/report.default_study/out "${REPORT_PNGS}")

# Ties said out loud: physical-sweep's best designs tie at the traction bound; the console's
# line after the ranked table and report.md say how many and what broke the tie (its "then",
# then grid order), and report.md's sensitivity section states its tie tolerance.
drivesweep_cli_case(report.ties_said_out_loud
  ARGS run ${STUDIES}/physical-sweep.json --out out --quiet
  EXPECT "\nTies: [0-9]+ designs tie with #1 on time_to_distance_s \\(0\\.99729 s\\); [^\n]*sprint_charge_mah \\(the study's \"then\"\\)[^\n]*put #1 first\n"
  FILE_MATCHES
    out/report.md "\n\\*\\*Ties\\*\\*: [0-9]+ designs tie with #1 on time_to_distance_s"
    out/report.md "a tie on the objective goes to the smaller sprint_charge_mah \\(the study's \"then\"\\), then grid order"
    out/report.md "Values within 0\\.001 % of each other \\(relative\\) tie")
set_tests_properties(cli.report.ties_said_out_loud PROPERTIES TIMEOUT 300)

# --plots on a study without a "report" block: the motion plots and the heat map; the Pareto
# scatter is left out, and report.md says why.
drivesweep_cli_case(report.plots_flag
  ARGS run ${GOOD}/small_sweep.json --plots --out out --quiet
  TEXT "Plotted speed_time.png distance_time.png objective_heatmap.png"
  PRESENT out/speed_time.png out/distance_time.png out/objective_heatmap.png
  ABSENT out/pareto_front.png out/pareto.csv
  FILE_MATCHES out/report.md "Not drawn: Pareto scatter: the study lists no Pareto metrics")

# --plots on an uncertain study: the spread across the scenarios alone, linked from "Across the
# scenarios"; the plots of the nominal values are left out in one line.
drivesweep_cli_case(report.uncertain_plots
  ARGS run ${GOOD}/uncertainty_scenarios.json --plots --out out --quiet
  TEXT "Plotted robust_spread.png"
  REJECT "warning"
  PRESENT out/robust_spread.png out/plot-data.json
  ABSENT out/speed_time.png out/distance_time.png out/pareto_front.png out/objective_heatmap.png
  FILE_MATCHES
    out/report.md "## Across the scenarios\n[^#]*drawn in \\[robust_spread\\.png\\]\\(robust_spread\\.png\\)"
    out/report.md "## Plots\n\n### Spread across the scenarios\n\n!\\[Spread across the scenarios\\]\\(robust_spread\\.png\\)"
    out/report.md "Not drawn: Speed, distance and heat-map plots: an uncertain study draws its spread across the scenarios and its Pareto front over the statistics only"
    out/report.md "Not drawn: Pareto scatter: the study lists no Pareto metrics"
    out/plot-data.json [["kind":"box".*"boxes":\[{"label":"#1","highlight":true,"min":]]
  FIXTURE_SETUP report_uncertain_plots)
drivesweep_cli_files_check(report.uncertain_plots_png report_uncertain_plots ${CMAKE_CURRENT_SOURCE_DIR}/check_png.cmake
                           ${DRIVESWEEP_CLI_WORK}/report.uncertain_plots/out robust_spread.png)
# An uncertain study's Pareto front is drawn over the statistics across its scenarios.
drivesweep_cli_case(report.uncertain_pareto_plot
  ARGS run ${GOOD}/uncertainty_pareto.json --plots --out out --quiet
  TEXT "Plotted robust_spread.png pareto_front.png"
  REJECT "warning"
  PRESENT out/robust_spread.png out/pareto_front.png out/pareto.csv
  ABSENT out/speed_time.png out/distance_time.png out/objective_heatmap.png
  FILE_MATCHES
    out/plot-data.json [["title":"Pareto front on worst top speed and worst time to 16 ft"]]
    out/report.md "Each value is the design's worst across the 3 scenarios")

# An uncertain search with a continuous parameter: its designs have no nominal rank, and
# report.md's note on the "-" says why.
drivesweep_cli_case(report.uncertain_continuous_search_nominal_rank
  ARGS run ${GOOD}/uncertainty_nlopt_continuous.json --out out --quiet
  FILE_MATCHES
    out/report.md "`-`: infeasible there, or the search's continuous parameters, which give no design a grid rank\\)"
    out/report.md "\n\\| 1 +\\| - +\\|")

# The plotting tool missing: one warning naming the install command, exit 0 as without plots,
# every table written, no PNG (an older run's PNG, in its manifest, is removed), and report.md
# says so.
foreach(tool no_python no_matplotlib)
  if(tool STREQUAL "no_python")
    set(python ${REPORT_DATA}/no_such_dir/python3)
    set(says "python3 was not found (tried ${python})")
  else()
    set(python ${REPORT_DATA}/python_without_matplotlib)
    set(says "matplotlib is missing for ${python}")
  endif()
  set(tables "")
  foreach(f IN LISTS REPORT_TABLES)
    list(APPEND tables out/${f})
  endforeach()
  drivesweep_cli_case(report.${tool}
    ARGS run ${REPORT_DATA}/review_sweep.json --out out --quiet
    EXIT 0
    TEXT "warning: plots not drawn: ${says}; install it with `apt-get install python3-matplotlib`. The tables were written"
    EXPECT "^[^\n]*\n(.*\n)?Wrote out/results.csv, results.json, report.md\nWrote pareto.csv\nwarning: [^\n]*\n$"
    REJECT "Plotted"
    TOUCH out/speed_time.png "an older run's plot" out/.drivesweep-files "speed_time.png\n"
    PRESENT ${tables} out/plot-data.json
    ABSENT out/speed_time.png out/distance_time.png out/pareto_front.png out/objective_heatmap.png
    FILE_MATCHES out/report.md "## Plots\n\n\\*\\*Plots were asked for but not drawn\\*\\*: [^\n]*apt-get install python3-matplotlib"
                 out/report.md "## Pareto front.*## Sensitivity to the assumptions")
  set_tests_properties(cli.report.${tool} PROPERTIES ENVIRONMENT "DRIVESWEEP_PYTHON=${python}")
endforeach()

# Nothing feasible with plots asked for: exit 1 as without plots, nothing to draw, no crash.
drivesweep_cli_case(report.plots_nothing_feasible
  ARGS run ${BAD}/infeasible.json --plots --out out --quiet
  EXIT 1 TEXT "no feasible design"
  PRESENT out/report.md ABSENT out/speed_time.png
  FILE_MATCHES out/report.md "Not drawn: Speed and distance against time: no feasible design")

# The same bytes for any number of threads: tables, the Pareto front, the plot data and PNGs.
set(identical "")
foreach(f IN LISTS REPORT_TABLES REPORT_PNGS)
  list(APPEND identical out@VARIANT@/${f})
endforeach()
drivesweep_cli_case(report.determinism
  ARGS run ${REPORT_DATA}/review_sweep.json --jobs @VARIANT@ --out out@VARIANT@ --quiet
  VARIANTS 1 3 8
  IDENTICAL ${identical} out@VARIANT@/plot-data.json)
