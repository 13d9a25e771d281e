// Reads and validates a study file (format documented in README.md, "Studies").
#include <cmath>
#include <set>

#include "base/json_text.hpp"
#include "base/name_rules.hpp"
#include "calibration/analysis/printed_value.hpp"
#include "calibration/error.hpp"
#include "calibration/study/detail/schema_cursor.hpp"
#include "calibration/study/stage_reader.hpp"
#include "calibration/study/study.hpp"
#include "calibration/study/units.hpp"

namespace ricecal::calibration {

using detail::SchemaCursor;

double StudyFactor::scale(double actual) const { return log ? std::log10(actual) : actual; }
double StudyFactor::unscale(double scaled) const { return log ? std::pow(10.0, scaled) : scaled; }
double StudyFactor::centre() const { return unscale(0.5 * (scale(low) + scale(high))); }

std::size_t Study::factor_index(const std::string& name) const {
  for (std::size_t i = 0; i < factors.size(); ++i)
    if (factors[i].name == name) return i;
  return factors.size();
}
std::size_t Study::response_index(const std::string& name) const {
  for (std::size_t i = 0; i < responses.size(); ++i)
    if (responses[i].name == name) return i;
  return responses.size();
}
std::size_t Study::test_index(const std::string& name) const {
  for (std::size_t i = 0; i < tests.size(); ++i)
    if (tests[i].name == name) return i;
  return tests.size();
}

namespace {

// "note" keys are comments: sims ignores them, and they must not change a run's store key.
void strip_notes(nlohmann::json& j) {
  if (j.is_object()) {
    j.erase("note");
    for (auto& [k, v] : j.items()) strip_notes(v);
  } else if (j.is_array()) {
    for (auto& v : j) strip_notes(v);
  }
}

StudyTest read_test(const SchemaCursor& c, const std::filesystem::path& folder, bool single) {
  StudyTest t;
  t.pointer = c.pointer();
  if (!c.is_object()) c.fail("study.schema.103", "a simulator is an object: {\"test\": NAME, \"settings_file\": PATH}");
  if (c.has("test")) {
    c.require_object({"name", "test", "settings", "settings_file", "note"});
    t.spec = {{"test", c.at("test").text()}};
  } else if (c.has("command") || c.has("analytic")) {
    t.spec = c.json();
    for (const char* k : {"name", "settings", "settings_file", "note"}) t.spec.erase(k);
  } else {
    c.fail("study.schema.102",
           "a simulator names a built-in \"test\" (`ricecal sim --list`), an external \"command\" or an \"analytic\" "
           "function");
  }
  if (auto n = c.find("name")) {
    t.name = n->text();
    if (const std::string p = ricecal::name_problem(t.name); !p.empty())
      n->fail("study.schema.104", "a test name is an identifier: " + p);
  } else {
    t.name = c.has("test") ? c.at("test").text() : c.has("analytic") ? "analytic" : "command";
    if (!single && !c.has("test")) c.fail("study.schema.102", "with several simulators each needs a \"name\"");
  }
  if (c.has("settings") && c.has("settings_file"))
    c.at("settings_file").fail("study.schema.104", "give \"settings\" or \"settings_file\", not both");
  if (auto s = c.find("settings")) {
    if (!s->is_object()) s->fail("study.schema.103", "settings are an object (a settings file's content)");
    t.settings = s->json();
  } else if (auto f = c.find("settings_file")) {
    t.settings_file = f->text();
    const std::filesystem::path p = folder / t.settings_file;
    t.settings = parse_json(read_text_file(p.string(), "study.io.100"), p.string(), "study.json.100");
    if (!t.settings.is_object()) f->fail("study.schema.103", p.string() + " does not hold a JSON object");
  } else {
    t.settings = nlohmann::json::object();
  }
  strip_notes(t.settings);
  return t;
}

StudyFactor read_factor(const SchemaCursor& c) {
  c.require_object({"name", "label", "unit", "low", "high", "scale", "setting", "settings", "to_setting", "limits",
                    "hold", "article", "note"});
  StudyFactor f;
  f.pointer = c.pointer();
  f.name = c.at("name").text();
  if (const std::string p = ricecal::name_problem(f.name); !p.empty()) c.at("name").fail("study.schema.104", p);
  f.label = c.text_or("label", "");
  f.unit = c.text_or("unit", "");
  f.low = c.at("low").number();
  f.high = c.at("high").number();
  if (!(f.low < f.high))
    c.at("high").fail("study.schema.104", shortest_text(f.high) + " must be greater than low " + shortest_text(f.low));
  if (auto s = c.find("scale")) f.log = s->one_of({"linear", "log"}) == "log";
  if (f.log && !(f.low > 0))
    c.at("low").fail("study.schema.104",
                     "a \"log\" factor needs low > 0 (it is coded in log10); got " + shortest_text(f.low));
  if (c.has("setting") && c.has("settings"))
    c.at("settings").fail("study.schema.104", "give \"setting\" (one pointer) or \"settings\" (a list), not both");
  if (auto s = c.find("setting")) {
    f.settings.push_back(s->text());
  } else if (auto l = c.find("settings")) {
    f.settings = l->texts();
    if (f.settings.empty()) l->fail("study.schema.104", "name at least one setting pointer");
  } else {
    c.fail("study.schema.102",
           "missing \"setting\": the JSON pointer of the setting this factor drives, e.g. "
           "\"/bonds/primary_stalks/kn_N_m3\"");
  }
  for (std::size_t i = 0; i < f.settings.size(); ++i)
    if (f.settings[i].empty() || f.settings[i][0] != '/') {
      const SchemaCursor at = c.has("setting") ? c.at("setting") : c.at("settings").at(i);
      at.fail("study.schema.104",
              "\"" + f.settings[i] +
                  "\" is not a JSON pointer; it starts with '/', e.g. \"/bonds/primary_stalks/kn_N_m3\"");
    }
  if (auto t = c.find("to_setting")) {
    f.to_setting = t->positive();
  } else if (auto m = si_multiplier(f.unit)) {
    f.to_setting = *m;
  } else {
    std::string list;
    for (const auto& u : known_units()) list += (list.empty() ? "" : " ") + u;
    c.at("unit").fail("study.schema.107", "unknown unit \"" + f.unit + "\" (known: " + list +
                                              "); or give \"to_setting\", the setting's value per unit of this factor");
  }
  if (f.log || f.low >= 0) f.limit_low = 0;
  if (auto l = c.find("limits")) {
    if (l->size() != 2) l->fail("study.schema.106", "limits are [min, max]");
    f.limit_low = l->at(std::size_t{0}).number();
    f.limit_high = l->at(std::size_t{1}).number();
    if (!(f.limit_low < f.limit_high)) l->fail("study.schema.104", "limits [min, max] need min < max");
    if (f.low < f.limit_low || f.high > f.limit_high)
      l->fail("study.schema.104",
              "the range [" + shortest_text(f.low) + ", " + shortest_text(f.high) + "] must lie inside the limits");
    if (f.log && f.limit_low < 0) l->fail("study.schema.104", "a \"log\" factor's limits must be >= 0");
  }
  if (auto h = c.find("hold")) {
    f.hold = h->number();
    if (*f.hold < f.limit_low || *f.hold > f.limit_high || (f.log && *f.hold <= 0))
      h->fail("study.schema.104", "the held value must lie inside the factor's limits");
  }
  if (auto a = c.find("article")) f.article = a->number();
  return f;
}

Measured read_measured(const SchemaCursor& c) {
  c.require_object({"mean", "sd", "n", "source"});
  Measured m;
  m.mean = c.at("mean").number();
  if (auto s = c.find("sd")) {
    m.sd = s->number();
    if (*m.sd < 0) s->fail("study.schema.104", "a standard deviation cannot be negative");
  }
  if (auto n = c.find("n")) m.n = static_cast<int>(n->integer(1, 1000000));
  m.source = c.text_or("source", "");
  return m;
}

StudyResponse read_response(const SchemaCursor& c, const Study& s) {
  c.require_object({"name", "key", "test", "label", "unit", "measured", "goal", "target", "low", "high", "weight",
                    "weight_lower", "weight_upper", "importance", "range", "note"});
  StudyResponse r;
  r.pointer = c.pointer();
  r.name = c.at("name").text();
  r.key = c.text_or("key", r.name);
  if (auto t = c.find("test")) {
    r.test = t->text();
    if (s.test_index(r.test) == s.tests.size()) {
      std::string names;
      for (const auto& x : s.tests) names += (names.empty() ? "" : ", ") + x.name;
      t->fail("study.schema.107", "no simulator is named \"" + r.test + "\"; the study has: " + names);
    }
  } else if (s.tests.size() == 1) {
    r.test = s.tests[0].name;
  } else {
    c.fail("study.schema.102", "with several simulators each response names its \"test\"");
  }
  r.label = c.text_or("label", "");
  r.unit = c.text_or("unit", "");
  if (auto m = c.find("measured")) r.measured = read_measured(*m);
  const std::string goal =
      c.has("goal")
          ? c.at("goal").one_of({"target", "maximize", "maximise", "minimize", "minimise", "in_range", "none"})
          : (c.has("target") || r.measured ? "target" : "none");
  r.goal = goal == "target"                           ? doe::Goal::target
           : goal == "maximize" || goal == "maximise" ? doe::Goal::maximize
           : goal == "minimize" || goal == "minimise" ? doe::Goal::minimize
           : goal == "in_range"                       ? doe::Goal::in_range
                                                      : doe::Goal::none;
  if (auto t = c.find("target")) r.target = t->number();
  if (auto l = c.find("low")) r.low = l->number();
  if (auto h = c.find("high")) r.high = h->number();
  if (r.goal == doe::Goal::target && !r.target) {
    if (!r.measured)
      c.fail("study.schema.102", "a \"target\" goal needs \"target\" or \"measured\" (its mean is the target)");
    r.target = r.measured->mean;
  }
  if (r.goal == doe::Goal::in_range && !(r.low && r.high))
    c.fail("study.schema.102", "an \"in_range\" goal needs \"low\" and \"high\"");
  if (r.low && r.high && !(*r.low < *r.high))
    c.at("high").fail("study.schema.104",
                      shortest_text(*r.high) + " must be greater than low " + shortest_text(*r.low));
  if (auto w = c.find("weight")) r.weight_lower = r.weight_upper = w->number();
  if (auto w = c.find("weight_lower")) r.weight_lower = w->number();
  if (auto w = c.find("weight_upper")) r.weight_upper = w->number();
  for (double w : {r.weight_lower, r.weight_upper})
    if (w < 0.1 || w > 10) c.fail("study.schema.104", "weights must be in [0.1, 10] (Design-Expert's range)");
  r.importance = static_cast<int>(c.integer_or("importance", 3, 1, 5));
  if (auto g = c.find("range")) {
    if (g->size() != 2) g->fail("study.schema.106", "range is [min, max], the values the response can take");
    r.range = {g->at(std::size_t{0}).number(), g->at(std::size_t{1}).number()};
    if (!(r.range->first < r.range->second)) g->fail("study.schema.104", "range [min, max] needs min < max");
  }
  if (r.target) {
    const SchemaCursor at = c.has("target") ? c.at("target") : c.at("measured").at("mean");
    r.target_pointer = at.pointer();
    if (r.range && (*r.target < r.range->first || *r.target > r.range->second))
      at.fail("study.schema.110", "target " + shortest_text(*r.target) + " lies outside the response's range [" +
                                      shortest_text(r.range->first) + ", " + shortest_text(r.range->second) +
                                      "]: no run can reach it");
    if ((r.low && *r.target < *r.low) || (r.high && *r.target > *r.high))
      at.fail("study.schema.110", "target " + shortest_text(*r.target) +
                                      " lies outside the goal's limits [low, high]; widen them or move the target");
  }
  return r;
}

// "effects": {NAME: {PARAMETER: number}}; names and ranges are checked against the
// simulator's effect catalog when the study context is built.
nlohmann::json read_effects(const SchemaCursor& c) {
  if (!c.is_object())
    c.fail("study.schema.103", "effects is an object {\"loading_rate\": {\"strength_per_decade\": 0.05}}");
  for (auto it = c.json().begin(); it != c.json().end(); ++it) {
    const SchemaCursor e = c.at(it.key());
    if (!e.is_object())
      e.fail("study.schema.103", "an effect's parameters are an object {PARAMETER: value} (`ricecal sim --effects`)");
    for (auto p = e.json().begin(); p != e.json().end(); ++p) (void)e.at(p.key()).number();
  }
  return c.json();
}

// Which of the study's simulators a measurements file's "test" names: a simulator's name,
// or the built-in test / analytic function it runs.
std::optional<std::size_t> test_for(const Study& s, const std::string& test) {
  for (std::size_t t = 0; t < s.tests.size(); ++t) {
    const auto& spec = s.tests[t].spec;
    if (s.tests[t].name == test) return t;
    for (const char* k : {"test", "analytic"})
      if (spec.is_object() && spec.contains(k) && spec[k].is_string() && spec[k].get<std::string>() == test) return t;
  }
  return std::nullopt;
}

void read_measurement_files(const SchemaCursor& c, Study& s) {
  std::vector<SchemaCursor> items;
  if (c.is_string()) {
    items.push_back(c);
  } else if (c.is_array()) {
    if (c.size() == 0) c.fail("study.schema.104", "name at least one measurements file, or leave \"measurements\" out");
    for (std::size_t i = 0; i < c.size(); ++i) items.push_back(c.at(i));
  } else {
    c.fail("study.schema.103", "measurements is a file (\"data.json\", \"data.csv\") or a list of files");
  }
  for (const SchemaCursor& i : items) {
    StudyMeasurements m;
    m.file = i.text();
    m.pointer = i.pointer();
    m.data = read_measurements((s.folder / m.file).string());
    const auto t = test_for(s, m.data.test);
    if (!t) {
      std::string names;
      for (const auto& x : s.tests) names += (names.empty() ? "" : ", ") + x.name;
      i.fail("study.schema.111", m.file + " measures test \"" + m.data.test +
                                     "\", which the study does not simulate (its simulators: " + names + ")");
    }
    m.test = *t;
    s.measurements.push_back(std::move(m));
  }
}

}  // namespace

Study parse_study(const nlohmann::json& json, const std::string& file, const std::filesystem::path& folder) {
  const SchemaCursor root(json, "");
  root.require_object({"format", "title", "description", "note", "simulator", "factors", "fixed", "seeds", "responses",
                       "stages", "measurements", "effects", "output"});
  const SchemaCursor format = root.at("format");
  if (format.text() != "ricecal-study/1")
    format.fail("study.schema.104",
                "\"" + format.text() + "\" is not a study; a study says \"format\": \"ricecal-study/1\"");
  Study s;
  s.file = file;
  s.folder = folder;
  s.source = json;
  s.title = root.text_or("title", "");
  s.description = root.text_or("description", "");
  const SchemaCursor sim = root.at("simulator");
  if (sim.is_array()) {
    if (sim.size() == 0) sim.fail("study.schema.104", "name at least one simulator");
    for (std::size_t i = 0; i < sim.size(); ++i) s.tests.push_back(read_test(sim.at(i), folder, false));
  } else {
    s.tests.push_back(read_test(sim, folder, true));
  }
  for (std::size_t i = 0; i < s.tests.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (s.tests[i].name == s.tests[j].name)
        sim.at(i).fail("study.schema.106",
                       "two simulators are named \"" + s.tests[i].name + "\"; give each a \"name\"");

  const SchemaCursor factors = root.at("factors");
  if (factors.size() == 0) factors.fail("study.schema.104", "a study calibrates at least one factor");
  for (std::size_t i = 0; i < factors.size(); ++i) {
    s.factors.push_back(read_factor(factors.at(i)));
    if (s.factor_index(s.factors.back().name) != i)
      factors.at(i).at("name").fail("study.schema.106", "a second factor named \"" + s.factors.back().name + "\"");
  }
  if (auto f = root.find("fixed")) {
    if (!f->is_object()) f->fail("study.schema.103", "fixed is an object {\"/json/pointer\": value}");
    for (auto it = f->json().begin(); it != f->json().end(); ++it)
      if (it.key().empty() || it.key()[0] != '/')
        f->at(it.key()).fail("study.schema.104", "\"" + it.key() + "\" is not a JSON pointer; it starts with '/'");
    s.fixed = f->json();
  }
  if (auto sd = root.find("seeds")) {
    sd->require_object({"base", "replicates", "note"});
    s.seeds.base = static_cast<std::uint64_t>(sd->integer_or("base", 1, 0, 1LL << 40));
    s.seeds.replicates = static_cast<int>(sd->integer_or("replicates", 1, 1, 100));
    s.seeds.replicates_given = sd->has("replicates");
  }
  const SchemaCursor responses = root.at("responses");
  if (responses.size() == 0) responses.fail("study.schema.104", "a study needs at least one response");
  for (std::size_t i = 0; i < responses.size(); ++i) {
    s.responses.push_back(read_response(responses.at(i), s));
    if (s.response_index(s.responses.back().name) != i)
      responses.at(i).at("name").fail("study.schema.106", "a second response named \"" + s.responses.back().name +
                                                              "\"; give one a \"key\" and another name");
  }
  if (auto e = root.find("effects")) s.effects = read_effects(*e);
  if (auto m = root.find("measurements")) read_measurement_files(*m, s);
  s.stages = read_stages(root.at("stages"), s);
  s.output = root.text_or("output", "");
  return s;
}

Study read_study(const std::filesystem::path& path) {
  const nlohmann::json j = parse_json(read_text_file(path.string(), "study.io.100"), path.string(), "study.json.100");
  return parse_study(j, path.string(), path.parent_path());
}

}  // namespace ricecal::calibration
