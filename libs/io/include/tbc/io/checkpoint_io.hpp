// Checkpoint files (HDF5): the one place that knows their schema (docs/formats.md, "Checkpoint
// file"). A checkpoint holds an Archive (tbc/core/archive.hpp): float64, int64 and text entries
// under /real, /int and /text, one dataset per key with '/' in the key written as ':', doubles bit
// for bit. Root attributes: format = "tbc-checkpoint", format_version.
#pragma once
#include <filesystem>

#include "tbc/core/archive.hpp"

namespace tbc {

inline constexpr const char* kCheckpointFormat = "tbc-checkpoint";
inline constexpr std::int64_t kCheckpointFormatVersion = 1;

/// Writes `archive` as `path` atomically: a temporary file beside it, fsync, then an existing
/// `path` is renamed to `previous` (when given) and the temporary file to `path`, and the folder
/// is fsynced. Killed at any moment, the last complete checkpoint survives under one of the two
/// names. IoError naming the file on failure.
void write_checkpoint(const std::filesystem::path& path, const Archive& archive,
                      const std::filesystem::path& previous = {});

/// True when `path` is a regular HDF5 file with the root attribute format = "tbc-checkpoint":
/// the only files simulate replaces or removes at a checkpoint path.
bool is_checkpoint_file(const std::filesystem::path& path);

/// Reads a checkpoint; IoError naming the file when it is missing, not HDF5, not a checkpoint
/// (format attribute), of another format version, or truncated. The archive's `source` is `path`.
Archive read_checkpoint(const std::filesystem::path& path);

}  // namespace tbc
