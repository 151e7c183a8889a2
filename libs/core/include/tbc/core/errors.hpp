// Error types shared by every library and tool.
// Libraries throw; each apps/*/main.cpp catches at the top, prints one clean message and
// returns the exit code of the error's kind, so that Make stops at the step that failed.
#pragma once
#include <stdexcept>
#include <string>

namespace tbc {

/// Exit codes of the tools: 0 success, 1 unexpected internal error, then one per error kind.
enum ExitCode : int { kExitOk = 0, kExitInternal = 1, kExitInput = 2, kExitIo = 3, kExitNumerical = 4 };

/// Bad user input: a file, key or flag that is missing, malformed or out of range.
/// The message names the input (file, field or flag), the bad value and what was expected.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file that cannot be read or written (missing, permissions, corrupt, wrong format).
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A numerical failure at run time (NaN, singular system, no convergence); says where.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A run stopped on request (SIGINT / SIGTERM) after writing a checkpoint; the message says where
/// the checkpoint is and how to resume. run_tool returns 128 + signal.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

/// Always-on check of a runtime invariant; throws NumericalError-free std::logic_error.
#define TBC_VERIFY(cond, msg)                                                             \
  do {                                                                                    \
    if (!(cond)) throw std::logic_error(std::string("internal check failed: ") + (msg)); \
  } while (0)

/// Runs `body` and maps the error kinds to exit codes, printing "tool: message" on stderr.
int run_tool(const char* tool_name, int (*body)(int, char**), int argc, char** argv);

}  // namespace tbc
