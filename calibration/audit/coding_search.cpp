#include "calibration/audit/coding_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "doe/report.hpp"

namespace ricecal::calibration {

namespace {
bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

// A value recovered from rounded printed numbers, snapped to a preferred value (a level)
// or to the shortest decimal within `tol` (4.24999e8 -> 4.25e8).
double snap(double v, double tol, const std::vector<double>& prefer) {
  for (double p : prefer)
    if (std::abs(p - v) <= tol) return p;
  for (int sig = 1; sig <= 8; ++sig) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*e", sig - 1, v);
    const double r = std::strtod(buf, nullptr);
    if (std::abs(r - v) <= tol) return r;
  }
  return v;
}

struct Score {
  std::size_t matches = 0;
  double misfit = 0.0;
  bool better_than(const Score& o) const {
    return matches > o.matches || (matches == o.matches && misfit < o.misfit - 1e-12);
  }
};

Score score(const doe::Polynomial& coded, const std::vector<doe::Coding>& coding,
            const std::vector<std::pair<std::optional<doe::Term>, PrintedValue>>& printed,
            std::vector<double>* values) {
  const doe::Polynomial actual = doe::to_actual_units(coded, coding);
  Score s;
  if (values) values->clear();
  for (const auto& [t, p] : printed) {
    double v = NAN;
    if (t && std::find(actual.terms.begin(), actual.terms.end(), *t) != actual.terms.end()) v = actual.coefficient(*t);
    if (values) values->push_back(v);
    if (std::isnan(v)) {
      s.misfit += 50;
      continue;
    }
    if (p.agrees(v)) ++s.matches;
    s.misfit += (v != 0 && p.value != 0 && (v > 0) == (p.value > 0)) ? std::abs(std::log(std::abs(v / p.value))) : 50.0;
  }
  return s;
}

std::vector<doe::Coding> with_coding(const std::vector<doe::Coding>& own, const std::vector<CodingCandidate>& pick) {
  std::vector<doe::Coding> c = own;
  for (std::size_t f = 0; f < c.size(); ++f) {
    c[f].centre = pick[f].centre;
    c[f].half_range = pick[f].half_range;
    c[f].stated_centre.reset();
  }
  return c;
}
}  // namespace

std::vector<CodingCandidate> coding_candidates(const doe::Coding& own, const std::vector<LevelValue>& values) {
  std::vector<CodingCandidate> out{{own.centre, own.half_range, "the file's coding", "the file's coding"}};
  auto add = [&](double c, double h, std::string co, std::string ho) {
    if (!(h > 0) || !std::isfinite(c)) return;
    for (const auto& o : out)
      if (same(o.centre, c) && same(o.half_range, h)) return;
    out.push_back({c, h, std::move(co), std::move(ho)});
  };
  std::vector<LevelValue> v;
  for (const auto& x : values) {
    bool dup = false;
    for (const auto& y : v) dup = dup || same(x.value, y.value);
    if (!dup) v.push_back(x);
  }
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = 0; j < v.size(); ++j) {
      if (i == j) continue;
      const double a = v[i].value, b = v[j].value;
      if (a < b) {
        const std::string both = "levels " + doe::format_number(a, 6) + " (" + v[i].origin + ") and " +
                                 doe::format_number(b, 6) + " (" + v[j].origin + ")";
        add(0.5 * (a + b), 0.5 * (b - a), both, both);
      }
      add(a, std::abs(b - a), doe::format_number(a, 6) + " (" + v[i].origin + ")",
          "distance to " + doe::format_number(b, 6) + " (" + v[j].origin + ")");
    }
  return out;
}

