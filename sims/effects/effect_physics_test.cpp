// Each dem effect acts as its physics says: on bending-analytic against
// hand-computed beams, on the pendulum against closed-form swings, and on a
// DEM run as the bond table or torque it stands for.
#include "sims/effects/effect.hpp"
#include "sims/effects/stalk_site.hpp"
#include "sims/lab/bending_analytic.hpp"
#include "sims/lab/pendulum.hpp"
#include "sims/lab/threshing.hpp"
#include "sims/lab/virtual_test.hpp"
#include "sims/plant/coarse_stalk.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <numbers>

using namespace ricecal::sims;
using nlohmann::json;

namespace {
json analytic(const json& s) { return run_virtual_test("bending-analytic", s)["responses"]; }
double num(const json& r, const char* k) { return r[k].get<double>(); }
const double kPitch = 0.4e-3, kSpan = 0.13;
const double kMidAxial = 0.5 * (0.15 - kPitch);  // the midspan ring's centre from the first ring's
json weak() { return {{"bonds", {{"primary_stalks", {{"sigma_c_Pa", 1e7}}}}}}; }
}  // namespace

TEST_CASE("node_stiffening: a node over the whole sample scales K by f_S exactly, a 4 mm node by the beam integral",
          "[sims]") {
  const json base = analytic(weak());
  json all = weak();
  // node_length_m is at most 0.05 m: 50 mm nodes 50 mm apart cover the sample.
  all["effects"] = {{"node_stiffening",
                     {{"stiffness_factor", 3.0},
                      {"node_length_m", 0.05},
                      {"first_node_m", kMidAxial},
                      {"internode_length_m", 0.05}}}};
  CHECK(num(analytic(all), "beam_stiffness_N_m") == Approx(3 * num(base, "beam_stiffness_N_m")).epsilon(1e-9));
  // A node of 10 ring layers centred under the probe: EI = f EI_0, GA = f GA_0 on [L/2 - 2 mm, L/2 + 2 mm].
  json node = weak();
  node["effects"] = {
      {"node_stiffening",
       {{"stiffness_factor", 4.0}, {"strength_factor", 2.0}, {"node_length_m", 0.004}, {"first_node_m", kMidAxial}}}};
  const json r = analytic(node);
  const RingBeam b0 = ring_beam(PlantOptions::article().primary_stalk,
                                bond_table_from_json(weak()["bonds"], "/bonds")[BondClass::primary_stalks], 0.0);
  auto m2 = [](double x) {
    return x <= kSpan / 2 ? x * x * x / 12 : 2 * std::pow(kSpan / 2, 3) / 12 - std::pow(kSpan - x, 3) / 12;
  };
  const double lo = kSpan / 2 - 0.002, hi = kSpan / 2 + 0.002;
  const double compliance =
      (m2(kSpan) - (m2(hi) - m2(lo)) * (1 - 0.25)) / b0.EI_N_m2 + (kSpan - (hi - lo) * (1 - 0.25)) / (4 * b0.GA_N);
  CHECK(num(r, "beam_stiffness_N_m") == Approx(1 / compliance).epsilon(1e-9));
  CHECK(num(r, "beam_stiffness_N_m") > num(base, "beam_stiffness_N_m"));
  // Twice as strong under the probe: the first bond fails just outside the node, 2.2 mm off the middle.
  CHECK(num(r, "failure_position_m") == Approx(kSpan / 2 - 0.0022).epsilon(1e-9));
  CHECK(num(r, "bending_failure_force_N") ==
        Approx(num(base, "bending_failure_force_N") * (kSpan / 2 - 0.0002) / (kSpan / 2 - 0.0022)).epsilon(1e-9));
}

