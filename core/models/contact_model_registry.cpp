// Contact models, alphabetical. Adding one: write its law in one file
// (models/<name>.hpp: pair constants, law over the number type, elastic
// energy, contact duration; see hooke.hpp) and add its line here.
#include "model_registry.hpp"

#include "../detail/contact_pass.hpp"
#include "hertz_mindlin.hpp"
#include "hooke.hpp"

namespace ricecal::core::models {

namespace {
template <class Model>
constexpr ContactModelOps contact_ops() {
  return {&Model::mix, &Model::elastic_energy, &Model::contact_duration, &detail::contact_pass<Model>};
}
}  // namespace

static const ModelEntry<ContactKind, ContactModelOps> kContactModels[] = {
    {"hertz_mindlin",
     ContactKind::hertz_mindlin,
     "Hertz-Mindlin no-slip with Tsuji damping (EDEM, LIGGGHTS hertz)",
     {},
     {.tangential_stiffness = true},
     contact_ops<HertzMindlin>()},
    {"hooke",
     ContactKind::hooke,
     "linear spring-dashpot with Coulomb friction (Cundall & Strack 1979, LIGGGHTS hooke)",
     {},
     {.tangential_stiffness = true},
     contact_ops<Hooke>()},
};

std::span<const ModelEntry<ContactKind, ContactModelOps>> contact_models() { return kContactModels; }

}  // namespace ricecal::core::models
