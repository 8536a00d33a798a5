# The library's layers, lowest first (docs/architecture.md): a file of one layer includes
# headers of its own layer and of the layers below it, never of one above.
#   cmake -DSOURCE_DIR=<repo> -P layer_includes_check.cmake
include(${CMAKE_CURRENT_LIST_DIR}/check_script.cmake)
check_script_requires(SOURCE_DIR)

set(layers model io study sweep search report fit cli)
file(GLOB_RECURSE files RELATIVE ${SOURCE_DIR}
     ${SOURCE_DIR}/src/*.cpp ${SOURCE_DIR}/src/*.hpp ${SOURCE_DIR}/src/*.inc
     ${SOURCE_DIR}/include/drivesweep/*.hpp)
set(checked 0)
foreach(file ${files})
  # src/<layer>/... or include/drivesweep/<layer>/...
  string(REGEX REPLACE "^(src|include/drivesweep)/([a-z_]+)/.*$" "\\2" own "${file}")
  list(FIND layers "${own}" own_rank)
  if(own_rank EQUAL -1)
    fail("${file}: in no layer (${layers})")
    continue()
  endif()
  math(EXPR checked "${checked} + 1")
  file(STRINGS ${SOURCE_DIR}/${file} includes REGEX "^#include \"")
  foreach(line ${includes})
    string(REGEX REPLACE "^#include \"(drivesweep/)?([a-z_]+)/.*$" "\\2" layer "${line}")
    list(FIND layers "${layer}" rank)
    if(rank GREATER own_rank)
      fail("${file} (${own}) includes a header of the ${layer} layer above it: ${line}")
    endif()
  endforeach()
endforeach()
if(checked LESS 100)
  fail("only ${checked} files found under ${SOURCE_DIR}/src and include/drivesweep")
endif()
if(failures)
  message(FATAL_ERROR "includes that go up a layer:\n${failures}")
endif()
string(REPLACE ";" " < " order "${layers}")
message(STATUS "${checked} files: every include goes down the layers ${order}")
