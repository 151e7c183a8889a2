#include "tbc/core/archive.hpp"

#include "tbc/core/errors.hpp"

namespace tbc {

void Archive::missing(const std::string& key, const char* kind) const {
  throw IoError((source.empty() ? std::string("archive") : source) + ": checkpoint entry '" + key + "' (" + kind +
                ") is missing or has the wrong size; the file is not a checkpoint of this run");
}

const std::vector<double>& Archive::reals(const std::string& key) const {
  const auto it = reals_.find(key);
  if (it == reals_.end()) missing(key, "float64 array");
  return it->second;
}

const std::vector<double>& Archive::reals(const std::string& key, std::size_t n) const {
  const auto& v = reals(key);
  if (v.size() != n) missing(key, ("float64 [" + std::to_string(n) + "]").c_str());
  return v;
}

double Archive::real(const std::string& key) const { return reals(key, 1)[0]; }

const std::vector<std::int64_t>& Archive::ints(const std::string& key) const {
  const auto it = ints_.find(key);
  if (it == ints_.end()) missing(key, "int64 array");
  return it->second;
}

std::int64_t Archive::integer(const std::string& key) const {
  const auto& v = ints(key);
  if (v.size() != 1) missing(key, "int64 [1]");
  return v[0];
}

const std::string& Archive::text(const std::string& key) const {
  const auto it = texts_.find(key);
  if (it == texts_.end()) missing(key, "text");
  return it->second;
}

}  // namespace tbc
