# libFuzzer targets, one per reader (RICECAL_FUZZ=ON, clang; preset "fuzz").
# Each is a few lines over the reader's parse-and-validate entry point; see
# fuzz/README.md for the corpora and the scripts that run them.
#
# The readers of analyze-files, results, measurements and design arguments
# need neither the DEM engine nor the study runner: they are built here from
# their own sources (the statistics layer doe/ and base/ as libraries), so the
# instrumented build of these four targets compiles a third of the tree. A
# reader source that gains a dependency on another calibration file adds it
# to this list.
add_library(ricecal_fuzz_readers STATIC
  ${PROJECT_SOURCE_DIR}/calibration/analysis/analysis.cpp
  ${PROJECT_SOURCE_DIR}/calibration/analysis/analyze_file.cpp
  ${PROJECT_SOURCE_DIR}/calibration/analysis/atomic_write.cpp
  ${PROJECT_SOURCE_DIR}/calibration/analysis/detail/json_cursor.cpp
  ${PROJECT_SOURCE_DIR}/calibration/analysis/printed_blocks.cpp
  ${PROJECT_SOURCE_DIR}/calibration/analysis/printed_value.cpp
  ${PROJECT_SOURCE_DIR}/calibration/analysis/result_json.cpp
  ${PROJECT_SOURCE_DIR}/calibration/analysis/term_label.cpp
  ${PROJECT_SOURCE_DIR}/calibration/analysis/text_report.cpp
  ${PROJECT_SOURCE_DIR}/calibration/diagnosis/covariate_settings.cpp
  ${PROJECT_SOURCE_DIR}/calibration/diagnosis/measurements.cpp
  ${PROJECT_SOURCE_DIR}/calibration/diagnosis/measurements_csv.cpp
  ${PROJECT_SOURCE_DIR}/calibration/regression/check.cpp
  ${PROJECT_SOURCE_DIR}/calibration/regression/study_check.cpp
)
target_include_directories(ricecal_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ricecal_fuzz_readers PUBLIC ricecal_base ricecal_doe nlohmann_json::nlohmann_json PRIVATE ricecal_options)

foreach(t analyze_file_fuzz design_args_fuzz measurements_fuzz result_fuzz)
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE ricecal_fuzz_readers ricecal_options)
endforeach()
target_sources(design_args_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/calibration/cli/design_verb.cpp)
target_link_libraries(design_args_fuzz PRIVATE CLI11::CLI11)

# The study and sims settings readers validate against the virtual tests' settings: the whole tree.
foreach(t sim_settings_fuzz study_fuzz)
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE ricecal_calibration ricecal_sims ricecal_base ricecal_options)
endforeach()
target_compile_definitions(study_fuzz PRIVATE RICECAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

foreach(t analyze_file_fuzz design_args_fuzz measurements_fuzz result_fuzz sim_settings_fuzz study_fuzz)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