TEST_CASE("stalk_taper: K is even in the gradient and falls as g^2, the thin side fails first", "[sims]") {
  const json base = analytic(weak());
  auto taper = [&](double g) {
    json s = weak();
    s["effects"] = {{"stalk_taper", {{"diameter_gradient_per_m", g}}}};
    return analytic(s);
  };
  const json up = taper(2.0), down = taper(-2.0), half = taper(1.0);
  CHECK(num(up, "beam_stiffness_N_m") == Approx(num(down, "beam_stiffness_N_m")).epsilon(1e-12));
  const double drop = 1 - num(up, "beam_stiffness_N_m") / num(base, "beam_stiffness_N_m");
  const double drop_half = 1 - num(half, "beam_stiffness_N_m") / num(base, "beam_stiffness_N_m");
  CHECK(drop > 0);
  CHECK(drop / drop_half == Approx(4).epsilon(0.02));  // second order in g
  CHECK(num(up, "failure_position_m") < kSpan / 2);    // g > 0: thinner toward the first ring
  CHECK(num(down, "failure_position_m") > kSpan / 2);
  // Against an independent integral of the continuous taper (Simpson, 20000 cells): within the layers' O(p^2).
  const StalkOptions s0 = PlantOptions::article().primary_stalk;
  const BondParameters b = bond_table_from_json(weak()["bonds"], "/bonds")[BondClass::primary_stalks];
  auto compliance_density = [&](double x) {
    StalkOptions s = s0;
    s.ring_circle_diameter_m *= std::exp(2.0 * (x - kSpan / 2));
    const RingBeam beam = ring_beam(s, b, 0.0);
    const double m = 0.5 * std::min(x, kSpan - x);
    return m * m / beam.EI_N_m2 + 0.25 / beam.GA_N;
  };
  const int n = 20000;
  double sum = compliance_density(0) + compliance_density(kSpan);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * compliance_density(kSpan * i / n);
  CHECK(num(up, "beam_stiffness_N_m") == Approx(1 / (sum * kSpan / n / 3)).epsilon(1e-4));
}

TEST_CASE("bond_strength_scatter: Weibull draws with mean Gamma(1 + 1/m), seeded, the weakest bond ends the peak",
          "[sims]") {
  const Effect* e = find_effect("bond_strength_scatter");
  REQUIRE(e);
  const EffectValues v{e, {0.2, 1.0}};  // m = 5
  const int n = 200000;
  double sum = 0, sq = 0;
  for (int i = 0; i < n; ++i) {
    BondParameters p;
    p.critical_normal_stress_pa = 1.0, p.critical_shear_stress_pa = 2.0;
    e->bond(v, BondSite{BondClass::primary_stalks, 0.0, static_cast<std::uint64_t>(i)}, 7, p);
    CHECK(p.critical_shear_stress_pa == 2 * p.critical_normal_stress_pa);  // one draw per bond for both
    sum += p.critical_normal_stress_pa, sq += p.critical_normal_stress_pa * p.critical_normal_stress_pa;
  }
  const double mean = sum / n, var = sq / n - mean * mean;
  const double g1 = std::tgamma(1 + 1 / 5.0), g2 = std::tgamma(1 + 2 / 5.0);
  CHECK(mean == Approx(g1).epsilon(0.005));
  CHECK(var == Approx(g2 - g1 * g1).epsilon(0.02));
  // No scatter (s = 0): the scale alone, exactly.
  json scaled = weak();
  scaled["effects"] = {{"bond_strength_scatter", {{"scale_ratio", 0.5}}}};
  const json base = analytic(weak()), half = analytic(scaled);
  CHECK(num(half, "bending_failure_force_N") == Approx(0.5 * num(base, "bending_failure_force_N")).epsilon(1e-12));
  CHECK(num(half, "beam_stiffness_N_m") == num(base, "beam_stiffness_N_m"));
  // Mean-preserving scatter: the weakest of thousands of bonds fails first, below the uniform strength;
  // the same seed gives the same sample, another seed another.
  json s = weak();
  s["effects"] = {{"bond_strength_scatter", {{"inverse_weibull_modulus", 0.2}, {"scale_ratio", 1 / g1}}}};
  const json a = analytic(s);
  CHECK(num(a, "peak_force_N") < 0.8 * num(base, "peak_force_N"));
  CHECK(analytic(s) == a);
  s["run"] = {{"seed", 2}};
  CHECK(num(analytic(s), "peak_force_N") != num(a, "peak_force_N"));
  // Continuous at absent: a scatter of s = 1e-6 moves the failure force by ~1e-5 at most.
  json tiny = weak();
  tiny["effects"] = {{"bond_strength_scatter", {{"inverse_weibull_modulus", 1e-6}}}};
  CHECK(num(analytic(tiny), "bending_failure_force_N") == Approx(num(base, "bending_failure_force_N")).epsilon(2e-5));
}

