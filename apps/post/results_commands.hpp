// The results subcommands of `post` (vtk, map, plot, table, values, halo, report): their CLI11 wiring,
// kept out of main.cpp; the work is done by libs/post.
#pragma once
#include <CLI/CLI.hpp>
#include <memory>

namespace tbc {

/// Registers the results subcommands on `app`; run() executes the one selected.
class ResultsCommands {
 public:
  explicit ResultsCommands(CLI::App& app);
  ~ResultsCommands();
  /// True when the parsed command line selected one of these subcommands.
  bool selected() const;
  /// Runs it; returns the exit code. Throws tbc errors (caught by run_tool).
  int run() const;

  struct Args;  ///< the parsed options (opaque; defined in results_commands.cpp)

 private:
  std::unique_ptr<Args> a_;
};

}  // namespace tbc
