# Runs EXE with ARGS (a ;-list) in a fresh working folder HOME_DIR/a/b/c, checks the exit code and
# the message, and then that nothing was written where a hostile string would have put it: no file
# `pwned` (a command that ran) and no `escaped` (a path that climbed out) anywhere under HOME_DIR,
# and no `pwned` in the source tree either (issue 18, hostile strings).
include("${CMAKE_CURRENT_LIST_DIR}/expect_exit_and_output.cmake")
file(REMOVE_RECURSE "${HOME_DIR}")
set(work "${HOME_DIR}/a/b/c")
file(MAKE_DIRECTORY "${work}")
string(REPLACE "@WORK@" "${work}" ARGS "${ARGS}")
execute_process(COMMAND ${EXE} ${ARGS} WORKING_DIRECTORY "${work}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
ttdyn_expect_exit_and_output("${rc}" "${out}" "${err}")
# Files only: a command that ran leaves the file `pwned`; a folder that escaped holds its outputs.
file(GLOB_RECURSE planted "${HOME_DIR}/*pwned*" "${HOME_DIR}/*escaped*")
file(GLOB in_source "${SOURCE_DIR}/pwned" "${SOURCE_DIR}/*/pwned" "${SOURCE_DIR}/escaped")
list(APPEND planted ${in_source})
if(planted)
  message(FATAL_ERROR "a hostile string reached a shell or a path: ${planted}\n--- output ---\n${all}")
endif()
message(STATUS "exit ${rc} as expected; nothing planted")
