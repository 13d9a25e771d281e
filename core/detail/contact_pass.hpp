#pragma once
// The contact pass of one contact model: the model's law (a template
// parameter, so the pair loops have no virtual calls or per-pair branching on
// the model) on every candidate sphere pair and sphere-wall pair, four at a
// time where the CPU has AVX2 (contact_packed.hpp) or one at a time
// (contact_single.hpp), with the rolling model a template parameter too. The
// contact model registry (models/contact_model_registry.cpp) points its row at
// contact_pass<Model>, which instantiates it.
#include "contact_packed.hpp"
#include "contact_single.hpp"

namespace ricecal::core::detail {

bool cpu_has_avx2();  // contact_pass.cpp

template <class Model>
void contact_pass(State& s, bool kick_free_spheres) {
  using models::RollingKind;
  const bool packed = s.opt.packed_contacts && cpu_has_avx2();
  s.all_unfinished = true;  // the one-at-a-time path leaves every sphere to apply_body_forces
  s.inv_dt = s.dt > 0.0 ? 1.0 / s.dt : 0.0;
  switch (s.rolling) {
    case RollingKind::none:
      if (packed)
        all_contacts_in_packs<Model, RollingKind::none>(s, kick_free_spheres);
      else
        all_contacts<Model, RollingKind::none>(s);
      break;
    case RollingKind::cdt:
      if (packed)
        all_contacts_in_packs<Model, RollingKind::cdt>(s, kick_free_spheres);
      else
        all_contacts<Model, RollingKind::cdt>(s);
      break;
    case RollingKind::epsd: all_contacts<Model, RollingKind::epsd>(s); break;
  }
}

}  // namespace ricecal::core::detail
