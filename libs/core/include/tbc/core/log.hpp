// Progress and messages on stderr; results never go to stdout unasked.
#pragma once
#include <chrono>
#include <string>

namespace tbc {

/// Prints "tool: message" on stderr unless quiet mode is on.
void log_info(const std::string& message);
/// Prints a warning on stderr (always).
void log_warning(const std::string& message);
/// Silences log_info (for tests and scripted runs).
void set_quiet(bool quiet);
/// Sets the prefix ("pack", "simulate", ...) of every log line.
void set_log_prefix(const std::string& prefix);

/// Wall-clock stopwatch in seconds.
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

/// Peak resident memory of this process in MB (from /proc/self/status VmHWM), 0 if unknown.
double peak_rss_mb();

}  // namespace tbc
