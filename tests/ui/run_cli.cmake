# Runs EXE with ARGS (a ;-list), then checks the exit code is EXPECT and, when MATCH is not empty,
# that stdout + stderr match the regular expression MATCH.
separate_arguments(args UNIX_COMMAND "")
if(NOT ARGS STREQUAL "")
  set(args ${ARGS})
endif()
execute_process(COMMAND ${EXE} ${args} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT code STREQUAL EXPECT)
  message(FATAL_ERROR "exit code ${code}, expected ${EXPECT}")
endif()
if(NOT MATCH STREQUAL "" AND NOT "${out}${err}" MATCHES "${MATCH}")
  message(FATAL_ERROR "output does not match: ${MATCH}")
endif()
