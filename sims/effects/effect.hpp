#pragma once
// A physical effect: a model of something the base plant model leaves out
// (rate-dependent bonds, moisture, stiffer stalk nodes, ...), as a plug-in
// with its parameters in physical units. A test's settings switch effects on
//   "effects":    {"loading_rate": {"stiffness_per_decade": 0.07}},
//   "covariates": {"moisture_content_pct": 30}
// and every effect parameter has an `absent` value at which the run is the
// base model bit for bit (an effect whose parameters are all absent is not
// applied at all).
//
// Kinds:
//   parameter_transform: changes the bond table and the materials for the
//     run's conditions (covariates, the test's loading speed); works with
//     every test that reads those settings (`transform`).
//   dem: acts inside a test through one of the hooks below (per bond, along
//     the stalk's axis, at the pendulum's pivot); only the tests that call
//     the hook honour it, and the effect lists them in `tests`.
//
// Adding an effect is one file in effects/ defining a `const Effect&
// NAME_effect()` and one row in effect_registry.cpp (README.md walks
// through one).
#include "sims/field_table.hpp"
#include "sims/plant/bond_classes.hpp"
#include "sims/plant/material_set.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ricecal::sims {

enum class EffectKind { parameter_transform, dem };
const char* name(EffectKind k);  // "parameter_transform" | "dem"

struct EffectParameter {
  const char* name;  // JSON key under /effects/EFFECT/
  const char* unit;  // SI unit; "1" for a ratio
  Limits limits;     // physical range (the reader refuses values outside it)
  double absent;     // the value at which the effect does nothing (the base model)
  const char* help;  // one line
};

// The measured conditions an effect reads: a covariate by name (settings'
// "covariates") or a simulator setting by JSON pointer (the settings, else the
// test's defaults). Missing: nullopt; the effect then uses its reference
// value and says so through warn().
class EffectConditions {
 public:
  using Lookup = std::function<std::optional<double>(const std::string&)>;
  EffectConditions(Lookup covariate, Lookup setting, std::vector<std::string>* warnings)
      : covariate_(std::move(covariate)), setting_(std::move(setting)), warnings_(warnings) {}
  std::optional<double> covariate(const std::string& name) const { return covariate_(name); }
  std::optional<double> setting(const std::string& pointer) const { return setting_(pointer); }
  void warn(const std::string& text) const {
    if (warnings_) warnings_->push_back(text);
  }

 private:
  Lookup covariate_, setting_;
  std::vector<std::string>* warnings_;
};

struct Effect;

// An effect's parameters as a run uses them (absent where the settings leave one out).
struct EffectValues {
  const Effect* effect = nullptr;
  std::vector<double> values;                 // in the order of effect->parameters
  double operator[](const char* name) const;  // throws std::logic_error on a name the effect does not have
  bool absent() const;                        // every value equals its `absent` exactly
};

// Where a bond sits, for the per-bond hook: its class, its position along
// the stalk axis from the sample's first ring (m) and its index in the sample
// (for a seeded draw).
struct BondSite {
  BondClass cls = BondClass::primary_stalks;
  double axial_m = 0;
  std::uint64_t index = 0;
};

// A ring of the stalk at an axial position (dem geometry hook and the analytic
// beam): scales of the ring circle diameter and of the sphere diameter.
struct RingScale {
  double circle = 1.0;
  double sphere = 1.0;
};

// The pendulum arm's state for the pivot hook.
struct PendulumState {
  double angular_velocity_rad_s = 0;
  double arm_length_m = 0;
  double mass_kg = 0;
};

struct Effect {
  const char* name;
  const char* description;  // one paragraph: the physics, its formula and source
  EffectKind kind;
  std::span<const EffectParameter> parameters;
  std::span<const char* const> covariates;  // covariate names or setting pointers ("/bending/loading_speed_m_s")
  std::span<const char* const> tests;       // tests that honour it
  // parameter_transform: bonds and materials for the run's conditions.
  void (*transform)(const EffectValues&, const EffectConditions&, BondTable&, MaterialSet&) = nullptr;
  // dem hooks (nullptr: not used). `seed`: /run/seed.
  void (*bond)(const EffectValues&, const BondSite&, std::uint64_t seed, BondParameters&) = nullptr;
  // `middle_m`: the axial position of the sample's middle (the same origin as axial_m).
  RingScale (*ring)(const EffectValues&, double axial_m, double middle_m) = nullptr;
  double (*pivot_torque)(const EffectValues&, const PendulumState&) = nullptr;  // N m opposing the swing, >= 0
};

// Every effect, alphabetical (effect_registry.cpp).
std::span<const Effect* const> effects();
const Effect* find_effect(const std::string& name);  // nullptr if unknown
bool applies_to(const Effect& e, const std::string& test);

// The effects a run uses, read from the settings' "effects" and "covariates"
// blocks and checked (sims.settings errors naming /effects/NAME/KEY): unknown
// effect or parameter, a value outside its range or not finite, an effect
// that does not act on `test`, a covariate that is not a finite number.
// Effects whose parameters are all absent are left out: the run is then the
// base model bit for bit.
struct ActiveEffects {
  std::vector<EffectValues> active;
  nlohmann::json covariates = nlohmann::json::object();
  const EffectValues* find(const std::string& name) const;  // nullptr unless active
  bool empty() const { return active.empty(); }
  // Applies the parameter transforms (in registry order) to the bonds and materials.
  void transform(const EffectConditions& c, BondTable& bonds, MaterialSet& materials) const;
  // The dem hooks, over every active effect that has one.
  void bond(const BondSite& site, std::uint64_t seed, BondParameters& p) const;
  bool has_bond_hook() const;
  RingScale ring(double axial_m, double middle_m) const;
  bool has_ring_hook() const;
  double pivot_torque(const PendulumState& s) const;
  bool has_pivot_hook() const;
};
ActiveEffects read_effects(const nlohmann::json& settings, const std::string& test);

// The "effects" block of a test's defaults: every effect that acts on it, each
// parameter at its absent value.
nlohmann::json default_effects(const std::string& test);

// {"name", "description", "kind", "parameters": [{"name", "unit", "low", "high", "absent", "help"}],
//  "covariates", "tests"} for every effect; `test` non-empty: only those that act on it.
nlohmann::json effect_catalog(const std::string& test = "");
// The catalog as text for `ricecal sim --effects`.
std::vector<std::string> describe_effects();

// Scales a bond's stiffnesses (S_n, S_t) by `stiffness` and its critical
// stresses (sigma_c, tau_c) by `strength`: the form the rate, moisture and node
// laws share.
inline void scale_bond(BondParameters& b, double stiffness, double strength) {
  b.normal_stiffness_pa_per_m *= stiffness;
  b.shear_stiffness_pa_per_m *= stiffness;
  b.critical_normal_stress_pa *= strength;
  b.critical_shear_stress_pa *= strength;
}

}  // namespace ricecal::sims
