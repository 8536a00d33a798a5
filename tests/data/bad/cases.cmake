# The command-line test table: one row per ctest case ("cli.<name>"). The row functions and the
# path variables (BAD, GOOD, TEMPLATES, STUDIES, REFERENCE, DRIVESWEEP_CLI_WORK) are defined in
# tests/cli_tests.cmake. Commands run in a fresh folder of their own, so "out.csv" or "out" below
# is inside the case's folder.
#
# Bad input is exit 2 with one "error: " line per problem, naming the file, the JSON pointer or
# line, the value and the rule, and no output file. TEXT fragments are literal;
# EXPECT are CMake regexes.

# ---------------------------------------------------------------------------------------------
# Broken design files: `simulate FILE --csv out.csv` (no out.csv written)
# ---------------------------------------------------------------------------------------------
drivesweep_bad_design(missing_file no_such_design.json
  TEXT "no_such_design.json: cannot open: no such file")
drivesweep_bad_design(malformed_json malformed.json
  TEXT "malformed.json:4:27: invalid JSON: unexpected ','")
drivesweep_bad_design(truncated_json truncated.json
  TEXT "truncated.json:6:1: invalid JSON: unexpected end of input")
drivesweep_bad_design(unknown_key unknown_key.json
  TEXT [[unknown_key.json: /constraints/ride_hieght: unknown key; did you mean "ride_height"?]])
drivesweep_bad_design(unknown_parameter unknown_parameter.json
  TEXT [[unknown_parameter.json: /parameters/front_puley_teeth: unknown parameter; did you mean "front_pulley_teeth"?]])
drivesweep_bad_design(wrong_type_string wrong_type_string.json
  TEXT [[wrong_type_string.json: /parameters/total_weight_lb = "30"; must be a number]])
drivesweep_bad_design(wrong_type_object_setting wrong_type_object_setting.json
  TEXT [[wrong_type_object_setting.json: /simulation/time_step_s = {"value":0.02}; must be a number]])
drivesweep_bad_design(tooth_count_fraction tooth_fraction.json
  TEXT "tooth_fraction.json: /parameters/front_pulley_teeth = 20.5; must be a whole number of teeth")
drivesweep_bad_design(total_weight_zero total_weight_zero.json
  TEXT "total_weight_zero.json: /parameters/total_weight_lb = 0; must be > 0")
drivesweep_bad_design(front_wheel_negative front_wheel_negative.json
  TEXT "front_wheel_negative.json: /parameters/front_wheel_diameter_in = -2.5; must be > 0")
drivesweep_bad_design(rear_wheel_zero rear_wheel_zero.json
  TEXT "rear_wheel_zero.json: /parameters/rear_wheel_diameter_in = 0; must be > 0")
drivesweep_bad_design(tooth_count_zero teeth_zero.json
  TEXT "teeth_zero.json: /parameters/rear_motor_pulley_teeth = 0; must be > 0")
drivesweep_bad_design(motor_kv_zero kv_zero.json
  TEXT "kv_zero.json: /parameters/motor_kv_rpm_per_volt = 0; must be > 0")
drivesweep_bad_design(battery_voltage_negative voltage_negative.json
  TEXT "voltage_negative.json: /parameters/battery_voltage_v = -22.2; must be > 0")
drivesweep_bad_design(friction_zero friction_zero.json
  TEXT "friction_zero.json: /parameters/friction_coefficient = 0; must be > 0")
drivesweep_bad_design(time_step_zero time_step_zero.json
  TEXT "time_step_zero.json: /simulation/time_step_s = 0; must be > 0")
drivesweep_bad_design(total_time_zero total_time_zero.json
  TEXT "total_time_zero.json: /simulation/total_time_s = 0; must be > 0")
drivesweep_bad_design(total_time_negative total_time_negative.json
  TEXT "total_time_negative.json: /simulation/total_time_s = -5; must be > 0")
drivesweep_bad_design(efficiency_zero efficiency_zero.json
  TEXT "efficiency_zero.json: /parameters/drivetrain_efficiency = 0; must be in (0, 1]")
drivesweep_bad_design(efficiency_above_one efficiency_above_one.json
  TEXT "efficiency_above_one.json: /parameters/drivetrain_efficiency = 1.2; must be in (0, 1]")
drivesweep_bad_design(speed_factor_zero speed_factor_zero.json
  TEXT "speed_factor_zero.json: /parameters/speed_factor = 0; must be in (0, 1]")
drivesweep_bad_design(speed_factor_above_one speed_factor_above_one.json
  TEXT "speed_factor_above_one.json: /parameters/speed_factor = 1.2; must be in (0, 1]")
drivesweep_bad_design(time_step_above_total_time time_step_above_total.json
  TEXT "time_step_above_total.json: /simulation/time_step_s = 6; must be <= total_time_s")
drivesweep_bad_design(current_limit_negative current_limit_negative.json
  TEXT "current_limit_negative.json: /parameters/current_limit_a = -1; must be >= 0")
drivesweep_bad_design(three_problems three_problems.json ERROR_LINES 3
  TEXT "three_problems.json: /parameters/total_weight_lb = 0; must be > 0"
       "three_problems.json: /parameters/speed_factor = 1.2; must be in (0, 1]"
       "three_problems.json: /parameters/front_pulley_teeth = 20.5; must be a whole number of teeth")
# A whole number a double cannot hold is refused, not rounded (18446744073709551617 read as
# ...616).
drivesweep_bad_design(teeth_beyond_64_bits teeth_beyond_64_bits.json ERROR_LINES 1
  TEXT "teeth_beyond_64_bits.json: /parameters/front_pulley_teeth = 18446744073709551617; not exactly representable: beyond 2^53 = 9007199254740992 a double holds only some whole numbers, and this one would read as 18446744073709551616")
# Past a parameter's hard bound the model's arithmetic means nothing: an error (a 1e308 in wheel,
# a 1e6 V battery were ranked).
drivesweep_bad_design(wheel_1e308 wheel_1e308.json ERROR_LINES 1
  TEXT "wheel_1e308.json: /parameters/front_wheel_diameter_in = 1e+308; must be <= 10000 in: beyond that the model's arithmetic is meaningless")
drivesweep_bad_study(battery_1e6_v battery_1e6_v.json ERROR_LINES 1
  TEXT "battery_1e6_v.json: /parameters/battery_voltage_v = 1000000.0; must be <= 10000 V: beyond that the model's arithmetic is meaningless")
# Outside the plausible range of a robot drive: a warning naming the range and, for a length,
# the unit slip; the study is valid and runs (60 mm wheels written as inches ranked at 372 mph).
foreach(command validate run)
  set(options)
  if(command STREQUAL "run")
    set(options --out out --quiet)
  endif()
  drivesweep_cli_case(warning.wheel_60_in.${command}
    ARGS ${command} ${BAD}/wheel_60_in.json ${options}
    TEXT "warning: ${BAD}/wheel_60_in.json: /parameters/front_wheel_diameter_in = 60; outside the plausible range for a robot drive, 0.5 to 12 in; a metric length written in inches? 60 mm = 2.362 in"
         "warning: ${BAD}/wheel_60_in.json: /parameters/rear_wheel_diameter_in = 61; outside the plausible range for a robot drive, 0.5 to 12 in; a metric length written in inches? 61 mm = 2.402 in")
endforeach()
drivesweep_cli_case(warning.set_battery_1000_v
  ARGS simulate --set battery_voltage_v=1000 --json
  TEXT "warning: --set battery_voltage_v=1000: outside the plausible range for a robot drive, 3 to 60 V"
       [["battery_voltage_v": 1000]])
drivesweep_bad_design(simulate_list design_with_list.json
  TEXT "design_with_list.json: /parameters/gearbox_reduction = [15, 19]; simulate takes one design")
drivesweep_bad_design(simulate_range design_with_range.json
  TEXT "design_with_range.json: /parameters/front_pulley_teeth = 18..22 step 1; simulate takes one design")

# An out.csv that already exists is left as it was when the design is bad.
drivesweep_cli_case(bad.csv_kept_on_bad_design
  ARGS simulate ${BAD}/speed_factor_above_one.json --csv out.csv
  EXIT 2 TEXT "speed_factor_above_one.json: /parameters/speed_factor = 1.2"
  TOUCH out.csv "the previous run's CSV\n")
drivesweep_cli_case(bad.csv_into_missing_folder
  ARGS simulate --csv no_such_folder/out.csv
  EXIT 3 TEXT "no_such_folder/out.csv: cannot create a file here"
  ABSENT no_such_folder)

# Broken templates (tests/data/templates): the message names file:line.
drivesweep_bad_template(missing_value missing_value.txt
  TEXT "missing_value.txt:11: TimeStep (s): missing value")
drivesweep_bad_template(unparsable_value unparsable_value.txt
  TEXT [[unparsable_value.txt:21: Front Pulley Teeth: value "abc" is not a number]])
drivesweep_bad_template(out_of_range out_of_range.txt
  TEXT "out_of_range.txt:32: Speed_Factor = 1.2; must be in (0, 1] (speed_factor)")
drivesweep_bad_template(duplicate_line duplicate_line.txt
  TEXT "duplicate_line.txt:42: Current Limit (Amps): duplicate entry (first on line 40)")
drivesweep_bad_template(missing_line missing_line.txt
  TEXT [[missing_line.txt: missing line "Kv (rpm/Volt): VALUE"]])
drivesweep_bad_template(empty empty.txt
  TEXT "empty.txt: file is empty")
drivesweep_bad_template(several_problems several_problems.txt ERROR_LINES 6
  TEXT [[several_problems.txt:18: Gearbox Reduction: value "19abc" is not a number]]
       "several_problems.txt:21: Front Pulley Teeth = 20.5; must be a whole number of teeth"
       "several_problems.txt:40: Battery Voltage (V) = -22.2; must be > 0"
       "several_problems.txt:47: Coefficient of Friction: duplicate entry (first on line 46)"
       [[several_problems.txt: missing line "Rear Wheel Diameter (in): VALUE"]]
       "several_problems.txt:11: TimeStep (s) = 0; must be > 0")

# simulate --set and the other simulate options.
drivesweep_cli_case(bad.set_tooth_fraction
  ARGS simulate --set front_pulley_teeth=20.5 --csv out.csv
  EXIT 2 ABSENT out.csv
  TEXT "--set front_pulley_teeth=20.5: front_pulley_teeth must be a whole number of teeth")
drivesweep_cli_case(bad.set_unknown_name
  ARGS simulate --set nosuch=1
  EXIT 2 TEXT [[--set nosuch=1: unknown parameter "nosuch"]])
drivesweep_cli_case(bad.set_misspelt_name
  ARGS simulate --set front_puley_teeth=20
  EXIT 2 TEXT [[--set front_puley_teeth=20: unknown parameter "front_puley_teeth"; did you mean "front_pulley_teeth"?]])
drivesweep_cli_case(bad.set_without_equals
  ARGS simulate --set x
  EXIT 2 TEXT "--set x: expected NAME=VALUE")
drivesweep_cli_case(bad.set_not_a_number
  ARGS simulate --set total_weight_lb=30lb
  EXIT 2 TEXT [[--set total_weight_lb=30lb: "30lb" is not a number]])
drivesweep_cli_case(bad.set_out_of_range
  ARGS simulate --set drivetrain_efficiency=1.2
  EXIT 2 TEXT "--set drivetrain_efficiency=1.2: drivetrain_efficiency must be in (0, 1]")
drivesweep_cli_case(bad.set_three_problems
  ARGS simulate --set speed_factor=0 --set nosuch=3 --set x --csv out.csv
  EXIT 2 ERROR_LINES 3 ABSENT out.csv
  TEXT "--set speed_factor=0: speed_factor must be in (0, 1]"
       [[--set nosuch=3: unknown parameter "nosuch"]]
       "--set x: expected NAME=VALUE")
