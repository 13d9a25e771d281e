// `ricecal sim TEST [SETTINGS.json] [--json]` runs one virtual lab test of
// sims/ (bending, tensile, shear, ...; `ricecal sim --list` names them) and
// prints its named responses. Without a settings file the test runs at the
// article's defaults (the ring-resolved bending run takes tens of minutes:
// any run longer than a few seconds shows its progress and an estimate of the
// time left on stderr). `ricecal sim derive-bonds` prints the bond-parameter
// derivation (Eqs 1-10 beside Table A7).
#include "verb.hpp"

#include "base/finite.hpp"
#include "base/json_text.hpp"
#include "sims/effects/effect.hpp"
#include "sims/error.hpp"
#include "sims/lab/virtual_test.hpp"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace ricecal::cli {
namespace {

nlohmann::json read_settings(const std::string& path) {
  if (path.empty()) return nlohmann::json::object();
  return ricecal::read_json_file(path, "sims.settings.100");
}

void print_list() {
  std::puts("Virtual tests (ricecal sim TEST [SETTINGS.json] [--json]; without a file: the article's defaults):");
  for (const auto& t : ricecal::sims::virtual_tests()) {
    std::printf("  %-18s %s%s\n", t.name, t.summary,
                t.runs ? "" : "  [settings and validation only; the run is not implemented yet]");
    if (t.block[0]) {
      std::printf("      settings block \"%s\":\n", t.block);
      for (const auto& f : t.fields()) std::printf("        %s\n", f.c_str());
    }
  }
  std::puts("Every test also reads these blocks (`ricecal sim TEST --defaults` prints every block with its values):");
  for (const auto& line : ricecal::sims::describe_common_settings()) std::printf("  %s\n", line.c_str());
}

// A run's progress on stderr, once it has lasted a few seconds: one line
// rewritten in place on a terminal, a plain line every 10 % (or minute)
// otherwise. Shown by the command line only; a run's settings never name it.
class ProgressLine {
 public:
  explicit ProgressLine(std::string test) : test_(std::move(test)), tty_(isatty(fileno(stderr)) != 0) {}
  ~ProgressLine() {
    if (shown_ && tty_) std::fputc('\n', stderr);
  }
  void update(const ricecal::sims::Progress& p) {
    const double elapsed = seconds_since(start_);
    if (elapsed < kQuietSeconds || !(p.total > 0)) return;
    const double fraction = std::clamp(p.done / p.total, 0.0, 1.0);
    if (tty_ ? seconds_since(last_) < 0.5 && fraction < 1 : fraction < next_mark_ && seconds_since(last_) < 60) return;
    last_ = Clock::now();
    next_mark_ = std::floor(fraction * 10 + 1) / 10;
    const std::string left = fraction > 0 ? duration(elapsed * (1 - fraction) / fraction) : "?";
    std::fprintf(stderr, "%s%s: %3.0f %% (%.0f of %.0f), %s elapsed, about %s left%s", tty_ ? "\r" : "",
                 p.stage[0] ? p.stage : test_.c_str(), 100 * fraction, p.done, p.total, duration(elapsed).c_str(),
                 left.c_str(), tty_ ? "   " : "\n");
    std::fflush(stderr);
    shown_ = true;
  }

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr double kQuietSeconds = 2.0;  // runs shorter than this show nothing
  static double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
  static std::string duration(double s) {
    char buf[32];
    if (s < 90)
      std::snprintf(buf, sizeof buf, "%.0f s", s);
    else if (s < 5400)
      std::snprintf(buf, sizeof buf, "%.0f min", s / 60);
    else
      std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
    return buf;
  }
  std::string test_;
  bool tty_;
  bool shown_ = false;
  double next_mark_ = 0;
  Clock::time_point start_ = Clock::now(), last_ = Clock::time_point{};
};

void print_human(const nlohmann::json& out) {
  if (out.contains("table")) {
    std::fputs(out["table"].get<std::string>().c_str(), stdout);
    return;
  }
  std::printf("test: %s\n", out["test"].get<std::string>().c_str());
  for (const auto& w : out["warnings"]) std::printf("warning: %s\n", w.get<std::string>().c_str());
  std::printf("%s\n", out["responses"].dump(2).c_str());
}

}  // namespace

void add_sim_verb(CLI::App& app, int& exit_code) {
  auto* sub =
      app.add_subcommand("sim", "Run a virtual lab test (bending, tensile, shear, ...) and print its responses");
  auto test = std::make_shared<std::string>();
  auto settings = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto list = std::make_shared<bool>(false);
  auto defaults = std::make_shared<bool>(false);
  auto effects = std::make_shared<bool>(false);
  sub->add_option("test", *test, "test name (see --list)");
  sub->add_option("settings", *settings, "settings JSON file (optional)");
  sub->add_flag("--json", *json, "print the full result as JSON");
  sub->add_flag("--list", *list, "list the tests and their settings");
  sub->add_flag("--defaults", *defaults, "print the test's default settings as JSON");
  sub->add_flag("--effects", *effects, "list the physical effects a settings file can switch on (--json: the catalog)");
  sub->callback([=, &exit_code] {
    if (*list) {
      print_list();
      exit_code = kOk;
      return;
    }
    if (*effects) {
      if (*json)
        std::fputs(
            ricecal::finite_json_text(ricecal::sims::effect_catalog(), 2, "the effects catalog", "sims.output.402")
                .c_str(),
            stdout);
      else
        for (const auto& line : ricecal::sims::describe_effects()) std::printf("%s\n", line.c_str());
      exit_code = kOk;
      return;
    }
    if (test->empty())
      throw ricecal::sims::Error("sims.settings.105", "test", "name a test (ricecal sim --list shows them)");
    const auto* t = ricecal::sims::find_virtual_test(*test);
    if (!t) (void)ricecal::sims::run_virtual_test(*test, {});  // throws the "unknown test" message
    if (*defaults) {
      std::fputs(ricecal::finite_json_text(t->defaults(), 2, "the defaults of " + *test, "sims.output.402").c_str(),
                 stdout);
      exit_code = kOk;
      return;
    }
    auto line = std::make_shared<ProgressLine>(*test);
    const nlohmann::json out = ricecal::sims::run_virtual_test(
        *test, read_settings(*settings), [line](const ricecal::sims::Progress& p) { line->update(p); });
    line.reset();  // ends the progress line before the result is printed
    // Both forms show the result's numbers (the responses, the derive-bonds table made from
    // the same values): none may be NaN or infinite (JSON would show null).
    const std::string text = ricecal::finite_json_text(out, 2, "the result of sim " + *test, "sims.output.402");
    if (*json)
      std::fputs(text.c_str(), stdout);
    else
      print_human(out);
    exit_code = kOk;
  });
}

}  // namespace ricecal::cli
