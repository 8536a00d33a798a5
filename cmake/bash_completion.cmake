# Writes the bash completion of drivesweep from the program itself, so that it cannot go stale:
# the commands from `DRIVESWEEP --help`, each command's options and positional choices from
# `DRIVESWEEP help COMMAND`, the parameter and metric names from `DRIVESWEEP list ...`. The
# completion's logic is TEMPLATE (drivesweep.bash.in); this script fills in its tables.
#   cmake -DDRIVESWEEP=path/to/drivesweep -DTEMPLATE=cmake/drivesweep.bash.in -DOUT=drivesweep.bash
#         -P bash_completion.cmake

include(${CMAKE_CURRENT_LIST_DIR}/help_text.cmake)

# The text of `help`'s section TITLE ("Options", "Positionals"): its lines up to a blank one,
# with no ';', '[' or ']' (which would split or join the items of a CMake list).
function(help_section out_var help title)
  set(section "")
  if(help MATCHES "\n${title}:\n")
    string(REGEX REPLACE ".*\n${title}:\n" "" section "${help}")
    string(REGEX REPLACE "\n\n.*" "" section "${section}")
    string(REGEX REPLACE "[][;]" " " section "${section}")
  endif()
  set(${out_var} "${section}" PARENT_SCOPE)
endfunction()

# A command's options, space-separated, each followed by "=" when it takes a value: a line
# "  -o,--out TEXT  ..." gives "-o= --out=", "  -q,--quiet  ..." gives "-q --quiet".
function(command_options out_var help)
  help_section(section "${help}" "Options")
  string(REGEX MATCHALL "(^|\n)  -[^\n]*" lines "${section}")
  set(options "")
  foreach(line IN LISTS lines)
    string(STRIP "${line}" line)
    string(REGEX MATCH "^(-[a-zA-Z],)?-[-a-z0-9]+" names "${line}")
    string(LENGTH "${names}" length)
    string(SUBSTRING "${line}" ${length} -1 rest)
    set(value "")
    if(rest MATCHES "^ [A-Z]+([: ]|$)")  # a type: TEXT, UINT, FLOAT:POSITIVE, ...
      set(value "=")
    endif()
    string(REPLACE "," ";" names "${names}")
    foreach(name IN LISTS names)
      list(APPEND options "${name}${value}")
    endforeach()
  endforeach()
  list(JOIN options " " options)
  set(${out_var} "${options}" PARENT_SCOPE)
endfunction()

# The case branches of a command's positionals that take one of a set of words
# ("what TEXT:{parameters,metrics}"): '    "list 1") echo "parameters metrics" ;;'.
function(positional_choices out_var command help)
  help_section(section "${help}" "Positionals")
  string(REGEX MATCHALL "(^|\n)  [a-z][^\n]*" lines "${section}")
  set(branches "")
  set(index 0)
  foreach(line IN LISTS lines)
    math(EXPR index "${index} + 1")
    if(line MATCHES ":\\{([^}]*)\\}")
      string(REPLACE "," " " words "${CMAKE_MATCH_1}")
      string(APPEND branches "    \"${command} ${index}\") echo \"${words}\" ;;\n")
    endif()
  endforeach()
  set(${out_var} "${branches}" PARENT_SCOPE)
endfunction()

# The first column of `list WHAT`'s table (the rows below its line of dashes), space-separated.
function(listed_names out_var what)
  help_text(text list ${what})
  string(REGEX REPLACE ".*\n-+\n" "" rows "${text}")
  string(REGEX MATCHALL "(^|\n)[a-z0-9_]+" names "${rows}")
  list(TRANSFORM names STRIP)
  list(LENGTH names count)
  if(count EQUAL 0)
    message(FATAL_ERROR "${DRIVESWEEP} list ${what} listed no names")
  endif()
  list(JOIN names " " names)
  set(${out_var} "${names}" PARENT_SCOPE)
endfunction()

help_text(main --help)
help_commands(commands "${main}")
command_options(DRIVESWEEP_TOP_OPTIONS "${main}")
set(DRIVESWEEP_OPTION_BRANCHES "")
set(DRIVESWEEP_CHOICE_BRANCHES "")
foreach(command IN LISTS commands)
  help_text(text help ${command})
  command_options(options "${text}")
  string(APPEND DRIVESWEEP_OPTION_BRANCHES "    ${command}) echo \"${options}\" ;;\n")
  positional_choices(choices ${command} "${text}")
  string(APPEND DRIVESWEEP_CHOICE_BRANCHES "${choices}")
endforeach()
list(JOIN commands " " DRIVESWEEP_COMMANDS)
listed_names(DRIVESWEEP_PARAMETERS parameters)
listed_names(DRIVESWEEP_METRICS metrics)
configure_file(${TEMPLATE} ${OUT} @ONLY)
