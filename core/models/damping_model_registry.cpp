// Global damping models, alphabetical.
#include "model_registry.hpp"

#include "../error.hpp"

namespace ricecal::core::models {

static const ModelEntry<DampingKind> kDampingModels[] = {
    {"local",
     DampingKind::local,
     "PFC local non-viscous damping F -= alpha |F| sgn(v) (quasi-static only)",
     {},
     {},
     {}},
    {"none", DampingKind::none, "no global damping", {}, {}, {}},
};

std::span<const ModelEntry<DampingKind>> damping_models() { return kDampingModels; }

template <typename Kind, typename Ops>
const ModelEntry<Kind, Ops>& find_model(std::span<const ModelEntry<Kind, Ops>> table, std::string_view name,
                                        std::string_view what) {
  std::string known;
  for (const auto& entry : table) {
    if (entry.name == name) return entry;
    known += (known.empty() ? "'" : ", '") + std::string(entry.name) + "'";
  }
  throw Error("core.model.201",
              std::string(what) + " = '" + std::string(name) + "' is not a known model; choose one of " + known);
}

template const ModelEntry<ContactKind, ContactModelOps>& find_model(
    std::span<const ModelEntry<ContactKind, ContactModelOps>>, std::string_view, std::string_view);
template const ModelEntry<RollingKind>& find_model(std::span<const ModelEntry<RollingKind>>, std::string_view,
                                                   std::string_view);
template const ModelEntry<BondKind, BondModelOps>& find_model(std::span<const ModelEntry<BondKind, BondModelOps>>,
                                                              std::string_view, std::string_view);
template const ModelEntry<DampingKind>& find_model(std::span<const ModelEntry<DampingKind>>, std::string_view,
                                                   std::string_view);

}  // namespace ricecal::core::models
