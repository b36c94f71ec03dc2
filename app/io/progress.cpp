#include "app/io/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ff {

namespace {
constexpr auto kTerminalInterval = std::chrono::milliseconds(100);
constexpr auto kPlainInterval = std::chrono::seconds(5);
constexpr int kBarWidth = 30;
}  // namespace

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char text[32];
  if (s >= 3600) std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

Progress::Progress(std::string label, double total, std::string unit, bool quiet)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      quiet_(quiet),
      terminal_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {
  if (!quiet_) print(0.0, false);  // the first line comes at once
}

void Progress::update(double done) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_print_ < (terminal_
                               ? std::chrono::duration_cast<std::chrono::steady_clock::duration>(kTerminalInterval)
                               : std::chrono::duration_cast<std::chrono::steady_clock::duration>(kPlainInterval)))
    return;
  last_print_ = now;
  print(done, false);
}

void Progress::finish(const std::string& closing_text) {
  if (quiet_) return;
  print(total_, true);
  if (!closing_text.empty()) std::fprintf(stderr, "%s\n", closing_text.c_str());
}

void Progress::stop(double done, const std::string& closing_text) {
  if (quiet_) return;
  print(done, true);
  if (!closing_text.empty()) std::fprintf(stderr, "%s\n", closing_text.c_str());
}

void Progress::print(double done, bool final_line) {
  const double fraction = total_ > 0 ? std::clamp(done / total_, 0.0, 1.0) : 1.0;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : NAN;
  if (terminal_) {
    std::string bar(kBarWidth, ' ');
    const int filled = static_cast<int>(fraction * kBarWidth);
    for (int i = 0; i < filled; ++i) bar[i] = '#';
    std::fprintf(stderr, "\r%s [%s] %5.1f%%  %.6g/%.6g %s  elapsed %s  ETA %s\x1b[K", label_.c_str(), bar.c_str(),
                 100.0 * fraction, done, total_, unit_.c_str(), format_duration(elapsed).c_str(),
                 final_line ? "0:00" : format_duration(eta).c_str());
    if (final_line) std::fputc('\n', stderr);
  } else {
    std::fprintf(stderr, "%s: %5.1f%%  %.6g/%.6g %s  elapsed %s  ETA %s\n", label_.c_str(), 100.0 * fraction, done,
                 total_, unit_.c_str(), format_duration(elapsed).c_str(),
                 final_line ? "0:00" : format_duration(eta).c_str());
  }
  std::fflush(stderr);
}

}  // namespace ff
