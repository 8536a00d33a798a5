# Command-line tests of the NLopt search ("search": {"method": "nlopt"}), one ctest case per
# row, with the helpers of tests/cli_tests.cmake. Study files are in tests/data/search/.
#
#   drivesweep_bad_search(NAME FILE TEXT ...)  -> "cli.search.bad.NAME.validate" and
#     "cli.search.bad.NAME.run": exit 2, one "error: " line per problem, nothing written.

set(SEARCH_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data/search)

function(drivesweep_bad_search NAME FILE)
  cmake_parse_arguments(PARSE_ARGV 2 S "" "ERROR_LINES" "TEXT")
  set(extra "")
  if(DEFINED S_ERROR_LINES)
    set(extra ERROR_LINES ${S_ERROR_LINES})
  endif()
  drivesweep_cli_case(search.bad.${NAME}.validate
    ARGS validate ${SEARCH_DATA}/${FILE}
    EXIT 2 TEXT ${S_TEXT} ${extra})
  drivesweep_cli_case(search.bad.${NAME}.run
    ARGS run ${SEARCH_DATA}/${FILE} --out out --quiet
    EXIT 2 TEXT ${S_TEXT} ${extra}
    ABSENT out/results.json out/results.csv out/report.md out)
endfunction()

# --- bad input: exit 2 --------------------------------------------------------------------
drivesweep_bad_search(unknown_algorithm unknown_algorithm.json ERROR_LINES 1
  TEXT [[unknown_algorithm.json: /search/algorithm = "LN_COBYLAA"; not an NLopt algorithm drivesweep can use; did you mean "LN_COBYLA"? valid: LN_COBYLA, LN_BOBYQA, ]]
       "GN_ISRES" "AUGLAG")
drivesweep_bad_search(gradient_algorithm gradient_algorithm.json ERROR_LINES 1
  TEXT [[gradient_algorithm.json: /search/algorithm = "LD_MMA"; needs gradients, which the drivetrain model does not give; derivative-free ones: LN_COBYLA,]])
drivesweep_bad_search(max_evaluations_zero max_evaluations_zero.json ERROR_LINES 1
  TEXT "max_evaluations_zero.json: /search/max_evaluations = 0; must be a whole number >= 1")
drivesweep_bad_search(max_evaluations_negative max_evaluations_negative.json ERROR_LINES 1
  TEXT "max_evaluations_negative.json: /search/max_evaluations = -5; must be a whole number >= 1")
drivesweep_bad_search(three_problems three_problems.json ERROR_LINES 3
  TEXT "three_problems.json: /search/seed = -1; must be a whole number >= 0"
       "three_problems.json: /search/relative_tolerance = 0; must be > 0 and < 1"
       "three_problems.json: /search/starts = 0; must be a whole number from 1 to 1000")
drivesweep_bad_search(unknown_key unknown_key.json ERROR_LINES 1
  TEXT [[unknown_key.json: /search/algoritm: unknown key; did you mean "algorithm"?]])
drivesweep_bad_search(nothing_to_optimise nothing_to_optimise.json ERROR_LINES 1
  TEXT [[nothing_to_optimise.json: /parameters: nothing to optimise: no parameter is a continuous interval {"from", "to"} or has more than one value; use "search": {"method": "grid"}]])
drivesweep_bad_search(fixed_by_constraint fixed_by_constraint.json ERROR_LINES 1
  TEXT [[fixed_by_constraint.json: /parameters: nothing left to optimise: every varying parameter is fixed by a constraint (rear_wheel_diameter_in by ride_height); use "search": {"method": "grid"}]])
drivesweep_bad_search(unconstrained_algorithm unconstrained_algorithm.json ERROR_LINES 1
  TEXT [[unconstrained_algorithm.json: /search/algorithm = "LN_BOBYQA"; cannot take constraints, and this search gives NLopt 2 (wheel_speed_match: mismatch <= 0.5 %, traction_ratio >= 1); use one that can: LN_COBYLA, GN_ORIG_DIRECT, GN_ORIG_DIRECT_L, GN_ISRES, AUGLAG (with a local_algorithm)]])
drivesweep_bad_search(local_on_cobyla local_on_cobyla.json ERROR_LINES 1
  TEXT [[local_on_cobyla.json: /search/local_algorithm = "LN_BOBYQA"; only AUGLAG, G_MLSL and G_MLSL_LDS take a local algorithm; LN_COBYLA does not]])
drivesweep_bad_search(auglag_bad_local auglag_bad_local.json ERROR_LINES 1
  TEXT [[auglag_bad_local.json: /search/local_algorithm = "GN_ISRES"; must be a local derivative-free NLopt algorithm; valid: LN_COBYLA, LN_BOBYQA, LN_NEWUOA_BOUND, LN_PRAXIS, LN_NELDERMEAD, LN_SBPLX]])
drivesweep_bad_search(newuoa_one_variable newuoa_one_variable.json ERROR_LINES 1
  TEXT [[newuoa_one_variable.json: /search/algorithm = "LN_NEWUOA_BOUND"; needs at least 2 variables, and this search has 1; use LN_BOBYQA]])
