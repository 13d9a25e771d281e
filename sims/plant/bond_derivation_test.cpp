#include "sims/plant/bond_derivation.hpp"

#include <catch2/catch.hpp>

#include <numbers>

using namespace ricecal::sims;

namespace {
const DerivationRow& row(const Derivation& d, const std::string& name) {
  for (const auto& r : d.rows)
    if (r.structure == name) return r;
  FAIL("no row " << name);
  return d.rows.front();
}
}  // namespace

TEST_CASE("Eq 8 inverts Eq 5: a chain of N particles has the measured stiffness back", "[sims]") {
  const double kn = normal_stiffness_per_area(25.0e3, 2.0e-6, 101);
  CHECK(kn == Approx(100 * 25.0e3 / 2.0e-6).epsilon(1e-12));
  CHECK(chain_stiffness(kn, 2.0e-6, 101) == Approx(25.0e3).epsilon(1e-12));
}

TEST_CASE("Eq 3 gives ks = kn / 2.8 for a Poisson ratio of 0.4", "[sims]") {
  CHECK(shear_to_normal_ratio(0.4) == Approx(1.0 / 2.8).epsilon(1e-12));
}

TEST_CASE("The derivation covers the ten Table A7 structures", "[sims]") {
  const Derivation d = derive_bond_parameters();
  REQUIRE(d.rows.size() == 10);
  CHECK(d.poisson_ratio == Approx(0.4));
}

TEST_CASE("Chain structures: Eqs 9-10 over the measured disk reproduce Table A7's strengths", "[sims]") {
  const Derivation d = derive_bond_parameters();
  // Table A7: rachis 10.1-12.3 / 8.9-11.2 MPa; from Table A5/A6 over pi/4 (1.99 mm)^2.
  const auto& r = row(d, "rachis");
  CHECK(r.sigma_c.agrees);
  CHECK(r.tau_c.agrees);
  CHECK(r.sigma_c.derived.lo == Approx(31.26 / (0.25 * std::numbers::pi * 1.99e-3 * 1.99e-3)).epsilon(1e-9));
  CHECK(row(d, "grain_stalk").sigma_c.agrees);
  CHECK(row(d, "primary_branches").tau_c.agrees);
}

TEST_CASE("Hollow stalks: Table A7's strengths are about 1.5-1.7 x what Eqs 9-10 give over the measured annulus",
          "[sims]") {
  const Derivation d = derive_bond_parameters();
  for (const char* s : {"primary_stalks", "secondary_stalks", "tertiary_stalks"}) {
    const auto& r = row(d, s);
    INFO(s);
    CHECK_FALSE(r.sigma_c.agrees);
    CHECK(r.sigma_c.ratio > 1.4);
    CHECK(r.sigma_c.ratio < 1.75);
    CHECK_FALSE(r.sigma_c.implied.empty());
  }
}

TEST_CASE("Table A7's primary-branch stiffness is Eq 8 with the whole 64-sphere branch, not the 40 mm sample",
          "[sims]") {
  const Derivation d = derive_bond_parameters();
  const auto& r = row(d, "primary_branches");
  CHECK_FALSE(r.kn.agrees);
  CHECK(r.kn.implied.find("N = 64") != std::string::npos);
}

TEST_CASE("Table A7's kn/ks follows Eq 3 except the secondary-tertiary node's upper bound", "[sims]") {
  const Derivation d = derive_bond_parameters();
  for (const auto& r : d.rows) {
    INFO(r.structure << " " << r.printed_kn_ks_ratio_lo << " " << r.printed_kn_ks_ratio_hi);
    CHECK(r.printed_ratio_consistent == (r.structure != "secondary_stalks-tertiary_stalks"));
  }
}

TEST_CASE("The derivation table prints a verdict for every row", "[sims]") {
  const Derivation d = derive_bond_parameters();
  const std::string t = format_table(d);
  for (const auto& r : d.rows) CHECK(t.find(r.structure + ": ") != std::string::npos);
  const auto j = to_json(d);
  CHECK(j.at("rows").size() == 10);
}
