// The `--summary file.json` every tool writes for scripts: a flat JSON object of results.
#pragma once
#include <filesystem>

#include <nlohmann/json.hpp>

namespace tbc {

/// Writes `summary` (pretty-printed) to `path` atomically. NaN or Inf values are refused with
/// a NumericalError naming the key, since JSON cannot carry them and a script must not read null.
void write_summary(const std::filesystem::path& path, const nlohmann::json& summary);

/// Throws NumericalError naming the first non-finite number found in `j` (key path given).
void check_finite(const nlohmann::json& j, const std::string& where = "");

}  // namespace tbc
