# Run a command and check that nothing it printed or wrote holds a number that is not one
# (a CTest helper): no nan, -nan, inf, -inf, NaN or Infinity as a word in stdout, stderr or
# any text output file (.json .md .csv .txt .dat .gp .pts .vtk) under FOLDER.
#   cmake -DCOMMAND="prog|arg|..." (arguments separated by '|') -DEXPECT_EXIT=0 [-DFOLDER=dir]
#         [-DEXPECT_OUTPUT=regex] [-DEXPECT_FILES=n] -P no_non_finite.cmake
# FOLDER is emptied before the run, so only what this run wrote is read; EXPECT_FILES is the
# least number of text files it must hold (a run that wrote nothing proves nothing).
set(word "(^|[^A-Za-z_])(-?nan|-?inf|NaN|-?Infinity)([^A-Za-z_]|$)")
if(DEFINED FOLDER)
  file(REMOVE_RECURSE "${FOLDER}")
  file(MAKE_DIRECTORY "${FOLDER}")
endif()
# The run, its exit code and EXPECT_OUTPUT: expect_exit.cmake (it leaves stdout + stderr in `all`).
include(${CMAKE_CURRENT_LIST_DIR}/expect_exit.cmake)
if(all MATCHES "${word}")
  message(FATAL_ERROR "the output holds '${CMAKE_MATCH_2}'\n--- output:\n${all}")
endif()
set(files "")
if(DEFINED FOLDER)
  file(GLOB_RECURSE files "${FOLDER}/*.json" "${FOLDER}/*.md" "${FOLDER}/*.csv" "${FOLDER}/*.txt" "${FOLDER}/*.dat"
       "${FOLDER}/*.gp" "${FOLDER}/*.pts" "${FOLDER}/*.vtk")
endif()
list(LENGTH files count)
if(DEFINED EXPECT_FILES AND count LESS EXPECT_FILES)
  message(FATAL_ERROR "${count} text files under ${FOLDER}, expected at least ${EXPECT_FILES}\n--- output:\n${all}")
endif()
foreach(f IN LISTS files)
  file(STRINGS "${f}" lines REGEX "${word}" LIMIT_COUNT 1)
  if(lines)
    message(FATAL_ERROR "${f} holds a number that is not one:\n${lines}")
  endif()
endforeach()
