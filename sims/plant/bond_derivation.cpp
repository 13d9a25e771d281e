#include "sims/plant/bond_derivation.hpp"

#include "sims/article_data.hpp"
#include "sims/field_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

namespace ricecal::sims {
namespace {
// Unit factors at the JSON boundary (the tables carry their printed units).
constexpr double kMm = 1e-3;     // mm -> m
constexpr double kNPerMm = 1e3;  // N/mm -> N/m
constexpr double kMPa = 1e6;     // MPa -> Pa

double disk(double d) { return 0.25 * std::numbers::pi * d * d; }

std::string fmt(double x, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

bool within(double a, double b, double tol) { return std::abs(a / b - 1.0) <= tol; }

Range row_range(const nlohmann::json& table, const std::string& row, double factor) {
  const auto& r = table.at("rows").at(row);
  return {r.at("min").get<double>() * factor, r.at("max").get<double>() * factor};
}

Comparison compare(Range derived, Range printed, double tol) {
  Comparison c;
  c.derived = derived;
  c.printed = printed;
  c.agrees = within(derived.lo, printed.lo, tol) && within(derived.hi, printed.hi, tol);
  c.ratio = printed.mid() / derived.mid();
  return c;
}

struct AreaCandidate {
  std::string what;
  double area;
};
std::vector<AreaCandidate> area_candidates(const std::vector<MemberSection>& members) {
  std::vector<AreaCandidate> out;
  for (const auto& m : members) {
    out.push_back({"the model cross-section of the " + m.name, m.model_area_m2});
    out.push_back({"the measured cross-section of the " + m.name, m.real_area_m2});
    if (m.sphere_area_m2 != m.model_area_m2)
      out.push_back({"the sphere disks of one " + m.name + " ring", m.sphere_area_m2});
  }
  return out;
}
}  // namespace

double shear_to_normal_ratio(double poisson_ratio) { return 1.0 / (2.0 * (1.0 + poisson_ratio)); }
double chain_stiffness(double kn, double area, int particles) { return area * kn / (particles - 1); }
double normal_stiffness_per_area(double measured, double area, int particles) {
  return (particles - 1) * measured / area;
}
double critical_stress(double force, double area) { return force / area; }

std::vector<MemberSection> member_sections(const PlantOptions& p, const nlohmann::json& a1) {
  std::vector<MemberSection> out;
  auto mm = [&](const char* key) { return a1.at(key).get<double>() * kMm; };
  auto stalk = [&](const char* name, const StalkOptions& s, const char* outer, const char* inner) {
    const double d = s.sphere_diameter_m;
    out.push_back({name, d, s.rings,
                   std::numbers::pi * s.ring_circle_diameter_m * d,  // annulus (Dc+d)^2-(Dc-d)^2 over 4
                   s.spheres_per_ring * disk(d), disk(mm(outer)) - disk(mm(inner))});
  };
  const double gs = p.grain_stalk.sphere_diameter_m, br = p.primary_branch.sphere_diameter_m,
               ra = p.rachis.sphere_diameter_m;
  out.push_back({"grain_stalk", gs, 1, disk(gs), disk(gs), disk(mm("grain_stalk_diameter"))});
  out.push_back(
      {"primary_branch", br, p.primary_branch.spheres, disk(br), disk(br), disk(mm("primary_branch_diameter"))});
  out.push_back({"rachis", ra, p.rachis.spheres, disk(ra), disk(ra), disk(mm("rachis_diameter"))});
  stalk("primary_stalk", p.primary_stalk, "primary_stalk_outer", "primary_stalk_inner");
  stalk("secondary_stalk", p.secondary_stalk, "secondary_stalk_outer", "secondary_stalk_inner");
  stalk("tertiary_stalk", p.tertiary_stalk, "tertiary_stalk_outer", "tertiary_stalk_inner");
  return out;
}

Derivation derive_bond_parameters(const PlantOptions& plant) { return derive_bond_parameters(plant, article_data()); }

Derivation derive_bond_parameters(const PlantOptions& plant, const nlohmann::json& data) {
  const auto& meas = data.at("measurements");
  const auto& rules = data.at("derivation");
  Derivation d;
  d.poisson_ratio = rules.at("poisson_ratio").get<double>();
  d.tolerance = rules.at("agreement_tolerance").get<double>();
  const double shear = shear_to_normal_ratio(d.poisson_ratio);
  const auto members = member_sections(plant, meas.at("table_A1_mean_mm"));
  const auto areas = area_candidates(members);
  // Readings that reproduce a printed row are reported only when they match
  // closely (2 %), so that a loose coincidence is not offered as the reason.
  const double match_tol = std::min(d.tolerance, 0.02);
  const auto& a7 = meas.at("table_A7_bond_parameter_ranges").at("rows");

  for (BondClass c : all_bond_classes()) {
    const std::string row = name(c);
    const auto& rule = rules.at("rows").at(row);
    const std::string member = rule.at("member").get<std::string>();
    const MemberSection* m = nullptr;
    for (const auto& cand : members)
      if (cand.name == member) m = &cand;
    if (!m)
      throw Error("sims.derivation.201", "/derivation/rows/" + row + "/member", "unknown member '" + member + "'");
    const double length = rule.at("sample_length_mm").get<double>() * kMm;

    DerivationRow r;
    r.structure = row;
    r.member = member;
    r.particles = std::max(2, static_cast<int>(std::lround(length / m->pitch_m)));  // rings/particles in the sample
    r.model_area_m2 = m->model_area_m2;
    r.real_area_m2 = m->real_area_m2;

    const Range k = row_range(meas.at("table_A4_normal_stiffness"), row, kNPerMm);
    const Range ft = row_range(meas.at("table_A5_max_tensile_force"), row, 1.0);
    const Range fs = row_range(meas.at("table_A6_max_shear_force"), row, 1.0);
    auto pr = [&](int col, double f) {
      return Range{a7.at(row).at(col).at(0).get<double>() * f, a7.at(row).at(col).at(1).get<double>() * f};
    };
    const Range kn{normal_stiffness_per_area(k.lo, m->model_area_m2, r.particles),
                   normal_stiffness_per_area(k.hi, m->model_area_m2, r.particles)};
    r.kn = compare(kn, pr(0, 1.0), d.tolerance);
    r.ks = compare({kn.lo * shear, kn.hi * shear}, pr(1, 1.0), d.tolerance);
    r.sigma_c = compare({critical_stress(ft.lo, m->real_area_m2), critical_stress(ft.hi, m->real_area_m2)}, pr(2, kMPa),
                        d.tolerance);
    r.tau_c = compare({critical_stress(fs.lo, m->real_area_m2), critical_stress(fs.hi, m->real_area_m2)}, pr(3, kMPa),
                      d.tolerance);
    r.printed_kn_ks_ratio_lo = r.kn.printed.lo / r.ks.printed.lo;
    r.printed_kn_ks_ratio_hi = r.kn.printed.hi / r.ks.printed.hi;
    const double want = 1.0 / shear;
    r.printed_ratio_consistent =
        within(r.printed_kn_ks_ratio_lo, want, d.tolerance) && within(r.printed_kn_ks_ratio_hi, want, d.tolerance);

    // --- what the printed numbers imply where they disagree ---------------
    if (!r.kn.agrees) {
      const double factor = r.kn.printed.lo / k.lo;  // (N-1)/A_v the table used
      std::string s = "Table A7 implies (N-1)/A_v = " + fmt(factor) + " m^-2: N-1 = " + fmt(factor * m->model_area_m2) +
                      " at this A_v, or A_v = " + fmt((r.particles - 1) / factor * 1e6) +
                      " mm^2 at N-1 = " + std::to_string(r.particles - 1);
      std::string match;
      const int counts[] = {r.particles, m->particles_in_model, 2};
      const char* count_what[] = {"the tested sample", "the whole model member", "a single bond"};
      for (int ci = 0; ci < 3 && match.empty(); ++ci)
        for (const auto& a : areas)
          if (match.empty() && within((counts[ci] - 1) / a.area, factor, match_tol) &&
              within((counts[ci] - 1) * k.hi / a.area, r.kn.printed.hi, match_tol))
            match =
                "; reproduced with N = " + std::to_string(counts[ci]) + " (" + count_what[ci] + ") and A_v = " + a.what;
      r.kn.implied = s + (match.empty() ? "; no reading of N and A_v from the model's geometry reproduces it" : match);
    }
    if (!r.ks.agrees)
      r.ks.implied =
          r.printed_ratio_consistent
              ? "printed kn/ks follows Eq 3 (2(1+mu) = " + fmt(want) + "); the difference is inherited from kn"
              : "printed kn/ks = " + fmt(r.printed_kn_ks_ratio_lo) + ".." + fmt(r.printed_kn_ks_ratio_hi) +
                    " instead of 2(1+mu) = " + fmt(want) + " (Eq 3)";
    auto stress_implied = [&](Comparison& cmp, const Range& force) {
      if (cmp.agrees) return;
      const double a_lo = force.lo / cmp.printed.lo, a_hi = force.hi / cmp.printed.hi;
      std::string s = "Table A7 implies A_r = " + fmt(a_lo * 1e6) + ".." + fmt(a_hi * 1e6) + " mm^2 (measured " +
                      fmt(m->real_area_m2 * 1e6) + " mm^2)";
      std::string match;
      for (const auto& a : areas)
        if (match.empty() && within(a_lo, a.area, match_tol) && within(a_hi, a.area, match_tol))
          match = " = " + a.what + " (numerically)";
      cmp.implied = s + (match.empty() ? "; matches no cross-section of the model or of Table A1" : match);
    };
    stress_implied(r.sigma_c, ft);
    stress_implied(r.tau_c, fs);
    d.rows.push_back(r);
  }
  return d;
}

std::string DerivationRow::verdict() const {
  if (agrees()) return "agrees";
  std::string s = "disagrees:";
  auto add = [&](const char* what, const Comparison& c) {
    if (!c.agrees) s += std::string(" ") + what + " x" + fmt(c.ratio);
  };
  add("kn", kn);
  add("ks", ks);
  add("sigma_c", sigma_c);
  add("tau_c", tau_c);
  return s;
}

std::string format_table(const Derivation& d) {
  std::ostringstream o;
  char buf[512];
  o << "Bond parameters from Eqs 1-10 (Tables A1, A4, A5, A6) beside Table A7 (printed)\n"
    << "  N = rings/particles of the model in the tested sample; A_v model, A_r measured cross-section;\n"
    << "  ks = kn/(2(1+mu)), mu = " << fmt(d.poisson_ratio)
    << "; a quantity agrees when both ends of its range are within " << fmt(100 * d.tolerance) << " %.\n\n";
  std::snprintf(buf, sizeof buf, "%-33s %4s %8s %8s | %-21s %-21s | %-21s %-21s | %-13s %-13s | %-13s %-13s\n",
                "structure", "N", "A_v mm2", "A_r mm2", "kn derived N/m3", "kn Table A7", "ks derived", "ks Table A7",
                "sig_c der MPa", "sig_c A7", "tau_c der MPa", "tau_c A7");
  o << buf;
  auto rg = [](const Range& r, double f) { return fmt(r.lo * f) + "-" + fmt(r.hi * f); };
  for (const auto& r : d.rows) {
    std::snprintf(buf, sizeof buf, "%-33s %4d %8.4g %8.4g | %-21s %-21s | %-21s %-21s | %-13s %-13s | %-13s %-13s\n",
                  r.structure.c_str(), r.particles, r.model_area_m2 * 1e6, r.real_area_m2 * 1e6,
                  rg(r.kn.derived, 1).c_str(), rg(r.kn.printed, 1).c_str(), rg(r.ks.derived, 1).c_str(),
                  rg(r.ks.printed, 1).c_str(), rg(r.sigma_c.derived, 1e-6).c_str(), rg(r.sigma_c.printed, 1e-6).c_str(),
                  rg(r.tau_c.derived, 1e-6).c_str(), rg(r.tau_c.printed, 1e-6).c_str());
    o << buf;
  }
  o << "\nVerdicts and what the data imply:\n";
  for (const auto& r : d.rows) {
    o << "  " << r.structure << ": " << r.verdict() << "\n";
    for (const auto* c : {&r.kn, &r.ks, &r.sigma_c, &r.tau_c})
      if (!c->implied.empty())
        o << "      "
          << (c == &r.kn        ? "kn"
              : c == &r.ks      ? "ks"
              : c == &r.sigma_c ? "sigma_c"
                                : "tau_c")
          << ": " << c->implied << "\n";
    if (!r.printed_ratio_consistent && r.ks.agrees)
      o << "      Table A7 kn/ks = " << fmt(r.printed_kn_ks_ratio_lo) << ".." << fmt(r.printed_kn_ks_ratio_hi)
        << " departs from 2(1+mu)\n";
  }
  return o.str();
}

nlohmann::json to_json(const Derivation& d) {
  nlohmann::json rows = nlohmann::json::array();
  auto cmp = [](const Comparison& c) {
    nlohmann::json j{{"derived", {c.derived.lo, c.derived.hi}},
                     {"printed", {c.printed.lo, c.printed.hi}},
                     {"agrees", c.agrees},
                     {"printed_over_derived", c.ratio}};
    if (!c.implied.empty()) j["implied"] = c.implied;
    return j;
  };
  for (const auto& r : d.rows)
    rows.push_back({{"structure", r.structure},
                    {"member", r.member},
                    {"particles_in_sample", r.particles},
                    {"model_area_m2", r.model_area_m2},
                    {"real_area_m2", r.real_area_m2},
                    {"kn_N_m3", cmp(r.kn)},
                    {"ks_N_m3", cmp(r.ks)},
                    {"sigma_c_Pa", cmp(r.sigma_c)},
                    {"tau_c_Pa", cmp(r.tau_c)},
                    {"printed_kn_over_ks", {r.printed_kn_ks_ratio_lo, r.printed_kn_ks_ratio_hi}},
                    {"printed_ratio_follows_eq3", r.printed_ratio_consistent},
                    {"verdict", r.verdict()}});
  return {{"poisson_ratio", d.poisson_ratio}, {"tolerance", d.tolerance}, {"rows", rows}};
}

}  // namespace ricecal::sims
