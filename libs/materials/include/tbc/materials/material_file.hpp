// Reading material tables from TOML (format in docs/formats.md, "Materials file").
// The file says its units: units = "si" (Pa, 1/K, s^-1 Pa^-n) or units = "paper" (GPa, 1e-6/degC,
// s^-1 MPa^-n); values are converted to SI once, here. Every problem of the file is reported in
// one tbc::InputError, one line each, as `file.toml:LINE: [layers.BC] E = -1: must be > 0 (Pa)`;
// unknown keys suggest the closest valid one.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>

#include "tbc/materials/material_table.hpp"

namespace tbc {

/// Reads a materials file. Throws IoError if it cannot be read, InputError listing every problem.
MaterialSet read_material_set(const std::filesystem::path& path);

/// Parses materials TOML text; `source_name` is the file name used in messages.
MaterialSet parse_material_set(std::string_view text, const std::string& source_name);

/// The default materials file of the project (paper tables 1 and 4, cleaned), relative to the
/// source tree: data/materials/tbc_paper.toml.
inline constexpr const char* kDefaultMaterialsFile = "data/materials/tbc_paper.toml";

}  // namespace tbc
