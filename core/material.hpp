#pragma once
// Materials (per solid) and pair properties (per pair of materials).
//
// A Material holds the bulk properties a contact model mixes into pair
// constants (E*, G*, m*); PairProperties hold what is defined only for a pair
// (EDEM "interaction" table): restitution, static and rolling friction.
// Every pair of materials that can touch -- walls included -- must be given
// in the Scene's pair table; a missing pair is an error at setup naming both.
#include <string>
#include <vector>

namespace ricecal::core {

struct Material {
  std::string name = "material";   // used in messages and output
  double youngs_modulus_pa = 1e7;  // E [Pa]
  double poisson_ratio = 0.3;      // nu, in (-1, 0.5)
  double density_kg_m3 = 1000.0;   // rho [kg/m^3]; walls ignore it

  // Shear modulus G = E / (2 (1 + nu)).
  double shear_modulus_pa() const { return youngs_modulus_pa / (2.0 * (1.0 + poisson_ratio)); }
  // Messages like "material 'grain': poisson_ratio = 0.7 must be in (-1, 0.5)".
  std::vector<std::string> validate() const;
};

struct PairProperties {
  double restitution = 0.5;       // e in (0, 1]: normal coefficient of restitution
  double friction = 0.5;          // mu_s >= 0: Coulomb static friction coefficient
  double rolling_friction = 0.0;  // mu_r >= 0: rolling friction coefficient (cdt / epsd)
  std::vector<std::string> validate() const;
};

}  // namespace ricecal::core
