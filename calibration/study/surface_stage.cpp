// Surface: a Box-Behnken (or central composite) design on the significant
// factors, centred at the path step nearest the target with ±1 = its
// neighbours (the article's Tables 7 and 13); the other factors stay at their
// held values (path factors outside the surface at the chosen step). The
// quadratic fit with backward elimination is calibration/analysis's. When the
// target lies outside what the fitted surface reaches inside its region, the
// record says so with the reachable range and the region moves (along the
// path, or toward the boundary point nearest the target), at most
// max_extensions times; a target still out of reach is an error unless
// on_unreachable = "continue", and then every later stage is flagged.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "calibration/analysis/printed_value.hpp"
#include "calibration/analysis/result_json.hpp"
#include "calibration/error.hpp"
#include "calibration/study/design_runs.hpp"
#include "calibration/study/reachability.hpp"
#include "calibration/study/stages.hpp"
#include "doe/box_behnken.hpp"
#include "doe/central_composite.hpp"

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;

namespace {

constexpr int kMaxJump = 4;  // path steps a region moves at most at once

std::string short_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

doe::Design surface_design(const SurfaceOptions& o, const std::string& design, std::vector<doe::Coding> coding,
                           const std::string& where) {
  try {
    if (design == "box_behnken")
      return doe::box_behnken(std::move(coding), static_cast<std::size_t>(o.centre_points < 0 ? 5 : o.centre_points));
    doe::CentralCompositeOptions c;
    c.centre_points = static_cast<std::size_t>(o.centre_points < 0 ? 6 : o.centre_points);
    if (o.ccd_alpha == "face")
      c.alpha = doe::CcdAlpha::face_centred;
    else if (o.ccd_alpha == "orthogonal")
      c.alpha = doe::CcdAlpha::orthogonal;
    else if (o.ccd_alpha != "rotatable")
      c.alpha = doe::CcdAlpha::custom, c.custom_alpha = std::stod(o.ccd_alpha);
    return doe::central_composite(std::move(coding), c);
  } catch (const std::exception& e) {
    throw Error("study.stage.302", where, std::string("the surface design cannot be built: ") + e.what());
  }
}

}  // namespace

