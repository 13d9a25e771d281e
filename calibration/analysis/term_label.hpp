#pragma once
// Term labels as sources print them: "x1", "x2x4", "x2*x4", "x1^2", "z4*z5", "AB",
// "A^2", "A2" (a trailing digit on a DX letter = power), "Intercept". Tokens match the
// factor names and aliases of an analyze-file (longest match first), then DX letters.
#include <optional>
#include <string>
#include <vector>

#include "doe/term.hpp"

namespace ricecal::calibration {

struct FactorSpec;

// The term a label denotes, or std::nullopt when a token names no factor
// (e.g. "x1x4" in a model without x4: the audit then matches it by its numbers).
std::optional<doe::Term> resolve_term_label(const std::string& label, const std::vector<FactorSpec>& factors);

// Canonical label with factor names joined by '*' ("x4*x5", "x2^2", "Intercept").
std::string term_name(const doe::Term& term, const std::vector<FactorSpec>& factors);

}  // namespace ricecal::calibration
