// Fuzz target: the arguments of `ricecal design` (one argument per line of
// the input), parsed by the verb itself; the design goes to a null stream.
// Arguments that would name an output file (-o, --output) are dropped so that
// the fuzzer writes nothing; the process also works in a fresh temporary folder.
#include "calibration/cli/verb.hpp"
#include "fuzz/fuzz_target.hpp"

#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace ricecal::cli {
void add_design_verb(CLI::App& app, int& exit_code);
}

namespace {
std::ostringstream sink;  // std::cout of the verb; emptied after each input

bool names_output(const std::string& a) {
  if (a.rfind("--o", 0) == 0) return true;
  return a.size() > 1 && a[0] == '-' && a[1] != '-' && a.find('o') != std::string::npos;
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  static char dir[] = "/tmp/ricecal-design-fuzz-XXXXXX";
  if (mkdtemp(dir) == nullptr || chdir(dir) != 0) std::abort();
  std::cout.rdbuf(sink.rdbuf());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args{"ricecal", "design"};
  std::string line;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') {
      args.push_back(line);
      line.clear();
    } else {
      line.push_back(static_cast<char>(data[i]));
    }
  }
  if (!line.empty()) args.push_back(line);
  for (const auto& a : args)
    if (names_output(a)) return 0;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  sink.str("");
  return ricecal::fuzz::refuse_cleanly("design_args_fuzz", [&] {
    CLI::App app{"ricecal"};
    app.require_subcommand(1);
    int exit_code = 0;
    ricecal::cli::add_design_verb(app, exit_code);
    try {
      app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::ParseError&) {
      // a usage error: CLI11 prints it and main exits 2
    }
  });
}