drivesweep_bad_search(report_block report_block.json ERROR_LINES 1
  TEXT [[report_block.json: /report: the Pareto front, sensitivity table and plots are built from a grid run's feasible designs]])

# --- nothing feasible: exit 1, the binding constraint named, the results written -------------
drivesweep_cli_case(search.infeasible.limit_discrete
  ARGS run ${SEARCH_DATA}/infeasible_limit.json --out out --quiet
  EXIT 1 TEXT "no feasible design: top_speed_mph >= 1000 binds: the closest the search came is "
  PRESENT out/results.json out/results.csv out/report.md
  FILE_MATCHES out/results.json [["feasible": 0,]] out/results.json [["constraint": "limits"]])
drivesweep_cli_case(search.infeasible.limit_continuous
  ARGS run ${SEARCH_DATA}/infeasible_continuous.json --out out --quiet
  EXIT 1 TEXT "no feasible design: top_speed_mph >= 1000 binds: the closest the search came is "
  PRESENT out/results.json out/results.csv out/report.md)
drivesweep_cli_case(search.infeasible.ride_height
  ARGS run ${SEARCH_DATA}/infeasible_ride_height.json --out out --quiet
  EXIT 1
  TEXT "no feasible design: ride_height (rear - front wheel radius = 0.5 in) binds: no front_wheel_diameter_in in its range gives a rear_wheel_diameter_in in 4..5"
  PRESENT out/results.json out/results.csv out/report.md
  FILE_MATCHES out/results.json [["constraint": "ride_height"]])

# --- good runs -------------------------------------------------------------------------------
# A budget too small for any run to converge: its best point is shown, never as a bound, and
# the buildable design is not measured against it.
drivesweep_cli_case(search.good.budget_too_small_is_no_bound
  ARGS run ${SEARCH_DATA}/budget_too_small.json --out out --quiet
  TEXT "Best continuous point found (not a bound: run 1 (centre) ended budget_reached): top_speed_mph "
  REJECT "a bound\\)" "from the bound"
  FILE_MATCHES out/results.json [["continuous_optimum_is_a_bound": false]]
    out/report.md "\\| best continuous point found \\(not a bound: run 1 \\(centre\\) ended budget_reached\\) \\|")
# max_evaluations is the whole search's budget: 3 evaluations over both starts, said so on the
# console, in report.md and in results.json.
drivesweep_cli_case(search.good.budget_is_the_whole_search
  ARGS run ${SEARCH_DATA}/budget_too_small.json --out out --quiet
  TEXT "Budget: 3 of the budget of 3 NLopt evaluations spent; the budget was reached and the search stopped there\n"
  FILE_MATCHES out/results.json [["max_evaluations": 3,]] out/results.json [["evaluations_spent": 3,]]
    out/results.json [["budget_reached": true,]]
    out/report.md "Budget: 3 of the budget of 3 NLopt evaluations spent; the budget was reached")
# A mixed search whose budget runs out before every combination is judged stops there and says
# so; with nothing feasible found yet it names no binding constraint (none was proven).
drivesweep_cli_case(search.good.budget_cut_short
  ARGS run ${SEARCH_DATA}/budget_cut_short.json --out out --quiet
  EXIT 1
  TEXT "before every combination of the buildable axes was judged"
    "no feasible design found before the evaluation budget (max_evaluations 500) was spent"
  REJECT "binds"
  PRESENT out/results.json out/results.csv out/report.md
  FILE_MATCHES out/results.json [["buildable_search_cut_short": true,]]
    out/results.json [["evaluations_spent": 500,]])
# The analytic case: the top speed under traction is K* omega_NL = 40.488139 mph (the
# gtest NloptSearch.TopSpeedUnderTractionIsWhereStallTorqueMeetsTheTractionLimit derives it).
drivesweep_cli_case(search.good.analytic
  ARGS run ${SEARCH_DATA}/analytic_top_speed.json --out out --quiet
  TEXT "Search: NLopt LN_COBYLA, continuous strategy, 4 starts"
       "Best buildable design: top_speed_mph 40.488139 (0 % from the bound)"
       "Wrote out/results.csv, results.json, report.md"
  FILE_MATCHES out/results.json [["optimizer": {]] out/report.md "## Optimizer")
drivesweep_cli_case(search.good.auglag
  ARGS run ${SEARCH_DATA}/analytic_auglag.json --out out --quiet
  TEXT "Search: NLopt AUGLAG" "Best buildable design: top_speed_mph 40.48")
drivesweep_cli_case(search.good.isres
  ARGS run ${SEARCH_DATA}/analytic_isres.json --out out --quiet
  TEXT "Search: NLopt GN_ISRES" "Best buildable design: top_speed_mph 40.4")
drivesweep_cli_case(search.good.tooth_count_interval
  ARGS run ${SEARCH_DATA}/tooth_count_interval.json --out out --quiet
  TEXT "Designs: 426387 raw, " "Best buildable design: top_speed_mph 31.023697")
# validate counts a whole-number interval's designs as the search does (it once showed it as
# continuous and counted 14703 raw designs): 29 x 29 pulleys, 13 x 13 wheels, 3 limits.
drivesweep_cli_case(search.good.tooth_count_interval.validate
  ARGS validate ${SEARCH_DATA}/tooth_count_interval.json
  TEXT "Raw grid: 426387 designs" EXPECT "front_pulley_teeth +12\\.\\.40 +29\n")
drivesweep_cli_case(search.good.validate_shows_search
  ARGS validate ${STUDIES}/shear-force-optimize.json
  TEXT "valid study" "Search: NLopt LN_COBYLA, at most 2000 evaluations in all its runs")

# Same seed, same bytes: a deterministic local run, and a stochastic global one.
drivesweep_cli_case(search.determinism.cobyla
  ARGS run ${STUDIES}/shear-force-optimize.json --out out@VARIANT@ --quiet
  VARIANTS a b
  IDENTICAL out@VARIANT@/results.json out@VARIANT@/results.csv out@VARIANT@/report.md)
drivesweep_cli_case(search.determinism.isres
  ARGS run ${SEARCH_DATA}/analytic_isres.json --out out@VARIANT@ --quiet
  VARIANTS a b
  IDENTICAL out@VARIANT@/results.json out@VARIANT@/results.csv out@VARIANT@/report.md)