drivesweep_cli_case(bad.set_on_template
  ARGS simulate ${REFERENCE}/DrivetrainInputTemplate.txt --set rear_pulley_teeth=-28
  EXIT 2 TEXT "--set rear_pulley_teeth=-28: rear_pulley_teeth must be > 0")
drivesweep_cli_case(bad.dt_zero
  ARGS simulate --dt 0 --csv out.csv
  EXIT 2 ABSENT out.csv TEXT "time_step_s = 0; must be > 0 (--dt)")
drivesweep_cli_case(bad.t_end_negative
  ARGS simulate --t-end -1
  EXIT 2 TEXT "total_time_s = -1; must be > 0 (--t-end)")
drivesweep_cli_case(bad.dt_above_t_end
  ARGS simulate --dt 10
  EXIT 2 TEXT "time_step_s = 10; must be <= total_time_s (--dt)")
drivesweep_cli_case(bad.unknown_method
  ARGS simulate --method rk4
  EXIT 2 TEXT [[--method rk4: must be "euler" or "exact"]])
drivesweep_cli_case(bad.distance_zero
  ARGS simulate --distance-ft 0
  EXIT 2 TEXT "--distance-ft 0: must be a finite number > 0")

# ---------------------------------------------------------------------------------------------
# Broken studies, for `validate` and `run --out out` (no results written)
# ---------------------------------------------------------------------------------------------
drivesweep_bad_study(missing_file no_such_study.json
  TEXT "no_such_study.json: cannot open: no such file")
drivesweep_bad_study(malformed_json malformed.json
  TEXT "malformed.json:4:27: invalid JSON")
drivesweep_bad_study(unknown_key unknown_key.json
  TEXT [[unknown_key.json: /constraints/ride_hieght: unknown key; did you mean "ride_height"?]])
drivesweep_bad_study(range_step_zero range_step_zero.json
  TEXT "range_step_zero.json: /parameters/front_pulley_teeth/step = 0; must be > 0")
drivesweep_bad_study(range_step_negative range_step_negative.json
  TEXT "range_step_negative.json: /parameters/front_wheel_diameter_in/step = -1; must be > 0")
drivesweep_bad_study(range_from_above_to range_from_above_to.json
  TEXT [[range_from_above_to.json: /parameters/front_pulley_teeth/from = 40; must be <= "to" (12)]])
drivesweep_bad_study(count_zero count_zero.json
  TEXT "count_zero.json: /parameters/front_wheel_diameter_in/count = 0; must be a whole number >= 1")
drivesweep_bad_study(count_fractional count_fractional.json
  TEXT "count_fractional.json: /parameters/front_wheel_diameter_in/count = 2.5; must be a whole number >= 1")
drivesweep_bad_study(bare_interval_in_grid bare_interval.json
  TEXT "bare_interval.json: /parameters/gearbox_reduction = 10 to 30 (continuous)"
       [[a grid search needs discrete values: add "step" or "count"]])
drivesweep_bad_study(empty_list empty_list.json
  TEXT "empty_list.json: /parameters/gearbox_reduction: empty list; give at least one value")
drivesweep_bad_study(duplicate_in_list duplicate_in_list.json
  TEXT "duplicate_in_list.json: /parameters/gearbox_reduction/2 = 15; appears twice in the list")
drivesweep_bad_study(same_as_unknown same_as_unknown.json
  TEXT [[same_as_unknown.json: /parameters/rear_motor_pulley_teeth/same_as = "front_motor_puley_teeth"; not a parameter; did you mean "front_motor_pulley_teeth"?]])
drivesweep_bad_study(same_as_itself same_as_self.json
  TEXT [[same_as_self.json: /parameters/rear_motor_pulley_teeth/same_as = "rear_motor_pulley_teeth"; a parameter cannot be the same as itself]])
drivesweep_bad_study(same_as_cycle same_as_cycle.json
  TEXT [[same_as_cycle.json: /parameters/front_motor_pulley_teeth/same_as = "rear_motor_pulley_teeth"; same_as links form a cycle]])
drivesweep_bad_study(limit_unknown_metric limit_unknown_metric.json
  TEXT [[limit_unknown_metric.json: /constraints/limits/0/metric = "top_sped_mph"; not a metric; did you mean "top_speed_mph"?]])
drivesweep_bad_study(objective_unknown_metric objective_unknown_metric.json
  TEXT [[objective_unknown_metric.json: /objective/maximize = "top_speed_mp"; not a metric; did you mean "top_speed_mph"?]])
# The objective's "then" (the tie-break): a metric name with a did-you-mean, an object.
drivesweep_bad_study(objective_then_unknown_metric objective_then_unknown_metric.json ERROR_LINES 1
  TEXT [[objective_then_unknown_metric.json: /objective/then/maximize = "top_speed_mp"; not a metric; did you mean "top_speed_mph"?]])
drivesweep_bad_study(objective_then_not_object objective_then_not_object.json ERROR_LINES 1
  TEXT [[objective_then_not_object.json: /objective/then = "top_speed_mph"; must be an object]])
# A name of the other table is named as such, the closest name of either table is suggested, and
# the message points to the list (unknown names once listed nothing).
drivesweep_bad_study(metric_as_parameter metric_as_parameter.json ERROR_LINES 2
  TEXT [[metric_as_parameter.json: /parameters/top_sped_mph: unknown parameter; did you mean the metric "top_speed_mph"? (see drivesweep list parameters)]]
       [[metric_as_parameter.json: /parameters/top_speed_mph: unknown parameter; "top_speed_mph" is a metric, not a parameter (see drivesweep list parameters)]])
drivesweep_bad_study(parameter_as_metric parameter_as_metric.json ERROR_LINES 1
  TEXT [[parameter_as_metric.json: /constraints/limits/0/metric = "gearbox_reduction"; not a metric; "gearbox_reduction" is a parameter, not a metric (see drivesweep list metrics)]])
drivesweep_bad_study(limit_min_above_max limit_min_above_max.json
  TEXT "limit_min_above_max.json: /constraints/limits/0/min = 20; must be <= max (10)")
drivesweep_bad_study(two_objectives two_objectives.json
  TEXT [[two_objectives.json: /objective: give one of "minimize" or "maximize", not both]])
drivesweep_bad_study(time_to_distance_without_distance time_to_distance_no_distance.json
  TEXT [[time_to_distance_no_distance.json: /objective: time_to_distance_s needs "distance_ft" or "distance_m"]])
drivesweep_bad_study(grid_above_max_designs huge_grid.json
  TEXT "huge_grid.json: /parameters: the raw grid has 1.968e+13 designs, more than --max-designs (1e+12)")
drivesweep_bad_study(duplicate_keys duplicate_keys.json
  TEXT [[duplicate_keys.json: /parameters/gearbox_reduction: duplicate key "gearbox_reduction"]])
drivesweep_bad_study(top_level_array top_level_array.json
  TEXT "top_level_array.json: top level is an array; expected a JSON object")
drivesweep_bad_study(empty_file empty.json
  TEXT "empty.json: file is empty")
drivesweep_bad_study(directory a_directory.json
  TEXT "a_directory.json: is a directory, not a file")
drivesweep_bad_study(null_value null_value.json
  TEXT "null_value.json: /parameters/gearbox_reduction = null; must be a number")
drivesweep_bad_study(number_out_of_range number_overflow.json
  TEXT "number_overflow.json:3:38: number out of range: 1e400 does not fit in a double")
drivesweep_bad_study(simulation_method wrong_simulation_method.json
  TEXT [[wrong_simulation_method.json: /simulation/method = "runge-kutta"; must be "exact" or "euler"]])
# "search": {"method": "nlopt"} is valid; its bad input is in tests/search_cli_tests.cmake.
drivesweep_bad_study(search_unknown search_unknown.json
  TEXT [[search_unknown.json: /search/method = "annealing"; must be "grid" or "nlopt"]])
drivesweep_bad_study(output_top_zero output_top_zero.json
  TEXT "output_top_zero.json: /output/top = 0; must be a whole number from 1 to 1000000")
# A grid in which some combinations have p + q = 0 (no normal loads can be computed): the rule
# holds for every design of the grid, not only the base design.
drivesweep_bad_study(cog_sum_zero_in_grid cog_sum_zero_in_grid.json
  TEXT "cog_sum_zero_in_grid.json: /parameters/cog_to_front_contact_in"
       "cog_from_rear_contact_in + cog_to_front_contact_in must be > 0")

# ---------------------------------------------------------------------------------------------
# The rest of the bad-input corpus, for `validate` and `run --out out` (exit 2, one "error: "
# line per problem, nothing written). The unreadable file is made at test time
# (tests/run_outputs_cli_tests.cmake: cli.unreadable_*).
# ---------------------------------------------------------------------------------------------
# Files that are not JSON text: the message names the file and line:col.
drivesweep_bad_study(not_json not_json.json ERROR_LINES 1
  TEXT "not_json.json:1:2: invalid JSON: invalid literal")
drivesweep_bad_study(top_level_string top_level_string.json ERROR_LINES 1
  TEXT "top_level_string.json: top level is a string; expected a JSON object")
drivesweep_bad_study(binary_file binary.json ERROR_LINES 1
  TEXT "binary.json:1:8: a NUL byte: binary data, not JSON text; expected a JSON object")
drivesweep_bad_study(latin1 latin1.json ERROR_LINES 1
  TEXT "latin1.json:3:29: not valid UTF-8")
drivesweep_bad_study(utf16 utf16.json ERROR_LINES 1
  TEXT "utf16.json: UTF-16 text (it starts with a UTF-16 byte order mark); save it as UTF-8")
drivesweep_bad_design(binary_design binary.json ERROR_LINES 1
  TEXT "binary.json:1:8: a NUL byte: binary data, not JSON text")
drivesweep_bad_design(latin1_design latin1.json ERROR_LINES 1
  TEXT "latin1.json:3:29: not valid UTF-8")

# A study's "baseline": one design, as parameter values or a design file (relative to the study).
drivesweep_bad_study(baseline_unknown_parameter baseline_unknown_parameter.json ERROR_LINES 1
  TEXT [[baseline_unknown_parameter.json: /baseline/front_puley_teeth: unknown parameter; did you mean "front_pulley_teeth"?]])
drivesweep_bad_study(baseline_not_scalar baseline_not_scalar.json ERROR_LINES 1
  TEXT "baseline_not_scalar.json: /baseline/front_pulley_teeth = [20,21]; must be a number: a baseline is one design")
drivesweep_bad_study(baseline_wrong_type baseline_wrong_type.json ERROR_LINES 1
  TEXT "baseline_wrong_type.json: /baseline = 5; must be an object of parameter values or the name of a design file")
drivesweep_bad_study(baseline_beyond_hard_bound baseline_beyond_hard_bound.json ERROR_LINES 1
  TEXT "baseline_beyond_hard_bound.json: /baseline/front_wheel_diameter_in = 1e+308; must be <= 10000 in: beyond that the model's arithmetic is meaningless")
drivesweep_bad_study(baseline_missing_file baseline_missing_file.json ERROR_LINES 1
  TEXT [[baseline_missing_file.json: /baseline = "no_such_design.json"; in the design file: ]]
       "no_such_design.json: cannot open: no such file")
drivesweep_bad_study(baseline_design_file_varies baseline_design_file_varies.json ERROR_LINES 1
  TEXT [[baseline_design_file_varies.json: /baseline = "baseline_varying_design.json"; in the design file: ]]
       "baseline_varying_design.json: /parameters/current_limit_a = [60, 80]; a baseline is one design: give a single value")
drivesweep_bad_study(baseline_model_mismatch baseline_model_mismatch.json ERROR_LINES 1
  TEXT [[baseline_model_mismatch.json: /baseline = "baseline_physical_design.json"; the design file's model is "physical", the study's "spec": they must be the same]])

