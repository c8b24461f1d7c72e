# Runs `COMMAND drive --headless --script SCRIPT` and fails unless it exits with status 1 (a bad
# file), not by a signal or abort (status 134 was issue 11's uncaught exception).
execute_process(COMMAND ${COMMAND} drive --headless --script ${SCRIPT} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc STREQUAL "1")
  message(FATAL_ERROR "expected exit status 1 for a bad script, got '${rc}'")
endif()
