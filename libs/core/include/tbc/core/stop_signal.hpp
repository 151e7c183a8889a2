// SIGINT / SIGTERM as a request to stop cleanly: the handler only records the signal; long loops
// poll stop_signal() between increments, write a checkpoint and throw Interrupted, which run_tool
// turns into the exit code 128 + signal (130 for SIGINT, 143 for SIGTERM). A second signal of
// the same kind ends the process at once (the handler restores the default action).
#pragma once

namespace tbc {

/// Installs the handlers for SIGINT and SIGTERM (idempotent).
void install_stop_signal_handlers();
/// The signal received since installation (SIGINT or SIGTERM), or 0.
int stop_signal();
/// Clears the recorded signal and re-arms the handlers (for tests).
void reset_stop_signal();
/// "SIGINT", "SIGTERM" or "signal N".
const char* signal_name(int signal);

}  // namespace tbc
