#pragma once
// Models selected by name. Each kind has one small table, alphabetical, one
// line per model, in <kind>_model_registry.cpp. A contact or bond model's row
// carries its operations -- pair mixing, elastic energy, step limits and the
// pass that runs its law -- and Simulation calls the chosen row's; a row
// without a pass is refused at setup. A model states what it needs from the
// others; Simulation checks the combination once and fails naming both, e.g.
//   [core.model.203] rolling model 'epsd' needs the tangential stiffness S_t,
//   which contact model 'xyz' does not provide
#include <span>
#include <string>
#include <string_view>

#include "../bond.hpp"
#include "../material.hpp"
#include "contact_law.hpp"
#include "contact_settings.hpp"
#include "parallel_bond.hpp"

namespace ricecal::core::detail {
struct State;
}

namespace ricecal::core::models {

enum class ContactKind { hertz_mindlin, hooke };
enum class RollingKind { none, cdt, epsd };
enum class BondKind { parallel_bond };
enum class DampingKind { local, none };

// What a model needs from the others and provides to them.
struct Needs {
  bool pair_rolling_friction = false;  // reads the pair table's rolling_friction (else a non-zero value is refused)
  bool tangential_stiffness = false;   // S_t from the contact model
};
struct Provides {
  bool tangential_stiffness = false;  // the contact model computes S_t
};

// The operations of a contact model (contact_ops<Model>() in contact_model_registry.cpp).
struct ContactModelOps {
  PairConstants (*mix)(const Material&, const Material&, const PairProperties&, const ContactSettings&) = nullptr;
  double (*elastic_energy)(const PairConstants&, double delta, double shear2) = nullptr;
  double (*contact_duration)(const PairConstants&, double speed) = nullptr;  // elastic impact at `speed`
  void (*kernel)(detail::State&, bool kick_free_spheres) = nullptr;          // the contact pass with this law
};

struct BondModelOps {
  BondStiffness (*stiffness)(const BondParameters&, double radius_i, double radius_j) = nullptr;
  double (*elastic_energy)(const ParallelBondSection&, const ParallelBondState&) = nullptr;
  void (*kernel)(detail::State&) = nullptr;  // the bond pass
};
struct NoOps {};

template <typename Kind, typename Ops = NoOps>
struct ModelEntry {
  std::string_view name;
  Kind kind;
  std::string_view summary;
  Needs needs;
  Provides provides;
  Ops ops;
};

std::span<const ModelEntry<ContactKind, ContactModelOps>> contact_models();
std::span<const ModelEntry<RollingKind>> rolling_models();
std::span<const ModelEntry<BondKind, BondModelOps>> bond_models();
std::span<const ModelEntry<DampingKind>> damping_models();

// Look-up by name; throws Error [core.model.201] listing the known names.
template <typename Kind, typename Ops>
const ModelEntry<Kind, Ops>& find_model(std::span<const ModelEntry<Kind, Ops>> table, std::string_view name,
                                        std::string_view what);

}  // namespace ricecal::core::models