# Huge, tiny and negative-zero numbers, where a range makes them invalid.
drivesweep_bad_study(speed_factor_1e308 speed_factor_1e308.json ERROR_LINES 1
  TEXT "speed_factor_1e308.json: /parameters/speed_factor = 1e+308; must be in (0, 1]")
drivesweep_bad_study(range_to_1e308 range_to_1e308.json ERROR_LINES 1
  TEXT "range_to_1e308.json: /parameters/front_wheel_diameter_in/to = 1e+308; must be <= 10000 in: beyond that the model's arithmetic is meaningless")
drivesweep_bad_study(range_step_denormal range_step_denormal.json ERROR_LINES 1
  TEXT "range_step_denormal.json: /parameters/front_wheel_diameter_in/step = 1e-320; gives more than 1e308 values; at most 1e7 per axis")
drivesweep_bad_study(time_step_1e-308 time_step_1e-308.json ERROR_LINES 1
  TEXT "time_step_1e-308.json: /simulation/time_step_s = 1e-308; must give at most 1e7 steps over total_time_s = 5 ")
drivesweep_bad_study(total_time_1e308 total_time_1e308.json ERROR_LINES 1
  TEXT "total_time_1e308.json: /simulation/time_step_s = 0.02; must give at most 1e7 steps over total_time_s = 1e308 ")
drivesweep_bad_study(weight_tiny_negative weight_tiny_negative.json ERROR_LINES 1
  TEXT "weight_tiny_negative.json: /parameters/total_weight_lb = -1e-308; must be > 0")
drivesweep_bad_study(wheel_minus_zero wheel_minus_zero.json ERROR_LINES 1
  TEXT "wheel_minus_zero.json: /parameters/front_wheel_diameter_in = 0; must be > 0")
drivesweep_bad_study(gearbox_minus_zero gearbox_minus_zero.json ERROR_LINES 1
  TEXT "gearbox_minus_zero.json: /parameters/gearbox_reduction/1 = -0.0; must be > 0")

# Wrong types, section by section.
drivesweep_bad_study(name_not_string name_not_string.json ERROR_LINES 1
  TEXT "name_not_string.json: /name = 42; must be a string")
drivesweep_bad_study(schema_key_number schema_key_number.json ERROR_LINES 1
  TEXT "schema_key_number.json: /$schema = 7; must be a string: the path or URL of drivesweep's study schema")
drivesweep_bad_study(parameters_not_object parameters_not_object.json ERROR_LINES 1
  TEXT "parameters_not_object.json: /parameters = [19,2.5]; must be an object")
drivesweep_bad_study(parameter_boolean parameter_boolean.json ERROR_LINES 1
  TEXT [[parameter_boolean.json: /parameters/gearbox_reduction = true; must be a number, a list, a {"from","to","step"|"count"} range or {"same_as": NAME}]])
drivesweep_bad_study(simulation_not_object simulation_not_object.json ERROR_LINES 1
  TEXT [[simulation_not_object.json: /simulation = "exact"; must be an object]])
drivesweep_bad_study(simulation_method_number simulation_method_number.json ERROR_LINES 1
  TEXT [[simulation_method_number.json: /simulation/method = 1; must be "exact" or "euler"]])
drivesweep_bad_study(constraints_not_object constraints_not_object.json ERROR_LINES 1
  TEXT [[constraints_not_object.json: /constraints = ["ride_height"]; must be an object]])
drivesweep_bad_study(ride_height_offset_string ride_height_offset_string.json ERROR_LINES 1
  TEXT [[ride_height_offset_string.json: /constraints/ride_height/rear_radius_minus_front_radius_in = "0.5"; must be a number]])
drivesweep_bad_study(wheel_speed_match_number wheel_speed_match_number.json ERROR_LINES 1
  TEXT "wheel_speed_match_number.json: /constraints/wheel_speed_match = 0.5; must be an object")
drivesweep_bad_study(limits_not_list limits_not_list.json ERROR_LINES 1
  TEXT [[limits_not_list.json: /constraints/limits = {"metric":"traction_ratio","min":1}; must be a list of {"metric", "min"?, "max"?}]])
drivesweep_bad_study(limit_not_object limit_not_object.json ERROR_LINES 1
  TEXT "limit_not_object.json: /constraints/limits/0 = 1.0; must be an object")
drivesweep_bad_study(limit_min_string limit_min_string.json ERROR_LINES 1
  TEXT [[limit_min_string.json: /constraints/limits/0/min = "1"; must be a number]])
drivesweep_bad_study(limit_metric_number limit_metric_number.json ERROR_LINES 1
  TEXT "limit_metric_number.json: /constraints/limits/0/metric = 7; must be a metric name (a string)")
drivesweep_bad_study(objective_not_object objective_not_object.json ERROR_LINES 1
  TEXT [[objective_not_object.json: /objective = "time_to_distance_s"; must be an object]])
drivesweep_bad_study(objective_metric_number objective_metric_number.json ERROR_LINES 1
  TEXT "objective_metric_number.json: /objective/maximize = 3; must be a metric name (a string)")
drivesweep_bad_study(objective_distance_string objective_distance_string.json ERROR_LINES 1
  TEXT [[objective_distance_string.json: /objective/distance_ft = "16"; must be a number]])
drivesweep_bad_study(output_not_object output_not_object.json ERROR_LINES 1
  TEXT "output_not_object.json: /output = 20; must be an object")
drivesweep_bad_study(output_top_string output_top_string.json ERROR_LINES 1
  TEXT [[output_top_string.json: /output/top = "20"; must be a whole number from 1 to 1000000]])
drivesweep_bad_study(search_not_object search_not_object.json ERROR_LINES 1
  TEXT [[search_not_object.json: /search = "grid"; must be an object]])
drivesweep_bad_study(search_method_number search_method_number.json ERROR_LINES 1
  TEXT [[search_method_number.json: /search/method = 1; must be "grid" or "nlopt"]])
drivesweep_bad_study(report_not_object report_not_object.json ERROR_LINES 1
  TEXT "report_not_object.json: /report = true; must be an object")
drivesweep_bad_study(report_plots_string report_plots_string.json ERROR_LINES 1
  TEXT [[report_plots_string.json: /report/plots = "yes"; must be true or false]])
drivesweep_bad_study(report_pareto_not_list report_pareto_not_list.json ERROR_LINES 1
  TEXT [[report_pareto_not_list.json: /report/pareto = {"minimize":"time_to_distance_s"}; must be a list of {"minimize": METRIC} or {"maximize": METRIC}]])

# Physical ranges not covered above.
drivesweep_bad_study(gearbox_negative gearbox_negative.json ERROR_LINES 1
  TEXT "gearbox_negative.json: /parameters/gearbox_reduction/1 = -19; must be > 0")
drivesweep_bad_study(range_teeth_from_zero range_teeth_from_zero.json ERROR_LINES 1
  TEXT "range_teeth_from_zero.json: /parameters/front_pulley_teeth/from = 0; must be > 0")
drivesweep_bad_study(efficiency_in_range_above_one efficiency_in_range_above_one.json ERROR_LINES 1
  TEXT "efficiency_in_range_above_one.json: /parameters/drivetrain_efficiency/to = 1.1; must be in (0, 1]")
drivesweep_bad_study(inertia_negative inertia_negative.json ERROR_LINES 1
  TEXT "inertia_negative.json: /parameters/rotor_inertia_kg_m2 = -1e-05; must be >= 0")
# One line: the invalid p is not also reported as missing.
drivesweep_bad_study(cog_negative cog_negative.json ERROR_LINES 1
  TEXT "cog_negative.json: /parameters/cog_from_rear_contact_in = -1; must be >= 0")
drivesweep_bad_study(ride_height_tolerance_negative ride_height_tolerance_negative.json ERROR_LINES 1
  TEXT "ride_height_tolerance_negative.json: /constraints/ride_height/tolerance_in = -0.01; must be >= 0")
drivesweep_bad_study(wheel_speed_match_negative wheel_speed_match_negative.json ERROR_LINES 1
  TEXT "wheel_speed_match_negative.json: /constraints/wheel_speed_match/max_mismatch_percent = -0.5; must be >= 0")
drivesweep_bad_study(distance_negative distance_negative.json ERROR_LINES 1
  TEXT "distance_negative.json: /objective/distance_ft = -16; must be > 0")

# Every grid-spec rule of the study loader not covered above: one file per rule.
drivesweep_bad_study(range_missing_to range_missing_to.json ERROR_LINES 1
  TEXT [[range_missing_to.json: /parameters/front_pulley_teeth: a range needs "from" and "to" (and "step" or "count"), or use {"same_as": NAME}]])
drivesweep_bad_study(range_unknown_key range_unknown_key.json ERROR_LINES 1
  TEXT [[range_unknown_key.json: /parameters/front_pulley_teeth/stpe: unknown key; did you mean "step"?]])
drivesweep_bad_study(range_step_and_count range_step_and_count.json ERROR_LINES 1
  TEXT [[range_step_and_count.json: /parameters/front_wheel_diameter_in: give "step" or "count", not both]])
drivesweep_bad_study(range_from_string range_from_string.json ERROR_LINES 1
  TEXT [[range_from_string.json: /parameters/front_pulley_teeth/from = "12"; must be a number]])
drivesweep_bad_study(range_step_string range_step_string.json ERROR_LINES 1
  TEXT [[range_step_string.json: /parameters/front_wheel_diameter_in/step = "0.25"; must be a number]])
drivesweep_bad_study(range_step_fraction_teeth range_step_fraction_teeth.json ERROR_LINES 1
  TEXT "range_step_fraction_teeth.json: /parameters/front_pulley_teeth/step = 0.5; must be a whole number of teeth")
drivesweep_bad_study(count_too_large count_too_large.json ERROR_LINES 1
  TEXT "count_too_large.json: /parameters/front_wheel_diameter_in/count = 100000000.0; must be <= 1e7 values per axis")
drivesweep_bad_study(count_teeth_fraction count_teeth_fraction.json ERROR_LINES 1
  TEXT "count_teeth_fraction.json: /parameters/front_pulley_teeth/count = 4; must be a whole number of teeth")
drivesweep_bad_study(list_item_string list_item_string.json ERROR_LINES 1
  TEXT [[list_item_string.json: /parameters/gearbox_reduction/1 = "19"; must be a number]])
drivesweep_bad_study(list_item_null list_item_null.json ERROR_LINES 1
  TEXT "list_item_null.json: /parameters/gearbox_reduction/1 = null; must be a number")
drivesweep_bad_study(same_as_not_string same_as_not_string.json ERROR_LINES 1
  TEXT "same_as_not_string.json: /parameters/rear_motor_pulley_teeth/same_as = 30; must be a parameter name")
drivesweep_bad_study(same_as_extra_key same_as_extra_key.json ERROR_LINES 1
  TEXT "same_as_extra_key.json: /parameters/rear_motor_pulley_teeth/from: unknown key")
drivesweep_bad_study(same_as_kind_mismatch same_as_kind_mismatch.json ERROR_LINES 1
  TEXT [[same_as_kind_mismatch.json: /parameters/rear_wheel_diameter_in/same_as = "front_pulley_teeth"; links a tooth count and a real-valued parameter; link like with like]])
drivesweep_bad_study(same_as_three_cycle same_as_three_cycle.json ERROR_LINES 3
  TEXT [[same_as_three_cycle.json: /parameters/front_motor_pulley_teeth/same_as = "rear_motor_pulley_teeth"; same_as links form a cycle]]
       [[same_as_three_cycle.json: /parameters/rear_motor_pulley_teeth/same_as = "rear_pulley_teeth"; same_as links form a cycle]]
       [[same_as_three_cycle.json: /parameters/rear_pulley_teeth/same_as = "front_motor_pulley_teeth"; same_as links form a cycle]])
