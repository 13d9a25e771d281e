#include "calibration/diagnosis/detail/selftest_trial.hpp"

#include "calibration/analysis/atomic_write.hpp"
#include "calibration/diagnosis/compare_study.hpp"
#include "calibration/diagnosis/diagnosis.hpp"
#include "calibration/error.hpp"

namespace ricecal::calibration::detail {

using nlohmann::json;
using Json = nlohmann::ordered_json;

SelftestSetup selftest_setup(const std::string& test) {
  SelftestSetup s;
  s.test = test;
  if (test == "planted_beam") {
    s.spec = s.probe_spec = {{"analytic", "planted_beam"}};
    s.factor_pointer = "/x/strength";
    s.factor_unit = "1";
    s.low = 0.5, s.high = 2;
    return s;
  }
  if (test != "bending" && test != "bending-analytic")
    throw Error("selftest.input.601", "--test", "\"" + test + "\" is not bending-analytic, bending or planted_beam");
  s.spec = {{"test", test}};
  s.probe_spec = {{"test", "bending-analytic"}};
  // The peak force of the default bending test is reached at the end of the descent (the beam
  // does not break), so it follows the bond stiffness: the calibrated factor is kn.
  s.factor_pointer = "/bonds/primary_stalks/kn_N_m3";
  s.factor_unit = "N/m3";
  s.low = 2e12, s.high = 8e12, s.log = true;
  if (test == "bending") s.fit_step = 0.02, s.sensitivity_step = 0.05;
  return s;
}

double draw_strength(const SelftestSetup& su, SelftestRng& rng) {
  return su.log ? std::pow(10.0, rng.uniform(std::log10(su.low) + 0.2, std::log10(su.high) - 0.2))
                : rng.uniform(su.low + 0.2 * (su.high - su.low), su.high - 0.2 * (su.high - su.low));
}

Json diagnose_trial(const std::filesystem::path& dir, const json& measurements, const SelftestSetup& su,
                    const TrialChain& chain) {
  std::filesystem::create_directories(dir);
  write_json_atomically(dir / "measurements.json", measurements);
  json sim_block = su.spec;
  if (!chain.settings.empty()) sim_block["settings"] = chain.settings;
  const json study = {{"format", "ricecal-study/1"},
                      {"title", chain.title},
                      {"simulator", sim_block},
                      {"factors",
                       {{{"name", "strength"},
                         {"unit", su.factor_unit},
                         {"low", su.low},
                         {"high", su.high},
                         {"scale", su.log ? "log" : "linear"},
                         {"setting", su.factor_pointer}}}},
                      {"responses", {{{"name", "peak_force_N"}, {"unit", "N"}}}},
                      {"measurements", "measurements.json"},
                      {"stages",
                       {{{"kind", "least_squares"},
                         {"data", "measurements"},
                         {"relative_step", chain.fit_step},
                         {"stop_below_step", chain.stop_below_step}}}},
                      {"output", (dir / "out").string()}};
  write_json_atomically(dir / "study.json", study);
  Json dj;
  try {
    const Study st = read_study(dir / "study.json");
    CompareOptions co;
    co.jobs = chain.jobs;
    co.progress = false;
    co.plots = false;
    StudySession session(st, co);
    DiagnoseOptions d;
    d.cross_validation = chain.cross_validation;
    d.relative_step = chain.fit_step;
    d.stop_below_step = chain.stop_below_step;
    d.step_fraction = chain.sensitivity_step;
    dj = diagnose_conditions(session.context(), study_observations(st), session.calibrated_factors(),
                             session.calibrated_point(), d);
  } catch (const ricecal::Error& e) {
    // A trial whose calibration or diagnosis fails keeps its message; the callers count it.
    dj = {{"error", e.what()},
          {"verdict", {{"missing_effect", nullptr}, {"missing_effects", Json::array()}, {"ambiguous_with", nullptr}}},
          {"fit_before", {{"chi2", nullptr}, {"p", nullptr}}}};
  }
  write_json_atomically(dir / "diagnosis.json", dj);
  return dj;
}

}  // namespace ricecal::calibration::detail
