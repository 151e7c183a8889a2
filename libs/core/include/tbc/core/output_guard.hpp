// What a run reads and what it writes, checked before anything is written, and the run's outputs
// published together (docs/refusals.md).
//
// A tool lists every input it reads (including the files named inside other inputs: the packing a
// scene names, the mask a mask-meta JSON names) and every output it will write (given and derived:
// overlay, CSV, JSON beside a mask, checkpoint, spool folder, Markdown beside a report), then calls
// check(). check() refuses, with an InputError naming both roles, an output that is an input or
// another output (the same file under another spelling, a hard link or a symbolic link counts as
// the same file) and an output whose folder does not exist or cannot be written, before the long
// work starts and before any byte is written.
//
// From check() on, the plan is the run's transaction: a file written through tbc/core/atomic_file
// whose target is one of the plan's committed outputs stays under its temporary name until
// commit(), which renames them all; an exception before then removes them, so that a failed run
// leaves none of its outputs (Make does not see a half-made target as up to date).
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace tbc {

/// `path` resolved for comparison: absolute, symbolic links followed (also a dangling last one),
/// "." and ".." removed; for a path that does not exist yet, as far as it exists.
std::filesystem::path resolved_path(const std::filesystem::path& path);

/// True when `a` and `b` name one file: std::filesystem::equivalent for existing files (hard
/// links included), the resolved paths otherwise.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

/// Refuses (InputError naming `role` and the path) an existing `path` that is not a regular file:
/// a FIFO would block the reader, a folder or a device is no input. Call before opening it; a
/// missing file is left to the reader's own message.
void require_regular_file(const std::filesystem::path& path, const std::string& role);

class OutputPlan {
 public:
  OutputPlan() = default;
  /// Unwinding from an exception before commit(): the outputs' temporary files are removed (a
  /// normal return without commit() commits, so that finished outputs are never dropped silently).
  ~OutputPlan();
  OutputPlan(const OutputPlan&) = delete;
  OutputPlan& operator=(const OutputPlan&) = delete;

  /// A file the run reads. `role` says what it is and where it is named, e.g. "the scene" or
  /// "the packing the scene reads (sim.toml: packing)". Empty paths are ignored.
  void input(const std::filesystem::path& path, std::string role);
  /// A file the run writes, published with the others at commit(). `role` is the option or what
  /// the file is, e.g. "-o", "--summary", "the overlay beside -o". Empty paths are ignored.
  void output(const std::filesystem::path& path, std::string role);
  /// A file the run writes on its own schedule (a checkpoint): checked like an output, written
  /// at once, not part of the commit.
  void side_output(const std::filesystem::path& path, std::string role);
  /// A folder the run fills and removes (a spool): no input may lie inside it.
  void output_folder(const std::filesystem::path& path, std::string role);

  /// Refuses collisions and unwritable output folders (InputError naming both roles), then makes
  /// this the active plan of the process. Call once, before the work.
  void check();
  /// Renames every output written since check() into place, then runs the after_commit actions.
  /// On a failed rename the outputs already renamed are removed again and IoError is thrown.
  void commit();

  /// Internal to atomic_file.cpp: when `target` is a committed output of the active plan, the
  /// plan takes over `temp` (renamed at commit) and true is returned.
  static bool defer(const std::filesystem::path& target, const std::filesystem::path& temp);
  /// Runs `action` after the active plan's commit (at once when no plan is active); dropped when
  /// the plan fails. For clean-ups that must not happen unless the outputs are published
  /// (removing the spool and the checkpoints of a finished run).
  static void after_commit(std::function<void()> action);

 private:
  enum class Kind { kInput, kOutput, kSide, kFolder };
  struct Entry {
    std::filesystem::path path, resolved;
    std::string role;
    Kind kind;
    bool exists = false;  // then `id` (device, inode) tells hard links apart from other files
    std::pair<unsigned long long, unsigned long long> id{};
  };
  void add(const std::filesystem::path& path, std::string role, Kind kind);
  std::vector<Entry> entries_;
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> pending_;  // target, temporary
  std::vector<std::function<void()>> after_;
  bool active_ = false, committed_ = false;
  int uncaught_at_check_ = 0;
};

}  // namespace tbc
