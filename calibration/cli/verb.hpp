#pragma once
// A verb of the `ricecal` command line (`ricecal design`, `ricecal sim`, ...).
//
// Each verb lives in its own file `<name>_verb.cpp` and exposes one function
// that adds its CLI11 subcommand to the application. The subcommand's
// callback runs the verb and stores its exit code in `exit_code`. Verbs are
// listed once, alphabetically, in verb_registry.cpp.
//
// Exit codes shared by every verb:
//   0  success
//   1  the verb ran and found a difference it was asked to find
//      (e.g. `check` found moved coefficients)
//   2  bad input or usage (message on stderr names the field and the fix)
//   3  internal error (a bug: please report it)
//   130 interrupted (SIGINT): what finished is saved; the message says how to resume
#include <CLI/CLI.hpp>

#include <span>

namespace ricecal::cli {

enum ExitCode : int { kOk = 0, kDifference = 1, kBadInput = 2, kInternal = 3, kInterrupted = 130 };

struct Verb {
  const char* name;                            // subcommand name
  void (*add)(CLI::App& app, int& exit_code);  // registers the subcommand
};

// Every verb, alphabetical. Defined in verb_registry.cpp.
std::span<const Verb> all_verbs();

}  // namespace ricecal::cli
