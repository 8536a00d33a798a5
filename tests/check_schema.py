#!/usr/bin/env python3
"""The study schema against drivesweep's own loader, with a real JSON Schema validator (Debian's
python3-jsonschema):

  check_schema.py DRIVESWEEP SCHEMA STUDIES_DIR TEST_DATA_DIR

- SCHEMA is a valid draft-07 schema and is exactly what `DRIVESWEEP schema` prints;
- every shipped study (STUDIES_DIR) and every good test study and design (TEST_DATA_DIR/good)
  validates against it;
- on the bad-input corpus (TEST_DATA_DIR/bad), the schema and `DRIVESWEEP validate` agree: a
  file is valid for one exactly when it is for the other. The files only the loader can judge
  (LOADER_ONLY, each with the rule the schema cannot state) must be valid for the schema and
  refused by the loader, so that the list stays true. Files that are not JSON text (the loader
  reports them before any schema could apply) are skipped.

Prints one line per disagreement and exits 1 if there is any."""
import json
import pathlib
import subprocess
import sys

import jsonschema

LOADER_ONLY = {
    # The physical model's rules between keys: which model a parameter or metric needs, what a
    # physical study requires, and V_oc - M R_b B > 0 across the designs.
    "physical_battery_limit_too_large.json": "V_oc - M R_b B > 0 in every design",
    "physical_battery_limit_too_large_design.json": "V_oc - M R_b B > 0",
    "physical_metric_limit_in_spec_study.json": "a sprint metric needs \"model\": \"physical\"",
    "physical_metric_objective_in_spec_study.json": "a sprint metric needs \"model\": \"physical\"",
    "physical_parameter_in_spec_study.json": "a physical parameter needs \"model\": \"physical\"",
    "physical_pareto_in_spec_study.json": "a sprint metric needs \"model\": \"physical\"",
    "physical_same_as_in_spec_study.json": "a physical parameter needs \"model\": \"physical\"",
    "physical_sensitivity_breaks_battery_limit.json": "V_oc - M R_b B > 0 at a sensitivity end",
    "physical_sensitivity_in_spec_study.json": "a physical parameter needs \"model\": \"physical\"",
    "physical_sensitivity_speed_factor.json": "the physical model does not use speed_factor",
    "physical_temperature_without_heat_capacity.json": "the temperature rise needs C_th",
    "physical_with_speed_factor.json": "the physical model does not use speed_factor",
    # The match model's rules between keys: a match needs the physical model and the thermal
    # network, a turn the footprint, each metric its inputs, and T_max > T_a in every design.
    "match_in_spec_study.json": "a match needs \"model\": \"physical\"",
    "match_without_case_capacity.json": "a match needs the four thermal parameters",
    "match_turn_without_footprint.json": "a turn needs wheelbase_in and track_width_in",
    "push_time_without_thermal.json": "push_time_to_winding_limit_s needs the thermal network",
    "pivot_time_without_footprint.json": "a turn metric needs wheelbase_in and track_width_in",
    "match_metric_without_match.json": "a match metric needs a match",
    "match_share_without_capacity.json": "the pack's share needs battery_capacity_mah",
    "winding_limit_below_ambient.json": "T_max > T_a",
    "winding_limit_below_ambient_in_grid.json": "T_max > T_a in every design",
    "physical_without_motor_resistance.json": "a physical study needs motor_resistance_ohm",
    "baseline_design_file_varies.json": "a baseline's design file gives single values",
    "baseline_missing_file.json": "a baseline's design file exists",
    "baseline_model_mismatch.json": "a baseline's design file is of the study's model",
    "baseline_physical_design.json": "a run needs an objective (a baseline's design does not)",
    "baseline_varying_design.json": "a run needs an objective (a baseline's design does not)",
    "parts_and_parameter.json": "a parameter is set by a part or directly, not both",
    "parts_different_parameters.json": "the parts of a kind set the same parameters",
    "parts_duplicate_name.json": "the parts of a kind have names of their own",
    "parts_malformed_file.json": "a parts file is valid JSON",
    "parts_missing_file.json": "a parts file exists",
    "parts_nlopt.json": "the NLopt search has no part axes",
    "parts_unknown_name.json": "a part axis names parts of its kind",
    "weight_and_total.json": "the weight budget sets total_weight_lb",
    "weight_below_base.json": "a weight budget's max_lb >= base_lb",
    "bare_interval.json": "a grid needs a step or count (a search takes the interval)",
    "belt_metric_without_belt.json": "a belt metric needs that axle's belt",
    "belt_too_close.json": "the centre distance clears the smallest pulleys",
    "cog_only_one.json": "p and q come together",
    "cog_sum_zero_in_grid.json": "p + q > 0 in every design of the grid",
    "count_teeth_fraction.json": "a linspace of tooth counts must give whole numbers",
    "design_with_list.json": "a run needs an objective (a design for simulate does not)",
    "design_with_range.json": "a run needs an objective (a design for simulate does not)",
    "duplicate_keys.json": "each key once (a JSON parser keeps the last)",
    "fuzz_belt_table_huge.json": "the search's size",
    "fuzz_same_as_breaks_rule.json": "a same_as link gives the other parameter's values",
    "fuzz_same_as_cog_sum_zero.json": "p + q > 0 through a same_as link",
    "grid_beyond_64_bits.json": "the grid's size",
    "grid_beyond_64_bits_lists.json": "the grid's size",
    "huge_grid.json": "the grid's size",
    "limit_min_above_max.json": "a limit's min <= max",
    "limit_time_without_distance.json": "time_to_distance_s needs a distance",
    "objective_needs_cog.json": "the normal loads need p and q",
    "range_from_above_to.json": "a range's from <= to",
    "range_step_denormal.json": "a range's number of values",
    "same_as_cycle.json": "same_as links form no cycle",
    "same_as_kind_mismatch.json": "same_as links like with like",
    "same_as_self.json": "same_as names another parameter",
    "same_as_three_cycle.json": "same_as links form no cycle",
    "time_step_1e-308.json": "at most 1e7 time steps",
    "time_step_above_total.json": "time_step_s <= total_time_s",
    "time_to_distance_no_distance.json": "time_to_distance_s needs a distance",
    "total_time_1e308.json": "at most 1e7 time steps",
    "pareto_yes_no_mean.json": "a yes/no Pareto metric has no mean across the scenarios",
    "probability_without_uncertainty.json": "a probability needs an uncertainty block",
    "statistic_percentile_above_100.json": "a percentile is in (0, 100]",
    "statistic_percentile_zero.json": "a percentile is in (0, 100]",
    "statistic_without_uncertainty.json": "a statistic needs an uncertainty block",
    "search_percentile_zero.json": "a percentile is in (0, 100]",
    "search_statistic_without_uncertainty.json": "a statistic needs an uncertainty block",
    "search_uncertainty_over_continuous.json": "an uncertain parameter is not swept",
    "uncertainty_distribution_without_samples.json": "distributions need \"samples\"",
    "uncertainty_no_nominal.json": "an uncertain p or q needs a nominal value",
    "uncertainty_pairs_beyond_64_bits.json": "designs times scenarios fit a 64-bit index",
    "uncertainty_same_as_target.json": "an uncertain parameter is no same_as target",
    "uncertainty_samples_without_distribution.json": "\"samples\" needs a distribution",
    "uncertainty_swept_parameter.json": "an uncertain parameter is not swept",
    "uncertainty_triangular_mode_outside.json": "a triangular mode lies in [from, to]",
    "uncertainty_uniform_without_width.json": "a distribution's from < to",
    "uncertainty_weight_under_budget.json": "a weight budget sets total_weight_lb",
}


