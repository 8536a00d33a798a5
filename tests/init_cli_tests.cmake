# `drivesweep init`: each form of the starting study written into an empty folder, then read by
# `validate` and run by `run` (both in folders of their own, on the file init wrote), and init
# refusing to replace a file that is already there.
#   init_form(FORM ARG...) -> cli.init.FORM, cli.init.FORM.validate, cli.init.FORM.run
function(init_form FORM)
  set(made ${DRIVESWEEP_CLI_WORK}/init.${FORM}/my-robot.json)
  set(present my-robot.json)
  if(FORM STREQUAL "parts")
    list(APPEND present my-robot-parts.json)
  endif()
  drivesweep_cli_case(init.${FORM}
    ARGS init my-robot ${ARGN}
    TEXT "Wrote my-robot.json" "drivesweep validate my-robot.json" "drivesweep run my-robot.json"
    PRESENT ${present}
    FILE_MATCHES my-robot.json "\"description\": \"A starting study for your own robot"
    FIXTURE_SETUP init_${FORM})
  drivesweep_cli_case(init.${FORM}.validate
    ARGS validate ${made}
    TEXT "valid study \"my-robot\"" "Objective: minimize time_to_distance_s over 16 ft"
         "ride_height:" "wheel_speed_match:" "limit: traction_ratio >= 1"
    REJECT "warning:"
    FIXTURE_REQUIRED init_${FORM})
  # A ranked table with at least two designs: the grid is small but has a choice in it.
  drivesweep_cli_case(init.${FORM}.run
    ARGS run ${made} --quiet --out out
    EXPECT "\nrank  [^\n]*time s" "\n1  [^\n]*\n2  "
    PRESENT out/results.csv out/results.json out/report.md
    FIXTURE_REQUIRED init_${FORM})
endfunction()

init_form(spec)
init_form(physical --model physical)
init_form(parts --parts)

# The physical study's table shows the pack (no limit names it).
drivesweep_cli_case(init.physical.run_shows_the_pack
  ARGS run ${DRIVESWEEP_CLI_WORK}/init.physical/my-robot.json --quiet --out out
  TEXT "pack peak A" "pack min V" "charge mAh"
  FIXTURE_REQUIRED init_physical)
# The parts form names its parts file, beside it, and a weight budget.
drivesweep_cli_case(init.parts_names_its_parts_file
  ARGS init robot --parts
  FILE_MATCHES robot.json "\"parts\": \"robot-parts.json\"" robot.json "\"weight\": "
               robot-parts.json "\"front_wheel\": ")
# NAME ending in .json is the file's name.
drivesweep_cli_case(init.name_with_json_suffix
  ARGS init robot.json PRESENT robot.json ABSENT robot.json.json)

# Never replaces a file: exit 2, one line, the file unchanged, nothing else written.
drivesweep_cli_case(init.refuses_to_replace_the_study
  ARGS init my-robot EXIT 2 ERROR_LINES 1 TOUCH my-robot.json "{}\n"
  TEXT "error: my-robot.json: already exists; init never replaces a file")
drivesweep_cli_case(init.refuses_to_replace_the_parts_file
  ARGS init my-robot --parts EXIT 2 ERROR_LINES 1 TOUCH my-robot-parts.json "{}\n"
  TEXT "error: my-robot-parts.json: already exists" ABSENT my-robot.json)
drivesweep_cli_case(init.help
  ARGS help init TEXT "Usage: drivesweep init [OPTIONS] name" "--model" "--parts"
  SAME_OUTPUT_AS init --help)
# A NAME that leaves no file name (it wrote a hidden ".json").
drivesweep_cli_case(init.refuses_a_name_without_a_file_name
  ARGS init .json EXIT 2 ERROR_LINES 1 TEXT [[error: init ".json": NAME must name a file]])
