# No NaN or infinity in any output: every verb's printed text and JSON and the files it
# writes (results, reports, CSV tables, plot data, VTK) are searched for nan, -nan, inf,
# NaN and Infinity as words (no_non_finite.cmake). The inputs are those that used to print
# them (alpha_out 1e-300 and confidence 1 - 1e-16, now refused naming the field; responses
# whose squares overflow; a range whose actual-unit equation overflows), the edges the
# readers accept (alpha_out 1e-6, confidence 0.999999: quantiles far in the tails), and
# fits whose statistics are undefined (saturated, constant: N/A and null with the reason).
# Included from tests/CMakeLists.txt.
set(finite_dir ${CMAKE_CURRENT_BINARY_DIR}/finite)

# ricecal_finite(NAME <test> EXIT <code> [MATCH <regex>] [FOLDER <dir> FILES <n>] ARGS <ricecal args...>)
function(ricecal_finite)
  cmake_parse_arguments(T "" "NAME;EXIT;MATCH;FOLDER;FILES" "ARGS" ${ARGN})
  set(extra "")
  if(T_MATCH)
    list(APPEND extra "-DEXPECT_OUTPUT=${T_MATCH}")
  endif()
  if(T_FOLDER)
    list(APPEND extra "-DFOLDER=${T_FOLDER}" "-DEXPECT_FILES=${T_FILES}")
  endif()
  string(REPLACE ";" "|" args "$<TARGET_FILE:ricecal>;${T_ARGS}")
  add_test(NAME "finite: ${T_NAME}"
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${args}" -DEXPECT_EXIT=${T_EXIT} ${extra}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/no_non_finite.cmake
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("finite: ${T_NAME}" PROPERTIES TIMEOUT 60 LABELS finite)
endfunction()

# analyze: text and JSON, printed and written (-o), for every file.
foreach(case "tests/hostile/analyze/alpha-out-1e-300.json;2;analyze.schema.104. /options/alpha_out"
             "tests/hostile/analyze/confidence-1-1e-16.json;2;analyze.schema.104. /options/confidence"
             "tests/hostile/analyze/response-1e200.json;2;doe.fit.208"
             "tests/hostile/analyze/response-spread-1e-300.json;2;doe.fit.208"
             "tests/hostile/analyze/quadratic-range-1e-200.json;2;analyze.fit.202. /factors/0"
             "tests/data/finite/alpha-out-1e-6.json;0;Backward elimination|Removed|\"elimination\""
             "tests/data/finite/confidence-0.999999.json;0;95% PI|pi_low"
             "tests/data/finite/saturated.json;0;N/A|null"
             "tests/data/constant_response.json;0;N/A|null")
  list(GET case 0 file)
  list(GET case 1 exit)
  list(GET case 2 match)
  get_filename_component(stem ${file} NAME_WE)
  set(files 1)
  if(exit EQUAL 2)
    set(files 0)  # refused: nothing is written
  endif()
  ricecal_finite(NAME "analyze ${stem}" EXIT ${exit} MATCH "${match}" ARGS analyze ${file})
  ricecal_finite(NAME "analyze ${stem} --json" EXIT ${exit} MATCH "${match}" ARGS analyze ${file} --json)
  ricecal_finite(NAME "analyze ${stem} -o" EXIT ${exit} FOLDER ${finite_dir}/analyze-${stem} FILES ${files}
                 ARGS analyze ${file} -o ${finite_dir}/analyze-${stem}/report.txt)
  ricecal_finite(NAME "analyze ${stem} --json -o" EXIT ${exit} FOLDER ${finite_dir}/analyze-json-${stem}
                 FILES ${files} ARGS analyze ${file} --json -o ${finite_dir}/analyze-json-${stem}/result.json)
endforeach()

# reproduce: the audit's text and JSON of the article's files.
ricecal_finite(NAME "reproduce studies/paper --json" EXIT 0 MATCH "reproduce studies/paper: 8 files"
               FOLDER ${finite_dir}/reproduce FILES 1
               ARGS reproduce studies/paper --analyses --json ${finite_dir}/reproduce/audit.json)
# design: a central composite whose axial points come near the largest double.
foreach(format csv json)
  ricecal_finite(NAME "design ccd near the largest double, ${format}" EXIT 0 MATCH "1.18639610306789[0-9]*e\\+308"
                 ARGS design -t ccd -f a:1e307:1e308 -f b:0:1 --format ${format})
  ricecal_finite(NAME "design ccd near the largest double, ${format} -o" EXIT 0
                 FOLDER ${finite_dir}/design-${format} FILES 1
                 ARGS design -t ccd -f a:1e307:1e308 -f b:0:1 --format ${format}
                      -o ${finite_dir}/design-${format}/design.${format})
endforeach()
# run: study-result.json, report.md, csv/ and the plot data of a whole study.
ricecal_finite(NAME "run of the analytic bowl" EXIT 0 MATCH "complete" FOLDER ${finite_dir}/run FILES 8
               ARGS run studies/step-01-analytic-bowl/study.json -q --no-plots --output ${finite_dir}/run)
ricecal_finite(NAME "run --json of the analytic bowl" EXIT 0 MATCH "\"status\": \"complete\""
               FOLDER ${finite_dir}/run-json FILES 8
               ARGS run studies/step-01-analytic-bowl/study.json -q --no-plots --json --output ${finite_dir}/run-json)
# compare and diagnose: comparison.json/.md, diagnosis.json/.md, plot data.
foreach(verb compare diagnose)
  set(no_plots "")
  if(verb STREQUAL "compare")
    set(no_plots --no-plots)
  endif()
  ricecal_finite(NAME "${verb}" EXIT 0 MATCH "[Cc]alibrated|Verdict" FOLDER ${finite_dir}/${verb} FILES 5
                 ARGS ${verb} tests/data/finite/compare/study.json -q ${no_plots} --output ${finite_dir}/${verb})
  ricecal_finite(NAME "${verb} --json" EXIT 0 MATCH "\"format\": \"ricecal-" FOLDER ${finite_dir}/${verb}-json
                 FILES 5 ARGS ${verb} tests/data/finite/compare/study.json -q ${no_plots} --json
                              --output ${finite_dir}/${verb}-json)
endforeach()
# selftest: every trial's files and the summary.
ricecal_finite(NAME "selftest" EXIT 0 MATCH "recovery rate" FOLDER ${finite_dir}/selftest FILES 10
               ARGS selftest --test bending-analytic --trials 2 --clean 1 --no-cv -q -o ${finite_dir}/selftest)
# sim: the responses printed and the result JSON; the plant's VTK file.
file(MAKE_DIRECTORY ${finite_dir})
file(WRITE ${finite_dir}/plant-vtk.json "{\"run\": {\"vtk_prefix\": \"${finite_dir}/sim-plant/plant\"}}\n")
ricecal_finite(NAME "sim bending-analytic" EXIT 0 MATCH "peak_force_N" ARGS sim bending-analytic)
ricecal_finite(NAME "sim bending-analytic --json" EXIT 0 MATCH "peak_force_N" ARGS sim bending-analytic --json)
ricecal_finite(NAME "sim derive-bonds" EXIT 0 MATCH "Table A7" ARGS sim derive-bonds)
ricecal_finite(NAME "sim plant with a VTK file" EXIT 0 MATCH "_plant.vtk" FOLDER ${finite_dir}/sim-plant FILES 1
               ARGS sim plant ${finite_dir}/plant-vtk.json --json)
