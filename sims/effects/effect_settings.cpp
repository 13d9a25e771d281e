// Reading the "effects" and "covariates" blocks of a test's settings, the
// active effects' hooks, and the catalog.
#include "sims/effects/effect.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace ricecal::sims {

const char* name(EffectKind k) { return k == EffectKind::parameter_transform ? "parameter_transform" : "dem"; }

double EffectValues::operator[](const char* key) const {
  for (std::size_t i = 0; i < effect->parameters.size(); ++i)
    if (std::strcmp(effect->parameters[i].name, key) == 0) return values[i];
  throw std::logic_error(std::string("effect ") + effect->name + " has no parameter " + key);
}

bool EffectValues::absent() const {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (values[i] != effect->parameters[i].absent) return false;
  return true;
}

bool applies_to(const Effect& e, const std::string& test) {
  for (const char* t : e.tests)
    if (test == t) return true;
  return false;
}

namespace {
std::string list_names(std::span<const char* const> names) {
  std::string s;
  for (const char* n : names) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}
std::string effect_names() {
  std::string s;
  for (const Effect* e : effects()) s += (s.empty() ? "" : ", ") + std::string(e->name);
  return s;
}

EffectValues read_one(const Effect& e, const nlohmann::json& j, const std::string& path) {
  if (!j.is_object())
    throw Error("sims.settings.103", path, "expected an object of parameters, got " + std::string(j.type_name()));
  std::vector<std::string> keys;
  for (const auto& p : e.parameters) keys.emplace_back(p.name);
  check_keys(j, path, keys);
  EffectValues v{&e, {}};
  for (const auto& p : e.parameters) {
    const std::string where = path + "/" + p.name;
    double x = p.absent;
    if (j.contains(p.name)) {
      const auto& jv = j[p.name];
      if (!jv.is_number()) throw Error("sims.settings.103", where, "expected a number, got " + jv.dump());
      x = jv.get<double>();
      if (!std::isfinite(x)) throw Error("sims.settings.110", where, not_finite_message(x, p.unit, p.limits));
      if (!p.limits.contains(x)) throw Error("sims.settings.113", where, limits_message(x, p.unit, p.limits, p.help));
    }
    v.values.push_back(x);
  }
  return v;
}
}  // namespace

ActiveEffects read_effects(const nlohmann::json& s, const std::string& test) {
  ActiveEffects out;
  if (s.contains("covariates")) {
    const auto& c = s["covariates"];
    if (!c.is_object())
      throw Error("sims.settings.103", "/covariates",
                  "expected an object of measured conditions, e.g. {\"moisture_content_pct\": 30}");
    for (auto it = c.begin(); it != c.end(); ++it) {
      if (it.key() == "note") continue;
      if (!it.value().is_number() || !std::isfinite(it.value().get<double>()))
        throw Error("sims.settings.182", "/covariates/" + it.key(),
                    "expected a finite number (the measured condition), got " + it.value().dump());
    }
    out.covariates = c;
  }
  if (!s.contains("effects")) return out;
  const auto& j = s["effects"];
  if (!j.is_object()) throw Error("sims.settings.103", "/effects", "expected an object {EFFECT: {PARAMETER: value}}");
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it.key() == "note") continue;
    const std::string path = "/effects/" + it.key();
    const Effect* e = find_effect(it.key());
    if (!e)
      throw Error("sims.settings.180", path,
                  "unknown effect '" + it.key() + "'; the effects are: " + effect_names() +
                      " (ricecal sim --effects describes them)");
    if (!applies_to(*e, test))
      throw Error("sims.settings.181", path,
                  "effect '" + it.key() + "' does not act on test '" + test + "'; it acts on: " + list_names(e->tests) +
                      "; remove it from this test's settings");
    EffectValues v = read_one(*e, it.value(), path);
    if (!v.absent()) out.active.push_back(std::move(v));
  }
  // Registry order, whatever the order of the JSON keys (transforms of one
  // parameter by several effects then always compose the same way).
  std::vector<EffectValues> ordered;
  for (const Effect* e : effects())
    for (auto& v : out.active)
      if (v.effect == e) ordered.push_back(std::move(v));
  out.active = std::move(ordered);
  return out;
}

