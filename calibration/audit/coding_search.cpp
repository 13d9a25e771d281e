#include "calibration/audit/coding_search.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "doe/report.hpp"

namespace ricecal::calibration {

namespace {
bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

struct Score {
  std::size_t matches = 0;
  double misfit = 0.0;
  bool better_than(const Score& o) const { return matches > o.matches || (matches == o.matches && misfit < o.misfit - 1e-12); }
};

Score score(const doe::Polynomial& coded, const std::vector<doe::Coding>& coding,
            const std::vector<std::pair<std::optional<doe::Term>, PrintedValue>>& printed, std::vector<double>* values) {
  const doe::Polynomial actual = doe::to_actual_units(coded, coding);
  Score s;
  if (values) values->clear();
  for (const auto& [t, p] : printed) {
    double v = NAN;
    if (t && std::find(actual.terms.begin(), actual.terms.end(), *t) != actual.terms.end()) v = actual.coefficient(*t);
    if (values) values->push_back(v);
    if (std::isnan(v)) { s.misfit += 50; continue; }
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
  std::vector<CodingCandidate> out{{own.centre, own.half_range, "the file's coding"}};
  auto add = [&](double c, double h, std::string origin) {
    if (!(h > 0) || !std::isfinite(c)) return;
    for (const auto& o : out)
      if (same(o.centre, c) && same(o.half_range, h)) return;
    out.push_back({c, h, std::move(origin)});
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
      if (a < b) add(0.5 * (a + b), 0.5 * (b - a), "low " + doe::format_number(a, 6) + " (" + v[i].origin + "), high " +
                                                      doe::format_number(b, 6) + " (" + v[j].origin + ")");
      add(a, std::abs(b - a), "centre " + doe::format_number(a, 6) + " (" + v[i].origin + "), one coded unit = |" +
                                  doe::format_number(b, 6) + " - centre| (" + v[j].origin + ")");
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
        if (s.better_than(best)) { best = s; best_pick = pick; }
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
          if (s.better_than(best)) { best = s; best_pick = pick; improved = true; }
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
        implied[idx[0]].emplace_back(std::sqrt(ratio), why);
      } else {
        implied[idx[1]].emplace_back(ratio / current[idx[0]].half_range, why);
        implied[idx[0]].emplace_back(ratio / current[idx[1]].half_range, why);
      }
    }
    bool added = false;
    for (std::size_t f = 0; f < k; ++f) {
      std::vector<std::pair<double, std::string>> centres;
      for (const auto& c : cand[f]) {
        bool dup = false;
        for (const auto& x : centres) dup = dup || same(x.first, c.centre);
        if (!dup) centres.emplace_back(c.centre, c.origin);
      }
      for (const auto& [h, why] : implied[f]) {
        bool known = false;
        // Implied values carry the printed rounding: within 1e-4 of a level-built half-range is that one.
        for (const auto& c : cand[f]) known = known || std::abs(c.half_range - h) <= 1e-4 * h;
        if (known) continue;
        for (const auto& [c, origin] : centres) {
          cand[f].push_back({c, h, "centre " + doe::format_number(c, 6) + ", half-range " + doe::format_number(h, 6) + " " + why});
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
    trial[f].origin = "the file's centre " + doe::format_number(own[f].centre, 6) + "; half-range " +
                      doe::format_number(trial[f].half_range, 6) + " from " + r.best[f].origin;
    const Score s = score(coded, with_coding(own, trial), printed, nullptr);
    if (s.matches >= best.matches) r.best = trial;
  }
  for (std::size_t f = 0; f < k; ++f)
    r.changed.push_back(!same(r.best[f].centre, own[f].centre) || !same(r.best[f].half_range, own[f].half_range));
  r.best_matches = score(coded, with_coding(own, r.best), printed, &r.best_values).matches;
  for (std::size_t i = 0; i < printed.size(); ++i)
    r.matched.push_back(!std::isnan(r.best_values[i]) && printed[i].second.agrees(r.best_values[i]));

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
      os << t->label(names) << " " << p.text << " implies half-range " << doe::format_number(std::sqrt(ratio), 6) << " for "
         << names[idx[0]] << " (the coding used: " << doe::format_number(r.best[idx[0]].half_range, 6) << ")";
    } else {
      os << t->label(names) << " " << p.text << " implies h(" << names[idx[0]] << ")*h(" << names[idx[1]]
         << ") = " << doe::format_number(ratio, 6) << ", i.e. h(" << names[idx[1]] << ") = "
         << doe::format_number(ratio / r.best[idx[0]].half_range, 6) << " given h(" << names[idx[0]] << ") = "
         << doe::format_number(r.best[idx[0]].half_range, 6) << ", or h(" << names[idx[0]] << ") = "
         << doe::format_number(ratio / r.best[idx[1]].half_range, 6) << " given h(" << names[idx[1]]
         << ") = " << doe::format_number(r.best[idx[1]].half_range, 6);
    }
    r.implied.push_back(os.str());
  }
  return r;
}

}  // namespace ricecal::calibration
