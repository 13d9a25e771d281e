#include "calibration/study/stage_reader.hpp"

#include <algorithm>

#include "calibration/analysis/printed_value.hpp"
#include "calibration/error.hpp"
#include "calibration/study/stages.hpp"
#include "calibration/study/study.hpp"

namespace ricecal::calibration {

using detail::SchemaCursor;

const std::vector<std::string>& stage_kinds() {
  static const std::vector<std::string> k = [] {
    std::vector<std::string> v;
    for (const auto& s : stage_registry()) v.emplace_back(s.name);
    return v;
  }();
  return k;
}

namespace {

std::vector<std::string> factor_list(const SchemaCursor& c, const Study& s) {
  std::vector<std::string> names = c.texts();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (s.factor_index(names[i]) == s.factors.size())
      c.at(i).fail("study.schema.107", "no factor is named \"" + names[i] + "\"");
    if (std::count(names.begin(), names.end(), names[i]) > 1)
      c.at(i).fail("study.schema.106", "\"" + names[i] + "\" is listed twice");
  }
  return names;
}

std::string factor_name(const SchemaCursor& c, const Study& s) {
  const std::string n = c.text();
  if (s.factor_index(n) == s.factors.size()) c.fail("study.schema.107", "no factor is named \"" + n + "\"");
  return n;
}

std::string response_name(const SchemaCursor& c, const Study& s) {
  const std::string n = c.text();
  if (s.response_index(n) == s.responses.size()) c.fail("study.schema.107", "no response is named \"" + n + "\"");
  return n;
}

std::map<std::string, double> factor_values(const SchemaCursor& c, const Study& s) {
  if (!c.is_object()) c.fail("study.schema.103", "expected {\"factor\": value, ...} in the factors' units");
  std::map<std::string, double> out;
  for (auto it = c.json().begin(); it != c.json().end(); ++it) {
    const SchemaCursor v = c.at(it.key());
    const std::size_t i = s.factor_index(it.key());
    if (i == s.factors.size()) v.fail("study.schema.107", "no factor is named \"" + it.key() + "\"");
    const StudyFactor& f = s.factors[i];
    out[it.key()] = v.number();
    if (out[it.key()] < f.limit_low || out[it.key()] > f.limit_high || (f.log && out[it.key()] <= 0))
      v.fail("study.schema.104", "outside the factor's limits");
  }
  return out;
}

ScreeningOptions read_screening(const SchemaCursor& c, const Study& s) {
  c.require_object({"kind", "note", "design", "runs", "generators", "centre_points", "alpha", "max_significant",
                    "significant", "scatter_seeds", "one_at_a_time", "probe_point", "no_effect_pct", "response"});
  ScreeningOptions o;
  if (auto d = c.find("design")) o.design = d->one_of({"plackett_burman", "fractional_factorial", "full_factorial"});
  const int k = static_cast<int>(s.factors.size());
  if (o.design == "plackett_burman") {
    if (auto r = c.find("runs")) {
      o.runs = static_cast<int>(r->integer(12, 24));
      if (o.runs != 12 && o.runs != 20 && o.runs != 24)
        r->fail("study.schema.104", "Plackett-Burman designs have 12, 20 or 24 runs");
      if (o.runs - 1 < k)
        r->fail("study.schema.104", std::to_string(o.runs) + " runs screen at most " + std::to_string(o.runs - 1) +
                                        " factors; the study has " + std::to_string(k));
    } else {
      o.runs = k <= 11 ? 12 : k <= 19 ? 20 : 24;
      if (k > 23) c.fail("study.schema.104", "a Plackett-Burman design screens at most 23 factors");
    }
  } else if (c.has("runs")) {
    c.at("runs").fail("study.schema.101", "\"runs\" is for Plackett-Burman designs; factorials have 2^(k-p) runs");
  }
  if (auto g = c.find("generators")) {
    if (o.design != "fractional_factorial") g->fail("study.schema.101", "generators belong to a fractional_factorial");
    o.generators = g->texts();
  }
  if (o.design == "fractional_factorial" && o.generators.empty())
    c.fail("study.schema.102", "a fractional_factorial needs \"generators\", e.g. [\"E=ABCD\"]");
  if (o.design == "full_factorial" && k > 10)
    c.fail("study.schema.104",
           "a full factorial of " + std::to_string(k) + " factors has too many runs; use plackett_burman");
  o.centre_points = static_cast<int>(c.integer_or("centre_points", 0, 0, 50));
  if (auto a = c.find("alpha")) {
    o.alpha = a->number();
    if (!(o.alpha > 0 && o.alpha < 1))
      a->fail("study.schema.104", "alpha is a significance level in (0, 1), e.g. 0.05");
  }
  o.max_significant = static_cast<int>(c.integer_or("max_significant", 3, 1, 7));
  if (auto g = c.find("significant")) {
    o.significant = factor_list(*g, s);
    if (o.significant.empty()) g->fail("study.schema.104", "name at least one factor");
  }
  o.scatter_seeds = static_cast<int>(c.integer_or("scatter_seeds", 3, 0, 50));
  if (o.scatter_seeds == 1) c.at("scatter_seeds").fail("study.schema.104", "a scatter needs at least 2 seeds (or 0)");
  o.one_at_a_time = c.boolean_or("one_at_a_time", true);
  if (auto p = c.find("probe_point")) o.probe = factor_values(*p, s);
  o.no_effect_pct = c.number_or("no_effect_pct", 0.1);
  if (auto r = c.find("response")) o.response = response_name(*r, s);
  return o;
}

PathOptions read_path(const SchemaCursor& c, const Study& s) {
  c.require_object(
      {"kind", "note", "method", "factors", "base_factor", "base_step", "corner_steps", "max_steps", "response"});
  PathOptions o;
  if (auto m = c.find("method")) o.method = m->one_of({"steepest", "corner"});
  if (auto f = c.find("factors")) o.factors = factor_list(*f, s);
  if (auto b = c.find("base_factor")) {
    if (o.method != "steepest") b->fail("study.schema.101", "base_factor belongs to the \"steepest\" method");
    o.base_factor = factor_name(*b, s);
    if (!o.factors.empty() && std::find(o.factors.begin(), o.factors.end(), o.base_factor) == o.factors.end())
      b->fail("study.schema.107", "the base factor must be one of the path's factors");
  }
  if (auto b = c.find("base_step")) o.base_step = b->positive();
  o.corner_steps = static_cast<int>(c.integer_or("corner_steps", 4, 1, 50));
  o.max_steps = static_cast<int>(c.integer_or("max_steps", 12, 1, 200));
  if (o.method == "corner" && o.max_steps < o.corner_steps) o.max_steps = o.corner_steps;
  if (auto r = c.find("response")) o.response = response_name(*r, s);
  return o;
}

SurfaceOptions read_surface(const SchemaCursor& c, const Study& s) {
  c.require_object({"kind", "note", "design", "centre_points", "ccd_alpha", "factors", "centre_step", "region",
                    "min_half_range", "model", "eliminate", "alpha_out", "extend", "max_extensions", "on_unreachable",
                    "response"});
  SurfaceOptions o;
  if (auto d = c.find("design")) o.design = d->one_of({"box_behnken", "central_composite"});
  o.centre_points = static_cast<int>(c.integer_or("centre_points", -1, 0, 50));
  if (auto a = c.find("ccd_alpha")) {
    if (o.design != "central_composite") a->fail("study.schema.101", "ccd_alpha belongs to a central_composite design");
    if (a->json().is_number())
      o.ccd_alpha = shortest_text(a->positive());
    else
      o.ccd_alpha = a->one_of({"rotatable", "face", "orthogonal"});
  }
  if (auto f = c.find("factors")) {
    o.factors = factor_list(*f, s);
    const std::size_t k = o.factors.size();
    if (o.design == "box_behnken" && (k < 3 || k > 7))
      f->fail("study.schema.104", "a Box-Behnken design needs 3 to 7 factors (" + std::to_string(k) +
                                      " given); use \"design\": \"central_composite\" for 2");
    if (o.design == "central_composite" && (k < 2 || k > 12))
      f->fail("study.schema.104", "a central composite design needs 2 to 12 factors");
  }
  if (auto cs = c.find("centre_step")) o.centre_step = static_cast<int>(cs->integer(-200, 200));
  if (auto r = c.find("region")) {
    if (!r->is_object()) r->fail("study.schema.103", "region is {\"factor\": [low, high], ...}");
    for (auto it = r->json().begin(); it != r->json().end(); ++it) {
      const SchemaCursor v = r->at(it.key());
      const std::size_t i = s.factor_index(it.key());
      if (i == s.factors.size()) v.fail("study.schema.107", "no factor is named \"" + it.key() + "\"");
      if (v.size() != 2) v.fail("study.schema.106", "a region is [low, high]");
      const double lo = v.at(std::size_t{0}).number(), hi = v.at(std::size_t{1}).number();
      if (!(lo < hi)) v.fail("study.schema.104", shortest_text(hi) + " must be greater than low " + shortest_text(lo));
      const StudyFactor& f = s.factors[i];
      if (lo < f.limit_low || hi > f.limit_high || (f.log && lo <= 0))
        v.fail("study.schema.104", "the region must lie inside the factor's limits");
      o.region[it.key()] = {lo, hi};
    }
  }
  if (auto m = c.find("min_half_range")) o.min_half_range = m->positive();
  if (auto m = c.find("model")) o.model = m->one_of({"linear", "2fi", "quadratic"});
  o.eliminate = c.boolean_or("eliminate", true);
  if (auto a = c.find("alpha_out")) {
    o.alpha_out = a->number();
    if (!(o.alpha_out > 0 && o.alpha_out < 1)) a->fail("study.schema.104", "alpha_out is in (0, 1), e.g. 0.10");
  }
  if (auto e = c.find("extend")) o.extend = e->one_of({"path", "optimum", "none"});
  o.max_extensions = static_cast<int>(c.integer_or("max_extensions", 3, 0, 20));
  if (auto u = c.find("on_unreachable")) o.on_unreachable = u->one_of({"error", "continue"});
  if (auto r = c.find("response")) o.response = response_name(*r, s);
  return o;
}

OptimumOptions read_optimum(const SchemaCursor& c, const Study&) {
  c.require_object({"kind", "note", "seed", "random_starts", "max_solutions", "confidence"});
  OptimumOptions o;
  o.seed = static_cast<std::uint64_t>(c.integer_or("seed", 1, 0, 1LL << 40));
  o.random_starts = static_cast<int>(c.integer_or("random_starts", 30, 0, 10000));
  o.max_solutions = static_cast<int>(c.integer_or("max_solutions", 5, 1, 100));
  if (auto a = c.find("confidence")) {
    o.confidence = a->number();
    if (!(o.confidence > 0 && o.confidence < 1)) a->fail("study.schema.104", "confidence is in (0, 1), e.g. 0.95");
  }
  return o;
}

VerificationOptions read_verification(const SchemaCursor& c, const Study& s) {
  c.require_object({"kind", "note", "runs", "seeds", "at", "point"});
  VerificationOptions o;
  o.runs = static_cast<int>(c.integer_or("runs", 3, 1, 100));
  if (auto sd = c.find("seeds")) {
    for (std::size_t i = 0; i < sd->size(); ++i)
      o.seeds.push_back(static_cast<std::uint64_t>(sd->at(i).integer(0, 1LL << 40)));
    if (c.has("runs") && static_cast<int>(o.seeds.size()) != o.runs)
      sd->fail("study.schema.106", std::to_string(o.seeds.size()) + " seeds for " + std::to_string(o.runs) + " runs");
    if (o.seeds.empty()) sd->fail("study.schema.104", "give at least one seed");
    o.runs = static_cast<int>(o.seeds.size());
  }
  if (auto a = c.find("at")) o.at = a->one_of({"optimum", "least_squares"});
  if (auto p = c.find("point")) o.point = factor_values(*p, s);
  return o;
}

LeastSquaresOptions read_least_squares(const SchemaCursor& c, const Study& s) {
  c.require_object({"kind", "note", "factors", "start", "start_point", "relative_step", "max_iterations", "tolerance",
                    "central_differences", "stop_below_step", "seed", "box_half_ranges", "data"});
  LeastSquaresOptions o;
  if (auto f = c.find("factors")) o.factors = factor_list(*f, s);
  if (auto st = c.find("start")) o.start = st->one_of({"optimum", "centre"});
  if (auto p = c.find("start_point")) o.start_point = factor_values(*p, s);
  if (auto r = c.find("relative_step")) o.relative_step = r->positive();
  o.max_iterations = static_cast<int>(c.integer_or("max_iterations", 50, 1, 10000));
  if (auto t = c.find("tolerance")) o.tolerance = t->positive();
  o.central_differences = c.boolean_or("central_differences", false);
  o.stop_below_step = c.boolean_or("stop_below_step", false);
  o.seed = static_cast<std::uint64_t>(c.integer_or("seed", 0, 0, 1LL << 40));
  if (auto b = c.find("box_half_ranges")) o.box_half_ranges = b->positive();
  if (auto d = c.find("data")) o.data = d->one_of({"responses", "measurements"});
  if (o.data.empty())
    o.data = std::any_of(s.responses.begin(), s.responses.end(), [](const StudyResponse& r) { return r.measured; }) ||
                     s.measurements.empty()
                 ? "responses"
                 : "measurements";
  if (o.data == "measurements") {
    if (s.measurements.empty())
      c.at("data").fail("study.schema.102", "fitting \"measurements\" needs the study's \"measurements\" files");
    return o;
  }
  bool any = false;
  for (const auto& r : s.responses) {
    if (!r.measured) continue;
    any = true;
    if (!r.measured->sd)
      throw Error("study.schema.102", r.pointer + "/measured",
                  "least_squares weighs each residual by the measurement's standard error: give \"sd\" (and \"n\")");
  }
  if (!any) c.fail("study.schema.102", "least_squares fits measured values: give a response a \"measured\" block");
  return o;
}

}  // namespace

