#include "calibration/runner/progress.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace ricecal::calibration {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kLineEvery = 10;     // s between plain lines
constexpr double kRedrawEvery = 0.2;  // s between bar redraws

std::string counts_tail(const ProgressCounts& c) {
  std::string s;
  if (c.cached) s += " · " + std::to_string(c.cached) + " cached";
  if (c.failed) s += " · " + std::to_string(c.failed) + " failed";
  return s;
}

}  // namespace

std::string duration_text(double s) {
  if (s < 0 || !std::isfinite(s)) return "--";
  const long t = std::lround(s);
  char buf[32];
  if (t < 60)
    std::snprintf(buf, sizeof buf, "%lds", t);
  else if (t < 3600)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
  return buf;
}

std::string progress_bar_text(const std::string& stage, const ProgressCounts& c, double eta_s, int width,
                              bool with_eta) {
  const std::string count = std::to_string(c.done) + "/" + std::to_string(c.total) + " runs";
  const std::string tail = counts_tail(c) + (with_eta && c.done < c.total ? " · ETA " + duration_text(eta_s) : "");
  // The bar takes what the text leaves, between 10 and 30 columns.
  const int text = static_cast<int>(stage.size() + count.size() + tail.size()) + 6;
  const int bar = std::max(10, std::min(30, width - text));
  const int full = c.total ? static_cast<int>(bar * c.done / c.total) : bar;
  std::string s = stage + " [" + std::string(full, '#') + std::string(bar - full, '-') + "] " + count + tail;
  // "·" is two bytes and one column; count columns, not bytes, when cutting.
  int cols = 0;
  std::size_t cut = 0;
  for (; cut < s.size() && cols < width - 1; ++cut)
    if ((static_cast<unsigned char>(s[cut]) & 0xC0) != 0x80) ++cols;
  while (cut < s.size() && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) ++cut;
  return s.substr(0, cut);
}

std::string progress_line_text(const std::string& stage, const ProgressCounts& c, double eta_s, bool with_eta) {
  std::string s = stage + ": " + std::to_string(c.done) + "/" + std::to_string(c.total) + " runs done";
  if (c.cached || c.failed) {
    s += " (";
    if (c.cached) s += std::to_string(c.cached) + " cached";
    if (c.cached && c.failed) s += ", ";
    if (c.failed) s += std::to_string(c.failed) + " failed";
    s += ")";
  }
  if (with_eta && c.done < c.total) s += ", ETA " + duration_text(eta_s);
  return s;
}

Progress::Progress(bool enabled, std::string stage, std::size_t total, std::FILE* out, int terminal)
    : enabled_(enabled && total > 0), stage_(std::move(stage)), out_(out) {
  terminal_ = terminal < 0 ? ::isatty(::fileno(out)) == 1 : terminal == 1;
  c_.total = total;
  if (terminal_) {
    winsize ws{};
    if (::ioctl(::fileno(out), TIOCGWINSZ, &ws) == 0 && ws.ws_col > 20)
      width_ = ws.ws_col;
    else if (const char* cols = std::getenv("COLUMNS"); cols && std::atoi(cols) > 20)
      width_ = std::atoi(cols);
  }
  start_ = last_draw_ = Clock::now();
}

double Progress::eta_seconds() const {
  if (ran_ == 0) return -1;
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  return elapsed / static_cast<double>(ran_) * static_cast<double>(c_.total - c_.done);
}

void Progress::begin(std::size_t cached, std::size_t cached_failed) {
  c_.done = c_.cached = cached;
  c_.failed = cached_failed;
  start_ = Clock::now();
  if (!enabled_) return;
  if (terminal_) {
    draw(true);
  } else {
    std::fprintf(out_, "%s: %zu runs, %zu in the store, %zu to run\n", stage_.c_str(), c_.total, cached,
                 c_.total - cached);
    std::fflush(out_);
    last_draw_ = Clock::now();
  }
}

void Progress::finished(bool failed, const std::string& label, const std::string& error) {
  ++c_.done;
  ++ran_;
  if (failed) ++c_.failed;
  if (!enabled_) return;
  if (failed) {
    std::fprintf(out_, "%s%s: run %s failed: %s\n", terminal_ ? "\r\033[K" : "", stage_.c_str(), label.c_str(),
                 error.c_str());
    if (terminal_) draw(true);
  }
  draw(false);
}

void Progress::tick() {
  if (enabled_) draw(false);
}

void Progress::end(bool interrupted) {
  if (!enabled_) return;
  const double secs = std::chrono::duration<double>(Clock::now() - start_).count();
  const std::string why = interrupted ? " — stopped; the finished runs are stored" : "";
  if (terminal_)
    std::fprintf(out_, "\r\033[K%s in %s%s\n", progress_bar_text(stage_, c_, -1, width_, false).c_str(),
                 duration_text(secs).c_str(), why.c_str());
  else
    std::fprintf(out_, "%s in %s%s\n", progress_line_text(stage_, c_, -1, false).c_str(), duration_text(secs).c_str(),
                 why.c_str());
  std::fflush(out_);
}

void Progress::draw(bool force) {
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (terminal_) {
    if (!force && since < kRedrawEvery) return;
    std::fprintf(out_, "\r%s\033[K", progress_bar_text(stage_, c_, eta_seconds(), width_).c_str());
  } else {
    if (!force && since < kLineEvery) return;
    std::fprintf(out_, "%s\n", progress_line_text(stage_, c_, eta_seconds()).c_str());
  }
  std::fflush(out_);
  last_draw_ = now;
}

}  // namespace ricecal::calibration
