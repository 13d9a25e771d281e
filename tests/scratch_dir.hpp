#pragma once
// A fresh scratch folder for a test: <tmp>/ricecal-<suite>-<pid>-<name>, emptied first (a
// previous run's leftovers would be read as this run's output); the pid keeps parallel
// ctest processes apart. Header-only: the tests of several layers use it.
#include <unistd.h>

#include <filesystem>
#include <string>

namespace ricecal::testing {

enum class Scratch { empty, created };

inline std::filesystem::path scratch_dir(const std::string& suite, const std::string& name,
                                         Scratch state = Scratch::empty) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("ricecal-" + suite + "-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(p);
  if (state == Scratch::created) std::filesystem::create_directories(p);
  return p;
}

}  // namespace ricecal::testing
