#include "calibration/study/analytic_simulator.hpp"

#include <cmath>
#include <random>

#include "calibration/error.hpp"

namespace ricecal::calibration {

using nlohmann::json;

namespace {

struct Kind {
  const char* name;
  json (*defaults)();
  json (*run)(const json& settings, std::uint64_t seed);  // {"responses": ..., "detail": ...}; throws on bad settings
  json (*catalog)();                                      // its effects (nullptr: none)
  const char* noise;                                      // the setting scaling its seeded noise
};

double number(const json& s, const std::string& block, const std::string& key) {
  if (!s.contains(block) || !s[block].is_object() || !s[block].contains(key) || !s[block][key].is_number())
    throw std::runtime_error("/" + block + "/" + key + ": missing or not a number");
  return s[block][key].get<double>();
}

// Box-Muller on mt19937_64's raw output: the same numbers on every platform
// (std::normal_distribution's algorithm is not specified).
double gaussian(std::uint64_t seed) {
  std::mt19937_64 g(seed * 0x9E3779B97F4A7C15ULL + 12345);
  const double u1 = (static_cast<double>(g() >> 11) + 1.0) / 9007199254740993.0;
  const double u2 = static_cast<double>(g() >> 11) / 9007199254740992.0;
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
}

json bowl_defaults() {
  return {{"x", {{"a", 0.0}, {"b", 0.0}, {"c", 0.0}, {"d", 0.0}, {"e", 0.0}}},
          {"centre", {{"a", 1.0}, {"b", 2.0}, {"c", 0.0}, {"d", 0.0}, {"e", 0.0}}},
          {"weight", {{"a", 1.0}, {"b", 0.5}, {"c", 0.2}, {"d", 0.0}, {"e", 0.0}}},
          {"y0", 0.5},
          {"noise_sd", 0.0}};
}

json bowl_run(const json& s, std::uint64_t seed) {
  double y = s.at("y0").get<double>(), d2 = 0;
  for (auto it = s.at("x").begin(); it != s.at("x").end(); ++it) {
    const double dx = it->get<double>() - number(s, "centre", it.key());
    y += number(s, "weight", it.key()) * dx * dx;
    d2 += dx * dx;
  }
  y += s.at("noise_sd").get<double>() * gaussian(seed);
  return {{"responses", {{"y", y}, {"distance", std::sqrt(d2)}}}, {"detail", json::object()}};
}

json power_defaults() {
  return {{"x", {{"a", 1.0}, {"b", 1.0}, {"c", 1.0}}},
          {"ref", {{"a", 1.0}, {"b", 1.0}, {"c", 1.0}}},
          {"power", {{"a", 1.0}, {"b", 2.0}, {"c", 0.0}}},
          {"y0", 1.0},
          {"noise_rel", 0.0}};
}

json power_run(const json& s, std::uint64_t seed) {
  double y = s.at("y0").get<double>();
  for (auto it = s.at("x").begin(); it != s.at("x").end(); ++it) {
    const double x = it->get<double>(), ref = number(s, "ref", it.key());
    if (!(x > 0) || !(ref > 0)) throw std::runtime_error("/x/" + it.key() + ": a power law needs positive values");
    y *= std::pow(x / ref, number(s, "power", it.key()));
  }
  y *= 1 + s.at("noise_rel").get<double>() * gaussian(seed);
  json d = json::array(), f = json::array();
  for (int i = 0; i <= 20; ++i) d.push_back(i / 20.0), f.push_back(y * i / 20.0);
  return {{"responses", {{"y", y}}}, {"detail", {{"curve", {{"displacement", d}, {"y", f}}}}}};
}

// planted_beam: a peak force with three effects of known form, so the diagnosis can be
// checked against a planted answer in microseconds:
//   peak_force_N = strength·(1 + c_r·log10(v/v_ref))·(1 + c_m·(w − w_ref))·(1 + s) · (1 + noise)
// with v = /bending/loading_speed_m_s, w = /covariates/moisture_content_pct (reference 30 %
// when not given), c_r = /effects/loading_rate/strength_per_decade, c_m =
// /effects/moisture/strength_per_pct and s = /effects/uniform_scale/scale (no covariate:
// indistinguishable from `strength`, the confounded case). Every effect is absent at 0. A
// peak force <= 0 is refused (the run fails), as a DEM test refuses unphysical settings.
json planted_defaults() {
  return {{"x", {{"strength", 1.0}}},
          {"bending", {{"loading_speed_m_s", 1.667e-4}}},
          {"covariates", json::object()},
          {"effects",
           {{"loading_rate", {{"strength_per_decade", 0.0}}},
            {"moisture", {{"strength_per_pct", 0.0}}},
            {"uniform_scale", {{"scale", 0.0}}}}},
          {"noise_rel", 0.0}};
}

json planted_catalog() {
  auto param = [](const char* name, const char* unit, double low, double high) {
    return json{{"name", name}, {"unit", unit}, {"low", low}, {"high", high}, {"absent", 0.0}, {"help", ""}};
  };
  return json::array({{{"name", "loading_rate"},
                       {"description", "strength scales with log10 of the loading speed relative to 1.667e-4 m/s"},
                       {"kind", "parameter_transform"},
                       {"parameters", {param("strength_per_decade", "1", -0.5, 0.5)}},
                       {"covariates", {"/bending/loading_speed_m_s"}},
                       {"tests", {"planted_beam"}}},
                      {{"name", "moisture"},
                       {"description", "strength scales linearly with moisture content relative to 30 %"},
                       {"kind", "parameter_transform"},
                       {"parameters", {param("strength_per_pct", "1/%", -0.05, 0.05)}},
                       {"covariates", {"moisture_content_pct"}},
                       {"tests", {"planted_beam"}}},
                      {{"name", "uniform_scale"},
                       {"description", "every condition scaled alike: no data can tell it from the strength"},
                       {"kind", "parameter_transform"},
                       {"parameters", {param("scale", "1", -0.5, 0.5)}},
                       {"covariates", json::array()},
                       {"tests", {"planted_beam"}}}});
}

json planted_run(const json& s, std::uint64_t seed) {
  const double v = number(s, "bending", "loading_speed_m_s");
  if (!(v > 0)) throw std::runtime_error("/bending/loading_speed_m_s: must be > 0");
  const json& c = s.at("covariates");
  const double w = c.contains("moisture_content_pct") ? c["moisture_content_pct"].get<double>() : 30.0;
  const json& e = s.at("effects");
  const double cr = e.at("loading_rate").at("strength_per_decade").get<double>();
  const double cm = e.at("moisture").at("strength_per_pct").get<double>();
  const double sc = e.at("uniform_scale").at("scale").get<double>();
  if (std::abs(cr) > 0.5) throw std::runtime_error("/effects/loading_rate/strength_per_decade: outside [-0.5, 0.5]");
  if (std::abs(cm) > 0.05) throw std::runtime_error("/effects/moisture/strength_per_pct: outside [-0.05, 0.05]");
  if (std::abs(sc) > 0.5) throw std::runtime_error("/effects/uniform_scale/scale: outside [-0.5, 0.5]");
  double y = number(s, "x", "strength") * (1 + cr * std::log10(v / 1.667e-4)) * (1 + cm * (w - 30)) * (1 + sc);
  // Like a lab test refusing settings outside its physical range: no beam breaks at a
  // force <= 0, so the fits must cope with a trial point the simulator refuses.
  if (!(y > 0)) throw std::runtime_error("the peak force would be " + std::to_string(y) + " N; it must be > 0");
  y *= 1 + s.at("noise_rel").get<double>() * gaussian(seed);
  return {{"responses", {{"peak_force_N", y}}}, {"detail", json::object()}};
}

// Alphabetical.
const Kind kKinds[] = {
    {"bowl", bowl_defaults, bowl_run, nullptr, "noise_sd"},
    {"planted_beam", planted_defaults, planted_run, planted_catalog, "noise_rel"},
    {"power_law", power_defaults, power_run, nullptr, "noise_rel"},
};

class AnalyticSimulator final : public Simulator {
 public:
  explicit AnalyticSimulator(const Kind& k) : kind_(k) {}
  std::string identity() const override { return std::string("ricecal-analytic/1:") + kind_.name; }
  json default_settings() const override { return kind_.defaults(); }
  json effect_catalog() const override { return kind_.catalog ? kind_.catalog() : json::array(); }
  // The seed enters only through the noise term: seed-dependent when its scale is not 0.
  bool seed_dependent(const json& settings) const override {
    json s = kind_.defaults();
    s.merge_patch(settings);
    return s.contains(kind_.noise) && s[kind_.noise].is_number() && s[kind_.noise].get<double>() != 0;
  }
  RunOutput run(const json& settings, std::uint64_t seed) const override {
    RunOutput out;
    try {
      json s = kind_.defaults();
      s.merge_patch(settings);
      json r = kind_.run(s, seed);
      out.responses = r["responses"];
      out.detail = r["detail"];
      out.ok = true;
    } catch (const std::exception& e) {
      out.error = e.what();
    }
    return out;
  }

 private:
  const Kind& kind_;
};

}  // namespace

std::unique_ptr<Simulator> make_analytic_simulator(const json& spec, const std::string& path) {
  for (auto it = spec.begin(); it != spec.end(); ++it)
    if (it.key() != "analytic")
      throw Error("study.schema.101", path + "/" + it.key(),
                  "unknown key \"" + it.key() + "\"; an analytic simulator is {\"analytic\": NAME}");
  const std::string name = spec["analytic"].is_string() ? spec["analytic"].get<std::string>() : "";
  for (const Kind& k : kKinds)
    if (name == k.name) return std::make_unique<AnalyticSimulator>(k);
  std::string list;
  for (const Kind& k : kKinds) list += (list.empty() ? "" : ", ") + std::string(k.name);
  throw Error("study.schema.107", path + "/analytic",
              "unknown analytic simulator " + spec["analytic"].dump() + "; there are: " + list);
}

}  // namespace ricecal::calibration
