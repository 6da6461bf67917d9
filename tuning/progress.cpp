#include "tuning/progress.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>
#include <utility>

namespace blocksim::tuning {

namespace {
std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
}  // namespace

Progress::Progress(std::ostream& out, bool terminal, std::string what, std::size_t total, std::size_t first,
                   double first_seconds, std::size_t every)
    : out_(out),
      terminal_(terminal),
      what_(std::move(what)),
      total_(total),
      first_(first),
      every_(every == 0 ? 1 : every),
      first_seconds_(first_seconds) {}

std::string Progress::duration(double s) {
  char buf[48];
  if (!(s >= 0) || !std::isfinite(s)) return "?";
  if (s < 60) {
    std::snprintf(buf, sizeof buf, "%.1f s", s);
  } else if (s < 3600) {
    const long v = std::lround(s);
    std::snprintf(buf, sizeof buf, "%ld min %02ld s", v / 60, v % 60);
  } else {
    const long v = std::lround(s / 60);
    std::snprintf(buf, sizeof buf, "%ld h %02ld min", v / 60, v % 60);
  }
  return buf;
}

void Progress::update(std::size_t done, double best, std::size_t failures, double seconds) {
  // ETA from this session's pace (a resumed run's earlier time says nothing about this machine's load now).
  std::string eta = "?";
  if (done > first_ && done <= total_) {
    const double pace = (seconds - first_seconds_) / static_cast<double>(done - first_);
    eta = duration(pace * static_cast<double>(total_ - done));
  }
  if (!terminal_) {
    if (done % every_ != 0 && done != total_ && done != first_ + 1) return;
    out_ << what_ << " " << done << "/" << total_ << ": best " << number(best) << ", " << failures
         << " failed, " << duration(seconds) << ", ETA " << eta << "\n";
    out_.flush();
    return;
  }
  constexpr int kWidth = 30;
  const double frac = total_ ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  const int filled = static_cast<int>(frac * kWidth);
  std::string bar(static_cast<std::size_t>(kWidth), ' ');
  for (int i = 0; i < filled && i < kWidth; ++i) bar[static_cast<std::size_t>(i)] = '=';
  if (filled < kWidth) bar[static_cast<std::size_t>(filled)] = '>';
  out_ << "\r\x1b[K" << what_ << " [" << bar << "] " << done << "/" << total_ << "  best " << number(best)
       << "  failed " << failures << "  " << duration(seconds) << "  ETA " << eta;
  out_.flush();
  drawn_ = true;
}

void Progress::note(const std::string& text) {
  if (terminal_ && drawn_) out_ << "\r\x1b[K";
  out_ << text << "\n";
  drawn_ = false;
  out_.flush();
}

void Progress::finish() {
  if (terminal_ && drawn_) out_ << "\n";
  drawn_ = false;
  out_.flush();
}

}  // namespace blocksim::tuning
