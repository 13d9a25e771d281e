// `ricecal design`: a design matrix (Plackett–Burman, Box–Behnken, central composite,
// full or fractional factorial) as CSV or JSON, in coded or actual units, in standard
// order or in a run order randomised from a seed. The JSON form carries "runs" ready to
// paste into an analyze-file.
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "calibration/analysis/atomic_write.hpp"
#include "calibration/analysis/printed_value.hpp"
#include "calibration/error.hpp"
#include "doe/box_behnken.hpp"
#include "doe/central_composite.hpp"
#include "doe/error.hpp"
#include "doe/factorial.hpp"
#include "doe/plackett_burman.hpp"
#include "doe/run_order.hpp"
#include "verb.hpp"

namespace ricecal::cli {

namespace {
doe::Coding parse_factor(const std::string& text) {
  // NAME:LOW:HIGH[:UNIT]
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string p;
  while (std::getline(ss, p, ':')) parts.push_back(p);
  if (parts.size() < 3 || parts.size() > 4 || parts[0].empty())
    throw calibration::Error("design.input.501", "--factor " + text,
                             "write NAME:LOW:HIGH or NAME:LOW:HIGH:UNIT, e.g. x1:0.3:0.8:mm");
  auto number = [&](const std::string& s, const char* what) {
    auto v = calibration::parse_printed(s);
    if (!v || v->kind != calibration::PrintedValue::Kind::exact)
      throw calibration::Error("design.input.501", "--factor " + text,
                               std::string(what) + " \"" + s + "\" is not a finite number");
    return v->value;
  };
  const double low = number(parts[1], "low"), high = number(parts[2], "high");
  if (!(high > low))
    throw calibration::Error("design.input.501", "--factor " + text,
                             "high " + parts[2] + " must be greater than low " + parts[1]);
  return doe::coding_from_range(parts[0], parts.size() == 4 ? parts[3] : "", low, high);
}
}  // namespace

void add_design_verb(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand("design", "Make a design matrix: pb, bbd, ccd, factorial or fractional (CSV or JSON)");
  struct Args {
    std::string type;
    std::vector<std::string> factors;
    std::size_t runs = 12;
    std::size_t centre = 0;
    std::vector<std::string> generators;
    std::string alpha = "rotatable";
    long long seed = -1;
    std::string format = "csv";
    std::string units = "actual";
    std::string output;
  };
  auto args = std::make_shared<Args>();
  sub->add_option("-t,--type", args->type, "pb | bbd | ccd | factorial | fractional")
      ->required()
      ->check(CLI::IsMember({"pb", "bbd", "ccd", "factorial", "fractional"}));
  sub->add_option("-f,--factor", args->factors, "NAME:LOW:HIGH[:UNIT], once per factor, in order")->required();
  sub->add_option("--runs", args->runs, "Plackett-Burman run count: 12, 20 or 24 (default 12)");
  auto* centre = sub->add_option("-c,--centre", args->centre, "centre points (default: bbd 5, ccd 6, others 0)");
  sub->add_option("-g,--generator", args->generators,
                  "fractional factorial generator, e.g. D=ABC (once per added factor)");
  sub->add_option("--alpha", args->alpha,
                  "ccd axial distance: face, rotatable, orthogonal, or a number (default rotatable)");
  sub->add_option("--seed", args->seed, "randomise the run order with this seed >= 0 (default: standard order)")
      ->check(CLI::Validator(
          [](std::string& v) {
            return !v.empty() && v[0] == '-' ? std::string("the seed must be >= 0") : std::string();
          },
          "SEED >= 0"));
  sub->add_option("--format", args->format, "csv or json (default csv)")->check(CLI::IsMember({"csv", "json"}));
  sub->add_option("--units", args->units, "coded or actual (default actual)")
      ->check(CLI::IsMember({"coded", "actual"}));
  sub->add_option("-o,--output", args->output, "write to this file (atomically) instead of stdout");
  sub->callback([args, centre, &exit_code] {
    std::vector<doe::Coding> coding;
    for (const auto& f : args->factors) coding.push_back(parse_factor(f));
    const bool given = centre->count() > 0;
    doe::Design d;
    try {
      if (args->type == "pb")
        d = doe::plackett_burman(coding, args->runs, given ? args->centre : 0);
      else if (args->type == "bbd")
        d = doe::box_behnken(coding, given ? args->centre : 5);
      else if (args->type == "factorial")
        d = doe::full_factorial(coding, given ? args->centre : 0);
      else if (args->type == "fractional")
        d = doe::fractional_factorial(coding, args->generators, given ? args->centre : 0);
      else {
        doe::CentralCompositeOptions o;
        if (given) o.centre_points = args->centre;
        if (args->alpha == "face")
          o.alpha = doe::CcdAlpha::face_centred;
        else if (args->alpha == "rotatable")
          o.alpha = doe::CcdAlpha::rotatable;
        else if (args->alpha == "orthogonal")
          o.alpha = doe::CcdAlpha::orthogonal;
        else {
          auto v = calibration::parse_printed(args->alpha);
          if (!v || v->kind != calibration::PrintedValue::Kind::exact || !(v->value > 0))
            throw calibration::Error(
                "design.input.501", "--alpha",
                "\"" + args->alpha + "\" must be face, rotatable, orthogonal or a positive number");
          o.alpha = doe::CcdAlpha::custom;
          o.custom_alpha = v->value;
        }
        o.generators = args->generators;
        d = doe::central_composite(coding, o);
      }
      if (args->seed >= 0) d = doe::randomise(d, static_cast<std::uint64_t>(args->seed));
    } catch (const doe::Error& e) {
      throw calibration::Error("design.input.501", "--type " + args->type, e.what());
    }
    const bool coded = args->units == "coded";
    const Eigen::MatrixXd m = coded ? d.coded : d.actual();
    std::vector<std::size_t> order(d.runs());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = d.run_order.empty() ? i : d.run_order[i];
    std::ostringstream out;
    if (args->format == "csv") {
      out << "run,std";
      for (const auto& c : d.coding) out << "," << c.name;
      out << "\n";
      for (std::size_t i = 0; i < order.size(); ++i) {
        out << (i + 1) << "," << d.std_order[order[i]];
        for (Eigen::Index j = 0; j < m.cols(); ++j)
          out << "," << calibration::shortest_text(m(static_cast<Eigen::Index>(order[i]), j));
        out << "\n";
      }
    } else {
      nlohmann::ordered_json j;
      j["format"] = "ricecal-design/1";
      j["kind"] = d.kind;
      nlohmann::ordered_json fs = nlohmann::ordered_json::array();
      for (const auto& c : d.coding)
        fs.push_back({{"name", c.name}, {"unit", c.unit}, {"low", c.low()}, {"high", c.high()}});
      j["factors"] = fs;
      nlohmann::ordered_json levels = nlohmann::ordered_json::array(), std_order = nlohmann::ordered_json::array();
      for (std::size_t i : order) {
        nlohmann::ordered_json row = nlohmann::ordered_json::array();
        for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(static_cast<Eigen::Index>(i), c));
        levels.push_back(row);
        std_order.push_back(d.std_order[i]);
      }
      j["runs"] = {{"units", args->units}, {"levels", levels}};
      j["std_order"] = std_order;
      if (args->seed >= 0) j["seed"] = args->seed;
      j["centre_points"] = d.centre_points;
      j["notes"] = d.notes;
      out << j.dump(1) << "\n";
    }
    if (args->output.empty())
      std::cout << out.str();
    else
      calibration::write_file_atomically(args->output, out.str());
    exit_code = kOk;
  });
}

}  // namespace ricecal::cli
