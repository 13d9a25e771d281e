# Run a command and check its exit code and output (a CTest helper):
#   cmake -DCOMMAND="prog|arg|..."  (arguments separated by '|') -DEXPECT_EXIT=2 [-DEXPECT_OUTPUT=regex] [-DREJECT_OUTPUT=regex]
#         [-DOUTPUT_FILE=path -DEXPECT_NO_FILE=1] [-DOUTPUT_FILE=path -DMATCH_FILE=1] -P expect_exit.cmake
# stdout and stderr are matched together. EXPECT_NO_FILE checks that a failed run
# left no (half-written) output file behind; MATCH_FILE matches the output file's
# content too (after stdout and stderr; the file is removed first, so a stale one
# never counts).
if(DEFINED OUTPUT_FILE AND (EXPECT_NO_FILE OR MATCH_FILE))
  file(REMOVE "${OUTPUT_FILE}")
endif()
string(REPLACE "|" ";" COMMAND "${COMMAND}")
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(DEFINED OUTPUT_FILE AND MATCH_FILE AND EXISTS "${OUTPUT_FILE}")
  file(READ "${OUTPUT_FILE}" written)
  string(APPEND all "${written}")
endif()
if(NOT "${rc}" STREQUAL "${EXPECT_EXIT}")
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT_EXIT}\n--- output:\n${all}")
endif()
if(DEFINED EXPECT_OUTPUT AND NOT all MATCHES "${EXPECT_OUTPUT}")
  message(FATAL_ERROR "output does not match /${EXPECT_OUTPUT}/\n--- output:\n${all}")
endif()
if(DEFINED REJECT_OUTPUT AND all MATCHES "${REJECT_OUTPUT}")
  message(FATAL_ERROR "output matches the rejected /${REJECT_OUTPUT}/\n--- output:\n${all}")
endif()
if(DEFINED OUTPUT_FILE AND EXPECT_NO_FILE AND EXISTS "${OUTPUT_FILE}")
  message(FATAL_ERROR "a failed run left ${OUTPUT_FILE} behind")
endif()