drivesweep_bad_study(cog_only_one cog_only_one.json ERROR_LINES 1
  TEXT "cog_only_one.json: /parameters/cog_from_rear_contact_in: the normal loads need both cog_from_rear_contact_in and cog_to_front_contact_in")

# A section that lacks what it needs, or says one thing twice.
drivesweep_bad_study(objective_without_metric objective_without_metric.json ERROR_LINES 1
  TEXT [[objective_without_metric.json: /objective: needs "minimize" or "maximize" with a metric name]])
drivesweep_bad_study(objective_two_distances objective_two_distances.json ERROR_LINES 1
  TEXT [[objective_two_distances.json: /objective: give "distance_ft" or "distance_m", not both]])
drivesweep_bad_study(objective_needs_cog objective_needs_cog.json ERROR_LINES 1
  TEXT "objective_needs_cog.json: /objective: front_normal_load_n needs cog_from_rear_contact_in and cog_to_front_contact_in")
drivesweep_bad_study(limit_time_without_distance limit_time_without_distance.json ERROR_LINES 1
  TEXT "limit_time_without_distance.json: /constraints/limits/0: time_to_distance_s needs /objective/distance_ft or /objective/distance_m")
drivesweep_bad_study(limit_without_bounds limit_without_bounds.json ERROR_LINES 1
  TEXT [[limit_without_bounds.json: /constraints/limits/0: needs "min", "max" or both]])
drivesweep_bad_study(limit_without_metric limit_without_metric.json ERROR_LINES 1
  TEXT [[limit_without_metric.json: /constraints/limits/0: needs "metric"]])
drivesweep_bad_study(wheel_speed_match_both wheel_speed_match_both.json ERROR_LINES 1
  TEXT [[wheel_speed_match_both.json: /constraints/wheel_speed_match: give exactly one of "max_mismatch_percent" or "max_k_sys_difference_m_per_rad"]])
drivesweep_bad_study(ride_height_without_offset ride_height_without_offset.json ERROR_LINES 1
  TEXT [[ride_height_without_offset.json: /constraints/ride_height: needs "rear_radius_minus_front_radius_in"]])

# Templates that are not UTF-8 text (kept here, beside the JSON ones): file:line:col.
foreach(command simulate import)
  if(command STREQUAL "simulate")
    set(writes --csv out.csv)
    set(written out.csv)
  else()
    set(writes -o design.json)
    set(written design.json)
  endif()
  drivesweep_cli_case(bad.template.latin1.${command}
    ARGS ${command} ${BAD}/template_latin1.txt ${writes}
    EXIT 2 ERROR_LINES 1 ABSENT ${written}
    TEXT "template_latin1.txt:5:32: not valid UTF-8; save the template as UTF-8")
  drivesweep_cli_case(bad.template.nul_byte.${command}
    ARGS ${command} ${BAD}/template_nul.txt ${writes}
    EXIT 2 ERROR_LINES 1 ABSENT ${written}
    TEXT "template_nul.txt:21:23: a NUL byte: binary data, not a DrivetrainInputTemplate.txt text file")
endforeach()
drivesweep_cli_case(bad.template.binary_file.import
  ARGS import ${BAD}/binary.json -o design.json
  EXIT 2 ERROR_LINES 1 ABSENT design.json
  TEXT "binary.json:1:8: a NUL byte: binary data, not a DrivetrainInputTemplate.txt text file")
drivesweep_cli_case(bad.template.directory.import
  ARGS import ${BAD}/a_directory.json -o design.json
  EXIT 2 ERROR_LINES 1 ABSENT design.json
  TEXT "a_directory.json: is a directory, not a file")
drivesweep_cli_case(bad.template.missing_file.import
  ARGS import no_such_template.txt -o design.json
  EXIT 2 ERROR_LINES 1 ABSENT design.json
  TEXT "no_such_template.txt: cannot open: no such file")
drivesweep_cli_case(bad.template.utf16.import
  ARGS import ${BAD}/utf16.json -o design.json
  EXIT 2 ERROR_LINES 1 ABSENT design.json
  TEXT "utf16.json: UTF-16 text (it starts with a UTF-16 byte order mark); save it as UTF-8")

drivesweep_cli_case(bad.max_designs_100.validate
  ARGS validate ${GOOD}/small_sweep.json --max-designs 100
  EXIT 2 TEXT "small_sweep.json: /parameters: the raw grid has 841 designs, more than --max-designs (100)")
drivesweep_cli_case(bad.max_designs_100.run
  ARGS run ${GOOD}/small_sweep.json --max-designs 100 --out out --quiet
  EXIT 2 ABSENT out/results.json out
  TEXT "small_sweep.json: /parameters: the raw grid has 841 designs, more than --max-designs (100)")
drivesweep_cli_case(bad.run_without_objective
  ARGS run ${BAD}/design_with_list.json --out out --quiet
  EXIT 2 ABSENT out/results.json out
  TEXT "design_with_list.json: /objective: missing; a run ranks designs by an objective")
drivesweep_cli_case(bad.run_out_is_a_file
  ARGS run ${STUDIES}/shear-force.json --out taken --quiet
  EXIT 3 TOUCH taken "a file, not a folder\n" TEXT "taken: exists and is not a folder; give --out a folder")

# The output folder is the study's name made safe, inside the working folder; validate shows it
# and run writes there ("../escaped" and absolute names wrote outside it; "", ".", a tab and a
# 300-character name passed validate and failed or misbehaved in run).
foreach(row "escapes;escaped" "absolute;tmp-drivesweep-escaped" "empty;name_empty" "dot;name_dot"
            "tab;name_tab" "300_chars;xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx")
  list(GET row 0 which)
  list(GET row 1 folder)
  drivesweep_cli_case(output_folder.name_${which}.validate
    ARGS validate ${BAD}/name_${which}.json
    TEXT "Output folder: ${folder}/ (")
  drivesweep_cli_case(output_folder.name_${which}.run
    ARGS run ${BAD}/name_${which}.json --quiet
    TEXT "Wrote ${folder}/results.csv, results.json, report.md"
    PRESENT ${folder}/results.json ${folder}/report.md
    ABSENT ../escaped)
endforeach()
# Non-ASCII letters are kept in the folder name, and validate says so.
drivesweep_cli_case(output_folder.name_non_ascii.validate
  ARGS validate ${BAD}/name_non_ascii.json
  TEXT "Output folder: Gänge-ü-19/ (from the name \"Gänge ü/19\": letters, digits, '.', '_', '-' and non-ASCII characters only, inside this folder; run --out DIR writes elsewhere)")
# Nothing feasible: exit 1, the constraint that removed the last designs standing is named (a
# limit by its own name), the results are written.
drivesweep_cli_case(infeasible.run
  ARGS run ${BAD}/infeasible.json --out out --quiet
  EXIT 1 TEXT "no feasible design: top_speed_mph >= 1000 removed the last designs standing: it rejected the 4 that met every constraint applied before it"
  PRESENT out/results.json out/results.csv out/report.md
  FILE_MATCHES out/results.json [["feasible": 0,]])
# Constraints that can never hold: the study is valid (validate exits 0), the run finds nothing
# feasible (exit 1, the constraint named) and writes complete files.
foreach(never limit ride_height)
  drivesweep_cli_case(infeasible.never_holds_${never}.validate
    ARGS validate ${BAD}/never_holds_${never}.json
    TEXT "valid study")
endforeach()
drivesweep_cli_case(infeasible.never_holds_limit.run
  ARGS run ${BAD}/never_holds_limit.json --out out --quiet
  EXIT 1 TEXT "no feasible design: traction_ratio >= 1e+06 removed the last designs standing: it rejected the 8"
  PRESENT out/results.json out/results.csv out/report.md)
drivesweep_cli_case(infeasible.never_holds_ride_height.run
  ARGS run ${BAD}/never_holds_ride_height.json --out out --quiet
  EXIT 1 TEXT "no feasible design: ride_height removed the last designs standing: it rejected the 4"
  PRESENT out/results.json out/results.csv out/report.md)
# The ride height rejects the most (12 of 18) but the top-speed limit removed the last 3: the
# limit is named, and each limit is counted under its own name in the console, results.json and
# report.md.
drivesweep_cli_case(infeasible.last_standing_limit.run
  ARGS run ${BAD}/last_standing_limit.json --out out --quiet
  EXIT 1
  TEXT "no feasible design: top_speed_mph >= 1000 removed the last designs standing: it rejected the 3 that met every constraint applied before it"
       "limits 6 (traction_ratio >= 2: 3, top_speed_mph >= 1000: 3)"
  FILE_MATCHES
    out/results.json "\"rejected_by_limit\": \\[\n *{\n *\"limit\": \"traction_ratio >= 2\",\n *\"rejected\": 3\n *},\n *{\n *\"limit\": \"top_speed_mph >= 1000\",\n *\"rejected\": 3\n *}\n *\\],\n *\"last_designs_rejected_by\": \"top_speed_mph >= 1000\""
    out/report.md "\\| - of those, first failing `top_speed_mph >= 1000` \\| 3 \\|.*No design meets every constraint: top_speed_mph >= 1000 removed the last designs standing")

# Usage errors: CLI11's own messages, exit 2.
drivesweep_cli_case(usage.no_subcommand
  ARGS EXIT 2 NO_ERROR_FORMAT TEXT "A subcommand is required")
drivesweep_cli_case(usage.unknown_subcommand
  ARGS frobnicate EXIT 2 NO_ERROR_FORMAT
  TEXT [["frobnicate" is not a drivesweep command; the commands are simulate, import, init, validate, run, fit, list, schema, help and version (drivesweep help)]])
drivesweep_cli_case(usage.validate_without_file
  ARGS validate EXIT 2 NO_ERROR_FORMAT TEXT "study is required")
drivesweep_cli_case(usage.simulate_two_files
  ARGS simulate ${GOOD}/design.json ${GOOD}/design.json EXIT 2 NO_ERROR_FORMAT
  TEXT "was not expected")
drivesweep_cli_case(usage.jobs_zero
  ARGS run ${STUDIES}/shear-force.json --jobs 0 --out out EXIT 2 NO_ERROR_FORMAT
  TEXT "--jobs: Value 0 not in range 1 to 1024" ABSENT out)
# NaN would disable the grid-size check: refused like any number that is not finite and > 0.
drivesweep_cli_case(usage.max_designs_nan
  ARGS validate ${GOOD}/small_sweep.json --max-designs nan EXIT 2 NO_ERROR_FORMAT
  TEXT "--max-designs: must be a finite number > 0, not nan")

# ---------------------------------------------------------------------------------------------
# Good cases: exit 0
# ---------------------------------------------------------------------------------------------
drivesweep_cli_case(good.version ARGS --version EXPECT "^drivesweep [0-9]+\\.[0-9]+\\.[0-9]+\nlanes: (baseline|avx2|avx512) \\([^\n]+\\)\n$")
drivesweep_cli_case(good.help
  ARGS --help TEXT "simulate" "import" "validate" "run" "list" "help" "version" "--version")
# help and version as commands (they were options only).
drivesweep_cli_case(good.help_command
  ARGS help TEXT "Usage: drivesweep [OPTIONS] SUBCOMMAND" SAME_OUTPUT_AS --help)
drivesweep_cli_case(good.help_command_run
  ARGS help run TEXT "Usage: drivesweep run [OPTIONS] study" SAME_OUTPUT_AS run --help)
drivesweep_cli_case(good.version_command
  ARGS version EXPECT "^drivesweep [0-9]+\\.[0-9]+\\.[0-9]+\nlanes: (baseline|avx2|avx512) \\([^\n]+\\)\n$" SAME_OUTPUT_AS --version)
