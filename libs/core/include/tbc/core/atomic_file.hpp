// Writing output files so that a reader never sees a partial one.
// Write to a temporary name beside the target, flush it to disk, then rename over the target:
// a crash or an error leaves either the old complete file or none, never a half-written one.
// While an OutputPlan (tbc/core/output_guard.hpp) is active, the rename of one of its outputs
// waits for the plan's commit, so that the outputs of a run appear together or not at all.
#pragma once
#include <filesystem>
#include <functional>
#include <string>

namespace tbc {

/// A temporary path beside `target` (same directory, so rename is atomic); removed on
/// destruction unless commit() succeeded.
class AtomicOutput {
 public:
  explicit AtomicOutput(std::filesystem::path target);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  /// Where the writer should write.
  const std::filesystem::path& temp_path() const { return temp_; }
  /// fsync the temporary file and rename it to the target (or hand it to the active
  /// OutputPlan, which renames it at its commit). Throws IoError on failure.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

/// Writes `text` to `target` atomically. Throws IoError naming the file on failure.
void write_text_atomic(const std::filesystem::path& target, const std::string& text);

/// Calls `writer(temp_path)` and commits; on any exception the temporary file is removed.
void write_file_atomic(const std::filesystem::path& target,
                       const std::function<void(const std::filesystem::path&)>& writer);

}  // namespace tbc

namespace tbc {
/// Refuses, before any work starts, an output path whose directory does not exist
/// (InputError naming the flag and the path).
void check_output_path(const std::filesystem::path& target, const std::string& flag);
}  // namespace tbc
