# Golden regression test of one article file (a CTest helper):
#   cmake -DRICECAL=path -DINPUT=file.json -DGOLDEN=golden.json -DRESULT=out.json -P golden_check.cmake
# Re-runs `ricecal analyze INPUT --json` and `ricecal check RESULT --against GOLDEN`.
execute_process(COMMAND "${RICECAL}" analyze "${INPUT}" --json -o "${RESULT}" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ricecal analyze failed (${rc}): ${err}")
endif()
execute_process(COMMAND "${RICECAL}" check "${RESULT}" --against "${GOLDEN}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ricecal check exited ${rc}:\n${out}${err}")
endif()
