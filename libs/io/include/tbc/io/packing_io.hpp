// Reading and writing packing files (HDF5). The schema is documented in docs/formats.md
// ("Packing file") and this is the only code that knows it.
#pragma once
#include <filesystem>

#include "tbc/core/packing.hpp"

namespace tbc {

/// Current schema version of packing files.
inline constexpr std::int64_t kPackingFormatVersion = 1;

/// Writes `packing` to `path` atomically (temporary file, fsync, rename). Throws IoError.
void write_packing(const std::filesystem::path& path, const Packing& packing);

/// Reads and validates a packing file: format tag, array lengths, bond indices, labels.
/// Throws IoError naming the file and the offending dataset or attribute.
Packing read_packing(const std::filesystem::path& path);

/// Writes a ParaView view of the packing (.vtp: discs as points with radius, layer and boundary
/// flags; bonds as lines with the interface flag). Throws IoError.
void write_packing_vtp(const std::filesystem::path& path, const Packing& packing);

}  // namespace tbc
