#include "doe/design_by_name.hpp"

#include <charconv>
#include <cmath>

#include "doe/box_behnken.hpp"
#include "doe/central_composite.hpp"
#include "doe/error.hpp"
#include "doe/factorial.hpp"
#include "doe/plackett_burman.hpp"
#include "doe/run_order.hpp"

namespace ricecal::doe {

const std::vector<std::string_view>& design_names() {
  static const std::vector<std::string_view> names = {"bbd", "ccd", "factorial", "fractional", "pb"};
  return names;
}

namespace {
CentralCompositeOptions ccd_options(const DesignSpec& spec) {
  CentralCompositeOptions o;
  if (spec.centre_points) o.centre_points = *spec.centre_points;
  o.generators = spec.generators;
  if (spec.alpha == "face") {
    o.alpha = CcdAlpha::face_centred;
  } else if (spec.alpha == "rotatable") {
    o.alpha = CcdAlpha::rotatable;
  } else if (spec.alpha == "orthogonal") {
    o.alpha = CcdAlpha::orthogonal;
  } else {
    double v = 0.0;
    const char* end = spec.alpha.data() + spec.alpha.size();
    const auto r = std::from_chars(spec.alpha.data(), end, v);
    if (spec.alpha.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(v) || !(v > 0.0))
      throw Error("doe.design.115", "alpha",
                  "\"" + spec.alpha + "\" must be face, rotatable, orthogonal or a positive number");
    o.alpha = CcdAlpha::custom;
    o.custom_alpha = v;
  }
  return o;
}
}  // namespace

Design make_design(const DesignSpec& spec) {
  std::vector<Coding> coding;
  for (const auto& f : spec.factors) coding.push_back(coding_from_range(f.name, f.unit, f.low, f.high));
  const std::size_t centre = spec.centre_points.value_or(0);
  // Before any generator sizes a matrix or an alpha from it.
  if (centre > kMaxCentrePoints)
    throw Error("doe.design.119", "centre_points",
                std::to_string(centre) + " centre points: a design takes 0.." + std::to_string(kMaxCentrePoints));
  Design d;
  if (spec.type == "pb") {
    d = plackett_burman(coding, spec.runs, centre);
  } else if (spec.type == "bbd") {
    d = box_behnken(coding, spec.centre_points.value_or(5));
  } else if (spec.type == "ccd") {
    d = central_composite(coding, ccd_options(spec));
  } else if (spec.type == "factorial") {
    d = full_factorial(coding, centre);
  } else if (spec.type == "fractional") {
    d = fractional_factorial(coding, spec.generators, centre);
  } else {
    std::string list;
    for (auto n : design_names()) list += (list.empty() ? "" : ", ") + std::string(n);
    throw Error("doe.design.118", "type", "\"" + spec.type + "\" is not a design; use one of " + list);
  }
  if (spec.seed) d = randomise(d, *spec.seed);
  return d;
}

}  // namespace ricecal::doe
