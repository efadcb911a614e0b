// Progress of a long run: on a terminal a line redrawn in place (steps, simulated time, and the
// rate and ETA of the interval since the last line); otherwise a log line every `log_interval_s`
// seconds of wall time.
#pragma once

#include <chrono>
#include <string>

namespace pfdem {

class Progress {
 public:
  Progress(std::string label, double end_time_s, double log_interval_s = 30.0);
  // Call every step or after each chunk of steps (cheap: looks at the clock every 256 steps).
  void update(long long step, double time_s);
  // Final line with the total wall time.
  void finish(long long step, double time_s);
  double elapsed_s() const;

 private:
  void report(long long step, double time_s, bool final);
  std::string label_;
  double end_time_s_;
  double log_interval_s_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, last_report_;
  long long start_step_ = -1, last_step_ = -1;  // last_step_: at the last running line
  double start_time_s_ = 0, last_time_s_ = 0;
  long long checked_step_ = 0;  // step of the last look at the clock
};

// "1h02m", "3m12s", "4.2s".
std::string format_duration(double seconds);

}  // namespace pfdem
