#include "calibration/diagnosis/compare_study.hpp"

#include <set>
#include <thread>

#include "base/json_text.hpp"
#include "calibration/analysis/atomic_write.hpp"
#include "calibration/analysis/printed_value.hpp"
#include "calibration/error.hpp"
#include "calibration/study/study_run.hpp"

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;

StudySession::StudySession(const Study& study, const CompareOptions& o) : study_(study) {
  if (study.measurements.empty())
    throw Error("study.schema.102", "/measurements",
                "comparing needs measurements: add \"measurements\": \"data.json\" (format ricecal-measurements/1) to "
                "the study");
  RunStudyOptions ro;
  ro.jobs = o.jobs;
  ro.output = o.output;
  ro.progress = o.progress;
  ro.plots = o.plots;
  folder_ = output_folder(study, ro);
  result_ = run_study(study, ro);
  const int jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  RunnerOptions rn;
  rn.jobs = jobs;
  rn.store = folder_ / kRunStoreFile;
  rn.progress = o.progress;
  runner_ = std::make_unique<Runner>(rn);
  context_ = std::make_unique<StudyContext>(study, jobs);
  context_->attach(*runner_);
}

std::vector<double> StudySession::calibrated_point() const {
  std::vector<double> p = context_->held_point();
  const Json& c = result_["calibration"];
  if (c.contains("factors"))
    for (std::size_t f = 0; f < p.size(); ++f) p[f] = c["factors"][f]["value"].get<double>();
  return p;
}

std::vector<std::size_t> StudySession::calibrated_factors() const {
  std::vector<std::size_t> out;
  for (const auto& s : result_["stages"])
    if (s["kind"] == "least_squares")
      for (const auto& p : s["parameters"]) out.push_back(study_.factor_index(p["factor"].get<std::string>()));
  if (!out.empty()) return out;
  const Json& c = result_["calibration"];
  if (c.contains("factors"))
    for (std::size_t f = 0; f < study_.factors.size(); ++f)
      if (c["factors"][f]["varied"].get<bool>()) out.push_back(f);
  if (!out.empty()) return out;
  for (const auto& s : result_["stages"])
    if (s["kind"] == "screening" && s.contains("significant"))
      for (const auto& n : s["significant"]) out.push_back(study_.factor_index(n.get<std::string>()));
  if (!out.empty()) return out;
  for (std::size_t f = 0; f < study_.factors.size(); ++f) out.push_back(f);
  return out;
}

int StudySession::fitted_to_measurements() const {
  // Every factor a stage calibrated, whichever stage fitted it and to which data (a
  // least_squares stage to the measurements or to a target, a response surface's optimum):
  // its value was tuned to the data, so it costs the χ² test a degree of freedom. A study
  // whose stages fit nothing (a verification at a point calibrated elsewhere, Table A8's
  // 45°) still calibrated its factors: calibrated_factors() then counts them all.
  std::set<std::size_t> fitted;
  for (const auto& s : result_["stages"])
    if (s["kind"] == "least_squares" && s.contains("parameters"))
      for (const auto& p : s["parameters"]) fitted.insert(study_.factor_index(p["factor"].get<std::string>()));
  const Json& c = result_["calibration"];
  if (c.contains("factors"))
    for (std::size_t f = 0; f < study_.factors.size(); ++f)
      if (c["factors"][f]["varied"].get<bool>()) fitted.insert(f);
  if (fitted.empty())
    for (std::size_t f : calibrated_factors()) fitted.insert(f);
  return static_cast<int>(fitted.size());
}

Json model_signature(const Study& s) {
  Json f = Json::array();
  for (const auto& x : s.factors) f.push_back(x.name);
  return {{"effects", s.effects}, {"factors", f}};
}

Json compare_study(const Study& study, const CompareOptions& o, std::string& text) {
  StudySession session(study, o);
  const auto& folder = session.folder();
  std::vector<Observation> obs = study_observations(study);
  decide_condition_seeds(session.context(), obs, session.calibrated_point());
  const auto values =
      model_at_conditions(session.context(), obs, {session.calibrated_point()}, {}, condition_seeds(study), "compare");
  const Comparison c = compare_conditions(study, obs, values[0], session.fitted_to_measurements());
  Json j = comparison_json(c);
  j["study_file"] = study.file;
  j["model"] = model_signature(study);
  Json point = Json::object();
  const auto p = session.calibrated_point();
  for (std::size_t f = 0; f < p.size(); ++f) point[study.factors[f].name] = p[f];
  j["calibrated_point"] = point;
  j["calibration_from"] = session.result()["calibration"]["from"];

  // Before/after: the previous comparison in the folder when the model changed since.
  const auto current = folder / "comparison.json", kept = folder / "comparison-before.json";
  std::error_code ec;
  if (std::filesystem::exists(current)) {
    const Json old = parse_json(read_text_file(current.string(), "study.io.100"), current.string(), "study.json.100");
    if (old.contains("model") && old["model"] != j["model"]) write_json_atomically(kept, old);
  }
  Json before;
  const auto before_file = o.before.empty() ? kept : o.before;
  if (std::filesystem::exists(before_file)) {
    before = parse_json(read_text_file(before_file.string(), "study.io.100"), before_file.string(), "study.json.100");
    if (before.value("format", "") != kComparisonFormat)
      throw Error("study.schema.104", before_file.string(), "not a comparison (\"format\": \"ricecal-comparison/1\")");
    if (before["model"] == j["model"]) before = Json();  // the same model: nothing to compare against
  }
  const Json* b = before.is_null() ? nullptr : &before;
  if (b)
    j["before"] = {
        {"file", before_file.string()},
        {"model", before["model"]},
        {"fit", before["fit"]},
        {"chi2_ratio", before["fit"]["chi2"].get<double>() > 0 ? Json(c.fit.chi2 / before["fit"]["chi2"].get<double>())
                                                               : Json(nullptr)}};
  // Every number of the plots and of comparison.md is in the JSON: checked before any is written.
  require_finite_output(j, "comparison.json");
  std::string note;
  const auto scripts = write_comparison_plots(c, b, folder / "plots", o.plots, note);
  j["plots"] = scripts;
  if (!note.empty()) j["plots_note"] = note;
  text = "# Comparison with the measurements: " + study.title + "\n\nCalibrated point (" +
         session.result()["calibration"]["from"].get<std::string>() + "):";
  for (std::size_t f = 0; f < p.size(); ++f) text += " " + study.factors[f].name + " = " + shortest_text(p[f]);
  text += "\n\n" + comparison_text(c, b) + "\nPlots: ";
  for (const auto& s : scripts) text += (folder / "plots" / s).replace_extension(".png").string() + " ";
  text += "\n";
  write_json_atomically(current, j);
  write_file_atomically(folder / "comparison.md", text);
  return j;
}

}  // namespace ricecal::calibration