drivesweep_cli_case(bad.help_unknown_command
  ARGS help frobnicate EXIT 2 ERROR_LINES 1
  TEXT "help frobnicate: not a drivesweep command; the commands are simulate, import, init, validate, run, fit, list, schema, help and version")
# run --help says it sweeps a grid or searches with NLopt (it said only that it swept a grid).
drivesweep_cli_case(good.run_help
  ARGS run --help
  TEXT "sweep its grid, or search it with NLopt" [["search": {"method": "grid"}]]
       [["search": {"method": "nlopt"}]] "Exit codes: 0 success")
# The names a study may use, with unit, rule, default and description, from the tables the
# loader reads them with (they were only in a document outside the repository).
drivesweep_cli_case(good.list_parameters
  ARGS list parameters
  EXPECT "\nname +unit +allowed +plausible +default +description\n"
         "\nfront_wheel_diameter_in +in +0\\.001 to 10000 in +0\\.5 to 12 in +2\\.5 +Front wheel diameter, 2 r_fw\n"
         "\nfront_pulley_teeth +teeth +whole, 1 to 10000 teeth +8 to 150 teeth +20 +Front belt's driven"
         "\ncog_from_rear_contact_in +in +0 to 10000 in +0 to 48 in +not set +p: ")
drivesweep_cli_case(good.list_metrics
  ARGS list metrics
  EXPECT "\nname +unit +description\n"
         "\ntop_speed_mph +mph +No-load top speed K_sys omega_NL \\(eq\\. 72\\)\n"
         "\ntraction_ratio +- +tau_0 / tau_limit")
# Named rows only, in the order given (the names a shell completion offers after `list metrics`).
drivesweep_cli_case(good.list_named_metrics
  ARGS list metrics traction_ratio top_speed_mph
  EXPECT "\nname +unit +description\n-+\ntraction_ratio +- +tau_0 / tau_limit[^\n]*\ntop_speed_mph +mph +No-load top speed[^\n]*\n$"
  REJECT "time_to_distance_s")
drivesweep_cli_case(good.list_named_parameter
  ARGS list parameters rear_pulley_teeth
  EXPECT "\nrear_pulley_teeth +teeth +whole, 1 to 10000 teeth +8 to 150 teeth +28 [^\n]*\n$"
  REJECT "front_pulley_teeth")
drivesweep_cli_case(bad.list_unknown_names
  ARGS list metrics top_sped_mph front_wheel_diameter_in EXIT 2 ERROR_LINES 2
  TEXT [[list metrics top_sped_mph: not a metric; did you mean "top_speed_mph"? (see drivesweep list metrics)]]
       [[list metrics front_wheel_diameter_in: not a metric; "front_wheel_diameter_in" is a parameter, not a metric]])
drivesweep_cli_case(usage.list_unknown
  ARGS list parts EXIT 2 NO_ERROR_FORMAT TEXT "what: parts not in {parameters,metrics}")
drivesweep_cli_case(good.simulate_help
  ARGS simulate --help TEXT "--set" "--method" "--csv" "--json" "--distance-ft")
drivesweep_cli_case(good.simulate_default
  ARGS simulate
  TEXT "Design: built-in default (spec Table 5)"
       "Method: euler (the spec calculator's explicit Euler loop), dt 0.02 s, 5 s"
       "time_to_distance_s (16 ft)"
  REJECT "do not roll at the same speed" "error")
# The time table has a distance column: at 0.4 s, still at the traction limit (1 g from rest,
# the trapezoid rule exact on a linear speed), 0.5 * 9.80665 m/s^2 * (0.4 s)^2 = 0.784532 m
# = 2.5739 ft.
drivesweep_cli_case(good.simulate_distance_column
  ARGS simulate
  EXPECT "\ntime s +speed mph +distance ft +accel g +force N +torque N m +status\n"
         "\n0\\.4 +8\\.7747 +2\\.5739 +1 +66\\.723 +0\\.16725 +LIMIT\n")
# A force, acceleration or torque that is the round-off of zero at top speed (2.9486e-14 N
# against 66.7 N at the start) prints as 0.
drivesweep_cli_case(good.simulate_round_off_prints_as_zero
  ARGS simulate ${STUDIES}/physical.json
  EXPECT "\n3\\.4 +18\\.153 +[0-9.]+ +0 +0 +0 +MOTOR "
  REJECT "[0-9]e-1[4-9]")
# A design file that names no method runs the method a study runs without one: exact.
drivesweep_cli_case(good.simulate_design_file_method_as_a_study
  ARGS simulate ${GOOD}/same_as_design.json
  TEXT "Method: exact (closed-form solution")
drivesweep_cli_case(good.simulate_template_csv
  ARGS simulate ${REFERENCE}/DrivetrainInputTemplate.txt --csv out.csv
  TEXT "Wrote out.csv"
  FILE_MATCHES out.csv "\nTime\\(s\\),Speed\\(mph\\),Accel\\(g\\),Force\\(N\\),Torque\\(Nm\\),Status"
               out.csv "\n0,0,1,66\\.72332"
               out.csv "\n5,15\\.5118[0-9]*,")
# --csv-plain: one header row and the rows only, which numpy reads with no options; times at
# the step's precision in both layouts (the last row's time was 4.999999999999981).
drivesweep_cli_case(good.simulate_csv_plain
  ARGS simulate ${REFERENCE}/DrivetrainInputTemplate.txt --csv out.csv --csv-plain
  TEXT "Wrote out.csv"
  FILE_MATCHES out.csv "^time_s,speed_mph,accel_g,force_n,torque_nm,status,distance_m\n0,0,1,66\\.72332"
               out.csv "\n0\\.06,1\\.3162110773085183,"
               out.csv "\n5,15\\.5118[0-9]*,[^\n]*,MOTOR,[^,\n]+\n$"
  REJECT "CONFIGURATION"
  FIXTURE_SETUP cli_csv_plain)
drivesweep_cli_case(usage.csv_plain_without_csv
  ARGS simulate --csv-plain EXIT 2 NO_ERROR_FORMAT TEXT "--csv-plain requires --csv")
