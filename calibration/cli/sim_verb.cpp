// `ricecal sim TEST [SETTINGS.json] [--json]` runs one virtual lab test of
// sims/ (bending, tensile, shear, ...; `ricecal sim --list` names them) and
// prints its named responses. Without a settings file the test runs at the
// article's defaults. `ricecal sim derive-bonds` prints the bond-parameter
// derivation (Eqs 1-10 beside Table A7).
#include "verb.hpp"

#include "base/json_text.hpp"
#include "sims/error.hpp"
#include "sims/lab/virtual_test.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <sstream>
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
  std::puts(
      "  every test also reads \"plant\", \"bonds\", \"materials\", \"contacts\" and \"run\" blocks; `ricecal sim TEST "
      "--defaults` prints them.");
}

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
  sub->add_option("test", *test, "test name (see --list)");
  sub->add_option("settings", *settings, "settings JSON file (optional)");
  sub->add_flag("--json", *json, "print the full result as JSON");
  sub->add_flag("--list", *list, "list the tests and their settings");
  sub->add_flag("--defaults", *defaults, "print the test's default settings as JSON");
  sub->callback([=, &exit_code] {
    if (*list) {
      print_list();
      exit_code = kOk;
      return;
    }
    if (test->empty())
      throw ricecal::sims::Error("sims.settings.105", "test", "name a test (ricecal sim --list shows them)");
    const auto* t = ricecal::sims::find_virtual_test(*test);
    if (!t) (void)ricecal::sims::run_virtual_test(*test, {});  // throws the "unknown test" message
    if (*defaults) {
      std::printf("%s\n", t->defaults().dump(2).c_str());
      exit_code = kOk;
      return;
    }
    const nlohmann::json out = ricecal::sims::run_virtual_test(*test, read_settings(*settings));
    if (*json)
      std::printf("%s\n", out.dump(2).c_str());
    else
      print_human(out);
    exit_code = kOk;
  });
}

}  // namespace ricecal::cli
