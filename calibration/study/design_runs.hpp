#pragma once
// A designed experiment inside a study: coded rows -> run points, the runs'
// responses -> an analysis input (the same AnalyzeFile `ricecal analyze` reads,
// so fits, ANOVA, elimination, equations and the result JSON are those of
// calibration/analysis), and the design table the report prints.
#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "calibration/analysis/analysis.hpp"
#include "calibration/study/study.hpp"
#include "calibration/study/study_context.hpp"
#include "doe/coding.hpp"

namespace ricecal::calibration {

// Every factor's actual value: `base`, with `factors` set from a coded row of `coding`.
std::vector<double> point_from_coded(const Study& study, const std::vector<double>& base,
                                     const std::vector<std::size_t>& factors, const std::vector<doe::Coding>& coding,
                                     const Eigen::VectorXd& coded);

// Coding of factor f over [low, high] in its scaled units (log10 for "log").
doe::Coding factor_coding(const StudyFactor& f, double low, double high);
doe::Coding factor_coding_scaled(const StudyFactor& f, double centre, double half_range);

// The analysis input of a design: one run per (point, seed), every response.
// model: "linear" | "2fi" | "quadratic".
AnalyzeFile analysis_file(const Study& study, const std::string& title, const std::vector<std::size_t>& factors,
                          const std::vector<doe::Coding>& coding, const Eigen::MatrixXd& coded, const Evaluation& runs,
                          const std::string& model, bool eliminate, double alpha_out, double confidence);

// analyze() timed into the study's statistics clock; a fit the statistics refuse is
// study.stage.302 at `where`.
Analysis timed_analysis(StudyContext& context, const AnalyzeFile& file, const std::string& where);

// The design table: per run its coded and actual settings, seed, responses, and the
// final fit's prediction and residual.
nlohmann::ordered_json design_table(const Study& study, const std::vector<std::size_t>& factors,
                                    const Eigen::MatrixXd& coded, const Evaluation& runs, const Analysis& analysis);

// {factor: value} of every factor at a point (actual units).
nlohmann::ordered_json point_json(const Study& study, const std::vector<double>& point);

// The response a stage follows: `name`, else the first with a goal, else the first.
std::size_t goal_response(const Study& study, const std::string& name);

// Seeds of a point: base + r for each replicate r.
std::vector<std::uint64_t> design_seeds(const Study& study);
// Seeds of every row of a design: base + r, except that the c-th centre row runs
// base + c·replicates + r, so replicated centre points measure the seed scatter
// (pure error) instead of repeating one run.
std::vector<std::vector<std::uint64_t>> design_seeds(const Study& study, const Eigen::MatrixXd& coded);

}  // namespace ricecal::calibration
