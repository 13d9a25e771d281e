// Reading the "printed" section of an analyze-file (see analyze_file.hpp).
#include "calibration/analysis/analyze_file.hpp"
#include "calibration/analysis/detail/json_cursor.hpp"
#include "calibration/error.hpp"

namespace ricecal::calibration {

using detail::JsonCursor;

namespace {

std::optional<PrintedValue> cell(const JsonCursor& c) {
  if (c.is_null()) return std::nullopt;
  if (c.json().is_string()) {
    const std::string s = c.text();
    if (s == "/" || s == "-" || s.empty()) return std::nullopt;
    auto p = parse_printed(s);
    if (!p) {
      c.number();  // "NaN"/"Inf" → analyze.schema.105
      c.fail("analyze.schema.103", "\"" + s + "\" is not a printed number or bound such as \"<0.0001\"");
    }
    return p;
  }
  return printed_from_double(c.number());
}

PrintedValue required_cell(const JsonCursor& c) {
  auto p = cell(c);
  if (!p) c.fail("analyze.schema.103", "expected a printed number, found null");
  return *p;
}

Measured measured(const JsonCursor& c) {
  c.require_object({"mean", "sd", "n", "source"});
  Measured m;
  m.mean = c.at("mean").number();
  if (auto s = c.find("sd")) m.sd = s->number();
  if (auto n = c.find("n")) m.n = static_cast<int>(n->integer(1, 1'000'000));
  if (auto s = c.find("source")) m.source = s->text();
  return m;
}

void entries(const JsonCursor& c, PrintedBlock& b) {
  if (!c.json().is_object()) c.fail("analyze.schema.103", "expected an object of printed values");
  for (auto it = c.json().begin(); it != c.json().end(); ++it) {
    const JsonCursor e = c.at(it.key());
    b.entries.push_back({it.key(), required_cell(e), e.pointer()});
  }
}

const char* const kFitStatistics[] = {"std_dev", "mean",  "cv_pct",        "r", "r2", "adj_r2",
                                      "pred_r2", "press", "adeq_precision"};

}  // namespace

void read_printed_blocks(const JsonCursor& c, AnalyzeFile& f) {
  for (std::size_t i = 0; i < c.size(); ++i) {
    const JsonCursor bc = c.at(i);
    if (!bc.json().is_object()) bc.fail("analyze.schema.103", "expected a printed block (an object)");
    const std::string kind = bc.at("kind").text();
    PrintedBlock b;
    b.pointer = bc.pointer();
    if (kind == "anova") {
      b.kind = PrintedBlock::Kind::anova;
      bc.require_object({"kind", "source", "response", "model", "rows"});
    } else if (kind == "fit") {
      b.kind = PrintedBlock::Kind::fit;
      bc.require_object({"kind", "source", "response", "model", "values"});
    } else if (kind == "coefficients") {
      b.kind = PrintedBlock::Kind::coefficients;
      bc.require_object({"kind", "source", "response", "model", "units", "terms"});
    } else if (kind == "optimum") {
      b.kind = PrintedBlock::Kind::optimum;
      b.reduced = true;
      bc.require_object({"kind", "source", "response", "model", "settings", "predicted", "verification"});
    } else if (kind == "path") {
      b.kind = PrintedBlock::Kind::path;
      bc.require_object(
          {"kind", "source", "response", "factors", "steps", "values", "target", "measured", "chosen_step"});
    } else {
      bc.at("kind").fail("analyze.schema.104",
                         "\"" + kind + "\" must be one of anova, fit, coefficients, optimum, path");
    }
    b.source = bc.at("source").text();
    b.response = bc.at("response").text();
    if (f.response_index(b.response) == f.responses.size())
      bc.at("response").fail("analyze.schema.107", "no response called \"" + b.response + "\"");
    if (auto m = bc.find("model")) {
      const std::string which = m->text();
      if (which != "full" && which != "reduced")
        m->fail("analyze.schema.104", "\"" + which + "\" must be \"full\" or \"reduced\" (after elimination)");
      b.reduced = which == "reduced";
    }

    switch (b.kind) {
      case PrintedBlock::Kind::anova: {
        const JsonCursor rows = bc.at("rows");
        if (!rows.json().is_object()) rows.fail("analyze.schema.103", "expected an object {label: [SS, df, MS, F, p]}");
        for (auto it = rows.json().begin(); it != rows.json().end(); ++it) {
          const JsonCursor rc = rows.at(it.key());
          if (rc.size() > 5) rc.fail("analyze.schema.106", "a row has at most 5 cells: SS, df, MS, F, p");
          PrintedBlock::Row row;
          row.label = it.key();
          row.pointer = rc.pointer();
          for (std::size_t k = 0; k < rc.size(); ++k) row.cells[k] = cell(rc.at(k));
          b.rows.push_back(std::move(row));
        }
        break;
      }
      case PrintedBlock::Kind::fit: {
        entries(bc.at("values"), b);
        for (const auto& e : b.entries) {
          bool known = false;
          for (const char* s : kFitStatistics) known = known || e.key == s;
          if (!known)
            throw Error("analyze.schema.107", e.pointer,
                        "unknown statistic \"" + e.key +
                            "\"; known: std_dev, mean, cv_pct, r, r2, adj_r2, pred_r2, "
                            "press, adeq_precision");
        }
        break;
      }
      case PrintedBlock::Kind::coefficients: {
        const std::string units = bc.at("units").text();
        if (units != "coded" && units != "actual")
          bc.at("units").fail("analyze.schema.104", "\"" + units + "\" must be \"coded\" or \"actual\"");
        b.actual_units = units == "actual";
        entries(bc.at("terms"), b);
        break;
      }
      case PrintedBlock::Kind::optimum: {
        entries(bc.at("settings"), b);
        for (const auto& e : b.entries)
          if (f.factor_index(e.key) == f.factors.size())
            throw Error("analyze.schema.107", e.pointer, "no factor called \"" + e.key + "\"");
        if (auto p = bc.find("predicted")) b.predicted = cell(*p);
        if (auto v = bc.find("verification")) {
          v->require_object({"values", "mean", "rel_error_pct"});
          if (auto vs = v->find("values")) b.verification = vs->numbers();
          if (auto m = v->find("mean")) b.verification_mean = cell(*m);
          if (auto r = v->find("rel_error_pct")) b.rel_error_pct = cell(*r);
        }
        break;
      }
      case PrintedBlock::Kind::path: {
        const JsonCursor fc = bc.at("factors");
        for (std::size_t k = 0; k < fc.size(); ++k) {
          const std::string n = fc.at(k).text();
          if (f.factor_index(n) == f.factors.size())
            fc.at(k).fail("analyze.schema.107", "no factor called \"" + n + "\"");
          b.factors.push_back(n);
        }
        const JsonCursor sc = bc.at("steps");
        for (std::size_t s = 0; s < sc.size(); ++s) {
          const JsonCursor row = sc.at(s);
          if (row.size() != b.factors.size())
            row.fail("analyze.schema.106", std::to_string(row.size()) + " settings for " +
                                               std::to_string(b.factors.size()) + " path factors");
          std::vector<PrintedValue> step;
          for (std::size_t k = 0; k < row.size(); ++k) step.push_back(required_cell(row.at(k)));
          b.steps.push_back(std::move(step));
        }
        if (auto v = bc.find("values")) {
          b.values = v->numbers();
          if (b.values.size() != b.steps.size())
            v->fail("analyze.schema.106",
                    std::to_string(b.values.size()) + " values for " + std::to_string(b.steps.size()) + " steps");
        }
        if (auto t = bc.find("target")) b.target = t->number();
        if (auto m = bc.find("measured")) b.measured = measured(*m);
        if (auto cs = bc.find("chosen_step")) {
          b.chosen_step = static_cast<int>(cs->integer(1, static_cast<long long>(b.steps.size())));
        }
        break;
      }
    }
    f.printed.push_back(std::move(b));
  }
}

}  // namespace ricecal::calibration