drivesweep_cli_case(good.simulate_json
  ARGS simulate --json
  EXPECT "^{.*}\n$"
  TEXT [["parameters": {]] [["metrics": {]] [["time_to_distance_s": ]]
  EXPECT [["front_pulley_teeth": 20(\.0)?,]])
drivesweep_cli_case(good.simulate_exact_8ft
  ARGS simulate --method exact --distance-ft 8
  TEXT "Method: exact" "time_to_distance_s (8 ft)  0.720786")
drivesweep_cli_case(good.simulate_mismatched
  ARGS simulate --set rear_pulley_teeth=26
  TEXT "WARNING: the front and rear wheels do not roll at the same speed"
       "K_sys front 0.0025065789 m/rad, rear 0.0026993927 m/rad: mismatch 7.692 %"
       "To sync it: rear_pulley_teeth 28"
       "with K front" "with K rear")
drivesweep_cli_case(good.simulate_design_file
  ARGS simulate ${GOOD}/design.json
  TEXT "Design: " "design.json" "gearbox_reduction             15"
       "Method: exact (closed-form solution" "dt 0.01 s, 3 s" "time_to_distance_s (8 ft)")
drivesweep_cli_case(good.simulate_same_as_scalar
  ARGS simulate ${GOOD}/same_as_design.json --json
  EXPECT [["rear_motor_pulley_teeth": 28(\.0)?
]])
drivesweep_cli_case(good.simulate_template_odd_spacing
  ARGS simulate ${TEMPLATES}/odd_spacing_crlf.txt --json
  SAME_OUTPUT_AS simulate ${REFERENCE}/DrivetrainInputTemplate.txt --json)
drivesweep_cli_case(good.import_template
  ARGS import ${REFERENCE}/DrivetrainInputTemplate.txt -o design.json
  TEXT "Wrote design.json"
  FILE_MATCHES design.json [["front_pulley_teeth": 20(\.0)?,]]
               design.json [["method": "euler"]]
  FIXTURE_SETUP cli_imported_design)
drivesweep_cli_case(good.simulate_imported_design
  ARGS simulate ${DRIVESWEEP_CLI_WORK}/good.import_template/design.json --json
  SAME_OUTPUT_AS simulate ${REFERENCE}/DrivetrainInputTemplate.txt --json
  FIXTURE_REQUIRED cli_imported_design)
drivesweep_cli_case(good.import_to_stdout
  ARGS import ${REFERENCE}/DrivetrainInputTemplate.txt
  TEXT [["name": "DrivetrainInputTemplate"]] [["time_step_s": 0.02]]
  EXPECT [["rear_pulley_teeth": 28(\.0)?,]])
drivesweep_cli_case(good.validate_small_sweep
  ARGS validate ${GOOD}/small_sweep.json
  TEXT "valid study \"small_sweep\"" "Raw grid: 841 designs" "linked")
drivesweep_cli_case(good.max_designs_exact
  ARGS run ${GOOD}/small_sweep.json --max-designs 841 --out out --quiet --top 2 --jobs 2
  TEXT "Designs: 841 raw, 3 feasible"
  FILE_MATCHES out/results.json [["rank": 2,]])
# A bare whole-number interval in a grid is every whole number in it (a grid once rejected it):
# validate and run count 5 x 5 designs.
drivesweep_cli_case(good.bare_tooth_interval_grid.validate
  ARGS validate ${GOOD}/bare_tooth_interval_grid.json
  TEXT "Raw grid: 25 designs" EXPECT "front_pulley_teeth +18\\.\\.22 +5\n")
drivesweep_cli_case(good.bare_tooth_interval_grid.run
  ARGS run ${GOOD}/bare_tooth_interval_grid.json --out out --quiet
  TEXT "Designs: 25 raw, 25 feasible")
# A study may name the schema ("$schema"), so that editors complete and check it.
drivesweep_cli_case(good.schema_key
  ARGS validate ${GOOD}/with_schema_key.json TEXT "valid study \"with_schema_key\"")
# "count": 3.0 is a whole number, as a tooth count of 20.0 is.
drivesweep_cli_case(good.count_written_as_float
  ARGS validate ${GOOD}/count_written_as_float.json
  TEXT "Raw grid: 3 designs")

file(GLOB shipped_studies ${STUDIES}/*.json)
foreach(study IN LISTS shipped_studies)
  get_filename_component(stem ${study} NAME_WE)
  drivesweep_cli_case(good.validate.${stem}
    ARGS validate ${study}
    TEXT "valid study" "Raw grid: ")
  drivesweep_cli_case(good.run.${stem}
    ARGS run ${study} --out out --quiet
    TEXT "Designs: " "Wrote out/results.csv, results.json, report.md"
    PRESENT out/results.csv out/results.json out/report.md)
endforeach()

# Determinism: the same results whatever the number of threads.
drivesweep_cli_case(determinism.jobs_1_2_8
  ARGS run ${STUDIES}/shear-force-sweep.json --jobs @VARIANT@ --out out@VARIANT@ --quiet
  VARIANTS 1 2 8
  IDENTICAL out@VARIANT@/results.json out@VARIANT@/results.csv out@VARIANT@/report.md)

# Found with the fuzz harness (fuzz/study_loader_fuzz.cpp); each exited 0 or ran out of memory
# (bad_alloc, exit 134) before its fix.
drivesweep_bad_study(fuzz_same_as_breaks_rule fuzz_same_as_breaks_rule.json
  TEXT [=[fuzz_same_as_breaks_rule.json: /parameters/speed_factor/same_as = "gearbox_reduction"; gives speed_factor = 19, which must be in (0, 1]]=])
drivesweep_bad_study(fuzz_same_as_cog_sum_zero fuzz_same_as_cog_sum_zero.json
  TEXT "fuzz_same_as_cog_sum_zero.json: " "cog_from_rear_contact_in + cog_to_front_contact_in must be > 0 for every design")
# Tooth counts past their hard bound (10000) are refused as they are read.
drivesweep_bad_study(fuzz_tooth_interval_huge fuzz_tooth_interval_huge.json ERROR_LINES 1
  TEXT "fuzz_tooth_interval_huge.json: /parameters/rear_pulley_teeth/to = 1000000000000.0; must be <= 10000 teeth")
drivesweep_bad_study(fuzz_tooth_interval_1e300 fuzz_tooth_interval_1e300.json ERROR_LINES 2
  TEXT "fuzz_tooth_interval_1e300.json: /parameters/rear_pulley_teeth/from = 1e+300; must be <= 10000 teeth")
drivesweep_bad_study(fuzz_belt_table_huge fuzz_belt_table_huge.json
  TEXT "fuzz_belt_table_huge.json: " "the buildable search enumerates 1e+16 combinations, more than --max-designs")

# 70,000 arrays nested inside each other crashed validate and run with a stack overflow (exit 139)
# while the study was hashed: the reader refuses nesting past 64 levels, at its line and column.
drivesweep_bad_study(fuzz_deep_nesting fuzz_deep_nesting.json ERROR_LINES 1
  TEXT "fuzz_deep_nesting.json:1:116: arrays and objects nested more than 64 deep")

# A raw grid past 2^63 designs cannot be indexed: an error even when --max-designs allows it
# (such a grid once wrapped round to fewer designs and ran), found before the axis that takes
# the grid past it is listed (15 ranges of 1e7 values once took 1.2 GB before the grid check).
drivesweep_cli_case(bad.grid_beyond_64_bits
  ARGS validate ${BAD}/grid_beyond_64_bits.json --max-designs 1e30
  EXIT 2 TEXT "grid_beyond_64_bits.json: /parameters/rear_wheel_diameter_in/step = 0.1; gives 1e+05 values, which with the axes before it make more designs than a 64-bit grid index holds")
drivesweep_cli_case(bad.grid_beyond_64_bits.run
  ARGS run ${BAD}/grid_beyond_64_bits.json --max-designs 1e30 --out out --quiet
  EXIT 2 ABSENT out TEXT "more designs than a 64-bit grid index holds")
drivesweep_bad_study(grid_beyond_64_bits_lists grid_beyond_64_bits_lists.json
  TEXT "grid_beyond_64_bits_lists.json: /parameters/total_weight_lb = " "gives 100 values, which with the axes before it make more designs than a 64-bit grid index holds (9.2e18)")

# ---------------------------------------------------------------------------------------------
# The physical model (docs/physical-model.md): `validate` and `run` (drivesweep_bad_study) or
# `simulate` (drivesweep_bad_design) reject each with one line.
# ---------------------------------------------------------------------------------------------
drivesweep_bad_study(physical_model_unknown physical_model_unknown.json ERROR_LINES 1
  TEXT [[physical_model_unknown.json: /model = "electric"; must be "spec" or "physical"]])
drivesweep_bad_study(physical_without_motor_resistance physical_without_motor_resistance.json
  ERROR_LINES 1
  TEXT [[physical_without_motor_resistance.json: /parameters/motor_resistance_ohm: missing; "model": "physical" needs the motor's winding resistance, measured phase to phase (ohm, > 0)]])
drivesweep_bad_study(physical_with_speed_factor physical_with_speed_factor.json ERROR_LINES 1
  TEXT [[physical_with_speed_factor.json: /parameters/speed_factor = 0.85; not used by "model": "physical" (it lumps the battery sag, ESC and winding losses that model computes from the motor, ESC and pack); remove it]])
drivesweep_bad_study(physical_motor_resistance_negative physical_motor_resistance_negative.json
  ERROR_LINES 1
  TEXT "physical_motor_resistance_negative.json: /parameters/motor_resistance_ohm = -0.05; must be > 0")
drivesweep_bad_study(physical_battery_resistance_negative
  physical_battery_resistance_negative.json ERROR_LINES 1
  TEXT "physical_battery_resistance_negative.json: /parameters/battery_resistance_ohm/1 = -0.02; must be >= 0")
drivesweep_bad_study(physical_no_load_current_negative physical_no_load_current_negative.json
  ERROR_LINES 1
  TEXT "physical_no_load_current_negative.json: /parameters/motor_no_load_current_a = -1.5; must be >= 0")
drivesweep_bad_study(physical_battery_limit_zero physical_battery_limit_zero.json ERROR_LINES 1
  TEXT "physical_battery_limit_zero.json: /parameters/esc_battery_current_limit_a = 0; must be > 0")
drivesweep_bad_study(physical_resistance_not_finite physical_resistance_not_finite.json
  ERROR_LINES 1
  TEXT "physical_resistance_not_finite.json:4:74: number out of range: 1e999 does not fit in a double")
drivesweep_bad_study(physical_motors_fraction physical_motors_fraction.json ERROR_LINES 1
  TEXT "physical_motors_fraction.json: /parameters/motors_per_side = 1.5; must be a whole number of motors")
drivesweep_bad_study(physical_motors_zero physical_motors_zero.json ERROR_LINES 1
  TEXT "physical_motors_zero.json: /parameters/motors_per_side/0 = 0; must be > 0")
drivesweep_bad_study(physical_battery_limit_too_large physical_battery_limit_too_large.json
  ERROR_LINES 1
  TEXT "physical_battery_limit_too_large.json: /parameters/esc_battery_current_limit_a = 120; must be < battery_voltage_v / (2 motors_per_side battery_resistance_ohm) = 22.2 / (4 x 0.05) = 111 A: V_oc - M R_b B must be > 0 in every design")
drivesweep_bad_design(physical_battery_limit_too_large_design
  physical_battery_limit_too_large_design.json ERROR_LINES 1
  TEXT "physical_battery_limit_too_large_design.json: /parameters/esc_battery_current_limit_a = 120; must be < battery_voltage_v / (2 motors_per_side battery_resistance_ohm) = 22.2 / (4 x 0.05) = 111 A: V_oc - M R_b B must be > 0")
drivesweep_bad_study(physical_parameter_in_spec_study physical_parameter_in_spec_study.json
  ERROR_LINES 1
  TEXT [[physical_parameter_in_spec_study.json: /parameters/motor_resistance_ohm = 0.05; needs "model": "physical" (a parameter of the physical model only)]])
drivesweep_bad_study(physical_same_as_in_spec_study physical_same_as_in_spec_study.json
  ERROR_LINES 1
  TEXT [[physical_same_as_in_spec_study.json: /parameters/current_limit_a/same_as = "esc_battery_current_limit_a"; needs "model": "physical" (a parameter of the physical model only)]])
drivesweep_bad_study(physical_metric_limit_in_spec_study physical_metric_limit_in_spec_study.json
  ERROR_LINES 1
  TEXT [[physical_metric_limit_in_spec_study.json: /constraints/limits/0: peak_battery_current_a needs "model": "physical" (the spec model does not compute it)]])
drivesweep_bad_study(physical_metric_objective_in_spec_study
  physical_metric_objective_in_spec_study.json ERROR_LINES 1
  TEXT [[physical_metric_objective_in_spec_study.json: /objective: sprint_charge_mah needs "model": "physical" (the spec model does not compute it)]])
drivesweep_bad_study(physical_pareto_in_spec_study physical_pareto_in_spec_study.json
  ERROR_LINES 1
  TEXT [[physical_pareto_in_spec_study.json: /report/pareto/1/minimize: sprint_energy_j needs "model": "physical" (the spec model does not compute it)]])
drivesweep_bad_study(physical_sensitivity_in_spec_study physical_sensitivity_in_spec_study.json
  ERROR_LINES 1
  TEXT [[physical_sensitivity_in_spec_study.json: /report/sensitivity/battery_resistance_ohm = [0.01,0.03]; needs "model": "physical" (a parameter of the physical model only)]])
drivesweep_bad_study(physical_sensitivity_speed_factor physical_sensitivity_speed_factor.json
  ERROR_LINES 1
  TEXT [[physical_sensitivity_speed_factor.json: /report/sensitivity/speed_factor = [0.8,0.9]; not used by "model": "physical"]])
drivesweep_bad_study(physical_sensitivity_breaks_battery_limit
  physical_sensitivity_breaks_battery_limit.json ERROR_LINES 1
  TEXT "physical_sensitivity_breaks_battery_limit.json: /report/sensitivity/battery_resistance_ohm = [0.04, 0.2]; takes esc_battery_current_limit_a = 80 past its rule: must be < battery_voltage_v / (2 motors_per_side battery_resistance_ohm) = 22.2 / (2 x 0.2) = 55.5 A: V_oc - M R_b B must be > 0")
drivesweep_bad_study(physical_temperature_without_heat_capacity
  physical_temperature_without_heat_capacity.json ERROR_LINES 1
  TEXT "physical_temperature_without_heat_capacity.json: /constraints/limits/0: sprint_temperature_rise_k needs motor_heat_capacity_j_per_k")
# --set names a parameter of the design's model, and keeps the rules between parameters.
drivesweep_cli_case(bad.set_physical_parameter_on_spec_design
  ARGS simulate --set motor_resistance_ohm=0.05 --csv out.csv
  EXIT 2 ERROR_LINES 1 ABSENT out.csv
  TEXT [[--set motor_resistance_ohm=0.05: motor_resistance_ohm needs "model": "physical" (a parameter of the physical model only)]])
drivesweep_cli_case(bad.set_speed_factor_on_physical_design
  ARGS simulate ${STUDIES}/physical.json --set speed_factor=0.9
  EXIT 2 ERROR_LINES 1
  TEXT [[--set speed_factor=0.9: speed_factor not used by "model": "physical"]])
drivesweep_cli_case(bad.set_battery_limit_past_the_pack
  ARGS simulate ${STUDIES}/physical.json --set esc_battery_current_limit_a=1000 --csv out.csv
  EXIT 2 ERROR_LINES 1 ABSENT out.csv
  TEXT "physical.json: esc_battery_current_limit_a = 1000; must be < battery_voltage_v / (2 motors_per_side battery_resistance_ohm) = 22.2 / (2 x 0.015) = 740 A: V_oc - M R_b B must be > 0 (with --set)")
# simulate --json on a physical design prints every metric of docs/physical-model.md, and its time
# table gains the phase current, pack current and pack voltage after the existing columns.
drivesweep_cli_case(good.simulate_physical_json
  ARGS simulate ${STUDIES}/physical.json --json
  EXPECT "^{.*}\n$" [["motor_resistance_ohm": 0\.035,]]
  TEXT [["top_speed_mph": ]] [["stall_torque_nm": ]] [["traction_limit_torque_nm": ]]
       [["traction_ratio": ]] [["traction_current_limit_a": ]] [["pushing_force_robot_n": ]]
       [["time_to_distance_s": ]] [["speed_at_end_mph": ]] [["peak_battery_current_a": ]]
       [["min_battery_voltage_v": ]] [["sprint_charge_mah": ]] [["sprint_energy_j": ]]
       [["sprint_motor_heat_j": ]] [["sprint_temperature_rise_k": ]]
  REJECT "null" "speed_factor")
drivesweep_cli_case(good.simulate_physical_table
  ARGS simulate ${STUDIES}/physical.json --csv out.csv
  TEXT "Model: physical" "status  phase A  pack A  pack V" "Wrote out.csv"
  FILE_MATCHES out.csv "\nTime\\(s\\),Speed\\(mph\\),Accel\\(g\\),Force\\(N\\),Torque\\(Nm\\),Status,Distance\\(m\\),PhaseCurrent\\(A\\),PackCurrent\\(A\\),PackVoltage\\(V\\)\n"
               out.csv "\n0,0,1,66\\.7233[0-9]*,0\\.1672[0-9]*,LIMIT,0,32\\.449[0-9]*,")
drivesweep_cli_case(good.validate_physical_sweep
  ARGS validate ${STUDIES}/physical-sweep.json
  TEXT [[valid study "physical-sweep"]] "or docs/physical-model.md's defaults" "Raw grid: 3979612 designs"
       "Simulation: physical model (docs/physical-model.md), exact closed-form solution")
drivesweep_cli_case(good.validate_one_design
  ARGS validate ${STUDIES}/physical.json
  TEXT "Raw grid: 1 design\n" "Output: the best design\n")

# ---------------------------------------------------------------------------------------------
# The belts constraint (docs/study-format.md): validate and run, exit 2, nothing written
# ---------------------------------------------------------------------------------------------
drivesweep_bad_study(belt_pitch_zero belt_pitch_zero.json ERROR_LINES 1
  TEXT "belt_pitch_zero.json: /constraints/belts/front/pitch_mm = 0; must be > 0")
drivesweep_bad_study(belt_too_close belt_too_close.json ERROR_LINES 1
  TEXT "belt_too_close.json: /constraints/belts/front/center_distance_in = 1.2; must be > 1.3785073811109045 in, the sum of the pitch radii of the smallest pulleys (20 and 24 teeth): closer, no pulley pair fits")
drivesweep_bad_study(belt_unknown_key belt_unknown_key.json ERROR_LINES 1
  TEXT [[belt_unknown_key.json: /constraints/belts/rear/tolerence_in: unknown key; did you mean "tolerance_in"?]])
drivesweep_bad_study(belt_unknown_axle belt_unknown_axle.json ERROR_LINES 2
  TEXT [[belt_unknown_axle.json: /constraints/belts/rears: unknown key; did you mean "rear"?]]
       [[belt_unknown_axle.json: /constraints/belts: needs "front", "rear" or both]])
drivesweep_bad_study(belt_lengths_fraction belt_lengths_fraction.json ERROR_LINES 1
  TEXT "belt_lengths_fraction.json: /constraints/belts/front/lengths_teeth/1 = 62.5; must be a whole number from 1 to 100000")
drivesweep_bad_study(belt_lengths_word belt_lengths_word.json ERROR_LINES 1
  TEXT [[belt_lengths_word.json: /constraints/belts/front/lengths_teeth = "all"; must be "any" or a non-empty list of whole tooth counts from 1 to 100000]])
drivesweep_bad_study(belt_tolerance_negative belt_tolerance_negative.json ERROR_LINES 1
  TEXT "belt_tolerance_negative.json: /constraints/belts/front/tolerance_in = -0.1; must be >= 0")
drivesweep_bad_study(belt_without_center belt_without_center.json ERROR_LINES 1
  TEXT [[belt_without_center.json: /constraints/belts/front: needs "center_distance_in"]])
drivesweep_bad_study(belt_metric_without_belt belt_metric_without_belt.json ERROR_LINES 1
  TEXT "belt_metric_without_belt.json: /constraints/limits/0: rear_belt_center_error_in needs /constraints/belts/rear")

# ---------------------------------------------------------------------------------------------
# The uncertainty block (docs/study-format.md): validate and run, exit 2, nothing written
# ---------------------------------------------------------------------------------------------
drivesweep_bad_study(uncertainty_bare_interval uncertainty_bare_interval.json ERROR_LINES 1
  TEXT [[uncertainty_bare_interval.json: /uncertainty/parameters/friction_coefficient: a bare interval gives no scenarios: add "step" or "count", or give a {"distribution": "uniform", "from", "to"}]])
drivesweep_bad_study(uncertainty_distribution_on_teeth uncertainty_distribution_on_teeth.json ERROR_LINES 1
  TEXT [[uncertainty_distribution_on_teeth.json: /uncertainty/parameters/front_pulley_teeth: a distribution draws real values; a whole-number parameter takes scenario values (a list or a range)]])
drivesweep_bad_study(uncertainty_distribution_without_samples uncertainty_distribution_without_samples.json ERROR_LINES 1
  TEXT [[uncertainty_distribution_without_samples.json: /uncertainty: needs "samples": how many times to draw the distributions]])
drivesweep_bad_study(uncertainty_no_nominal uncertainty_no_nominal.json ERROR_LINES 1
  TEXT [[uncertainty_no_nominal.json: /uncertainty/parameters/cog_from_rear_contact_in: has no nominal value: give it one in /parameters/cog_from_rear_contact_in (the value the scenarios vary around)]])
drivesweep_bad_study(uncertainty_pairs_beyond_64_bits uncertainty_pairs_beyond_64_bits.json ERROR_LINES 1
  TEXT [[uncertainty_pairs_beyond_64_bits.json: /uncertainty/samples = 10; gives 10 scenarios, which with the 1e+18 designs of /parameters make more (design, scenario) pairs than a 64-bit index holds (9.2e18)]])
drivesweep_bad_study(uncertainty_same_as_target uncertainty_same_as_target.json ERROR_LINES 1
  TEXT [[uncertainty_same_as_target.json: /uncertainty/parameters/front_wheel_diameter_in: /parameters/rear_wheel_diameter_in is the same as it: a design choice, not an assumption; take the link out of /parameters or the parameter out of /uncertainty]])
drivesweep_bad_study(uncertainty_samples_without_distribution uncertainty_samples_without_distribution.json ERROR_LINES 1
  TEXT [[uncertainty_samples_without_distribution.json: /uncertainty/samples: draws the distributions, and /uncertainty/parameters gives none (its scenarios are the grid of its values): take it out]])
drivesweep_bad_study(uncertainty_samples_zero uncertainty_samples_zero.json ERROR_LINES 1
  TEXT [[uncertainty_samples_zero.json: /uncertainty/samples = 0; must be a whole number from 1 to 1e6 (1,000,000)]])
# A refused "uncertainty" block is the one error: the statistic that needs it is not one more.
drivesweep_bad_study(uncertainty_samples_zero_with_statistic
  uncertainty_samples_zero_with_statistic.json ERROR_LINES 1
  TEXT [[uncertainty_samples_zero_with_statistic.json: /uncertainty/samples = 0; must be a whole number from 1 to 1e6 (1,000,000)]])
drivesweep_bad_study(uncertainty_sampling_unknown uncertainty_sampling_unknown.json ERROR_LINES 1
  TEXT [[uncertainty_sampling_unknown.json: /uncertainty/sampling = "halton"; must be "sobol" or "random"]])
drivesweep_bad_study(uncertainty_sd_zero uncertainty_sd_zero.json ERROR_LINES 1
  TEXT [[uncertainty_sd_zero.json: /uncertainty/parameters/drivetrain_efficiency/sd = 0; must be > 0]])
drivesweep_bad_study(uncertainty_swept_parameter uncertainty_swept_parameter.json ERROR_LINES 1
  TEXT [[uncertainty_swept_parameter.json: /uncertainty/parameters/friction_coefficient: is swept in /parameters/friction_coefficient ([0.7, 0.9]): a design choice, not an assumption; give it one value there (the nominal) or take it out of /uncertainty]])
drivesweep_bad_study(uncertainty_weight_under_budget uncertainty_weight_under_budget.json ERROR_LINES 1
  TEXT [[uncertainty_weight_under_budget.json: /uncertainty/parameters/total_weight_lb: is set by /constraints/weight (its base_lb plus the chosen parts' masses), not an assumption: take it out of /uncertainty]])
drivesweep_bad_study(uncertainty_triangular_mode_outside uncertainty_triangular_mode_outside.json ERROR_LINES 1
  TEXT [=[uncertainty_triangular_mode_outside.json: /uncertainty/parameters/drivetrain_efficiency/mode = 0.95; must be in [from, to] = [0.7, 0.9]]=])
drivesweep_bad_study(uncertainty_uniform_without_width uncertainty_uniform_without_width.json ERROR_LINES 1
  TEXT [[uncertainty_uniform_without_width.json: /uncertainty/parameters/friction_coefficient/from = 0.9; must be < "to" (0.9): a distribution needs a width]])
drivesweep_bad_study(uncertainty_unknown_distribution uncertainty_unknown_distribution.json ERROR_LINES 1
  TEXT [[uncertainty_unknown_distribution.json: /uncertainty/parameters/friction_coefficient/distribution = "lognormal"; not a distribution; must be "uniform", "normal" or "triangular"]])
drivesweep_bad_study(uncertainty_unknown_key uncertainty_unknown_key.json ERROR_LINES 1
  TEXT [[uncertainty_unknown_key.json: /uncertainty/sampeling: unknown key; did you mean "sampling"?]])
drivesweep_bad_study(uncertainty_value_breaks_rule uncertainty_value_breaks_rule.json ERROR_LINES 1
  TEXT [=[uncertainty_value_breaks_rule.json: /uncertainty/parameters/drivetrain_efficiency/1 = 1.2; must be in (0, 1]]=])
drivesweep_cli_case(good.validate_uncertainty
  ARGS validate ${GOOD}/uncertainty_scenarios.json
  TEXT "Uncertainty: 96 scenarios, the same for every design (3 value combinations x 32 sobol draws, seed 9)"
       "  friction_coefficient: 0.7..1.1, 3 values (nominal 0.9)"
       "  drivetrain_efficiency: triangular(0.7, 0.8, 0.9) (nominal 0.8)")
# run ranks an uncertain study's designs across its scenarios (by the grid or the NLopt search),
# and its Pareto front over their statistics. Its plots: tests/report_cli_tests.cmake.
drivesweep_cli_case(uncertainty.run_ranks_across_the_scenarios
  ARGS run ${GOOD}/uncertainty_scenarios.json --out out --quiet
  TEXT "uncertainty_scenarios: minimize time_to_distance_s over 16 ft (4.8768 m), the worst across the scenarios"
       "Ranked by the worst time_to_distance_s across 96 scenarios; the other columns are at the nominal values"
  FILE_MATCHES out/results.csv ",robust_time_to_distance_s,time_to_distance_s_min,time_to_distance_s_mean,time_to_distance_s_p10,time_to_distance_s_p90,time_to_distance_s_max,share_of_scenarios_meeting_limits,nominal_rank\n"
               out/report.md "## Across the scenarios")
# The NLopt search of an uncertain study: ranked by the statistic, the same bytes for any --jobs.
drivesweep_cli_case(uncertainty.nlopt_search_jobs_1_2
  ARGS run ${GOOD}/uncertainty_nlopt_search.json --jobs @VARIANT@ --out out@VARIANT@ --quiet
  VARIANTS 1 2
  TEXT "Ranked by the worst time_to_distance_s across 3 scenarios"
  IDENTICAL out@VARIANT@/results.json out@VARIANT@/results.csv out@VARIANT@/report.md)
drivesweep_cli_case(uncertainty.run_pareto_across_the_scenarios
  ARGS run ${GOOD}/uncertainty_pareto.json --out out --quiet
  TEXT "Wrote pareto.csv"
  FILE_MATCHES out/pareto.csv ",robust_top_speed_mph,robust_time_to_distance_s\n"
               out/report.md "Each metric is its worst across the 3 scenarios")
# A robust objective's statistic and a limit's probability: their ranges, and scenarios to
# apply to.
drivesweep_bad_study(statistic_percentile_zero statistic_percentile_zero.json ERROR_LINES 1
  TEXT [=[statistic_percentile_zero.json: /objective/statistic = "p0"; a percentile must be in (0, 100]]=])
drivesweep_bad_study(statistic_percentile_above_100 statistic_percentile_above_100.json ERROR_LINES 1
  TEXT [=[statistic_percentile_above_100.json: /objective/statistic = "p100.5"; a percentile must be in (0, 100]]=])
drivesweep_bad_study(statistic_unknown statistic_unknown.json ERROR_LINES 1
  TEXT [[statistic_unknown.json: /objective/statistic = "median"; must be "worst", "mean" or a percentile such as "p90"]])
drivesweep_bad_study(statistic_without_uncertainty statistic_without_uncertainty.json ERROR_LINES 1
  TEXT [[statistic_without_uncertainty.json: /objective/statistic = "p90"; a statistic needs an "uncertainty" block: without scenarios there is one value per design]])
drivesweep_bad_study(pareto_yes_no_mean pareto_yes_no_mean.json ERROR_LINES 1
  TEXT [[pareto_yes_no_mean.json: /report/pareto/1/minimize = "traction_limited_at_stall"; a yes/no metric has no mean across the scenarios, and a Pareto axis takes the objective's statistic ("mean"): rank by "worst" or a percentile, or take the metric out of /report/pareto]])
drivesweep_bad_study(probability_zero probability_zero.json ERROR_LINES 1
  TEXT [=[probability_zero.json: /constraints/limits/0/probability = 0; a probability must be in (0, 1]]=])
drivesweep_bad_study(probability_above_one probability_above_one.json ERROR_LINES 1
  TEXT [=[probability_above_one.json: /constraints/limits/0/probability = 1.5; a probability must be in (0, 1]]=])
# The same rules in an NLopt search's study.
drivesweep_bad_study(search_statistic_without_uncertainty search_statistic_without_uncertainty.json ERROR_LINES 1
  TEXT [[search_statistic_without_uncertainty.json: /objective/statistic = "worst"; a statistic needs an "uncertainty" block: without scenarios there is one value per design]])
drivesweep_bad_study(search_uncertainty_over_continuous search_uncertainty_over_continuous.json ERROR_LINES 1
  TEXT [[search_uncertainty_over_continuous.json: /uncertainty/parameters/current_limit_a: is swept in /parameters/current_limit_a]])
drivesweep_bad_study(search_probability_zero search_probability_zero.json ERROR_LINES 1
  TEXT [=[search_probability_zero.json: /constraints/limits/0/probability = 0; a probability must be in (0, 1]]=])
drivesweep_bad_study(search_percentile_zero search_percentile_zero.json ERROR_LINES 1
  TEXT [=[search_percentile_zero.json: /objective/statistic = "p0"; a percentile must be in (0, 100]]=])
drivesweep_bad_study(probability_without_uncertainty probability_without_uncertainty.json ERROR_LINES 1
  TEXT [[probability_without_uncertainty.json: /constraints/limits/0/probability = 0.9; a probability needs an "uncertainty" block: without scenarios a limit holds or not]])

# ---------------------------------------------------------------------------------------------
# Part lists and the weight budget (docs/study-format.md): exit 2, nothing written
# ---------------------------------------------------------------------------------------------
drivesweep_bad_study(parts_unknown_name parts_unknown_name.json ERROR_LINES 1
  TEXT [[parts_unknown_name.json: /parameters/motor/0 = "Repeat 3536 140kv"; not a part of "motor"; did you mean "Repeat 3536 1400kv"?]])
drivesweep_bad_study(parts_missing_file parts_missing_file.json ERROR_LINES 1
  TEXT [[parts_missing_file.json: /parts = "no_such_parts.json"; cannot read the parts file: ]]
       "no_such_parts.json: cannot open: no such file")
drivesweep_bad_study(parts_malformed_file parts_malformed_file.json ERROR_LINES 1
  TEXT [[parts_malformed_file.json: /parts = "parts_malformed.parts"; cannot read the parts file: ]]
       "parts_malformed.parts:3:65: invalid JSON: unexpected '}'")
drivesweep_bad_study(parts_unknown_parameter parts_unknown_parameter.json ERROR_LINES 1
  TEXT "parts_unknown_parameter.json: /parts/motor/0/parameters/motor_kv: unknown parameter")
# An unknown key in a kind's first part, a good second part (found by the study loader's fuzzer:
# the kind's parameters were taken from the second part, and the first part's values did not match).
drivesweep_bad_study(parts_unknown_parameter_first parts_unknown_parameter_first.json ERROR_LINES 1
  TEXT [[parts_unknown_parameter_first.json: /parts/motor/0/parameters/motor_kv_rpm_pEr_volt: unknown parameter; did you mean "motor_kv_rpm_per_volt"?]])
drivesweep_bad_study(parts_rule parts_rule.json ERROR_LINES 1
  TEXT "parts_rule.json: /parts/gearbox/0/parameters/gearbox_reduction = -19; must be > 0")
drivesweep_bad_study(parts_duplicate_name parts_duplicate_name.json ERROR_LINES 1
  TEXT [[parts_duplicate_name.json: /parts/motor/1/name = "A"; names two parts of "motor"; each needs its own name]])
drivesweep_bad_study(parts_and_parameter parts_and_parameter.json ERROR_LINES 1
  TEXT [[parts_and_parameter.json: /parameters/motor = "A"; sets motor_kv_rpm_per_volt, which /parameters/motor_kv_rpm_per_volt sets too; give it one way, by the part or directly]])
drivesweep_bad_study(parts_different_parameters parts_different_parameters.json ERROR_LINES 1
  TEXT "parts_different_parameters.json: /parts/motor/1/parameters: must set the same parameters as the kind's first part (motor_kv_rpm_per_volt)")
drivesweep_bad_study(parts_nlopt parts_nlopt.json ERROR_LINES 1
  TEXT [[parts_nlopt.json: /search/method = "nlopt"; the NLopt search cannot vary the part axis /parameters/motor; use "grid"]])
drivesweep_bad_study(weight_below_base weight_below_base.json ERROR_LINES 1
  TEXT "weight_below_base.json: /constraints/weight/max_lb = 30; must be >= base_lb = 31: a budget below the base leaves no design")
drivesweep_bad_study(weight_and_total weight_and_total.json ERROR_LINES 1
  TEXT "weight_and_total.json: /parameters/total_weight_lb: is set by /constraints/weight (its base_lb plus the chosen parts' masses); leave it out")
drivesweep_bad_study(weight_unknown_key weight_unknown_key.json ERROR_LINES 2
  TEXT [[weight_unknown_key.json: /constraints/weight/max_lbs: unknown key; did you mean "max_lb"?]])

# ---------------------------------------------------------------------------------------------
# The match model (docs/match-model.md): the "match" block and what its metrics need; `validate`
# and `run` reject each with one line, exit 2, nothing written
# ---------------------------------------------------------------------------------------------
drivesweep_bad_study(match_in_spec_study match_in_spec_study.json ERROR_LINES 1
  TEXT [[match_in_spec_study.json: /match: needs "model": "physical" (the spec model has no match)]])
drivesweep_bad_study(match_without_case_capacity match_without_case_capacity.json ERROR_LINES 1
  TEXT [[match_without_case_capacity.json: /parameters/motor_case_heat_capacity_j_per_k: missing; a "match" needs the motor's thermal network: motor_winding_to_case_k_per_w, motor_case_to_ambient_k_per_w, motor_heat_capacity_j_per_k and motor_case_heat_capacity_j_per_k (each > 0)]])
drivesweep_bad_study(push_time_without_thermal push_time_without_thermal.json ERROR_LINES 1
  TEXT "push_time_without_thermal.json: /constraints/limits/0: push_time_to_winding_limit_s needs motor_winding_to_case_k_per_w (the motor's thermal network)")
drivesweep_bad_study(match_empty_cycle match_empty_cycle.json ERROR_LINES 1
  TEXT [[match_empty_cycle.json: /match/cycle = []; must be a non-empty list of segments, each {"sprint_ft"|"sprint_m"|"push_s"|"turn_deg"|"rest_s": amount}]])
drivesweep_bad_study(match_segment_no_key match_segment_no_key.json ERROR_LINES 1
  TEXT "match_segment_no_key.json: /match/cycle/1 = {}; must have exactly one key: sprint_ft, sprint_m, push_s, turn_deg or rest_s (one segment per object)")
drivesweep_bad_study(match_segment_two_keys match_segment_two_keys.json ERROR_LINES 1
  TEXT [[match_segment_two_keys.json: /match/cycle/1 = {"push_s":3,"rest_s":2}; must have exactly one key: sprint_ft, sprint_m, push_s, turn_deg or rest_s (one segment per object)]])
drivesweep_bad_study(match_segment_unknown_key match_segment_unknown_key.json ERROR_LINES 1
  TEXT [[match_segment_unknown_key.json: /match/cycle/0/sprint_fet: unknown key; did you mean "sprint_ft"?]])
drivesweep_bad_study(match_unknown_key match_unknown_key.json ERROR_LINES 1
  TEXT [[match_unknown_key.json: /match/cycles: unknown key; did you mean "cycle"?]])
drivesweep_bad_study(match_sprint_zero match_sprint_zero.json ERROR_LINES 1
  TEXT "match_sprint_zero.json: /match/cycle/0/sprint_ft = 0; must be > 0")
drivesweep_bad_study(match_turn_negative match_turn_negative.json ERROR_LINES 1
  TEXT "match_turn_negative.json: /match/cycle/1/turn_deg = -90; must be > 0")
drivesweep_bad_study(match_push_zero match_push_zero.json ERROR_LINES 1
  TEXT "match_push_zero.json: /match/cycle/1/push_s = 0; must be > 0")
drivesweep_bad_study(match_duration_zero match_duration_zero.json ERROR_LINES 1
  TEXT "match_duration_zero.json: /match/duration_s = 0; must be > 0")
drivesweep_bad_study(match_turn_without_footprint match_turn_without_footprint.json ERROR_LINES 1
  TEXT [[match_turn_without_footprint.json: /match/cycle/1 = {"turn_deg":180}; a pivot turn needs wheelbase_in and track_width_in (the wheels' footprint): /parameters/track_width_in is missing]])
drivesweep_bad_study(winding_limit_below_ambient winding_limit_below_ambient.json ERROR_LINES 1
  TEXT "winding_limit_below_ambient.json: /parameters/motor_max_winding_temperature_c = 20; must be > ambient_temperature_c (25 C)")
drivesweep_bad_study(winding_limit_below_ambient_in_grid winding_limit_below_ambient_in_grid.json
  ERROR_LINES 1
  TEXT "winding_limit_below_ambient_in_grid.json: /parameters/motor_max_winding_temperature_c = 40; must be > ambient_temperature_c (45 C) in every design")
drivesweep_bad_study(pivot_time_without_footprint pivot_time_without_footprint.json ERROR_LINES 1
  TEXT "pivot_time_without_footprint.json: /constraints/limits/0: pivot_180_time_s needs wheelbase_in and track_width_in (the wheels' footprint)")
drivesweep_bad_study(match_metric_without_match match_metric_without_match.json ERROR_LINES 1
  TEXT [[match_metric_without_match.json: /constraints/limits/0: match_peak_winding_temperature_c needs a "match" block (its duration and cycle of segments)]])
drivesweep_bad_study(match_share_without_capacity match_share_without_capacity.json ERROR_LINES 1
  TEXT "match_share_without_capacity.json: /constraints/limits/0: match_battery_used_fraction needs battery_capacity_mah (the pack's capacity)")
# A design file's match is what `simulate` runs; one without a match has no series to write.
drivesweep_bad_design(match_in_spec_design match_in_spec_study.json ERROR_LINES 1
  TEXT [[match_in_spec_study.json: /match: needs "model": "physical" (the spec model has no match)]])
drivesweep_cli_case(bad.match_csv_without_match
  ARGS simulate ${STUDIES}/physical.json --match-csv out.csv --csv plain.csv EXIT 2
  ERROR_LINES 1 ABSENT out.csv plain.csv
  TEXT [[--match-csv out.csv: ]] [[physical.json has no "match" block (a physical design's {"duration_s", "cycle"}) to run]])
