// Contact models, alphabetical. Adding one: write its law (models/<name>.hpp/.cpp), add a line here
// and its case in detail/contact_pass.cpp.
#include "model_registry.hpp"

namespace ricecal::core::models {

static const ModelEntry<ContactKind> kContactModels[] = {
    {"hertz_mindlin",
     ContactKind::hertz_mindlin,
     "Hertz-Mindlin no-slip with Tsuji damping (EDEM, LIGGGHTS)",
     {.elastic_material = true, .density = true, .pair_restitution = true, .pair_friction = true, .history_doubles = 3},
     {.tangential_stiffness = true, .elastic_normal_force = true}},
};

std::span<const ModelEntry<ContactKind>> contact_models() { return kContactModels; }

}  // namespace ricecal::core::models