void run_surface(const StageSpec& spec, StudyContext& ctx, StudyState& state) {
  const auto& o = std::get<SurfaceOptions>(spec.options);
  const Study& s = ctx.study();
  SurfaceOutcome out;
  const std::optional<PathOutcome>& path = state.path;
  const std::optional<ScreeningOutcome>& scr = state.screening;
  if (!o.factors.empty())
    for (const auto& n : o.factors) out.factors.push_back(s.factor_index(n));
  else if (path)
    out.factors = path->factors;
  else
    out.factors = scr->significant;
  const std::size_t k = out.factors.size();
  std::string design = o.design;
  if (design == "box_behnken" && (k < 3 || k > 7)) {
    if (spec.given.contains("design") || k < 2)
      throw Error("study.stage.302", spec.pointer,
                  "a Box-Behnken design needs 3 to 7 factors and the surface has " + std::to_string(k) +
                      (k < 2 ? "; a response surface needs at least 2 (raise the screening's max_significant or name "
                               "the surface's \"factors\")"
                             : "; use \"design\": \"central_composite\""));
    design = "central_composite";
    state.notes.push_back("surface: " + std::to_string(k) +
                          " factors, so a central composite design (Box-Behnken needs 3 to 7)");
  }
  const std::size_t q = goal_response(s, o.response);
  const StudyResponse& resp = s.responses[q];
  const bool has_target = resp.goal == doe::Goal::target || resp.goal == doe::Goal::in_range;
  const double target = resp.goal == doe::Goal::in_range ? 0.5 * (*resp.low + *resp.high) : resp.target.value_or(0);
  const double tolerance = resp.goal == doe::Goal::in_range ? 0.5 * (*resp.high - *resp.low) : 0.0;

  // Scaled centre and half-range of every surface factor; the base point of the rest.
  std::vector<double> centre(k), half(k);
  int step = path ? o.centre_step.value_or(path->chosen) : 0;
  auto path_index = [&](std::size_t f) -> long {
    if (!path) return -1;
    auto it = std::find(path->factors.begin(), path->factors.end(), f);
    return it == path->factors.end() ? -1 : it - path->factors.begin();
  };
  auto scaled_on_path = [&](std::size_t f, int st) {
    const long m = path_index(f);
    return scr->coding[f].to_actual(path->origin(m) + static_cast<double>(st) * path->delta(m));
  };
  auto place = [&](int st) {
    out.base.clear();
    for (const auto& f : s.factors) out.base.push_back(f.held());
    if (path)
      for (std::size_t f : path->factors) out.base[f] = s.factors[f].unscale(scaled_on_path(f, st));
    for (std::size_t j = 0; j < k; ++j) {
      const std::size_t f = out.factors[j];
      const StudyFactor& fac = s.factors[f];
      const auto reg = o.region.find(fac.name);
      if (reg != o.region.end()) {
        centre[j] = 0.5 * (fac.scale(reg->second.first) + fac.scale(reg->second.second));
        half[j] = 0.5 * (fac.scale(reg->second.second) - fac.scale(reg->second.first));
      } else if (path_index(f) >= 0) {
        const double h0 = scr->coding[f].half_range;
        centre[j] = scaled_on_path(f, st);
        half[j] = std::max(std::abs(path->delta(path_index(f))) * h0, o.min_half_range * h0);
      } else {
        centre[j] = 0.5 * (fac.scale(fac.low) + fac.scale(fac.high));
        half[j] = 0.5 * (fac.scale(fac.high) - fac.scale(fac.low));
      }
    }
  };
  place(step);
  // Whether the path step's point lies inside every path factor's physical limits.
  auto centre_inside = [&](int st, std::string& why) {
    for (std::size_t f : path->factors) {
      const StudyFactor& fac = s.factors[f];
      const double v = fac.unscale(scaled_on_path(f, st));
      if (v <= fac.limit_low || v >= fac.limit_high || !std::isfinite(v)) {
        why = fac.name + " would be " + short_number(v) + (fac.unit.empty() ? "" : " " + fac.unit) + " at path step " +
              std::to_string(st) + ", outside its limits [" + short_number(fac.limit_low) + ", " +
              short_number(fac.limit_high) + "]";
        return false;
      }
    }
    return true;
  };

  // How far the design reaches in coded units (a central composite's axial points lie at ±α).
  const double extent = surface_design(o, design, doe::default_coding(k), spec.pointer).coded.cwiseAbs().maxCoeff();
  Json attempts = Json::array();
  Analysis analysis;
  AnalyzeFile file;
  std::vector<doe::Coding> coding;
  for (int extension = 0;; ++extension) {
    // Keep the region inside the physical limits (shrink the half-range where needed).
    coding.clear();
    for (std::size_t j = 0; j < k; ++j) {
      const StudyFactor& f = s.factors[out.factors[j]];
      double h = half[j];
      const double lo_room = f.log ? INFINITY : centre[j] - f.scale(f.limit_low);
      const double hi_room = std::isfinite(f.limit_high) ? f.scale(f.limit_high) - centre[j] : INFINITY;
      if (std::min(lo_room, hi_room) <= 0)
        throw Error("study.stage.301", (resp.target_pointer.empty() ? resp.pointer : resp.target_pointer),
                    "the surface region would be centred outside the limits of " + f.name + "; the target " +
                        shortest_text(target) + " is not reachable inside the factors' physical limits");
      if (h * extent >= std::min(lo_room, hi_room)) {
        h = 0.999 * std::min(lo_room, hi_room) / extent;
        state.notes.push_back("surface: the half-range of " + f.name + " is shrunk to stay inside its limits");
      }
      coding.push_back(factor_coding_scaled(f, centre[j], h));
    }
    const doe::Design d = surface_design(o, design, coding, spec.pointer);
    std::vector<std::vector<double>> points;
    for (std::size_t i = 0; i < d.runs(); ++i)
      points.push_back(point_from_coded(s, out.base, out.factors, coding, d.coded.row(static_cast<Eigen::Index>(i))));
    const Evaluation runs = ctx.evaluate(points, design_seeds(s, d.coded), "surface");
    file = analysis_file(s, "surface fit", out.factors, coding, d.coded, runs, o.model, o.eliminate, o.alpha_out, 0.95);
    analysis = timed_analysis(ctx, file, spec.pointer);

    const auto t0 = std::chrono::steady_clock::now();
    const ReachableRange rr = reachable_range(analysis.responses[q].final_fit(), target);
    ctx.timing().statistics += seconds_since(t0);
    const bool reached = !has_target || rr.contains(target, tolerance + 1e-9 * std::abs(target));
    Json region = Json::object();
    for (std::size_t j = 0; j < k; ++j) {
      const StudyFactor& f = s.factors[out.factors[j]];
      region[f.name] = {f.unscale(coding[j].low()), f.unscale(coding[j].high())};
    }
    Json attempt;
    attempt["extension"] = extension;
    attempt["design"] = {{"kind", d.kind}, {"runs", d.runs()}, {"centre_points", d.centre_points}, {"notes", d.notes}};
    if (path) attempt["path_step"] = step;
    attempt["region"] = region;
    attempt["held"] = point_json(s, out.base);
    attempt["reachable"] = {{"response", resp.name}, {"low", rr.low}, {"high", rr.high}, {"reached", reached}};
    attempt["table"] = design_table(s, out.factors, d.coded, runs, analysis);
    attempt["analysis"] = result_json(file, analysis);
    attempts.push_back(attempt);
    Json finding = {{"stage", "surface"},
                    {"extension", extension},
                    {"reached", reached},
                    {"response", resp.name},
                    {"target", has_target ? Json(target) : Json(nullptr)},
                    {"range", {rr.low, rr.high}},
                    {"region", region}};
    if (reached) {
      state.reachability.push_back(finding);
      break;
    }
    const std::string range_text = "the surface reaches [" + short_number(rr.low) + ", " + short_number(rr.high) + "]" +
                                   (resp.unit.empty() ? "" : " " + resp.unit) + " inside its region, not the target " +
                                   short_number(target);
    // Out of reach and no move left: an error naming the target, or (on_unreachable "continue") a flagged surface.
    auto give_up = [&](const std::string& why) {
      finding["why"] = range_text + "; " + why;
      state.reachability.push_back(finding);
      if (o.on_unreachable == "error") {
        Json names = Json::array();
        for (std::size_t f : out.factors) names.push_back(s.factors[f].name);
        state.stages.push_back({{"kind", "surface"},
                                {"pointer", spec.pointer},
                                {"response", resp.name},
                                {"factors", names},
                                {"reached", false},
                                {"attempts", attempts}});
        throw Error("study.stage.301", (resp.target_pointer.empty() ? resp.pointer : resp.target_pointer),
                    range_text + "; " + why +
                        ". Widen the factors' ranges or limits, allow more \"max_extensions\", or set "
                        "\"on_unreachable\": \"continue\" for a flagged boundary optimum");
      }
      out.reached = false;
      state.notes.push_back("surface: " + range_text +
                            "; the optimum below lies on the region's boundary and is NOT a calibration");
    };
    if (o.extend == "none") {
      give_up("the region does not move (extend: none)");
      break;
    }
    if (extension >= o.max_extensions) {
      give_up("the region has moved " + std::to_string(extension) + " times (max_extensions)");
      break;
    }
    // Move the region toward the target.
    if (o.extend == "path" && path) {
      Eigen::VectorXd along = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(k));
      for (std::size_t j = 0; j < k; ++j)
        if (path_index(out.factors[j]) >= 0)
          along(static_cast<Eigen::Index>(j)) = std::clamp(
              path->delta(path_index(out.factors[j])) * scr->coding[out.factors[j]].half_range / coding[j].half_range,
              -1.0, 1.0);
      const doe::Fit& fit = analysis.responses[q].final_fit();
      const double up = fit.predict(along), down = fit.predict(-along), here = fit.predict(along * 0.0);
      const int dir = std::abs(up - target) <= std::abs(down - target) ? 1 : -1;
      // As many steps as a straight line through the surface's slope along the path needs
      // (at least one, at most kMaxJump: a quadratic extrapolates badly), and no further than
      // the factors' physical limits allow.
      const double slope = 0.5 * std::abs(up - down);
      int jump = slope > 0 ? std::clamp(static_cast<int>(std::ceil(std::abs(target - here) / slope)), 1, kMaxJump) : 1;
      std::string blocked;
      while (jump > 0 && !centre_inside(step + dir * jump, blocked)) --jump;
      if (jump == 0) {
        give_up("the region cannot move further along the path: " + blocked);
        break;
      }
      step += dir * jump;
      finding["why"] = range_text + "; the region moves " + std::to_string(jump) + " path step" +
                       (jump > 1 ? "s" : "") + " to step " + std::to_string(step);
      place(step);
    } else {
      for (std::size_t j = 0; j < k; ++j) centre[j] += coding[j].half_range * rr.nearest(static_cast<Eigen::Index>(j));
      finding["why"] = range_text + "; the region moves to the boundary point nearest the target";
    }
    state.reachability.push_back(finding);
  }

  Json rec;
  rec["kind"] = "surface";
  rec["pointer"] = spec.pointer;
  rec["response"] = resp.name;
  Json names = Json::array();
  for (std::size_t f : out.factors) names.push_back(s.factors[f].name);
  rec["factors"] = names;
  rec["reached"] = out.reached;
  rec["attempts"] = attempts;
  state.stages.push_back(rec);
  out.coding = coding;
  out.file = file;
  out.analysis = std::move(analysis);
  state.surface = std::move(out);
}

}  // namespace ricecal::calibration
