// Bond models, alphabetical.
#include "model_registry.hpp"

namespace ricecal::core::models {

static const ModelEntry<BondKind> kBondModels[] = {
    {"parallel_bond",
     BondKind::parallel_bond,
     "parallel bond (Potyondy & Cundall 2004; EDEM HM with bonding)",
     {.density = true, .history_doubles = 11},
     {}},
};

std::span<const ModelEntry<BondKind>> bond_models() { return kBondModels; }

}  // namespace ricecal::core::models