CodingSearch search_coding(const doe::Polynomial& coded, const std::vector<doe::Coding>& own,
                           const std::vector<std::pair<std::optional<doe::Term>, PrintedValue>>& printed,
                           const std::vector<std::vector<LevelValue>>& values, const std::vector<std::string>& names) {
  const std::size_t k = own.size();
  std::vector<std::vector<CodingCandidate>> cand(k);
  for (std::size_t f = 0; f < k; ++f) cand[f] = coding_candidates(own[f], values[f]);
  CodingSearch r;
  std::vector<std::size_t> pick(k, 0), best_pick(k, 0);
  auto pick_codings = [&](const std::vector<std::size_t>& p) {
    std::vector<CodingCandidate> c;
    for (std::size_t f = 0; f < k; ++f) c.push_back(cand[f][p[f]]);
    return c;
  };
  Score own_score = score(coded, own, printed, nullptr);
  Score best = own_score;
  r.own_matches = own_score.matches;
  ++r.evaluated;
  auto search = [&] {
    double count = 1;
    for (const auto& c : cand) count *= static_cast<double>(c.size());
    if (count <= 100000) {
      // Exhaustive: odometer over all candidate indices.
      std::fill(pick.begin(), pick.end(), 0);
      while (true) {
        std::size_t f = 0;
        while (f < k && ++pick[f] == cand[f].size()) pick[f++] = 0;
        if (f == k) break;
        const Score s = score(coded, with_coding(own, pick_codings(pick)), printed, nullptr);
        ++r.evaluated;
        if (s.better_than(best)) {
          best = s;
          best_pick = pick;
        }
      }
      return;
    }
    for (int sweep = 0; sweep < 4; ++sweep) {
      bool improved = false;
      for (std::size_t f = 0; f < k; ++f) {
        pick = best_pick;
        for (std::size_t c = 0; c < cand[f].size(); ++c) {
          pick[f] = c;
          const Score s = score(coded, with_coding(own, pick_codings(pick)), printed, nullptr);
          ++r.evaluated;
          if (s.better_than(best)) {
            best = s;
            best_pick = pick;
            improved = true;
          }
        }
      }
      if (!improved) break;
    }
  };
  search();
  // Second pass: half-ranges the printed second-order terms imply (pure quadratics:
  // h_i = sqrt(b_ii/a_ii); interactions: h_j = b_ij/(a_ij h_i) with h_i of the best coding so far),
  // each combined with every candidate centre of that factor.
  {
    const auto current = pick_codings(best_pick);
    std::vector<std::vector<std::pair<double, std::string>>> implied(k);
    for (const auto& [t, p] : printed) {
      if (!t || t->degree() != 2 || p.kind != PrintedValue::Kind::exact || p.value == 0) continue;
      const double b = coded.coefficient(*t);
      std::vector<std::size_t> idx;
      for (std::size_t f = 0; f < t->powers.size(); ++f)
        for (int e = 0; e < t->powers[f]; ++e) idx.push_back(f);
      const double ratio = b / p.value;
      if (!(ratio > 0)) continue;
      const std::string why = "implied by the printed " + t->label(names);
      if (idx[0] == idx[1]) {
        implied[idx[0]].emplace_back(snap(std::sqrt(ratio), 1e-4 * std::sqrt(ratio), {}), why);
      } else {
        const double h1 = ratio / current[idx[0]].half_range, h0 = ratio / current[idx[1]].half_range;
        implied[idx[1]].emplace_back(snap(h1, 1e-4 * h1, {}), why);
        implied[idx[0]].emplace_back(snap(h0, 1e-4 * h0, {}), why);
      }
    }
    bool added = false;
    for (std::size_t f = 0; f < k; ++f) {
      std::vector<std::pair<double, std::string>> centres;
      for (const auto& c : cand[f]) {
        bool dup = false;
        for (const auto& x : centres) dup = dup || same(x.first, c.centre);
        if (!dup) centres.emplace_back(c.centre, c.centre_origin);
      }
      for (const auto& [h, why] : implied[f]) {
        bool known = false;
        // Implied values carry the printed rounding: within 1e-4 of a level-built half-range is that one.
        for (const auto& c : cand[f]) known = known || std::abs(c.half_range - h) <= 1e-4 * h;
        if (known) continue;
        for (const auto& [c, origin] : centres) {
          cand[f].push_back({c, h, origin, why});
          added = true;
        }
      }
    }
    if (added) search();
  }
  r.best = pick_codings(best_pick);
  // Report only what the printed terms determine: where the file's own centre does as well
  // (typically when only second-order terms match, which do not depend on centres), keep it.
  for (std::size_t f = 0; f < k; ++f) {
    if (best_pick[f] == 0 || same(r.best[f].centre, own[f].centre)) continue;
    auto trial = r.best;
    trial[f].centre = own[f].centre;
    trial[f].centre_origin = "the file's centre";
    const Score s = score(coded, with_coding(own, trial), printed, nullptr);
    if (s.matches >= best.matches) r.best = trial;
  }
  for (std::size_t f = 0; f < k; ++f)
    r.changed.push_back(!same(r.best[f].centre, own[f].centre) || !same(r.best[f].half_range, own[f].half_range));
  r.best_matches = score(coded, with_coding(own, r.best), printed, &r.best_values).matches;
  for (std::size_t i = 0; i < printed.size(); ++i)
    r.matched.push_back(!std::isnan(r.best_values[i]) && printed[i].second.agrees(r.best_values[i]));

  // Centres implied by the printed linear terms (least squares over the determined centres).
  {
    bool second_order = true;
    for (const auto& t : coded.terms) second_order = second_order && t.degree() <= 2;
    std::vector<std::pair<std::size_t, double>> linear;  // factor, printed a_i
    for (const auto& [t, p] : printed)
      if (t && t->degree() == 1 && p.kind == PrintedValue::Kind::exact)
        for (std::size_t f = 0; f < k; ++f)
          if (t->powers[f] == 1) linear.emplace_back(f, p.value);
    if (second_order && linear.size() >= 1) {
      auto coefficient = [&](std::vector<int> powers) {
        doe::Term t;
        t.powers = std::move(powers);
        return coded.coefficient(t);
      };
      Eigen::MatrixXd m = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(linear.size()), static_cast<Eigen::Index>(k));
      Eigen::VectorXd rhs(static_cast<Eigen::Index>(linear.size()));
      for (std::size_t row = 0; row < linear.size(); ++row) {
        const std::size_t i = linear[row].first;
        std::vector<int> pw(k, 0);
        pw[i] = 1;
        const double hi = r.best[i].half_range;
        rhs(static_cast<Eigen::Index>(row)) = coefficient(pw) / hi - linear[row].second;
        for (std::size_t j = 0; j < k; ++j) {
          std::vector<int> q(k, 0);
          q[i] += 1;
          q[j] += 1;
          const double bij = coefficient(q);
          m(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(j)) =
              (i == j ? 2.0 * bij / (hi * hi) : bij / (hi * r.best[j].half_range));
        }
      }
      // Unknowns: centres with a non-zero column; the others keep the best coding's centre.
      std::vector<std::size_t> unknown;
      for (std::size_t j = 0; j < k; ++j)
        if (m.col(static_cast<Eigen::Index>(j)).norm() > 0) unknown.push_back(j);
      if (!unknown.empty() && unknown.size() <= linear.size()) {
        Eigen::MatrixXd mu(m.rows(), static_cast<Eigen::Index>(unknown.size()));
        Eigen::VectorXd known = rhs;
        for (std::size_t j = 0, u = 0; j < k; ++j) {
          if (u < unknown.size() && unknown[u] == j)
            mu.col(static_cast<Eigen::Index>(u++)) = m.col(static_cast<Eigen::Index>(j));
          else
            known -= m.col(static_cast<Eigen::Index>(j)) * r.best[j].centre;
        }
        // Scale rows by h_i and unknowns by h_j (c_j = h_j u_j): raw stiffness-like factors
        // make the entries span 1e-18..1, which a rank test would misread.
        for (std::size_t row = 0; row < linear.size(); ++row) {
          const double hi = r.best[linear[row].first].half_range;
          mu.row(static_cast<Eigen::Index>(row)) *= hi;
          known(static_cast<Eigen::Index>(row)) *= hi;
        }
        for (std::size_t u = 0; u < unknown.size(); ++u)
          mu.col(static_cast<Eigen::Index>(u)) *= r.best[unknown[u]].half_range;
        const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(mu);
        if (qr.rank() == static_cast<Eigen::Index>(unknown.size())) {
          Eigen::VectorXd c = qr.solve(known);
          for (std::size_t u = 0; u < unknown.size(); ++u)
            c(static_cast<Eigen::Index>(u)) *= r.best[unknown[u]].half_range;
          std::vector<CodingCandidate> trial = r.best;
          for (std::size_t u = 0; u < unknown.size(); ++u) {
            const std::size_t f = unknown[u];
            std::vector<double> prefer;
            for (const auto& x : cand[f]) prefer.push_back(x.centre);
            for (const auto& x : values[f]) prefer.push_back(x.value);
            trial[f].centre = snap(c(static_cast<Eigen::Index>(u)), 1e-3 * trial[f].half_range, prefer);
          }
          for (const auto& t : trial) r.implied_centres.push_back(t.centre);
          r.implied_matches = score(coded, with_coding(own, trial), printed, nullptr).matches;
          if (r.implied_matches > r.best_matches) {
            // Adopt it: the centres come from the data (the printed linear terms), not from levels.
            for (std::size_t u = 0; u < unknown.size(); ++u) {
              auto& t = trial[unknown[u]];
              if (same(t.centre, r.best[unknown[u]].centre)) continue;
              t.centre_origin = "implied by the printed linear terms";
            }
            r.best = trial;
            r.changed.clear();
            for (std::size_t f = 0; f < k; ++f)
              r.changed.push_back(std::abs(r.best[f].centre - own[f].centre) > 1e-6 * own[f].half_range ||
                                  !same(r.best[f].half_range, own[f].half_range));
            r.best_matches = score(coded, with_coding(own, r.best), printed, &r.best_values).matches;
            r.matched.clear();
            for (std::size_t i = 0; i < printed.size(); ++i)
              r.matched.push_back(!std::isnan(r.best_values[i]) && printed[i].second.agrees(r.best_values[i]));
          }
          const doe::Polynomial actual = doe::to_actual_units(coded, with_coding(own, trial));
          doe::Term intercept;
          intercept.powers.assign(k, 0);
          r.implied_intercept = actual.coefficient(intercept);
        }
      }
    }
  }

  // What single printed terms imply: a pure quadratic b_ii x_i^2 gives a_ii = b_ii/h_i^2, so
  // h_i = sqrt(b_ii/a_ii); an interaction gives h_i h_j = b_ij/a_ij.
  for (const auto& [t, p] : printed) {
    if (!t || t->degree() != 2 || p.kind != PrintedValue::Kind::exact || p.value == 0) continue;
    const double b = coded.coefficient(*t);
    if (b == 0) continue;
    std::vector<std::size_t> idx;
    for (std::size_t f = 0; f < t->powers.size(); ++f)
      for (int e = 0; e < t->powers[f]; ++e) idx.push_back(f);
    const double ratio = b / p.value;
    std::ostringstream os;
    if (ratio <= 0) {
      os << "printed " << p.text << " for " << t->label(names) << " has the opposite sign of the coded coefficient "
         << doe::format_number(b, 5) << " (no coding can do that)";
    } else if (idx[0] == idx[1]) {
      os << t->label(names) << " " << p.text << " implies half-range " << doe::format_number(std::sqrt(ratio), 6)
         << " for " << names[idx[0]] << " (the coding used: " << doe::format_number(r.best[idx[0]].half_range, 6)
         << ")";
    } else {
      os << t->label(names) << " " << p.text << " implies h(" << names[idx[0]] << ")*h(" << names[idx[1]]
         << ") = " << doe::format_number(ratio, 6) << ", i.e. h(" << names[idx[1]]
         << ") = " << doe::format_number(ratio / r.best[idx[0]].half_range, 6) << " given h(" << names[idx[0]]
         << ") = " << doe::format_number(r.best[idx[0]].half_range, 6) << ", or h(" << names[idx[0]]
         << ") = " << doe::format_number(ratio / r.best[idx[1]].half_range, 6) << " given h(" << names[idx[1]]
         << ") = " << doe::format_number(r.best[idx[1]].half_range, 6);
    }
    r.implied.push_back(os.str());
  }
  return r;
}

}  // namespace ricecal::calibration
