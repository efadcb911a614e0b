#include "pfdem/core/progress.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "pfdem/core/log.hpp"

namespace pfdem {

std::string format_duration(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0) return "?";
  if (s < 60) {
    std::snprintf(buf, sizeof buf, "%.1fs", s);
  } else if (s < 3600) {
    std::snprintf(buf, sizeof buf, "%dm%02ds", int(s / 60), int(s) % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%dh%02dm", int(s / 3600), int(s / 60) % 60);
  }
  return buf;
}

Progress::Progress(std::string label, double end_time_s, double log_interval_s)
    : label_(std::move(label)),
      end_time_s_(end_time_s),
      log_interval_s_(log_interval_s),
      terminal_(log::stderr_is_terminal()),
      start_(std::chrono::steady_clock::now()),
      last_report_(start_) {}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(long long step, double time_s) {
  if (start_step_ < 0) {
    start_step_ = step;
    start_time_s_ = time_s;
  }
  if (step - checked_step_ < 256) return;  // the clock every 256 steps, called per step or per chunk
  checked_step_ = step;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_report_).count();
  if (since < (terminal_ ? 0.5 : log_interval_s_)) return;
  report(step, time_s, false);
}

void Progress::finish(long long step, double time_s) { report(step, time_s, true); }

// A running line gives the rate and the ETA of the last interval (a run that slows down, as a
// bed that packs, would otherwise show its faster past); the final line the whole run's.
void Progress::report(long long step, double time_s, bool final) {
  const auto now = std::chrono::steady_clock::now();
  const double wall = elapsed_s();
  const bool whole = final || last_step_ < 0;
  const double span = whole ? wall : std::chrono::duration<double>(now - last_report_).count();
  const long long steps = step - (whole ? std::max(start_step_, 0LL) : last_step_);
  const double done = time_s - (whole ? start_time_s_ : last_time_s_);
  const double rate = span > 0 ? double(steps) / span : 0.0;
  const double eta = done > 0 ? span * (end_time_s_ - time_s) / done : NAN;
  last_report_ = now;
  last_step_ = step;
  last_time_s_ = time_s;
  char line[256];
  std::snprintf(line, sizeof line, "%s: step %lld  t = %.5g / %.5g s  %.3g steps/s  %s %s",
                label_.c_str(), step, time_s, end_time_s_, rate, final ? "wall" : "ETA",
                format_duration(final ? wall : eta).c_str());
  if (terminal_ && !final) {
    std::cerr << "\r\033[K" << line << std::flush;
  } else {
    log::info("{}", line);
  }
}

}  // namespace pfdem
