#pragma once
// What every fuzz target checks: a reader given any bytes either accepts them
// or refuses them with a ricecal::Error (a stable id, the place, the fix).
// Anything else is a finding and aborts so that libFuzzer keeps the input: a
// crash or a sanitizer report (caught by the build), a hang (libFuzzer's
// -timeout), an exception of another type (a message without the JSON path,
// such as nlohmann's type_error), or an allocation beyond -rss_limit_mb.
#include "base/error.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <string>

namespace ricecal::fuzz {

// Runs `read` on the input; returns 0 (libFuzzer's "keep going") or aborts.
template <class Read>
int refuse_cleanly(const char* target, Read&& read) {
  try {
    read();
  } catch (const ricecal::Error&) {
    // a clean refusal
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: std::bad_alloc: an allocation sized from the input was not guarded\n", target);
    std::abort();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: not a ricecal::Error: %s\n", target, e.what());
    std::abort();
  }
  return 0;
}

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace ricecal::fuzz