const EffectValues* ActiveEffects::find(const std::string& n) const {
  for (const auto& v : active)
    if (n == v.effect->name) return &v;
  return nullptr;
}

void ActiveEffects::transform(const EffectConditions& c, BondTable& bonds, MaterialSet& materials) const {
  for (const auto& v : active)
    if (v.effect->transform) v.effect->transform(v, c, bonds, materials);
}

void ActiveEffects::bond(const BondSite& site, std::uint64_t seed, BondParameters& p) const {
  for (const auto& v : active)
    if (v.effect->bond) v.effect->bond(v, site, seed, p);
}
bool ActiveEffects::has_bond_hook() const {
  for (const auto& v : active)
    if (v.effect->bond) return true;
  return false;
}

RingScale ActiveEffects::ring(double axial_m, double middle_m) const {
  RingScale r;
  for (const auto& v : active)
    if (v.effect->ring) {
      const RingScale s = v.effect->ring(v, axial_m, middle_m);
      r.circle *= s.circle, r.sphere *= s.sphere;
    }
  return r;
}
bool ActiveEffects::has_ring_hook() const {
  for (const auto& v : active)
    if (v.effect->ring) return true;
  return false;
}

double ActiveEffects::pivot_torque(const PendulumState& s) const {
  double t = 0;
  for (const auto& v : active)
    if (v.effect->pivot_torque) t += v.effect->pivot_torque(v, s);
  return t;
}
bool ActiveEffects::has_pivot_hook() const {
  for (const auto& v : active)
    if (v.effect->pivot_torque) return true;
  return false;
}

nlohmann::json default_effects(const std::string& test) {
  nlohmann::json out = nlohmann::json::object();
  for (const Effect* e : effects()) {
    if (!applies_to(*e, test)) continue;
    nlohmann::json p = nlohmann::json::object();
    for (const auto& q : e->parameters) p[q.name] = q.absent;
    out[e->name] = p;
  }
  return out;
}

nlohmann::json effect_catalog(const std::string& test) {
  nlohmann::json out = nlohmann::json::array();
  for (const Effect* e : effects()) {
    if (!test.empty() && !applies_to(*e, test)) continue;
    nlohmann::json params = nlohmann::json::array();
    for (const auto& p : e->parameters)
      params.push_back({{"name", p.name},
                        {"unit", p.unit},
                        {"low", p.limits.min},
                        {"high", p.limits.max},
                        {"low_open", p.limits.min_open},
                        {"high_open", p.limits.max_open},
                        {"absent", p.absent},
                        {"help", p.help}});
    nlohmann::json cov = nlohmann::json::array(), tests = nlohmann::json::array();
    for (const char* c : e->covariates) cov.push_back(c);
    for (const char* t : e->tests) tests.push_back(t);
    out.push_back({{"name", e->name},
                   {"description", e->description},
                   {"kind", name(e->kind)},
                   {"parameters", params},
                   {"covariates", cov},
                   {"tests", tests}});
  }
  return out;
}

std::vector<std::string> describe_effects() {
  std::vector<std::string> out;
  for (const Effect* e : effects()) {
    out.push_back(std::string(e->name) + " (" + name(e->kind) + "; tests: " + list_names(e->tests) +
                  (e->covariates.empty() ? "" : "; reads: " + list_names(e->covariates)) + ")");
    out.push_back("  " + std::string(e->description));
    for (const auto& p : e->parameters)
      out.push_back("    " + describe_field(p.name, p.unit, p.limits, p.help) + "  [absent " + format_number(p.absent) +
                    "]");
  }
  return out;
}

}  // namespace ricecal::sims
