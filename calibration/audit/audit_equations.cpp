// The audit, part 2: (c) the factor coding behind a printed actual-unit equation, terms
// the computed model lacks, (f) the printed optimum and relative error, levels that the
// found coding explains.
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include "calibration/analysis/term_label.hpp"
#include "calibration/audit/detail/auditor.hpp"
#include "calibration/audit/scale_factor.hpp"
#include "calibration/audit/slips.hpp"
#include "doe/report.hpp"

namespace ricecal::calibration {

namespace detail {

// (c)
void Auditor::coding(BlockComparison& b) {
  const auto& r = a_.responses[file_.response_index(b.block->response)];
  const doe::Polynomial& coded = b.block->reduced ? r.coded_final : r.coded_full;
  std::vector<std::pair<std::optional<doe::Term>, PrintedValue>> printed;
  for (const auto& c : b.cells) printed.emplace_back(c.term, c.printed);
  std::vector<std::vector<LevelValue>> values(file_.factors.size());
  for (std::size_t f = 0; f < file_.factors.size(); ++f) {
    const auto& fs = file_.factors[f];
    const double range = fs.high - fs.low;
    for (const auto& l : levels_) {
      if (!same_factor(fs, l)) continue;
      if (l.file != file_.name && (l.value < fs.low - 10 * range || l.value > fs.high + 10 * range)) continue;
      values[f].push_back({l.value, (l.file == file_.name ? std::string("own ") : l.file + " ") + l.origin});
    }
  }
  const CodingSearch s = search_coding(coded, a_.coding, printed, values, file_.factor_names());
  std::ostringstream os;
  if (s.best_matches > s.own_matches) {
    os << "a different coding reproduces " << s.best_matches << " of " << printed.size()
       << " printed terms (the file's coding: " << s.own_matches << "; " << s.evaluated << " codings tried):";
    for (std::size_t f = 0; f < s.best.size(); ++f)
      if (s.changed[f])
        os << " " << file_.factors[f].name << " centre " << fmt(s.best[f].centre, 6) << ", half-range "
           << fmt(s.best[f].half_range, 6) << " (levels " << fmt(s.best[f].centre - s.best[f].half_range, 6) << " .. "
           << fmt(s.best[f].centre + s.best[f].half_range, 6) << "; centre: " << s.best[f].centre_origin
           << (s.best[f].half_origin == s.best[f].centre_origin ? std::string()
                                                                : "; half-range: " + s.best[f].half_origin)
           << ");";
    // Is a printed level of the file the found level with a slip (e.g. one digit)?
    for (std::size_t f = 0; f < s.best.size(); ++f) {
      if (!s.changed[f]) continue;
      const double found[2] = {s.best[f].centre - s.best[f].half_range, s.best[f].centre + s.best[f].half_range};
      const double given[2] = {file_.factors[f].low, file_.factors[f].high};
      const char* which[2] = {"low", "high"};
      for (int e = 0; e < 2; ++e) {
        const PrintedValue p = printed_from_double(given[e]);
        if (p.agrees(found[e])) continue;
        if (auto slip = find_slip(p, found[e]))
          os << " the file's " << file_.factors[f].name << " " << which[e] << ": " << slip->text << ";";
      }
    }
    // Where do the found levels come from? (any file of the folder, e.g. path steps)
    for (std::size_t f = 0; f < s.best.size(); ++f) {
      if (!s.changed[f]) continue;
      const double found[2] = {s.best[f].centre - s.best[f].half_range, s.best[f].centre + s.best[f].half_range};
      std::string where;
      for (double v : found)
        for (const auto& l : levels_)
          if (same_factor(file_.factors[f], l) && std::abs(l.value - v) <= 1e-9 * std::abs(v))
            where += (where.empty() ? "" : ", ") + fmt(v, 6) + " = " + l.file + " " + l.origin;
      if (!where.empty()) os << " the found " << file_.factors[f].name << " levels are " << where << ";";
    }
    std::vector<std::size_t> cells;
    for (std::size_t i = 0; i < s.matched.size(); ++i)
      if (s.matched[i]) cells.push_back(i);
    explain(b, "coding", os.str(), cells);
    std::vector<doe::Coding> found = a_.coding;
    for (std::size_t f = 0; f < found.size(); ++f) {
      found[f].centre = s.best[f].centre;
      found[f].half_range = s.best[f].half_range;
      found[f].stated_centre.reset();
    }
    found_coding_[b.block->response] = found;
  } else if (b.cells.size() - b.agreeing() >= 2) {
    os << "no coding built from the levels of this file and its neighbours reproduces more printed terms than the "
          "file's own ("
       << s.own_matches << " of " << printed.size() << "; " << s.evaluated << " codings tried)";
    explain(b, "coding", os.str(), {});
  }
  for (std::size_t i = 0; i < b.cells.size(); ++i)
    if (!std::isnan(s.best_values[i])) best_values_[i] = s.best_values[i];
  if (!s.implied.empty() && s.best_matches < printed.size() && b.cells.size() - b.agreeing() >= 2) {
    std::ostringstream im;
    im << "what the printed terms imply about the coding: ";
    for (std::size_t i = 0; i < s.implied.size(); ++i) im << (i ? "; " : "") << s.implied[i];
    if (!s.implied_centres.empty()) {
      im << "; with the half-ranges above, the printed linear terms imply centres";
      for (std::size_t f = 0; f < s.implied_centres.size(); ++f)
        im << " " << file_.factors[f].name << " = " << fmt(s.implied_centres[f], 6);
      im << " (the file's: ";
      for (std::size_t f = 0; f < a_.coding.size(); ++f) im << (f ? ", " : "") << fmt(a_.coding[f].centre, 6);
      im << "), which reproduce " << s.implied_matches << " of " << printed.size()
         << " printed terms and give the intercept " << fmt(s.implied_intercept, 6);
    }
    explain(b, "coding", im.str(), {});
  }
}

void Auditor::model_terms(BlockComparison& b) {
  std::vector<std::size_t> missing;
  std::string list;
  for (std::size_t i = 0; i < b.cells.size(); ++i)
    if (!b.cells[i].computed && b.cells[i].term) {
      missing.push_back(i);
      list += (list.empty() ? "" : ", ") + b.cells[i].row;
    }
  if (missing.empty()) return;
  explain(b, "model_terms",
          "the printed equation has terms the computed " + std::string(b.block->reduced ? "reduced" : "full") +
              " model does not: " + list + " (the term selection differs)",
          missing);
}

// (f) the optimum: other relative-error definitions; the printed equation at the printed settings.
void Auditor::optimum(BlockComparison& b) {
  const PrintedBlock& p = *b.block;
  std::optional<double> target;
  std::optional<Measured> measured;
  for (const auto& g : file_.goals)
    if (g.response == p.response) {
      target = g.target;
      measured = g.measured;
    }
  for (std::size_t i = 0; i < b.cells.size(); ++i) {
    auto& c = b.cells[i];
    if (c.agrees || c.explained_by >= 0) continue;
    if (c.row.rfind("relative error", 0) == 0 && target && !p.verification.empty()) {
      const double m = std::accumulate(p.verification.begin(), p.verification.end(), 0.0) /
                       static_cast<double>(p.verification.size());
      std::vector<std::pair<std::string, double>> defs = {
          {"|mean - target|/mean", std::abs(m - *target) / std::abs(m)}};
      if (measured) {
        defs.push_back({"|mean - measured|/measured", std::abs(m - measured->mean) / std::abs(measured->mean)});
        defs.push_back({"|mean - measured|/mean", std::abs(m - measured->mean) / std::abs(m)});
      }
      for (const auto& [name, v] : defs)
        if (c.printed.agrees(100 * v)) {
          explain(b, "relative_error",
                  "the printed relative error " + c.printed.text + "% is " + name + " = " + fmt(100 * v, 4) +
                      "% (divided by another quantity than the target; " + "against the target it is " +
                      fmt(*c.computed, 4) + "%)",
                  {i});
          break;
        }
    }
    if (c.row == "y at printed optimum" && found_coding_.count(p.response)) {
      // The settings read with the coding that reproduces the printed equation.
      std::vector<std::pair<std::size_t, PrintedValue>> settings;
      for (const auto& e : p.entries) settings.emplace_back(file_.factor_index(e.key), e.value);
      const auto& coding = found_coding_[p.response];
      Eigen::VectorXd centre(static_cast<Eigen::Index>(coding.size()));
      for (std::size_t f = 0; f < coding.size(); ++f) centre(static_cast<Eigen::Index>(f)) = coding[f].centre;
      const auto [lo, hi] = prediction_span(block_fit(p, file_, a_), coding, settings, centre);
      const double nearest = std::clamp(c.printed.value, lo, hi);
      std::ostringstream os;
      os << "read with the coding that reproduces the printed equation (see above), the printed settings give y = "
         << fmt(lo, 5) << " .. " << fmt(hi, 5);
      if (c.printed.agrees(nearest)) {
        os << ", which meets the " << c.printed.text << ": the optimum was searched with that coding";
        explain(b, "optimum", os.str(), {i});
        continue;
      }
      os << ", which does not meet the " << c.printed.text << " either";
      explain(b, "optimum", os.str(), {});
    }
    if (c.row == "y at printed optimum") {
      // Evaluate every printed actual-unit equation of this response at the printed settings.
      for (const auto& eq : file_.printed) {
        if (eq.kind != PrintedBlock::Kind::coefficients || !eq.actual_units || eq.response != p.response) continue;
        double y = 0;
        bool ok = true;
        for (const auto& e : eq.entries) {
          auto t = resolve_term_label(e.key, file_.factors);
          if (!t) {
            ok = false;
            break;
          }
          double term = e.value.value;
          for (std::size_t f = 0; f < t->powers.size(); ++f) {
            if (!t->powers[f]) continue;
            std::optional<double> x;
            for (const auto& s : p.entries)
              if (file_.factor_index(s.key) == f) x = s.value.value;
            if (!x) x = a_.coding[f].centre;
            term *= std::pow(*x, t->powers[f]);
          }
          y += term;
        }
        if (!ok) continue;
        std::ostringstream os;
        os << "the computed model misses the target at the printed settings (nearest " << fmt(*c.computed, 5)
           << "); the printed " << eq.source << " gives y = " << fmt(y, 5) << " there"
           << (c.printed.agrees(y) ? ", which meets the target: the optimum was searched on the printed equation"
                                   : ", which does not meet the target either");
        explain(b, c.printed.agrees(y) ? "optimum" : "unexplained", os.str(), {i});
      }
    }
  }
}

// Levels that disagree with the path they came from, but that the coding found in (c)
// uses: the analysis was run on the path steps, and the printed levels are not what it used.
void Auditor::levels(BlockComparison& b) {
  std::vector<std::size_t> cells;
  std::string eq;
  for (std::size_t i = 0; i < b.cells.size(); ++i) {
    const auto& c = b.cells[i];
    if (c.agrees || !c.computed) continue;
    const std::size_t f = file_.factor_index(c.row);
    if (f >= file_.factors.size()) continue;  // not a level row (e.g. a target block)
    for (const auto& [response, coding] : found_coding_) {
      const double lv[3] = {coding[f].low(), coding[f].centre, coding[f].high()};
      for (double v : lv)
        if (std::abs(v - *c.computed) <= 1e-9 * std::abs(v)) {
          cells.push_back(i);
          eq = response;
        }
    }
  }
  if (cells.empty()) return;
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  std::string src;
  for (const auto& p : file_.printed)
    if (p.kind == PrintedBlock::Kind::coefficients && p.actual_units && p.response == eq) src = p.source;
  explain(b, "levels",
          "the printed levels are not the path steps, but the coding that reproduces " + src +
              " (see above) is these path steps: the analysis used the path steps, not the printed levels",
          cells);
}

}  // namespace detail

}  // namespace ricecal::calibration
