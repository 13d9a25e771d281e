#include <catch2/catch.hpp>

#include "calibration/runner/progress.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

using namespace ricecal::calibration;

namespace {

// What a Progress wrote to a temporary file.
std::string text_of(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;) s += static_cast<char>(c);
  return s;
}

}  // namespace

TEST_CASE("durations read as seconds, minutes or hours", "[calibration][runner]") {
  CHECK(duration_text(0.4) == "0s");
  CHECK(duration_text(45) == "45s");
  CHECK(duration_text(130) == "2m10s");
  CHECK(duration_text(3900) == "1h05m");
  CHECK(duration_text(-1) == "--");
}

TEST_CASE("the progress bar shows the stage, run counts and the ETA within the width", "[calibration][runner]") {
  const ProgressCounts c{40, 23, 12, 1};
  const std::string bar = progress_bar_text("surface", c, 130, 80);
  CHECK(bar.find("surface [") == 0);
  CHECK(bar.find("] 23/40 runs · 12 cached · 1 failed · ETA 2m10s") != std::string::npos);
  const auto hashes = std::count(bar.begin(), bar.end(), '#');
  const auto dashes = std::count(bar.begin(), bar.end(), '-');
  CHECK(hashes == (hashes + dashes) * 23 / 40);
  CHECK(progress_bar_text("surface", c, 130, 40).size() <= 40 + 4);  // "·" is two bytes
  CHECK(progress_bar_text("surface", ProgressCounts{40, 40, 0, 0}, -1, 80).find("ETA") == std::string::npos);
}

TEST_CASE("plain progress lines name the stage, the counts and the ETA", "[calibration][runner]") {
  CHECK(progress_line_text("screening", {12, 5, 2, 1}, 75) ==
        "screening: 5/12 runs done (2 cached, 1 failed), ETA 1m15s");
  CHECK(progress_line_text("screening", {12, 12, 0, 0}, -1) == "screening: 12/12 runs done");
}

TEST_CASE("progress off a terminal is a start line, failures, and an end line", "[calibration][runner]") {
  std::FILE* f = std::tmpfile();
  REQUIRE(f);
  {
    Progress p(true, "path", 5, f, 0);
    p.begin(2, 0);
    p.finished(false, "path step 3", "");
    p.finished(true, "path step 4", "exited with code 3");
    p.tick();
    p.end(false);
  }
  const std::string s = text_of(f);
  CHECK(s.find("path: 5 runs, 2 in the store, 3 to run\n") == 0);
  CHECK(s.find("path: run path step 4 failed: exited with code 3\n") != std::string::npos);
  CHECK(s.find("path: 4/5 runs done (2 cached, 1 failed) in ") != std::string::npos);
  CHECK(s.find('\r') == std::string::npos);
  std::fclose(f);
}

TEST_CASE("progress on a terminal redraws one line, and disabled progress is silent", "[calibration][runner]") {
  std::FILE* f = std::tmpfile();
  {
    Progress p(true, "surface", 3, f, 1);
    p.begin(0, 0);
    p.finished(false, "a", "");
    p.end(true);
  }
  const std::string s = text_of(f);
  CHECK(s.find("\rsurface [") == 0);
  CHECK(s.find("\033[K") != std::string::npos);
  CHECK(s.find("stopped; the finished runs are stored\n") != std::string::npos);
  std::fclose(f);
  std::FILE* g = std::tmpfile();
  {
    Progress p(false, "surface", 3, g, 1);
    p.begin(1, 0);
    p.finished(true, "a", "boom");
    p.end(false);
  }
  CHECK(text_of(g).empty());
  std::fclose(g);
}
