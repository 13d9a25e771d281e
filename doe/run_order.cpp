#include "doe/run_order.hpp"

#include <limits>
#include <numeric>

namespace ricecal::doe {

std::uint64_t bounded_random(std::mt19937_64& engine, std::uint64_t bound) {
  // Reject the top partial bucket so every residue is equally likely.
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  const std::uint64_t limit = max - (max % bound + 1) % bound;  // largest multiple of bound, minus 1
  std::uint64_t v = engine();
  while (v > limit) v = engine();
  return v % bound;
}

double unit_random(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }

std::vector<std::size_t> random_permutation(std::size_t n, std::uint64_t seed) {
  std::vector<std::size_t> p(n);
  std::iota(p.begin(), p.end(), std::size_t{0});
  std::mt19937_64 engine(seed);
  for (std::size_t i = n; i > 1; --i) {
    const auto j = static_cast<std::size_t>(bounded_random(engine, i));
    std::swap(p[i - 1], p[j]);
  }
  return p;
}

Design randomise(Design design, std::uint64_t seed) {
  design.run_order = random_permutation(design.runs(), seed);
  return design;
}

}  // namespace ricecal::doe
