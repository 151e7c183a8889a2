// stderr logging with a tool prefix; peak memory from /proc for summaries and benchmarks.
#include "tbc/core/log.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace tbc {
namespace {
bool g_quiet = false;
std::string g_prefix = "tbc";
}  // namespace

void set_quiet(bool quiet) { g_quiet = quiet; }
void set_log_prefix(const std::string& prefix) { g_prefix = prefix; }

void log_info(const std::string& message) {
  if (!g_quiet) std::fprintf(stderr, "%s: %s\n", g_prefix.c_str(), message.c_str());
}

void log_warning(const std::string& message) {
  std::fprintf(stderr, "%s: warning: %s\n", g_prefix.c_str(), message.c_str());
}

double peak_rss_mb() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("VmHWM:", 0) == 0) {
      std::istringstream is(line.substr(6));
      double kb = 0;
      is >> kb;
      return kb / 1024.0;
    }
  }
  return 0.0;
}

}  // namespace tbc
