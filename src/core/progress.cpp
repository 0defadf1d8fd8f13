#include "core/progress.h"

#include <unistd.h>

#include <cmath>

namespace dayflux {

namespace {
std::string formatSeconds(double s) {
  char buf[32];
  if (s < 60) {
    std::snprintf(buf, sizeof buf, "%.1fs", s);
  } else {
    std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
  }
  return buf;
}
}  // namespace

Progress::Progress(bool quiet, std::FILE* out)
    : quiet_(quiet), out_(out), tty_(out && isatty(fileno(out))) {}

void Progress::begin(const std::string& stage, double total) {
  if (line_open_) end();
  stage_ = stage;
  total_ = total;
  start_ = last_print_ = Clock::now();
  last_quarter_ = -1;
  if (quiet_) return;
  if (tty_) {
    std::fprintf(out_, "\r\033[K%s ...", stage_.c_str());
    line_open_ = true;
  } else {
    std::fprintf(out_, "%s ...\n", stage_.c_str());
  }
  std::fflush(out_);
}

void Progress::update(double done) {
  if (quiet_ || total_ <= 0) return;
  const auto now = Clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  const double fraction = std::fmin(1.0, std::fmax(0.0, done / total_));
  const int quarter = int(fraction * 4);
  const bool due = tty_ ? since > 0.1 : (since > 5.0 || quarter > last_quarter_);
  if (!due) return;
  last_print_ = now;
  last_quarter_ = quarter;
  std::string left = "?";
  if (fraction > 0.01) left = formatSeconds(elapsed * (1 - fraction) / fraction);
  if (tty_) {
    std::fprintf(out_, "\r\033[K%s %3.0f%%  %s elapsed, about %s left", stage_.c_str(),
                 100 * fraction, formatSeconds(elapsed).c_str(), left.c_str());
    line_open_ = true;
  } else {
    std::fprintf(out_, "%s %3.0f%%  %s elapsed, about %s left\n", stage_.c_str(), 100 * fraction,
                 formatSeconds(elapsed).c_str(), left.c_str());
  }
  std::fflush(out_);
}

void Progress::end(const std::string& note) {
  last_seconds_ = std::chrono::duration<double>(Clock::now() - start_).count();
  if (quiet_) {
    line_open_ = false;
    return;
  }
  const std::string tail = note.empty() ? "" : "  (" + note + ")";
  if (tty_) {
    std::fprintf(out_, "\r\033[K%s done in %s%s\n", stage_.c_str(),
                 formatSeconds(last_seconds_).c_str(), tail.c_str());
  } else {
    std::fprintf(out_, "%s done in %s%s\n", stage_.c_str(), formatSeconds(last_seconds_).c_str(),
                 tail.c_str());
  }
  line_open_ = false;
  std::fflush(out_);
}

void Progress::message(const std::string& text) {
  if (quiet_) return;
  if (line_open_) std::fprintf(out_, "\n");
  line_open_ = false;
  std::fprintf(out_, "%s\n", text.c_str());
  std::fflush(out_);
}

}  // namespace dayflux
