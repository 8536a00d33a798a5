# Command-line tests of where drivesweep writes and of the small usage rules around it, with the
# helpers of tests/cli_tests.cmake (drivesweep_cli_case: see there):
#
#   cli.write_target.*    a device, a FIFO, a symlink, a full device, stdout on a full device, a
#                         folder, a dangling --out link, --out "" (write_target_cases.sh)
#   cli.signal.robust_*   Ctrl-C / SIGTERM while designs are judged across their scenarios, in a
#                         grid run at the maximum of 1e6 scenarios and an NLopt study's buildable
#                         search at 2e5: exit 130 within 1 s (signal_and_permission_cases.sh)
#   cli.usage.*           samples past the maximum, validate's run size, --set given twice,
#                         --distance-ft inf / nan, import --out and its aliases

set(WRITE_TARGET_CASES ${CMAKE_CURRENT_SOURCE_DIR}/write_target_cases.sh)
set(WRITE_TARGET_WORK ${CMAKE_CURRENT_BINARY_DIR}/write_target_work)
set(INTERRUPT_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data/interrupt)
find_program(DRIVESWEEP_BASH bash)

if(DRIVESWEEP_BASH)
  foreach(name device fifo symlink full stdout_full stdout_file folder)
    add_test(NAME cli.write_target.${name}
             COMMAND ${DRIVESWEEP_BASH} ${WRITE_TARGET_CASES} ${name} $<TARGET_FILE:drivesweep>
                     ${WRITE_TARGET_WORK}/${name} ${TEMPLATES}/odd_spacing_crlf.txt)
    set_tests_properties(cli.write_target.${name}
                         PROPERTIES LABELS cli TIMEOUT 60 SKIP_RETURN_CODE 77)
  endforeach()
  # A run's --out: a dangling symlink, an empty name (which a CMake list cannot pass).
  foreach(name dangling_out empty_out folder_in_out)
    add_test(NAME cli.write_target.${name}
             COMMAND ${DRIVESWEEP_BASH} ${WRITE_TARGET_CASES} ${name} $<TARGET_FILE:drivesweep>
                     ${WRITE_TARGET_WORK}/${name} ${STUDIES}/shear-force.json)
    set_tests_properties(cli.write_target.${name} PROPERTIES LABELS cli TIMEOUT 60)
  endforeach()

  # A design's 1e6 scenarios take 25 ms or more, its 2e5 a fifth of it; the 14,039 designs take
  # minutes. After the stop, the one ranked design's spread is computed (one design's scenarios):
  # the search study has fewer scenarios so that this stays well within 1 s on a loaded machine.
  foreach(signal INT TERM)
    string(TOLOWER "sig${signal}" name)
    add_test(NAME cli.signal.robust_grid_${name}
             COMMAND ${DRIVESWEEP_BASH} ${SIGNAL_AND_PERMISSION_CASES} signal ${signal}
                     $<TARGET_FILE:drivesweep> ${INTERRUPT_DATA}/robust_grid_max_samples.json
                     ${WRITE_TARGET_WORK}/signal.robust_grid_${name})
    add_test(NAME cli.signal.robust_search_${name}
             COMMAND ${DRIVESWEEP_BASH} ${SIGNAL_AND_PERMISSION_CASES} signal ${signal}
                     $<TARGET_FILE:drivesweep> ${INTERRUPT_DATA}/robust_search_many_samples.json
                     ${WRITE_TARGET_WORK}/signal.robust_search_${name})
    # Fifty designs kept: their spreads after the stop must not hold the answer past 1 s.
    add_test(NAME cli.signal.robust_grid_top50_${name}
             COMMAND ${DRIVESWEEP_BASH} ${SIGNAL_AND_PERMISSION_CASES} signal ${signal}
                     $<TARGET_FILE:drivesweep> ${INTERRUPT_DATA}/robust_grid_max_samples_top50.json
                     ${WRITE_TARGET_WORK}/signal.robust_grid_top50_${name})
    set_tests_properties(cli.signal.robust_grid_${name} cli.signal.robust_search_${name}
                         cli.signal.robust_grid_top50_${name} PROPERTIES LABELS cli TIMEOUT 90)
  endforeach()
endif()

# More draws than the maximum: bad input, before any work.
drivesweep_cli_case(usage.samples_above_the_maximum
  ARGS validate ${INTERRUPT_DATA}/robust_grid_too_many_samples.json
  EXIT 2 ERROR_LINES 1
  TEXT "robust_grid_too_many_samples.json: /uncertainty/samples = 10000000; must be a whole number from 1 to 1e6 (1,000,000)")
# validate shows a robust run's size in (design, scenario) pairs, and warns past 1e10.
drivesweep_cli_case(usage.validate_shows_the_pairs
  ARGS validate ${INTERRUPT_DATA}/robust_grid_max_samples.json
  TEXT "Run size: at most 1.4039e+10 (design, scenario) pairs (14039 raw designs x 1e+06 scenarios;"
       "warning: ${INTERRUPT_DATA}/robust_grid_max_samples.json: up to 1.4039e+10 (design, scenario) pairs, more than 1e+10")
drivesweep_cli_case(usage.validate_small_robust_run_no_warning
  ARGS validate ${STUDIES}/robust-sweep.json
  TEXT "Run size: at most "
  REJECT "warning: ")

drivesweep_cli_case(usage.set_twice
  ARGS simulate --set gearbox_reduction=3 --set gearbox_reduction=4
  EXIT 2 ERROR_LINES 1
  TEXT "--set gearbox_reduction=4: gearbox_reduction is set twice (--set gearbox_reduction=3 and --set gearbox_reduction=4); give it once")
foreach(value inf nan)
  drivesweep_cli_case(usage.distance_ft_${value}
    ARGS simulate --distance-ft ${value}
    EXIT 2 ERROR_LINES 1 TEXT ": must be a finite number > 0")
endforeach()
drivesweep_cli_case(usage.import_out
  ARGS import ${TEMPLATES}/odd_spacing_crlf.txt --out design.json
  TEXT "Wrote design.json; run it with: drivesweep simulate design.json"
  PRESENT design.json)
foreach(alias --output -o)
  drivesweep_cli_case(usage.import_out_alias${alias}
    ARGS import ${TEMPLATES}/odd_spacing_crlf.txt ${alias} design.json
    PRESENT design.json)
endforeach()
drivesweep_cli_case(usage.import_help_shows_out
  ARGS import --help
  EXPECT "--out[^\n]*Design JSON to write")
