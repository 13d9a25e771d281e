// The truths of the scenario self-test. None of this reads sims/effects: the laws below are
// the "real" specimens' physics, and the effect library is only what the diagnosis searches.
//
// Physics of each law (all act on the peak force of a three-point bending test that ends at
// a fixed descent d, where the peak is the beam's secant stiffness times d):
//  - zener_rate_factor: a standard linear solid (relaxed modulus E_∞, unrelaxed E_0,
//    relaxation time τ: relaxation modulus E(t) = E_∞ + (E_0 − E_∞) e^{−t/τ}) strained at a
//    constant rate ε̇ for a time t has σ = ∫_0^t E(t − s) ε̇ ds
//      = E_∞ ε̇ t + (E_0 − E_∞) ε̇ τ (1 − e^{−t/τ}),
//    so its secant modulus σ/ε is E_∞ [1 + a (τ/t)(1 − e^{−t/τ})], a = E_0/E_∞ − 1.
//    With t = d / v: τ/t = v / v_c, v_c = d / τ. Slow tests see E_∞, fast ones saturate at
//    E_0: a rate law with a plateau, where the library's loading_rate is log-linear without
//    end.
//  - power_rate_factor: F ∝ v^m, the strain-rate sensitivity m of a power-law (Norton)
//    material; ln F is linear in ln v, the same family as the library's law but written here.
//  - quadratic_moisture_factor: a stiffness with a maximum at an intermediate moisture M_peak
//    (turgid, wetter tissue softens as its cell walls plasticise; drier tissue loses the
//    turgor pressure that stiffens it): the second-order expansion about the maximum,
//    1 − q ((M − M_peak)/w)². An assumed form, chosen because it is not monotone, where the
//    library's moisture law (exp(b (M − M_ref))) is.
//  - linear_moisture_factor: 1 − β (M − M_ref), a first-order softening with moisture.
//  - thermal_softening_factor: stiffness of wet plant tissue falls about linearly with
//    temperature near room temperature (wood: Wood Handbook FPL-GTR-282 ch. 5,
//    "Temperature", the immediate effect); no effect of the library reads a temperature.
//  - weibull_breaking_force: weakest-link statistics of a specimen's strength (Weibull 1951,
//    J. Appl. Mech. 18:293), drawn by inverting the distribution function.
#include "calibration/diagnosis/selftest_truths.hpp"

#include <algorithm>
#include <cmath>

#include "calibration/error.hpp"

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;

double zener_rate_factor(double v, double a, double v_c) {
  if (a == 0) return 1;
  const double x = v / v_c;  // τ / t
  return 1 + a * x * -std::expm1(-1 / x);
}

double power_rate_factor(double v, double m, double v_ref) { return m == 0 ? 1 : std::pow(v / v_ref, m); }

double quadratic_moisture_factor(double moisture, double q, double peak, double width) {
  const double u = (moisture - peak) / width;
  return 1 - q * u * u;
}

double linear_moisture_factor(double moisture, double beta, double reference) {
  return 1 - beta * (moisture - reference);
}

double thermal_softening_factor(double t, double c, double reference) { return 1 - c * (t - reference); }

double weibull_breaking_force(double u, double modulus, double scale) {
  return scale * std::pow(-std::log(u), 1 / modulus);
}

double condition_factor(const TruthLaw& l, double v, double moisture, double t) {
  return zener_rate_factor(v, l.rate_stiffening, l.critical_speed_m_s) *
         power_rate_factor(v, l.rate_exponent, l.reference_speed_m_s) *
         quadratic_moisture_factor(moisture, l.moisture_drop, l.peak_moisture_pct, l.moisture_width_pct) *
         linear_moisture_factor(moisture, l.moisture_per_pct, l.reference_moisture_pct) *
         thermal_softening_factor(t, l.softening_per_K, l.reference_C);
}

double specimen_peak(const TruthLaw& l, double model_peak, double factor, double cv, double g, double u) {
  const double descent = model_peak * factor * (1 + cv * g);
  if (l.weibull_modulus <= 0) return descent;
  return std::min(descent, weibull_breaking_force(u, l.weibull_modulus, l.breaking_ratio * model_peak * factor));
}

