// Bond models, alphabetical.
#include "model_registry.hpp"

namespace ricecal::core::detail {
void compute_bonds(State& s);  // bond_pass.cpp
}

namespace ricecal::core::models {

static const ModelEntry<BondKind, BondModelOps> kBondModels[] = {
    {"parallel_bond",
     BondKind::parallel_bond,
     "parallel bond (Potyondy & Cundall 2004; EDEM HM with bonding)",
     {},
     {},
     {&parallel_bond_stiffness, &parallel_bond_energy, &detail::compute_bonds}},
};

std::span<const ModelEntry<BondKind, BondModelOps>> bond_models() { return kBondModels; }

}  // namespace ricecal::core::models
