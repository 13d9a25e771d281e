# The regression corpus of hostile inputs: every input below must get a clean
# refusal from `ricecal` — exit code 2 (not a signal, not 3), a message with a
# stable error id ([layer.kind.NNN]) and the words the case names, within the
# test's timeout (a hang fails). Included from tests/CMakeLists.txt.
#   cases.txt      one case per line: NAME | MATCH | ARGS (files in this folder)
#   generated      inputs too large to keep in the tree, written at configure time
#                  into the build folder (deep nesting, 300 000-character names,
#                  designs and models far beyond what a fit can afford)
set(hostile_dir ${CMAKE_CURRENT_BINARY_DIR}/hostile)
file(MAKE_DIRECTORY ${hostile_dir})

# Settings nested 100 000 deep.
string(REPEAT "[" 100000 open)
string(REPEAT "]" 100000 close)
file(WRITE ${hostile_dir}/deep.json "{\"bending\": ${open}1${close}}\n")

# Analyze-files: factors x2..xK, `runs` rows of `levels`, one response.
function(hostile_analyze_file path first_name response_name k runs level_row model)
  set(factors "{\"name\": \"${first_name}\", \"low\": 0, \"high\": 1}")
  foreach(i RANGE 2 ${k})
    string(APPEND factors ", {\"name\": \"x${i}\", \"low\": 0, \"high\": 1}")
  endforeach()
  math(EXPR rest "${runs} - 1")
  string(REPEAT "${level_row}, " ${rest} rows)
  string(REPEAT "1.5, " ${rest} values)
  file(WRITE ${path} "{\"format\": \"ricecal-analyze/1\", \"factors\": [${factors}],
 \"runs\": {\"units\": \"coded\", \"levels\": [${rows}${level_row}]},
 \"responses\": [{\"name\": \"${response_name}\", \"values\": [${values}2.5]}], \"model\": \"${model}\"}\n")
endfunction()
string(REPEAT "a" 300000 long_name)
hostile_analyze_file(${hostile_dir}/long-factor-name.json ${long_name} y 2 4 "[1, -1]" linear)
hostile_analyze_file(${hostile_dir}/long-response-name.json x1 ${long_name} 2 4 "[1, -1]" linear)
string(REPEAT "0, " 1999 zeros)
hostile_analyze_file(${hostile_dir}/terms-2003001.json x1 y 2000 1 "[${zeros}1]" quadratic)
hostile_analyze_file(${hostile_dir}/runs-100000-factors-12.json x1 y 12 100000
                     "[1, -1, 0, 1, -1, 0, 1, -1, 0, 1, -1, 0]" quadratic)
string(REPEAT "1, -1, " 19 pairs)
hostile_analyze_file(${hostile_dir}/runs-900-factors-40.json x1 y 40 900 "[${pairs}0, 1]" quadratic)
file(READ ${PROJECT_SOURCE_DIR}/studies/step-01-analytic-bowl/study.json bowl)
string(REPLACE "{\"name\": \"a\"," "{\"name\": \"${long_name}\"," bowl "${bowl}")
file(WRITE ${hostile_dir}/study-long-factor-name.json "${bowl}")

set(hostile_generated
  "sim settings nested 100000 deep | nested deeper than 64 | sim bending ${hostile_dir}/deep.json"
  "analyze factor name of 300000 characters | 300000 characters | analyze ${hostile_dir}/long-factor-name.json"
  "analyze response name of 300000 characters | 300000 characters | analyze ${hostile_dir}/long-response-name.json"
  "analyze quadratic of 2000 factors (2003001 terms) | 2003001 terms | analyze ${hostile_dir}/terms-2003001.json"
  "analyze 12 factors x 100000 runs quadratic | 100000 runs. at most 20000 | analyze ${hostile_dir}/runs-100000-factors-12.json"
  "analyze 40 factors x 900 runs quadratic | 861 terms. at most 500 | analyze ${hostile_dir}/runs-900-factors-40.json"
  "study factor name of 300000 characters | 300000 characters | run ${hostile_dir}/study-long-factor-name.json --check")

file(STRINGS ${CMAKE_CURRENT_LIST_DIR}/cases.txt hostile_lines REGEX "^[^#]")
foreach(line IN LISTS hostile_lines hostile_generated)
  # NAME | MATCH | ARGS: split at the first and the last " | " (a MATCH may hold '|').
  string(FIND "${line}" " | " first)
  string(FIND "${line}" " | " last REVERSE)
  string(SUBSTRING "${line}" 0 ${first} name)
  math(EXPR match_begin "${first} + 3")
  math(EXPR match_length "${last} - ${match_begin}")
  math(EXPR args_begin "${last} + 3")
  set(match "")
  if(match_length GREATER 0)
    string(SUBSTRING "${line}" ${match_begin} ${match_length} match)
  endif()
  string(SUBSTRING "${line}" ${args_begin} -1 argline)
  string(STRIP "${name}" name)
  string(STRIP "${match}" match)
  separate_arguments(args UNIX_COMMAND "${argline}")
  set(test_match "\\[[a-z_]+\\.[a-z_]+\\.[0-9]+\\]")
  if(match)
    set(test_match "${test_match}.*(${match})")
  endif()
  ricecal_expect(NAME "hostile: ${name}" EXIT 2 MATCH "${test_match}" ARGS ${args})
  set_tests_properties("hostile: ${name}" PROPERTIES TIMEOUT 20 LABELS hostile)
endforeach()
