#pragma once
// Models selected by name. Each kind has one small table, alphabetical, one
// line per model, in <kind>_model_registry.cpp. A model states what it needs
// (material properties, pair properties, per-contact history, quantities from
// the contact model); Simulation checks the combination once at setup and
// fails naming both parts, e.g.
//   [core.model.203] rolling model 'epsd' needs the tangential stiffness S_t,
//   which contact model 'xyz' does not provide
#include <span>
#include <string>
#include <string_view>

namespace ricecal::core::models {

enum class ContactKind { hertz_mindlin };
enum class RollingKind { none, cdt, epsd };
enum class BondKind { parallel_bond };
enum class DampingKind { local, none };

// What a model needs and provides.
struct Needs {
  bool elastic_material = false;       // E and nu of each material
  bool density = false;                // rho of each sphere material
  bool pair_restitution = false;       // pair table: restitution
  bool pair_friction = false;          // pair table: friction
  bool pair_rolling_friction = false;  // pair table: rolling_friction
  bool tangential_stiffness = false;   // S_t from the contact model
  int history_doubles = 0;             // per-contact (or per-bond) history it keeps
};
struct Provides {
  bool tangential_stiffness = false;  // contact model computes S_t
  bool elastic_normal_force = false;  // contact model computes F_el (for rolling laws)
};

template <typename Kind>
struct ModelEntry {
  std::string_view name;
  Kind kind;
  std::string_view summary;
  Needs needs;
  Provides provides;
};

std::span<const ModelEntry<ContactKind>> contact_models();
std::span<const ModelEntry<RollingKind>> rolling_models();
std::span<const ModelEntry<BondKind>> bond_models();
std::span<const ModelEntry<DampingKind>> damping_models();

// Look-up by name; throws CoreError [core.model.201] listing the known names.
template <typename Kind>
const ModelEntry<Kind>& find_model(std::span<const ModelEntry<Kind>> table, std::string_view name,
                                   std::string_view what);

}  // namespace ricecal::core::models