Json to_json(const TruthLaw& l) {
  Json j = Json::object();
  if (l.rate_stiffening != 0)
    j["zener_rate"] = {{"stiffening", l.rate_stiffening}, {"critical_speed_m_s", l.critical_speed_m_s}};
  if (l.rate_exponent != 0)
    j["power_rate"] = {{"exponent", l.rate_exponent}, {"reference_speed_m_s", l.reference_speed_m_s}};
  if (l.moisture_drop != 0)
    j["quadratic_moisture"] = {
        {"drop", l.moisture_drop}, {"peak_pct", l.peak_moisture_pct}, {"width_pct", l.moisture_width_pct}};
  if (l.moisture_per_pct != 0)
    j["linear_moisture"] = {{"per_pct", l.moisture_per_pct}, {"reference_pct", l.reference_moisture_pct}};
  if (l.softening_per_K != 0) j["thermal_softening"] = {{"per_K", l.softening_per_K}, {"reference_C", l.reference_C}};
  if (l.weibull_modulus > 0)
    j["weibull_breaking"] = {{"modulus", l.weibull_modulus}, {"breaking_ratio", l.breaking_ratio}};
  return j;
}

double pearson_correlation(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / n, my += y[i] / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx), syy += (y[i] - my) * (y[i] - my);
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0;
}

namespace {

constexpr double kSpeedLow1 = 1e-4, kSpeedHigh1 = 1e-2;       // m/s: the measured loading speeds (speed_scale 1)
constexpr double kMoistureLow = 12, kMoistureHigh = 40;       // %: the measured moisture contents
constexpr double kTemperatureLow = 5, kTemperatureHigh = 35;  // °C

struct Entry {
  const char* name;
  const char* description;
};
const std::vector<Entry>& entries() {
  static const std::vector<Entry> e{
      {"clean", "no effect: the model's own peak force and noise (a named effect is a false alarm)"},
      {"saturating_rate",
       "Zener rate law with a plateau, 1 + a x (1 - exp(-1/x)), x = v/v_c, a in [0.3, 0.6], v_c in [3e-4, 3e-3] m/s "
       "(x the speed scale; right: loading_rate)"},
      {"quadratic_moisture",
       "stiffness with a maximum inside the measured moisture range, 1 - q ((M - M_peak)/28 %)^2, q in [0.6, 1], "
       "M_peak in [19, 33] % (right: moisture)"},
      {"temperature",
       "linear thermal softening 1 - c (T - 20 C), c in [0.008, 0.015] /K, T measured in [5, 35] C; no effect of "
       "the library reads T (right: none named)"},
      {"rate_and_moisture",
       "power rate law (v/1e-3)^m, m in [0.04, 0.08], and linear moisture softening 1 - b (M - 26 %), b in "
       "[0.006, 0.012] /%, both acting (right: loading_rate and moisture)"},
      {"drying_series",
       "a drying series: slow tests on wet stalks, fast ones on dry (|rho(log10 v, M)| >= 0.95); the power rate law "
       "acts in odd trials, the linear moisture law in even ones (right: the ambiguity flagged)"},
      {"weibull_scatter",
       "specimens break at a Weibull breaking force (modulus in [3, 6], scale 1-1.3 x the peak without breaking) "
       "when it is below the peak at full descent: lower means, larger sd, alike at every condition (right: none "
       "named, or bond_strength_scatter)"},
  };
  return e;
}

}  // namespace

const std::vector<std::string>& scenario_names() {
  static const std::vector<std::string> n = [] {
    std::vector<std::string> v;
    for (const auto& e : entries()) v.emplace_back(e.name);
    return v;
  }();
  return n;
}

std::string scenario_description(const std::string& name) {
  for (const auto& e : entries())
    if (name == e.name) return e.description;
  std::string known;
  for (const auto& n : scenario_names()) known += (known.empty() ? "" : ", ") + n;
  throw Error("selftest.input.605", "--scenarios", "\"" + name + "\" is not a scenario; known: " + known);
}

