#pragma once
// Progress on stderr for long stages: stage name, percent, elapsed and an estimate of the time
// left. On a terminal one line is rewritten in place; otherwise (CI logs, pipes) plain lines are
// written at most every few seconds and at 25 % steps, so logs stay readable. Silent when quiet.
#include <chrono>
#include <cstdio>
#include <string>

namespace dayflux {

class Progress {
 public:
  explicit Progress(bool quiet, std::FILE* out = stderr);

  // Starts a stage of `total` units of work (0 when the amount is not known).
  void begin(const std::string& stage, double total = 0);
  void update(double done);
  // Ends the current stage and prints its time (and an optional result note).
  void end(const std::string& note = "");
  void message(const std::string& text);

  bool quiet() const { return quiet_; }
  // Seconds the last finished stage took (whether or not anything was printed).
  double lastStageSeconds() const { return last_seconds_; }

 private:
  using Clock = std::chrono::steady_clock;
  bool quiet_;
  std::FILE* out_;
  bool tty_;
  std::string stage_;
  double total_ = 0;
  Clock::time_point start_;
  Clock::time_point last_print_;
  int last_quarter_ = -1;
  bool line_open_ = false;
  double last_seconds_ = 0;
};

// Wall-clock stopwatch for the stage timings recorded in summary.json.
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  void restart() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace dayflux
