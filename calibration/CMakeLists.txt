# ricecal_calibration: study schema, runner, cache, stages, compare, diagnose,
# reports; and the `ricecal` command line (cli/).
# Uses doe/, sims/, core/.

# --- the library --------------------------------------------------------------
add_library(ricecal_calibration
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
  bench/anchor_runs.cpp
  bench/lab_bench.cpp
  diagnosis/compare_study.cpp
  diagnosis/condition_runs.cpp
  diagnosis/covariate_settings.cpp
  diagnosis/detail/selftest_trial.cpp
  diagnosis/diagnosis.cpp
  diagnosis/diagnosis_text.cpp
  diagnosis/discriminating_conditions.cpp
  diagnosis/effect_candidates.cpp
  diagnosis/effect_refit.cpp
  diagnosis/measurements.cpp
  diagnosis/measurements_csv.cpp
  diagnosis/model_comparison.cpp
  diagnosis/scatter_evidence.cpp
  diagnosis/selftest.cpp
  diagnosis/selftest_scenarios.cpp
  diagnosis/selftest_scoring.cpp
  diagnosis/selftest_truths.cpp
  regression/check.cpp
  regression/study_check.cpp
  runner/command_simulator.cpp
  runner/detail/child_process.cpp
  runner/detail/execute.cpp
  runner/detail/interrupt.cpp
  runner/detail/thread_pool.cpp
  runner/progress.cpp
  runner/run_key.cpp
  runner/run_store.cpp
  runner/runner.cpp
  study/analytic_simulator.cpp
  study/builtin_simulator.cpp
  study/design_runs.cpp
  study/detail/schema_cursor.cpp
  study/identifiability_record.cpp
  study/least_squares_stage.cpp
  study/optimum_stage.cpp
  study/path_stage.cpp
  study/reachability.cpp
  study/report_sections.cpp
  study/responses_at_calibration.cpp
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
# MPI mode: the real session with MPI, an inactive one without (same header).
if(RICECAL_MPI)
  target_sources(ricecal_calibration PRIVATE runner/mpi_session.cpp)
  target_link_libraries(ricecal_calibration PRIVATE MPI::MPI_CXX)
else()
  target_sources(ricecal_calibration PRIVATE runner/mpi_session_off.cpp)
endif()
target_link_libraries(ricecal_calibration PRIVATE ricecal_base SQLite::SQLite3 xxHash::xxHash)
target_include_directories(ricecal_calibration PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ricecal_calibration PUBLIC ricecal_base ricecal_doe nlohmann_json::nlohmann_json PRIVATE ricecal_sims ricecal_options)
target_compile_definitions(ricecal_calibration PRIVATE RICECAL_VERSION="${PROJECT_VERSION}")
# GCC 12 reports a false -Wrestrict inside std::string's operator+ at -O3 (GCC bug 105329).
target_compile_options(ricecal_calibration PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

# --- the command line -------------------------------------------------------
add_executable(ricecal
  cli/analyze_verb.cpp
  cli/bench_verb.cpp
  cli/check_verb.cpp
  cli/compare_verb.cpp
  cli/design_verb.cpp
  cli/diagnose_verb.cpp
  cli/main.cpp
  cli/report_verb.cpp
  cli/reproduce_verb.cpp
  cli/run_verb.cpp
  cli/selftest_verb.cpp
  cli/sim_verb.cpp
  cli/verb_registry.cpp
)
target_compile_definitions(ricecal PRIVATE RICECAL_VERSION="${PROJECT_VERSION}")
target_link_libraries(ricecal PRIVATE ricecal_sims ricecal_calibration CLI11::CLI11 nlohmann_json::nlohmann_json ricecal_options)
set_target_properties(ricecal PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# --- unit tests (beside the code they test) ---------------------------------------
# In-process simulators for the runner's tests and benchmark (not in the library).
add_library(ricecal_runner_testing STATIC runner/testing/test_simulators.cpp)
target_link_libraries(ricecal_runner_testing PUBLIC ricecal_calibration PRIVATE ricecal_options)

ricecal_add_test(NAME calibration_tests
  SOURCES analysis/analysis_test.cpp analysis/analyze_file_test.cpp analysis/atomic_write_test.cpp audit/audit_test.cpp audit/slips_test.cpp regression/check_test.cpp
          runner/command_simulator_test.cpp runner/progress_test.cpp runner/run_key_test.cpp
          runner/run_store_test.cpp runner/runner_test.cpp
          study/study_pipeline_test.cpp study/study_reader_test.cpp study/identifiability_study_test.cpp
  LIBS ricecal_calibration ricecal_runner_testing SQLite::SQLite3)
target_compile_options(calibration_tests PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
target_compile_definitions(calibration_tests PRIVATE RICECAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The measurements reader's, compare's and diagnose's tests (tag [calibration]).
target_sources(calibration_tests PRIVATE diagnosis/diagnosis_test.cpp diagnosis/measurements_test.cpp
  diagnosis/scatter_evidence_test.cpp)
# The scenario self-test: its truth laws, its scoring and a small run on bending-analytic.
target_sources(calibration_tests PRIVATE diagnosis/selftest_scenarios_test.cpp)
# compare's plot scripts; the study report's sections and its responses at the calibration.
target_sources(calibration_tests PRIVATE diagnosis/comparison_plots_test.cpp study/study_report_test.cpp)
# The lab benchmark's digest and case list (never its timing: benchmarks are not tests).
target_sources(calibration_tests PRIVATE bench/lab_bench_test.cpp)

# The runner's overhead per run (a benchmark command, see runner/README.md).
add_executable(runner_bench runner/runner_bench.cpp)
target_link_libraries(runner_bench PRIVATE ricecal_runner_testing ricecal_options)

# 2 MPI ranks against the thread pool, bit for bit.
add_executable(runner_mpi_check runner/mpi_check.cpp)
target_link_libraries(runner_mpi_check PRIVATE ricecal_runner_testing ricecal_options)
if(RICECAL_MPI)
  set(mpi_as_root "")
  execute_process(COMMAND id -u OUTPUT_VARIABLE uid OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(uid STREQUAL "0")
    set(mpi_as_root --allow-run-as-root)
  endif()
  add_test(NAME "calibration_mpi: 2 MPI ranks give the thread pool's numbers bit for bit"
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe ${mpi_as_root}
                   $<TARGET_FILE:runner_mpi_check>)
  # OpenMPI's own allocations are still held at exit: not ours to report.
  set_tests_properties("calibration_mpi: 2 MPI ranks give the thread pool's numbers bit for bit"
                       PROPERTIES LABELS calibration_mpi TIMEOUT 120 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0"
                                  PASS_REGULAR_EXPRESSION "agree with the thread pool bit for bit")
  # The command line in MPI mode: rank 1 serves runs and prints nothing; a rank that ran the study itself
  # would print a second summary.
  add_test(NAME "calibration_mpi: mpirun -n 2 ricecal run runs the study once, on rank 0"
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe ${mpi_as_root}
                   $<TARGET_FILE:ricecal> run studies/step-01-analytic-bowl/study.json -q --no-plots
                   --output ${CMAKE_CURRENT_BINARY_DIR}/mpi-bowl
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("calibration_mpi: mpirun -n 2 ricecal run runs the study once, on rank 0"
                       PROPERTIES LABELS calibration_mpi TIMEOUT 120 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0"
                                  PASS_REGULAR_EXPRESSION "runs: [0-9]+ executed" FAIL_REGULAR_EXPRESSION
                                  "executed.*executed")
endif()