ScenarioTrial draw_scenario_trial(const std::string& name, int trial, detail::SelftestRng& rng, int min_conditions,
                                  int max_conditions, double speed_scale) {
  if (!(speed_scale > 0))
    throw Error("selftest.input.607", "--speed-scale",
                "the speed scale must be positive, found " + std::to_string(speed_scale));
  const double speed_low = speed_scale * kSpeedLow1, speed_high = speed_scale * kSpeedHigh1;
  scenario_description(name);  // refuses an unknown name
  ScenarioTrial t;
  const int n = rng.integer(min_conditions, max_conditions);
  t.noise_cv = rng.uniform(0.05, 0.10);
  const bool drying = name == "drying_series";
  t.temperature_measured = name == "temperature";
  for (int c = 0; c < n; ++c) {
    TrialCondition tc;
    tc.speed_m_s = std::pow(10.0, rng.uniform(std::log10(speed_low), std::log10(speed_high)));
    tc.moisture_pct = rng.uniform(kMoistureLow, kMoistureHigh);
    tc.temperature_C = t.temperature_measured ? rng.uniform(kTemperatureLow, kTemperatureHigh) : 20.0;
    t.conditions.push_back(tc);
    t.specimens.push_back(rng.integer(5, 10));
  }
  std::vector<double> lv, m;
  auto correlate = [&] {
    lv.clear(), m.clear();
    for (const auto& c : t.conditions) lv.push_back(std::log10(c.speed_m_s)), m.push_back(c.moisture_pct);
    return pearson_correlation(lv, m);
  };
  if (drying) {
    // The stalks dry while the series goes on and each later test is faster: the moisture
    // falls along log10 v with a jitter of 2.5 points (the drying is not exactly regular);
    // drawn again until |ρ| ≥ 0.95 (no jitter after 50 draws).
    for (int k = 0; k <= 50; ++k) {
      for (auto& c : t.conditions) {
        const double s = (std::log10(c.speed_m_s) - std::log10(speed_low)) / std::log10(speed_high / speed_low);
        const double jitter = k < 50 ? 2.5 * rng.gaussian() : 0.0;
        c.moisture_pct =
            std::clamp(kMoistureHigh - s * (kMoistureHigh - kMoistureLow) + jitter, kMoistureLow, kMoistureHigh);
      }
      if (std::abs(correlate()) >= 0.95) break;
    }
  }
  t.speed_moisture_rho = correlate();
  TruthLaw& l = t.law;
  ScenarioTruth& truth = t.truth;
  if (name == "clean") {
  } else if (name == "saturating_rate") {
    l.rate_stiffening = rng.uniform(0.3, 0.6);
    l.critical_speed_m_s = speed_scale * std::pow(10.0, rng.uniform(std::log10(3e-4), std::log10(3e-3)));
    truth.planted = {"loading_rate"};
  } else if (name == "quadratic_moisture") {
    l.moisture_drop = rng.uniform(0.6, 1.0);
    l.moisture_width_pct = kMoistureHigh - kMoistureLow;
    l.peak_moisture_pct =
        rng.uniform(kMoistureLow + 0.25 * l.moisture_width_pct, kMoistureLow + 0.75 * l.moisture_width_pct);
    truth.planted = {"moisture"};
  } else if (name == "temperature") {
    l.softening_per_K = rng.uniform(0.008, 0.015);
  } else if (name == "rate_and_moisture") {
    l.reference_speed_m_s = speed_scale * 1e-3;
    l.rate_exponent = rng.uniform(0.04, 0.08);
    l.moisture_per_pct = rng.uniform(0.006, 0.012);
    truth.planted = {"loading_rate", "moisture"};
  } else if (name == "drying_series") {
    truth.inseparable = true;
    if (trial % 2 == 1) {
      l.reference_speed_m_s = speed_scale * 1e-3;
      l.rate_exponent = rng.uniform(0.04, 0.08);
      truth.planted = {"loading_rate"};
    } else {
      l.moisture_per_pct = rng.uniform(0.006, 0.012);
      truth.planted = {"moisture"};
    }
  } else if (name == "weibull_scatter") {
    l.weibull_modulus = rng.uniform(3, 6);
    l.breaking_ratio = rng.uniform(1.0, 1.3);
    truth.planted = {"bond_strength_scatter"};
    truth.also_right = {{}};
  }
  return t;
}

}  // namespace ricecal::calibration
