# ricecal_doe: designs, models, least squares, ANOVA, elimination, optimisation
# (../shared/DESIGN.md §2, §4). Depends on Eigen, GSL, NLopt and ricecal_base (the error
# shape) only.
add_library(ricecal_doe
  anova.cpp
  box_behnken.cpp
  canonical.cpp
  chi_bar_squared.cpp
  central_composite.cpp
  coding.cpp
  desirability.cpp
  design.cpp
  design_by_name.cpp
  design_writer.cpp
  discrimination_design.cpp
  detail/assemble.cpp
  detail/collinearity.cpp
  detail/distributions.cpp
  detail/least_squares.cpp
  detail/rank_deficient_step.cpp
  elimination.cpp
  equation.cpp
  factorial.cpp
  fit.cpp
  fit_summary.cpp
  identifiability.cpp
  levenberg_marquardt.cpp
  model.cpp
  model_selection.cpp
  non_nested.cpp
  optimize.cpp
  plackett_burman.cpp
  report.cpp
  run_order.cpp
  score_test.cpp
  steepest_path.cpp
  term.cpp
  variance_ratio.cpp
)
# Headers are included as "doe/xxx.hpp" from the project root.
target_include_directories(ricecal_doe PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ricecal_doe PUBLIC ricecal_base Eigen3::Eigen GSL::gsl NLopt::nlopt
  PRIVATE nlohmann_json::nlohmann_json ricecal_options)
# GCC 12 reports a false -Wrestrict inside libstdc++ for `"literal" + std::string`
# (GCC bugs 105329 and 105651, fixed in GCC 13); it is not a defect of our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(ricecal_doe PRIVATE -Wno-restrict)
endif()

# Unit tests (tag [doe]); test data and helpers under testdata/.
ricecal_add_test(NAME doe_tests
  SOURCES
    anova_test.cpp
    box_behnken_test.cpp
    canonical_test.cpp
    chi_bar_squared_test.cpp
    central_composite_test.cpp
    coding_test.cpp
    design_by_name_test.cpp
    design_writer_test.cpp
    discrimination_design_test.cpp
    desirability_test.cpp
    elimination_test.cpp
    equation_test.cpp
    factorial_test.cpp
    finite_output_test.cpp
    fit_collinear_test.cpp
    fit_degenerate_test.cpp
    identifiability_test.cpp
    fit_summary_test.cpp
    fit_test.cpp
    levenberg_marquardt_test.cpp
    model_selection_test.cpp
    non_nested_test.cpp
    model_test.cpp
    optimize_test.cpp
    plackett_burman_test.cpp
    report_test.cpp
    run_order_test.cpp
    score_test_test.cpp
    steepest_path_test.cpp
    variance_ratio_test.cpp
  LIBS ricecal_doe)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(doe_tests PRIVATE -Wno-restrict)
endif()
