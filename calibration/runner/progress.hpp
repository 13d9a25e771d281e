#pragma once
// What a batch of runs shows while it works. On a terminal: one bar redrawn
// in place, e.g.
//   surface [##########----------]  23/40 runs · 12 cached · 1 failed · ETA 2m10s
// Elsewhere (a log file, CI): a line when the batch starts, one at most every
// 10 s, one at the end. A failed run is always reported on a line of its own
// with its reason. Silent when disabled.
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace ricecal::calibration {

struct ProgressCounts {
  std::size_t total = 0;   // runs in the batch
  std::size_t done = 0;    // finished: from the store or run now (failures included)
  std::size_t cached = 0;  // of done: from the store (an earlier invocation)
  std::size_t failed = 0;  // of done: failed (now, or stored as failed)
};

// "45s", "2m10s", "1h05m"; "--" for a negative (unknown) duration.
std::string duration_text(double seconds);
// The bar line (without control characters), at most `width` columns.
// An ETA < 0 reads "--" (unknown); `with_eta` false leaves it out.
std::string progress_bar_text(const std::string& stage, const ProgressCounts& c, double eta_s, int width,
                              bool with_eta = true);
// The plain line: "surface: 23/40 runs done (12 cached, 1 failed), ETA 2m10s".
std::string progress_line_text(const std::string& stage, const ProgressCounts& c, double eta_s, bool with_eta = true);

class Progress {
 public:
  // `terminal` < 0: ask isatty(out).
  Progress(bool enabled, std::string stage, std::size_t total, std::FILE* out = stderr, int terminal = -1);
  // The runs found in the store before anything ran.
  void begin(std::size_t cached, std::size_t cached_failed);
  // A run executed now has finished (and is stored).
  void finished(bool failed, const std::string& label, const std::string& error);
  // Redraws the bar (the ETA moves); call now and then while waiting.
  void tick();
  // The batch has ended (or stopped early, by an interrupt or an error: the line says so).
  void end(bool stopped);

  const ProgressCounts& counts() const { return c_; }
  double eta_seconds() const;  // < 0 while unknown

 private:
  void draw(bool force);
  bool enabled_;
  std::string stage_;
  std::FILE* out_;
  bool terminal_;
  int width_ = 80;
  ProgressCounts c_;
  std::size_t ran_ = 0;  // executed now
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace ricecal::calibration
