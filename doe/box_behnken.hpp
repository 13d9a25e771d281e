#pragma once
// Box–Behnken designs for 3..7 factors in Design-Expert's standard order (the
// tables of Stat-Ease's dexpy, doe_anchors §2.1), centre points appended last.
// k = 3, 4, 5: pairs of factors at ±1 (2² blocks); k = 6, 7: the published
// incomplete-block structure of Box & Behnken (1960) with triples at ±1 (2³ blocks):
//   k = 6: (1,2,4) (2,3,5) (3,4,6) (1,4,5) (2,5,6) (1,3,6)             → 48 runs
//   k = 7: (4,5,6) (1,6,7) (2,5,7) (1,2,4) (3,4,7) (1,3,5) (2,3,6)     → 56 runs
// Within a block the first listed factor varies fastest.
#include <vector>

#include "doe/design.hpp"

namespace ricecal::doe {

// Throws doe.design.111 when factors.size() is outside 3..7.
// Design-Expert's default is 5 centre points; the seed article uses 5 (k = 3) and 7 (k = 4).
Design box_behnken(std::vector<Coding> factors, std::size_t centre_points = 5);

// The blocks (0-based factor indices varied together) for k factors, in standard order.
std::vector<std::vector<std::size_t>> box_behnken_blocks(std::size_t k);

}  // namespace ricecal::doe
