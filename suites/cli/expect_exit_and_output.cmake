# Shared by the CLI test runners (run_cli.cmake, run_hostile.cmake, run_bad_input.cmake):
# ttdyn_expect_exit_and_output(<rc> <stdout> <stderr>) fails the test unless the exit code is
# EXPECT_EXIT and stdout+stderr match MATCH (when given); sets `all` (the joined output) in the
# caller's scope for later messages.
function(ttdyn_expect_exit_and_output rc out err)
  set(all "${out}${err}")
  if(NOT rc STREQUAL "${EXPECT_EXIT}")
    message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT_EXIT}\n--- output ---\n${all}")
  endif()
  if(MATCH AND NOT all MATCHES "${MATCH}")
    message(FATAL_ERROR "output does not match /${MATCH}/\n--- output ---\n${all}")
  endif()
  set(all "${all}" PARENT_SCOPE)
endfunction()
