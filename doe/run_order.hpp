#pragma once
// Randomised run order from a seed, identical on every platform: std::mt19937_64
// (fully specified by the standard) with our own Fisher–Yates shuffle and
// rejection-sampled bounded integers (std::shuffle and std::uniform_int_distribution
// are implementation-defined and differ between standard libraries).
#include <cstdint>
#include <random>
#include <vector>

#include "doe/design.hpp"

namespace ricecal::doe {

// Uniform integer in [0, bound) from `engine` (bound >= 1), by rejection (no modulo bias).
std::uint64_t bounded_random(std::mt19937_64& engine, std::uint64_t bound);

// Uniform double in [0, 1) with 53 random bits.
double unit_random(std::mt19937_64& engine);

// A permutation of 0..n−1: Fisher–Yates from the last position down.
std::vector<std::size_t> random_permutation(std::size_t n, std::uint64_t seed);

// Copy of `design` with run_order = random_permutation(runs, seed).
Design randomise(Design design, std::uint64_t seed);

}  // namespace ricecal::doe
