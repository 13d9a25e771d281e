// Rolling resistance models, alphabetical.
#include "model_registry.hpp"

namespace ricecal::core::models {

static const ModelEntry<RollingKind> kRollingModels[] = {
    {"cdt",
     RollingKind::cdt,
     "constant directional torque (EDEM type A, LIGGGHTS cdt)",
     {.pair_rolling_friction = true},
     {},
     {}},
    {"epsd",
     RollingKind::epsd,
     "elastic-plastic spring-dashpot (Ai et al. 2011, LIGGGHTS epsd/epsd2)",
     {.pair_rolling_friction = true, .tangential_stiffness = true},
     {},
     {}},
    {"none", RollingKind::none, "no rolling resistance", {}, {}, {}},
};

std::span<const ModelEntry<RollingKind>> rolling_models() { return kRollingModels; }

}  // namespace ricecal::core::models
