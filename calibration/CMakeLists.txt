# ricecal_calibration: study schema, runner, cache, stages, compare, diagnose,
# reports; and the `ricecal` command line (cli/).
# Uses doe/, sims/, core/.

# --- the library --------------------------------------------------------------
add_library(ricecal_calibration
  error.cpp
  analysis/analysis.cpp
  analysis/analyze_file.cpp
  analysis/atomic_write.cpp
  analysis/detail/json_cursor.cpp
  analysis/printed_blocks.cpp
  analysis/printed_value.cpp
  analysis/result_json.cpp
  analysis/term_label.cpp
  analysis/text_report.cpp
  audit/audit.cpp
  audit/audit_equations.cpp
  audit/audit_json.cpp
  audit/audit_tables.cpp
  audit/coding_search.cpp
  audit/comparison.cpp
  audit/scale_factor.cpp
  audit/slips.cpp
  diagnosis/covariate_settings.cpp
  diagnosis/measurements.cpp
  diagnosis/measurements_csv.cpp
  regression/check.cpp
  regression/study_check.cpp
  runner/runner.cpp
  study/analytic_simulator.cpp
  study/builtin_simulator.cpp
  study/design_runs.cpp
  study/detail/schema_cursor.cpp
  study/least_squares_stage.cpp
  study/optimum_stage.cpp
  study/path_stage.cpp
  study/reachability.cpp
  study/report_sections.cpp
  study/screening_stage.cpp
  study/stage_reader.cpp
  study/stage_registry.cpp
  study/study_context.cpp
  study/study_plots.cpp
  study/study_reader.cpp
  study/study_report.cpp
  study/study_result.cpp
  study/study_run.cpp
  study/study_tables.cpp
  study/surface_stage.cpp
  study/units.cpp
  study/verification_stage.cpp
)
target_include_directories(ricecal_calibration PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ricecal_calibration PUBLIC ricecal_doe nlohmann_json::nlohmann_json PRIVATE ricecal_sims ricecal_options)
# The measurements reader reads its files through base/json_text.hpp.
target_link_libraries(ricecal_calibration PRIVATE ricecal_base)
target_compile_definitions(ricecal_calibration PRIVATE RICECAL_VERSION="${PROJECT_VERSION}")
# GCC 12 reports a false -Wrestrict inside std::string's operator+ at -O3 (GCC bug 105329).
target_compile_options(ricecal_calibration PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

# --- the command line -------------------------------------------------------
add_executable(ricecal
  cli/analyze_verb.cpp
  cli/bench_verb.cpp
  cli/check_verb.cpp
  cli/design_verb.cpp
  cli/main.cpp
  cli/report_verb.cpp
  cli/reproduce_verb.cpp
  cli/run_verb.cpp
  cli/sim_verb.cpp
  cli/verb_registry.cpp
)
target_compile_definitions(ricecal PRIVATE RICECAL_VERSION="${PROJECT_VERSION}")
target_link_libraries(ricecal PRIVATE ricecal_sims ricecal_calibration CLI11::CLI11 nlohmann_json::nlohmann_json ricecal_options)
set_target_properties(ricecal PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# --- unit tests (beside the code they test) ---------------------------------------
ricecal_add_test(NAME calibration_tests
  SOURCES analysis/analyze_file_test.cpp audit/audit_test.cpp audit/slips_test.cpp regression/check_test.cpp
          study/study_pipeline_test.cpp study/study_reader_test.cpp
  LIBS ricecal_calibration)
target_compile_options(calibration_tests PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
# The measurements reader's tests (tag [calibration]).
target_sources(calibration_tests PRIVATE diagnosis/measurements_test.cpp)