def schema_errors(validator, path):
    """The schema's first error for the file, "" when it is valid, None when it is not JSON."""
    try:
        with open(path, encoding="utf-8") as f:
            document = json.load(f)
    except (ValueError, RecursionError, UnicodeDecodeError, IsADirectoryError):
        return None
    error = next(iter(validator.iter_errors(document)), None)
    return "" if error is None else f"{error.json_path}: {error.message[:120]}"


def loader_accepts(drivesweep, path):
    run = subprocess.run([drivesweep, "validate", str(path)], capture_output=True, text=True,
                         check=False)
    return run.returncode == 0, (run.stderr.splitlines() or [""])[0]


def main(drivesweep, schema_path, studies_dir, data_dir):
    problems = []
    text = pathlib.Path(schema_path).read_text(encoding="utf-8")
    printed = subprocess.run([drivesweep, "schema"], capture_output=True, text=True,
                             check=True).stdout
    if printed != text:
        problems.append(f"{schema_path} is not what `drivesweep schema` prints; regenerate it")
    schema = json.loads(text)
    jsonschema.Draft7Validator.check_schema(schema)
    validator = jsonschema.Draft7Validator(schema)

    good = sorted(pathlib.Path(studies_dir).glob("*.json"))
    good += sorted((pathlib.Path(data_dir) / "good").glob("*.json"))
    for path in good:
        if (error := schema_errors(validator, path)) != "":
            problems.append(f"{path}: a good file the schema refuses: {error}")

    checked = 0
    for path in sorted((pathlib.Path(data_dir) / "bad").glob("*.json")):
        error = schema_errors(validator, path)
        if error is None:
            continue  # not JSON text
        accepted, message = loader_accepts(drivesweep, path)
        checked += 1
        if path.name in LOADER_ONLY:
            if error != "" or accepted:
                problems.append(f"{path}: listed as loader-only ({LOADER_ONLY[path.name]}) but "
                                f"schema says {error or 'valid'!r}, loader {accepted}")
        elif (error == "") != accepted:
            problems.append(f"{path}: the schema says {error or 'valid'!r}, the loader "
                            f"{'accepts it' if accepted else 'refuses it: ' + message}")
    if checked < 80:
        problems.append(f"only {checked} files of the bad-input corpus were compared")
    for p in problems:
        print(p)
    print(f"check_schema: {len(good)} good files, {checked} of the bad-input corpus compared, "
          f"{len(problems)} disagreements")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
