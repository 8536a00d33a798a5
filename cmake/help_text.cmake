# What the build reads from the program's own help, for the man page and the bash completion
# (include()d by man_page.cmake and bash_completion.cmake; DRIVESWEEP is the program to run).

# The standard output of `DRIVESWEEP ARGN...`, which must exit 0.
function(help_text out_var)
  execute_process(COMMAND ${DRIVESWEEP} ${ARGN} OUTPUT_VARIABLE text RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${DRIVESWEEP} ${ARGN} failed (exit ${rc})")
  endif()
  set(${out_var} "${text}" PARENT_SCOPE)
endfunction()

# The commands `drivesweep --help` lists: the lines after "Subcommands:" that start with two
# spaces and a name.
function(help_commands out_var main_help)
  string(REGEX REPLACE ".*\nSubcommands:\n" "" listed "${main_help}")
  string(REGEX REPLACE "\n\n.*" "" listed "${listed}")
  string(REGEX MATCHALL "(^|\n)  [a-z]+" commands "${listed}")
  list(TRANSFORM commands STRIP)
  set(${out_var} "${commands}" PARENT_SCOPE)
endfunction()
