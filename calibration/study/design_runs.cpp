#include "calibration/study/design_runs.hpp"

#include <cmath>

#include "calibration/error.hpp"
#include "doe/error.hpp"

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;

std::vector<double> point_from_coded(const Study& study, const std::vector<double>& base,
                                     const std::vector<std::size_t>& factors, const std::vector<doe::Coding>& coding,
                                     const Eigen::VectorXd& coded) {
  std::vector<double> p = base;
  for (std::size_t j = 0; j < factors.size(); ++j) {
    const StudyFactor& f = study.factors[factors[j]];
    // A fit's box ends at to_coded(limit); decoding that bound can land an ulp outside the
    // limit (centre + half * ((limit - centre) / half) != limit in floating point), which
    // the run check refuses. Only that round-off is moved onto the limit; a point farther
    // out (a path or a region beyond the limits) stays where it is, for its own checks.
    double v = f.unscale(coding[j].to_actual(coded(static_cast<Eigen::Index>(j))));
    const double ulps = 1e-12 * (std::abs(coding[j].centre) + coding[j].half_range);
    for (const double limit : {f.limit_low, f.limit_high})
      if (std::isfinite(limit) && std::abs(f.scale(v) - f.scale(limit)) <= ulps) v = limit;
    p[factors[j]] = v;
  }
  return p;
}

doe::Coding factor_coding(const StudyFactor& f, double low, double high) {
  return doe::coding_from_range(f.name, f.log ? "log10(" + f.unit + ")" : f.unit, f.scale(low), f.scale(high));
}

doe::Coding factor_coding_scaled(const StudyFactor& f, double centre, double half_range) {
  return doe::coding_from_range(f.name, f.log ? "log10(" + f.unit + ")" : f.unit, centre - half_range,
                                centre + half_range);
}

AnalyzeFile analysis_file(const Study& study, const std::string& title, const std::vector<std::size_t>& factors,
                          const std::vector<doe::Coding>& coding, const Eigen::MatrixXd& coded, const Evaluation& runs,
                          const std::string& model, bool eliminate, double alpha_out, double confidence) {
  AnalyzeFile file;
  file.name = title;
  file.title = title;
  for (std::size_t j = 0; j < factors.size(); ++j) {
    const StudyFactor& f = study.factors[factors[j]];
    FactorSpec s;
    s.name = f.name;
    s.label = f.label;
    s.unit = coding[j].unit;
    s.low = coding[j].low();
    s.high = coding[j].high();
    file.factors.push_back(s);
  }
  file.runs_coded = true;
  for (Eigen::Index i = 0; i < coded.rows(); ++i)
    for (std::size_t s = 0; s < runs.seeds[static_cast<std::size_t>(i)].size(); ++s) {
      std::vector<double> row(coded.cols());
      for (Eigen::Index j = 0; j < coded.cols(); ++j) row[static_cast<std::size_t>(j)] = coded(i, j);
      file.runs.push_back(row);
    }
  for (std::size_t q = 0; q < study.responses.size(); ++q) {
    ResponseSpec r;
    r.name = study.responses[q].name;
    r.unit = study.responses[q].unit;
    r.label = study.responses[q].label;
    for (std::size_t i = 0; i < runs.points.size(); ++i)
      for (double v : runs.values[q][i]) r.values.push_back(v);
    file.responses.push_back(r);
  }
  file.model.kind = model;
  file.options.eliminate = eliminate;
  file.options.elimination.alpha_out = alpha_out;
  file.options.fit().confidence = confidence;
  return file;
}

Analysis timed_analysis(StudyContext& context, const AnalyzeFile& file, const std::string& where) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    Analysis a = analyze(file);
    context.timing().statistics += seconds_since(t0);
    return a;
  } catch (const Error& e) {
    context.timing().statistics += seconds_since(t0);
    throw Error("study.stage.302", where, "the " + file.title + " cannot be fitted: " + e.what());
  } catch (const doe::Error& e) {
    context.timing().statistics += seconds_since(t0);
    throw Error("study.stage.302", where, "the " + file.title + " cannot be fitted: " + e.what());
  }
}

Json design_table(const Study& study, const std::vector<std::size_t>& factors, const Eigen::MatrixXd& coded,
                  const Evaluation& runs, const Analysis& analysis) {
  Json names = Json::array();
  for (std::size_t j : factors) names.push_back(study.factors[j].name);
  Json rows = Json::array();
  std::size_t row = 0;
  for (std::size_t i = 0; i < runs.points.size(); ++i)
    for (std::size_t s = 0; s < runs.seeds[i].size(); ++s, ++row) {
      Json c = Json::array();
      for (Eigen::Index j = 0; j < coded.cols(); ++j) c.push_back(coded(static_cast<Eigen::Index>(i), j));
      Json resp = Json::object(), pred = Json::object(), res = Json::object();
      for (std::size_t q = 0; q < study.responses.size(); ++q) {
        resp[study.responses[q].name] = runs.values[q][i][s];
        if (q < analysis.responses.size()) {
          const auto& d = analysis.responses[q].final_fit().diagnostics;
          pred[study.responses[q].name] = d.fitted(static_cast<Eigen::Index>(row));
          res[study.responses[q].name] = d.residual(static_cast<Eigen::Index>(row));
        }
      }
      rows.push_back({{"run", row + 1},
                      {"point", i + 1},
                      {"seed", runs.seeds[i][s]},
                      {"coded", c},
                      {"actual", point_json(study, runs.points[i])},
                      {"responses", resp},
                      {"predicted", pred},
                      {"residual", res}});
    }
  return {{"factors", names}, {"runs", rows}};
}

Json point_json(const Study& study, const std::vector<double>& point) {
  Json o = Json::object();
  for (std::size_t f = 0; f < study.factors.size(); ++f) o[study.factors[f].name] = point[f];
  return o;
}

std::size_t goal_response(const Study& study, const std::string& name) {
  if (!name.empty()) return study.response_index(name);
  for (std::size_t q = 0; q < study.responses.size(); ++q)
    if (study.responses[q].goal != doe::Goal::none) return q;
  return 0;
}

std::vector<std::uint64_t> design_seeds(const Study& study) {
  std::vector<std::uint64_t> s;
  for (int r = 0; r < study.seeds.replicates; ++r) s.push_back(study.seeds.base + static_cast<std::uint64_t>(r));
  return s;
}

std::vector<std::vector<std::uint64_t>> design_seeds(const Study& study, const Eigen::MatrixXd& coded) {
  std::vector<std::vector<std::uint64_t>> out;
  std::uint64_t centre = 0;
  const auto reps = static_cast<std::uint64_t>(study.seeds.replicates);
  for (Eigen::Index i = 0; i < coded.rows(); ++i) {
    const bool is_centre = coded.row(i).cwiseAbs().maxCoeff() < 1e-12;
    const std::uint64_t first = study.seeds.base + (is_centre ? reps * centre++ : 0);
    std::vector<std::uint64_t> s;
    for (std::uint64_t r = 0; r < reps; ++r) s.push_back(first + r);
    out.push_back(s);
  }
  return out;
}

}  // namespace ricecal::calibration
