# Golden regression test of a study (a CTest helper):
#   cmake -DRICECAL=path -DSTUDY=study.json -DGOLDEN=golden.json -DOUTPUT=dir -P study_golden_check.cmake
# Runs `ricecal run STUDY --output OUTPUT --no-plots -q`, then
# `ricecal check OUTPUT/study-result.json --against GOLDEN`, then `ricecal report OUTPUT --no-plots`.
file(REMOVE_RECURSE "${OUTPUT}")
execute_process(COMMAND "${RICECAL}" run "${STUDY}" --output "${OUTPUT}" --no-plots -q --jobs 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ricecal run failed (${rc}):\n${out}${err}")
endif()
execute_process(COMMAND "${RICECAL}" check "${OUTPUT}/study-result.json" --against "${GOLDEN}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ricecal check exited ${rc}:\n${out}${err}")
endif()
execute_process(COMMAND "${RICECAL}" report "${OUTPUT}" --no-plots RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUTPUT}/report.md")
  message(FATAL_ERROR "ricecal report exited ${rc}:\n${out}${err}")
endif()
