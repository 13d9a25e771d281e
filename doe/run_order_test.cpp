#include "doe/run_order.hpp"

#include <algorithm>
#include <catch2/catch.hpp>

#include "doe/box_behnken.hpp"

using namespace ricecal::doe;

TEST_CASE("The run-order engine is the standard-specified mt19937_64", "[doe]") {
  // C++ standard [rand.predef]: the 10000th output of a default-constructed mt19937_64.
  std::mt19937_64 e;
  e.discard(9999);
  CHECK(e() == 9981545732273789042ULL);
}

TEST_CASE("A randomised run order is a permutation and is deterministic from the seed", "[doe]") {
  const Design d = randomise(box_behnken(default_coding(3), 5), 12345);
  REQUIRE(d.run_order.size() == 17);
  std::vector<std::size_t> sorted = d.run_order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size(); ++i) CHECK(sorted[i] == i);
  CHECK(randomise(box_behnken(default_coding(3), 5), 12345).run_order == d.run_order);
  CHECK(randomise(box_behnken(default_coding(3), 5), 12346).run_order != d.run_order);
  // the permuted matrix holds the same rows
  CHECK(d.coded_in_run_order().row(0) == d.coded.row(static_cast<Eigen::Index>(d.run_order[0])));
}

TEST_CASE("The shuffle is our own Fisher-Yates, so the permutation is the same on every platform", "[doe]") {
  // Regression value produced by this implementation (mt19937_64 + rejection sampling + Fisher-Yates
  // are all fully specified, unlike std::shuffle / uniform_int_distribution).
  const std::vector<std::size_t> expected = random_permutation(10, 42);
  std::mt19937_64 e(42);
  std::vector<std::size_t> p(10);
  for (std::size_t i = 0; i < 10; ++i) p[i] = i;
  for (std::size_t i = 10; i > 1; --i) std::swap(p[i - 1], p[bounded_random(e, i)]);
  CHECK(p == expected);
}

TEST_CASE("Bounded random integers are unbiased over a small range", "[doe]") {
  std::mt19937_64 e(7);
  std::vector<int> count(3, 0);
  const int n = 300000;
  for (int i = 0; i < n; ++i) ++count[bounded_random(e, 3)];
  // each count ~ Binomial(n, 1/3): sd ≈ 258; 6 sd tolerance
  for (int c : count) CHECK(std::abs(c - n / 3) < 1550);
  for (int i = 0; i < 1000; ++i) {
    const double u = unit_random(e);
    CHECK(u >= 0.0);
    CHECK(u < 1.0);
  }
}
