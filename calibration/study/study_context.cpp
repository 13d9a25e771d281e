#include "calibration/study/study_context.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "calibration/analysis/printed_value.hpp"
#include "calibration/diagnosis/measurements.hpp"
#include "calibration/error.hpp"
#include "calibration/study/detail/schema_cursor.hpp"

namespace ricecal::calibration {

using nlohmann::json;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double process_cpu_seconds() {
  double t = 0;
  for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage u{};
    if (getrusage(who, &u) == 0)
      t += static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  }
  return t;
}

double Evaluation::mean(std::size_t r, std::size_t p) const {
  const auto& v = values[r][p];
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double Evaluation::sd(std::size_t r, std::size_t p) const {
  const auto& v = values[r][p];
  if (v.size() < 2) return 0;
  const double m = mean(r, p);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

namespace {

// The idle core time of one batch (StudyTiming::idle_core): runs executed now are those
// neither stored nor identical to another of the batch.
double idle_core_seconds(const std::vector<RunResult>& results, int jobs, double seconds) {
  int executed = 0;
  for (const RunResult& r : results) executed += !(r.from_store || r.attempts == 0);
  return executed > 0 && executed < jobs ? (jobs - executed) * seconds : 0.0;
}

// What exists at the deepest parent of a pointer that names nothing: the fix is usually there.
std::string nearest_keys(const json& settings, const std::string& pointer) {
  std::string parent = pointer;
  while (!parent.empty()) {
    parent = parent.substr(0, parent.rfind('/'));
    const json::json_pointer p(parent);
    if (settings.contains(p)) {
      const json& v = settings[p];
      if (!v.is_object()) return "\"" + (parent.empty() ? "/" : parent) + "\" is a value, not an object";
      std::string keys;
      int n = 0;
      for (auto it = v.begin(); it != v.end() && n < 24; ++it, ++n) keys += (keys.empty() ? "" : ", ") + it.key();
      if (static_cast<int>(v.size()) > n) keys += ", ...";
      return "\"" + (parent.empty() ? "/" : parent) + "\" has: " + keys;
    }
  }
  return "";
}

bool names_value(const json& settings, const std::string& pointer) {
  try {
    return settings.contains(json::json_pointer(pointer));
  } catch (const json::exception&) {
    return false;
  }
}

// The study's "effects" block, written at /effects/NAME/PARAMETER of every test that has the
// effect; an effect or parameter no test has is a typo (named with what exists), a value
// outside the catalog's range is refused here rather than by every run.
void apply_effects(const Study& study, const std::vector<json>& catalogs, std::vector<json>& base) {
  for (auto e = study.effects.begin(); e != study.effects.end(); ++e) {
    const std::string where = "/effects/" + detail::escape_key(e.key());
    bool found = false;
    for (std::size_t t = 0; t < base.size(); ++t) {
      if (!base[t].contains("effects") || !base[t]["effects"].contains(e.key())) continue;
      found = true;
      json& target = base[t]["effects"][e.key()];
      for (auto p = e->begin(); p != e->end(); ++p) {
        if (!target.contains(p.key()))
          throw Error("study.schema.108", where + "/" + detail::escape_key(p.key()),
                      "effect \"" + e.key() + "\" of test " + study.tests[t].name + " has no parameter \"" + p.key() +
                          "\"; " + nearest_keys(base[t], "/effects/" + e.key() + "/" + p.key()));
        for (const auto& c : catalogs[t])
          if (c.value("name", "") == e.key())
            for (const auto& q : c["parameters"])
              if (q.value("name", "") == p.key() &&
                  (p->get<double>() < q["low"].get<double>() || p->get<double>() > q["high"].get<double>()))
                throw Error("study.schema.104", where + "/" + detail::escape_key(p.key()),
                            shortest_text(p->get<double>()) + " lies outside the parameter's range [" +
                                shortest_text(q["low"].get<double>()) + ", " + shortest_text(q["high"].get<double>()) +
                                "] (`ricecal sim --effects`)");
        target[p.key()] = *p;
      }
    }
    if (!found) {
      std::string names;
      for (std::size_t t = 0; t < base.size(); ++t)
        if (base[t].contains("effects") && base[t]["effects"].is_object())
          for (auto it = base[t]["effects"].begin(); it != base[t]["effects"].end(); ++it)
            names += (names.empty() ? "" : ", ") + it.key();
      throw Error("study.schema.107", where,
                  "no simulator of the study has the effect \"" + e.key() + "\"; " +
                      (names.empty() ? std::string("its simulators have no effects") : "they have: " + names));
    }
  }
}

}  // namespace

std::vector<RunResult> StudyContext::run_requests(const std::vector<RunRequest>& requests, const std::string& stage) {
  if (!runner_) throw std::logic_error("study: run before a runner is attached");
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<RunResult> results = runner_->run(requests, stage);
  const double batch_s = seconds_since(t0);
  timing_.runner += batch_s;
  timing_.idle_core += idle_core_seconds(results, jobs_, batch_s);
  for (const RunResult& r : results) {
    if (r.from_store || r.attempts == 0) {
      ++timing_.from_store;
    } else {
      ++timing_.executed;
      timing_.simulation += r.output.seconds;
      if (r.attempts > 1) ++timing_.retried;
    }
  }
  return results;
}

StudyContext::StudyContext(const Study& study, int jobs, const SimulatorFactory& factory)
    : study_(study), jobs_(jobs) {
  for (const StudyTest& t : study.tests) {
    auto sim = factory ? factory(t.spec, t.pointer) : make_simulator(t.spec, t.pointer);
    identities_.push_back(sim->identity());
    catalogs_.push_back(sim->effect_catalog());
    json base = sim->default_settings();
    if (!base.is_object()) base = json::object();
    base.merge_patch(t.settings);
    base_.push_back(std::move(base));
    simulators_.push_back(std::move(sim));
  }
  apply_effects(study, catalogs_, base_);
  for (const StudyMeasurements& m : study.measurements)
    check_covariate_settings(m.data, base_[m.test], study.tests[m.test].name);
  needed_.assign(study.tests.size(), false);
  for (const auto& r : study.responses) needed_[study.test_index(r.test)] = true;

  // Fixed settings: applied where the pointer exists; one that exists nowhere is a typo.
  for (auto it = study.fixed.begin(); it != study.fixed.end(); ++it) {
    bool found = false;
    for (auto& b : base_)
      if (names_value(b, it.key())) {
        b[json::json_pointer(it.key())] = it.value();
        found = true;
      }
    if (!found)
      throw Error("study.schema.108", "/fixed/" + detail::escape_key(it.key()),
                  "\"" + it.key() + "\" names no setting of " + (study.tests.size() > 1 ? "any test" : "the test") +
                      "; " + nearest_keys(base_[0], it.key()));
  }
  for (std::size_t f = 0; f < study.factors.size(); ++f) {
    const StudyFactor& fac = study.factors[f];
    where_.emplace_back(study.tests.size());
    for (std::size_t p = 0; p < fac.settings.size(); ++p) {
      const std::string& ptr = fac.settings[p];
      bool found = false;
      for (std::size_t t = 0; t < base_.size(); ++t) {
        if (!names_value(base_[t], ptr)) continue;
        if (!base_[t][json::json_pointer(ptr)].is_number())
          throw Error("study.schema.108",
                      fac.pointer + (fac.settings.size() > 1 ? "/settings/" + std::to_string(p) : "/setting"),
                      "\"" + ptr + "\" names a " + base_[t][json::json_pointer(ptr)].type_name() + " setting of test " +
                          study.tests[t].name + ", not a number a factor can set");
        where_[f][t].push_back(ptr);
        found = true;
      }
      if (!found)
        throw Error("study.schema.108",
                    fac.pointer + (fac.settings.size() > 1 ? "/settings/" + std::to_string(p) : "/setting"),
                    "\"" + ptr + "\" names no setting of " + (study.tests.size() > 1 ? "any test" : "the test") +
                        " (checked against its default settings: `ricecal sim TEST --defaults`); " +
                        nearest_keys(base_[0], ptr));
    }
  }
}

json StudyContext::run_settings(std::size_t test, const std::vector<double>& point) const {
  json s = base_[test];
  for (std::size_t f = 0; f < study_.factors.size(); ++f)
    for (const auto& ptr : where_[f][test]) s[json::json_pointer(ptr)] = point[f] * study_.factors[f].to_setting;
  return s;
}

std::vector<double> StudyContext::held_point() const {
  std::vector<double> p;
  for (const auto& f : study_.factors) p.push_back(f.held());
  return p;
}

Evaluation StudyContext::evaluate_common(const std::vector<std::vector<double>>& points,
                                         const std::vector<std::uint64_t>& seeds, const std::string& stage,
                                         bool keep_details) {
  return evaluate(points, std::vector<std::vector<std::uint64_t>>(points.size(), seeds), stage, keep_details);
}

Evaluation StudyContext::evaluate(const std::vector<std::vector<double>>& points,
                                  const std::vector<std::vector<std::uint64_t>>& seeds, const std::string& stage,
                                  bool keep_details) {
  Evaluation e;
  e.points = points;
  e.seeds = seeds;
  const std::size_t reps = seeds.empty() ? 0 : seeds[0].size();
  if (seeds.size() != points.size()) throw std::logic_error("study: one seed list per point");
  std::vector<RunRequest> requests;
  struct Slot {
    std::size_t point, seed, test;
  };
  std::vector<Slot> slots;
  for (std::size_t p = 0; p < points.size(); ++p)
    for (std::size_t s = 0; s < reps; ++s)
      for (std::size_t t = 0; t < study_.tests.size(); ++t) {
        if (!needed_[t]) continue;
        for (std::size_t f = 0; f < study_.factors.size(); ++f) {
          const StudyFactor& fac = study_.factors[f];
          if (!(points[p][f] >= fac.limit_low && points[p][f] <= fac.limit_high) || !std::isfinite(points[p][f]))
            throw std::logic_error("study: a " + stage + " point lies outside the limits of factor " + fac.name);
        }
        RunRequest rq;
        rq.simulator = study_.tests[t].spec;
        rq.settings = run_settings(t, points[p]);
        rq.seed = seeds[p][s];
        rq.label = stage + " run " + std::to_string(p + 1) + " seed " + std::to_string(seeds[p][s]) +
                   (study_.tests.size() > 1 ? " (" + study_.tests[t].name + ")" : "");
        requests.push_back(std::move(rq));
        slots.push_back({p, s, t});
      }
  const auto t0 = std::chrono::steady_clock::now();
  if (!runner_) throw std::logic_error("study: evaluate before a runner is attached");
  const std::vector<RunResult> results = runner_->run(requests, stage);
  const double batch_s = seconds_since(t0);
  timing_.runner += batch_s;
  timing_.idle_core += idle_core_seconds(results, jobs_, batch_s);

  e.values.assign(study_.responses.size(),
                  std::vector<std::vector<double>>(points.size(), std::vector<double>(reps, NAN)));
  if (keep_details)
    e.details.assign(study_.tests.size(), std::vector<std::vector<json>>(points.size(), std::vector<json>(reps)));
  for (std::size_t i = 0; i < results.size(); ++i) {
    const RunResult& r = results[i];
    if (r.from_store || r.attempts == 0) {  // stored earlier, or an identical request in this batch ran
      ++timing_.from_store;
    } else {
      ++timing_.executed;
      timing_.simulation += r.output.seconds;
      if (r.attempts > 1) ++timing_.retried;
    }
    if (!r.output.ok)
      throw Error("study.run.201", requests[i].label,
                  "the run failed twice: " + r.output.error + " (finished runs are kept in the run store)");
    const Slot& sl = slots[i];
    for (std::size_t q = 0; q < study_.responses.size(); ++q) {
      const StudyResponse& resp = study_.responses[q];
      if (study_.test_index(resp.test) != sl.test) continue;
      const json& out = r.output.responses;
      if (!out.is_object() || !out.contains(resp.key) || !out[resp.key].is_number()) {
        std::string keys;
        if (out.is_object())
          for (auto it = out.begin(); it != out.end(); ++it)
            if (it->is_number()) keys += (keys.empty() ? "" : ", ") + it.key();
        throw Error(
            "study.run.202", resp.pointer + "/" + (resp.key == resp.name ? "name" : "key"),
            "test " + resp.test + " returned no number \"" + resp.key + "\"; its numeric responses are: " + keys);
      }
      const double v = out[resp.key].get<double>();
      if (!std::isfinite(v))
        throw Error("study.run.202", requests[i].label, "response \"" + resp.key + "\" is not finite");
      e.values[q][sl.point][sl.seed] = v;
    }
    note_warnings(sl.test, r.output.detail, requests[i].label);
    if (keep_details) e.details[sl.test][sl.point][sl.seed] = r.output.detail;
  }
  return e;
}

namespace {
// A warning's words with every run of digits as '#': "uses 0.000512 s" and "uses 5.12e-05 s"
// are one warning, "not quasi-static" and "unstable" two.
std::string warning_pattern(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const bool digit = text[i] >= '0' && text[i] <= '9';
    if (!digit) out += text[i];
    else if (i == 0 || !(text[i - 1] >= '0' && text[i - 1] <= '9')) out += '#';
  }
  return out;
}
}  // namespace

void StudyContext::note_warnings(std::size_t test, const json& detail, const std::string& label) {
  if (!detail.is_object() || !detail.contains("warnings") || !detail["warnings"].is_array()) return;
  for (const auto& w : detail["warnings"]) {
    if (!w.is_string()) continue;
    const std::string text = w.get<std::string>(), pattern = warning_pattern(text);
    auto it = std::find_if(warnings_.begin(), warnings_.end(), [&](const RunWarning& x) {
      return x.test == study_.tests[test].name && warning_pattern(x.text) == pattern;
    });
    if (it == warnings_.end()) it = warnings_.insert(warnings_.end(), {study_.tests[test].name, text, label, 0});
    ++it->runs;
  }
}

}  // namespace ricecal::calibration
