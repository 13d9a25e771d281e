#pragma once
// Central composite designs: 2^k (or 2^(k−p)) factorial points at ±1, 2k axial points
// at ±α (order −α A, +α A, −α B, ...), then centre points (Design-Expert's order).
//   face-centred: α = 1
//   rotatable:    α = n_f^(1/4), n_f = number of factorial points (Box & Hunter 1957)
//   orthogonal:   α = [ n_f · (√N − √n_f)² / 4 ]^(1/4), N = n_f + 2k + n_0
//                 (Myers, Montgomery & Anderson-Cook, RSM 3rd ed., §7.4.2; makes the
//                 pure quadratic columns orthogonal to each other after centring)
#include <string>
#include <vector>

#include "doe/design.hpp"

namespace ricecal::doe {

enum class CcdAlpha { face_centred, rotatable, orthogonal, custom };

struct CentralCompositeOptions {
  CcdAlpha alpha = CcdAlpha::rotatable;  // how α is chosen (formulas above)
  double custom_alpha = 1.0;             // used when alpha == custom; must be > 0
  std::size_t centre_points = 6;         // n_0 (6 gives the classic 20-run 3-factor CCD)
  std::vector<std::string> generators;   // optional fractional core, as in fractional_factorial()
  std::vector<std::string> validate() const;
};

// Throws doe.design.114 (k < 2 or > 12), doe.design.115 (bad options).
Design central_composite(std::vector<Coding> factors, const CentralCompositeOptions& options = {});

// α for k factors, n_f factorial points and n_0 centre points under the given rule.
double ccd_alpha(CcdAlpha rule, std::size_t k, std::size_t factorial_points, std::size_t centre_points,
                 double custom_alpha = 1.0);

}  // namespace ricecal::doe
