#pragma once
// What a run tells its user: log lines (also kept for log.txt) and, on a terminal, a progress bar
// with simulated time, steps, speed and ETA. Off a terminal (a log file, nohup) the bar becomes a
// plain line at every 10 %, and at least once per `plain_interval_s` of wall time between them:
// a long 3D run takes an hour or more per 10 %.
#include <chrono>
#include <string>

namespace mesosph::app {

class Console {
 public:
  explicit Console(double plain_interval_s = 600.0);
  // A line for the terminal and the log.
  void line(const std::string& text);
  // Redraws the bar; `fraction` in [0, 1], `label` says what is advancing.
  void progress(double fraction, const std::string& label);
  void end_progress();
  const std::string& log() const { return log_; }
  // A resumed run: the log of the runs before it, and the fraction they had done (the ETA is
  // taken from this run's own speed).
  void continue_from(std::string log, double fraction);

 private:
  bool tty_;
  bool bar_visible_ = false;
  int last_decile_ = -1;
  double plain_interval_s_;
  double start_fraction_ = 0.0;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;  // the bar's, or the last plain line's
  std::string log_;
};

std::string format_duration(double seconds);

}  // namespace mesosph::app
