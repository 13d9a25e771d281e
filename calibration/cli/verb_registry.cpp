// The table of `ricecal` verbs: one line per verb, alphabetical.
// Adding a verb: write <name>_verb.cpp with `void add_<name>_verb(CLI::App&, int&)`,
// declare it here, add one line to the table and the file to calibration/CMakeLists.txt.
#include "verb.hpp"

namespace ricecal::cli {

static const Verb kVerbs[] = {
    {"version", +[](CLI::App& app, int& exit_code) {
       auto* sub = app.add_subcommand("version", "Print the ricecal version");
       sub->callback([&exit_code] {
         std::puts("ricecal " RICECAL_VERSION);
         exit_code = kOk;
       });
     }},
};

std::span<const Verb> all_verbs() { return kVerbs; }

}  // namespace ricecal::cli
