#include "core/progress.h"

#include <unistd.h>

#include <cmath>

namespace gsph {

namespace {
std::string format_seconds(double s) {
  char buffer[32];
  if (!std::isfinite(s)) return "?";
  const long total = static_cast<long>(s + 0.5);
  std::snprintf(buffer, sizeof buffer, "%ld:%02ld", total / 60, total % 60);
  return buffer;
}
}  // namespace

Progress::Progress(std::string label, long total, std::FILE* out)
    : label_(std::move(label)),
      total_(total),
      out_(out),
      is_terminal_(isatty(fileno(out)) != 0),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

void Progress::update(long done, const std::string& detail) {
  const auto now = std::chrono::steady_clock::now();
  const double since_print = std::chrono::duration<double>(now - last_print_).count();
  // A terminal is redrawn a few times a second; a log gets a line every 10 s.
  if (since_print < (is_terminal_ ? 0.2 : 10.0) && done < total_) return;
  last_print_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = total_ > 0 ? static_cast<double>(done) / total_ : 1.0;
  const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : NAN;
  if (is_terminal_) {
    const int width = 30;
    const int filled = static_cast<int>(fraction * width);
    std::string bar(filled, '#');
    bar.resize(width, '.');
    std::fprintf(out_, "\r[%s] %s %ld/%ld  %s  ETA %s   ", bar.c_str(), label_.c_str(), done,
                 total_, detail.c_str(), format_seconds(eta).c_str());
  } else {
    std::fprintf(out_, "%s %ld/%ld (%.0f%%) %s elapsed %s ETA %s\n", label_.c_str(), done, total_,
                 100.0 * fraction, detail.c_str(), format_seconds(elapsed).c_str(),
                 format_seconds(eta).c_str());
  }
  std::fflush(out_);
}

void Progress::finish(const std::string& detail) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(out_, "%s%s %ld/%ld done in %s  %s\n", is_terminal_ ? "\r" : "", label_.c_str(),
               total_, total_, format_seconds(elapsed).c_str(), detail.c_str());
  std::fflush(out_);
}

}  // namespace gsph
