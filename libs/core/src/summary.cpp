// Summary JSON writing with a finiteness check: a NaN never reaches a script silently.
#include "tbc/core/summary.hpp"

#include <cmath>

#include "tbc/core/atomic_file.hpp"
#include "tbc/core/errors.hpp"

namespace tbc {

void check_finite(const nlohmann::json& j, const std::string& where) {
  if (j.is_number_float()) {
    if (!std::isfinite(j.get<double>())) throw NumericalError("non-finite value in result '" + where + "'");
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) check_finite(it.value(), where.empty() ? it.key() : where + "." + it.key());
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) check_finite(j[i], where + "[" + std::to_string(i) + "]");
  }
}

void write_summary(const std::filesystem::path& path, const nlohmann::json& summary) {
  check_finite(summary);
  write_text_atomic(path, summary.dump(2) + "\n");
}

}  // namespace tbc