TEST_CASE("bond_plasticity: yield at f_y F_c, then the hinge's softer layers, f_y = 1 or h = 1 is the base model",
          "[sims]") {
  const json base = analytic(json::object());
  auto plastic = [&](double fy, double h) {
    return analytic({{"effects", {{"bond_plasticity", {{"yield_fraction", fy}, {"hardening_ratio", h}}}}}});
  };
  CHECK(plastic(1.0, 0.2) == base);
  CHECK(plastic(0.3, 1.0) == base);
  const json r = plastic(0.3, 0.2);
  // By hand: the two layers beside the midspan ring carry m = (L - p) / 4 per newton.
  const BondParameters b = BondTable::article()[BondClass::primary_stalks];
  const double pi = std::numbers::pi, A = pi * b.radius_m * b.radius_m, I = pi * std::pow(b.radius_m, 4) / 4;
  const double k_layer = b.normal_stiffness_pa_per_m * 13 * (A * 0.64e-6 / 2 + I);
  const double m = (kSpan - kPitch) / 4, K = num(base, "beam_stiffness_N_m");
  const double Fy = 0.3 * num(base, "bending_failure_force_N");
  const double expected = Fy + (0.015 - Fy / K) / (1 / K + 2 * m * m * (1 / 0.2 - 1) / k_layer);
  CHECK(num(r, "peak_force_N") == Approx(expected).epsilon(1e-12));
  CHECK(num(r, "peak_force_N") < num(base, "peak_force_N"));
  CHECK(num(plastic(0.3, 0.1), "peak_force_N") < num(r, "peak_force_N"));  // less hardening, lower peak
}

TEST_CASE("Pendulum losses: Coulomb pivot friction takes T_f dtheta, quadratic drag follows its closed form",
          "[sims]") {
  const double L = 0.25, m = 0.3, g = 9.81, release = std::numbers::pi / 4;
  const PendulumStart free = pendulum_start(L, release, 0.05, g);
  auto energy = [&](double w) { return 0.5 * m * L * L * w * w; };
  const PendulumStart none = pendulum_start_with_losses(
      free, L, release, m, [](double) { return 0.0; }, g);
  CHECK(none.angular_velocity_rad_s == Approx(free.angular_velocity_rad_s).epsilon(1e-9));
  CHECK(none.free_swing_s == Approx(free.free_swing_s).epsilon(1e-6));
  const double Tf = 0.02;
  const PendulumStart f = pendulum_start_with_losses(
      free, L, release, m, [&](double) { return Tf; }, g);
  const double work = m * g * L * (std::cos(free.angle_rad) - std::cos(release)) - Tf * (free.angle_rad + release);
  CHECK(energy(f.angular_velocity_rad_s) == Approx(work).epsilon(1e-8));
  CHECK(f.free_swing_s > free.free_swing_s);
  // Friction above m g L sin(release) holds the pendulum.
  CHECK_FALSE(pendulum_start_with_losses(
                  free, L, release, m, [&](double) { return 0.6; }, g)
                  .reaches);
  // Drag torque k w^2: with E = w^2, dE/dtheta + 2 c E = -2 (g/L) sin(theta), c = k / (m L^2).
  const double k = 2e-3, c = k / (m * L * L), a = 2 * c;
  const PendulumStart d = pendulum_start_with_losses(
      free, L, release, m, [&](double w) { return k * w * w; }, g);
  auto prim = [&](double x) { return std::exp(a * x) * (a * std::sin(x) - std::cos(x)) / (1 + a * a); };
  const double E = -2 * g / L * std::exp(-a * free.angle_rad) * (prim(free.angle_rad) - prim(-release));
  CHECK(d.angular_velocity_rad_s == Approx(std::sqrt(E)).epsilon(1e-8));
  CHECK(d.angular_velocity_rad_s < free.angular_velocity_rad_s);
}

TEST_CASE("Stalk bond sites: the same axial position and index in the ring-resolved and the coarse stalk", "[sims]") {
  const StalkOptions s = PlantOptions::article().primary_stalk;
  const PlantGeometry fine = build_stalk_segment(s, 10, BondClass::primary_stalks, Part::primary_stalk);
  const CoarsePlant coarse = coarsen_stalks(fine, CoarseStalkOptions{5, 0, false});
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // the first ring's centre
  std::map<std::uint64_t, double> fine_sites;
  for (int k = 0; k < static_cast<int>(fine.bonds.size()); ++k) {
    const BondSite site = stalk_bond_site(fine, k, origin, Eigen::Vector3d::UnitZ(), s.pitch_m(), s.spheres_per_ring);
    CHECK(site.index == static_cast<std::uint64_t>(k));  // layer x 13 + sphere: the fine numbering
    fine_sites[site.index] = site.axial_m;
  }
  REQUIRE(!coarse.geometry.bonds.empty());
  for (int k = 0; k < static_cast<int>(coarse.geometry.bonds.size()); ++k) {
    const BondSite site =
        stalk_bond_site(coarse.geometry, k, origin, Eigen::Vector3d::UnitZ(), s.pitch_m(), s.spheres_per_ring);
    REQUIRE(fine_sites.count(site.index) == 1);
    CHECK(site.axial_m == Approx(fine_sites[site.index]).margin(1e-12));
  }
}
