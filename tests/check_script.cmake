# What the `cmake -P` check scripts of the command-line tests share: the -D variables a script
# requires, and the failures it collects so that it reports every failed check at once.
#
#   include(${CMAKE_CURRENT_LIST_DIR}/check_script.cmake)
#   check_script_requires(VAR...)   stops, naming the script, at the first VAR not set
#   fail(what)                      adds "  - what" to ${failures} (empty at the include)

macro(check_script_requires)
  foreach(required ${ARGN})
    if(NOT DEFINED ${required})
      get_filename_component(script "${CMAKE_SCRIPT_MODE_FILE}" NAME)
      message(FATAL_ERROR "${script}: ${required} is not set")
    endif()
  endforeach()
endmacro()

set(failures "")
macro(fail what)
  string(APPEND failures "  - ${what}\n")
endmacro()