std::vector<StageSpec> read_stages(const SchemaCursor& stages, const Study& s) {
  std::vector<StageSpec> out;
  auto seen = [&](const std::string& k) {
    return std::any_of(out.begin(), out.end(), [&](const StageSpec& x) { return x.kind == k; });
  };
  auto need = [&](const SchemaCursor& c, const std::string& kind, const std::string& what) {
    if (!seen(kind))
      c.fail("study.schema.109",
             "this stage needs a \"" + kind + "\" stage before it (" + what + "); add one earlier in \"stages\"");
  };
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const SchemaCursor c = stages.at(i);
    if (!c.is_object()) c.fail("study.schema.103", "a stage is an object {\"kind\": ...}");
    const SchemaCursor kc = c.at("kind");
    const std::string kind = kc.text();
    if (std::find(stage_kinds().begin(), stage_kinds().end(), kind) == stage_kinds().end()) {
      std::string list;
      for (const auto& k : stage_kinds()) list += (list.empty() ? "" : ", ") + k;
      kc.fail("study.schema.107", "unknown stage kind \"" + kind + "\"; stages are " + list);
    }
    if (seen(kind)) kc.fail("study.schema.106", "a second \"" + kind + "\" stage; each kind runs at most once");
    StageSpec spec{kind, c.pointer(), ScreeningOptions{}, c.json()};
    if (kind == "screening") {
      spec.options = read_screening(c, s);
    } else if (kind == "path") {
      need(c, "screening", "its direction comes from the screening fit");
      spec.options = read_path(c, s);
    } else if (kind == "surface") {
      const SurfaceOptions o = read_surface(c, s);
      if (o.factors.empty()) need(c, "screening", "or name its \"factors\"");
      spec.options = o;
    } else if (kind == "optimum") {
      need(c, "surface", "it optimises the surface's model");
      if (std::none_of(s.responses.begin(), s.responses.end(),
                       [](const StudyResponse& r) { return r.goal != doe::Goal::none; }))
        c.fail("study.schema.102", "an optimum needs a goal: give a response \"goal\" and \"target\"");
      spec.options = read_optimum(c, s);
    } else if (kind == "verification") {
      const VerificationOptions o = read_verification(c, s);
      if (o.at == "optimum") need(c, "optimum", "it verifies the optimum");
      if (o.at == "least_squares") need(c, "least_squares", "it verifies the least-squares estimate");
      if (o.at.empty() && o.point.empty() && !seen("optimum") && !seen("least_squares"))
        c.fail("study.schema.109",
               "this stage needs an \"optimum\" or \"least_squares\" stage before it (or a \"point\" to verify)");
      spec.options = o;
    } else {
      const LeastSquaresOptions o = read_least_squares(c, s);
      if (o.start == "optimum") need(c, "optimum", "it starts from the optimum");
      spec.options = o;
    }
    out.push_back(std::move(spec));
  }
  if (out.empty()) stages.fail("study.schema.104", "list at least one stage, e.g. [{\"kind\": \"screening\"}]");
  return out;
}

}  // namespace ricecal::calibration
