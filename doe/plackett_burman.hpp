#pragma once
// Plackett–Burman screening designs, N = 12, 20, 24 (Plackett & Burman 1946):
// row 1 is the published generator, rows 2..N−1 are cyclic right shifts of the
// previous row, row N is all −1; k factors take the first k columns
// (as FrF2 pb(randomize=FALSE) and daewr PBDes; doe_anchors §2.2).
#include "doe/design.hpp"

namespace ricecal::doe {

// runs ∈ {12, 20, 24}; 1 <= factors.size() <= runs − 1. Throws doe.design.112 otherwise.
Design plackett_burman(std::vector<Coding> factors, std::size_t runs, std::size_t centre_points = 0);

// The generator row (length N − 1, entries ±1) for N ∈ {12, 20, 24}; doe.design.112 otherwise.
std::vector<int> plackett_burman_generator(std::size_t runs);

}  // namespace ricecal::doe
