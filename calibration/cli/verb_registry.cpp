// The table of `ricecal` verbs: one line per verb, alphabetical.
// Adding a verb: write <name>_verb.cpp with `void add_<name>_verb(CLI::App&, int&)`,
// declare it here, add one line to the table and the file to calibration/CMakeLists.txt.
#include "verb.hpp"

namespace ricecal::cli {

void add_analyze_verb(CLI::App& app, int& exit_code);
void add_bench_verb(CLI::App& app, int& exit_code);
void add_check_verb(CLI::App& app, int& exit_code);
void add_compare_verb(CLI::App& app, int& exit_code);
void add_design_verb(CLI::App& app, int& exit_code);
void add_diagnose_verb(CLI::App& app, int& exit_code);
void add_report_verb(CLI::App& app, int& exit_code);
void add_reproduce_verb(CLI::App& app, int& exit_code);
void add_run_verb(CLI::App& app, int& exit_code);
void add_selftest_verb(CLI::App& app, int& exit_code);
void add_sim_verb(CLI::App& app, int& exit_code);

static const Verb kVerbs[] = {
    {"analyze", add_analyze_verb},
    {"bench", add_bench_verb},
    {"check", add_check_verb},
    {"compare", add_compare_verb},
    {"design", add_design_verb},
    {"diagnose", add_diagnose_verb},
    {"report", add_report_verb},
    {"reproduce", add_reproduce_verb},
    {"run", add_run_verb},
    {"selftest", add_selftest_verb},
    {"sim", add_sim_verb},
    {"version",
     +[](CLI::App& app, int& exit_code) {
       auto* sub = app.add_subcommand("version", "Print the ricecal version");
       sub->callback([&exit_code] {
         std::puts("ricecal " RICECAL_VERSION);
         exit_code = kOk;
       });
     }},
};

std::span<const Verb> all_verbs() { return kVerbs; }

}  // namespace ricecal::cli
