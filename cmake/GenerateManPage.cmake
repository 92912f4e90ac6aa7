# Writes the spinscape(1) man page from the program's own help texts, so the page cannot
# disagree with `spinscape --help`. Run at build time (app/CMakeLists.txt):
#   cmake -DSPINSCAPE=<bin/spinscape> -DOUTPUT=<spinscape.1> -DVERSION=<x.y.z> -P GenerateManPage.cmake

function(help_text out)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY ${SPINSCAPE} ${ARGN} --help
    OUTPUT_VARIABLE text ERROR_VARIABLE error RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "GenerateManPage: `spinscape ${ARGN} --help` failed (${status}): ${error}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# Help text as a roff no-fill block: backslashes escaped, hyphens as ASCII minus (so options
# copy-paste), and a line starting with . or ' protected from being read as a request.
function(roff_block out text)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REPLACE "-" "\\-" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${out} ".nf\n${text}\n.fi\n" PARENT_SCOPE)
endfunction()

help_text(usage)
string(FIND "${usage}" "Commands:\n" at)
if(at EQUAL -1)
  message(FATAL_ERROR "GenerateManPage: `spinscape --help` lists no commands")
endif()
string(SUBSTRING "${usage}" ${at} -1 listing)
string(REGEX MATCHALL "\n  [a-z][a-z0-9_-]*" names "${listing}")
string(REPLACE "\n  " "" names "${names}")

roff_block(description "${usage}")
set(page ".TH SPINSCAPE 1 \"\" \"Spinscape ${VERSION}\" \"User Commands\"
.SH NAME
spinscape \\- nonlinear flight dynamics workstation: equilibria, bifurcations, simulation
.SH SYNOPSIS
.B spinscape
[\\fIcommand\\fR [\\fIoptions\\fR]]
.SH DESCRIPTION
${description}.SH COMMANDS
")
foreach(name IN LISTS names)
  help_text(text ${name})
  roff_block(block "${text}")
  string(APPEND page ".SS ${name}\n${block}")
endforeach()
string(APPEND page ".SH ENVIRONMENT
.TP
.B SPINSCAPE_RESOURCE_DIR
The folder of the model files, scenarios, meshes and example sessions. By default the
program uses \\fIshare/spinscape/resources\\fR of the prefix it is installed in, found
from its own location, so an installed tree can be moved.
.TP
.BR DISPLAY ,\\ WAYLAND_DISPLAY
With neither set, \\fBspinscape\\fR with no command runs its session headless.
.SH FILES
.TP
.I <prefix>/libexec/spinscape/spinscape\\-studio
The workstation and the commands that draw (Qt, VTK, OSMesa); \\fBspinscape\\fR runs it
for those commands, so the numeric commands load none of these libraries.
")
file(WRITE "${OUTPUT}.tmp" "${page}")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
