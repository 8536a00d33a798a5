# Writes the man page drivesweep.1 from the program's own help text: `DRIVESWEEP --help` as the
# description, then `DRIVESWEEP help COMMAND` for every command it lists, then the sections of
# man_page_sections.roff beside this script (examples, study format, environment, files, exit
# status).
#   cmake -DDRIVESWEEP=path/to/drivesweep -DVERSION=0.1.0 -DOUT=drivesweep.1 -P man_page.cmake

include(${CMAKE_CURRENT_LIST_DIR}/help_text.cmake)

# The text as roff, verbatim: backslashes escaped, no line read as a request.
function(roff_verbatim out_var text)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  string(REGEX REPLACE "\n+$" "" text "${text}")
  set(${out_var} ".nf\n${text}\n.fi\n" PARENT_SCOPE)
endfunction()

help_text(main --help)
help_commands(commands "${main}")

string(REGEX MATCH "^[^\n]*" summary "${main}")
string(REGEX REPLACE "^drivesweep: " "" summary "${summary}")
string(REPLACE "-" "\\-" summary "${summary}")
roff_verbatim(description "${main}")
set(page ".TH DRIVESWEEP 1 \"\" \"drivesweep ${VERSION}\" \"User Commands\"\n")
string(APPEND page ".SH NAME\ndrivesweep \\- ${summary}\n")
string(APPEND page ".SH SYNOPSIS\n.B drivesweep\n\\fICOMMAND\\fR [\\fIOPTIONS\\fR]\n")
string(APPEND page ".SH DESCRIPTION\n${description}")
string(APPEND page ".SH COMMANDS\n")
foreach(command IN LISTS commands)
  help_text(text help ${command})
  roff_verbatim(text "${text}")
  string(APPEND page ".SS ${command}\n${text}")
endforeach()
file(READ ${CMAKE_CURRENT_LIST_DIR}/man_page_sections.roff sections)
string(APPEND page "${sections}")
file(WRITE ${OUT} "${page}")
