// Archive: a flat store of named arrays, the in-memory form of a checkpoint. The time loop, the
// effects and `simulate` each put their state under their own key prefix ("loop/t",
// "effect/tgo_growth/h", "probe/P1/sxx"); libs/io writes and reads it as HDF5 (docs/formats.md,
// "Checkpoint file"). Doubles are stored bit for bit, so a resumed run continues from exactly the
// state it left. Asking for a key that is absent, or for one value of a longer array, is an
// IoError naming the source file and the key.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace tbc {

class Archive {
 public:
  void put(const std::string& key, std::vector<double> values) { reals_[key] = std::move(values); }
  void put(const std::string& key, double value) { reals_[key] = {value}; }
  void put_ints(const std::string& key, std::vector<std::int64_t> values) { ints_[key] = std::move(values); }
  void put_int(const std::string& key, std::int64_t value) { ints_[key] = {value}; }
  void put_text(const std::string& key, std::string text) { texts_[key] = std::move(text); }

  bool has(const std::string& key) const { return reals_.count(key) || ints_.count(key) || texts_.count(key); }
  const std::vector<double>& reals(const std::string& key) const;
  /// The single value stored under `key`.
  double real(const std::string& key) const;
  const std::vector<std::int64_t>& ints(const std::string& key) const;
  std::int64_t integer(const std::string& key) const;
  const std::string& text(const std::string& key) const;
  /// reals(key), checked to hold `n` values.
  const std::vector<double>& reals(const std::string& key, std::size_t n) const;

  const std::map<std::string, std::vector<double>>& all_reals() const { return reals_; }
  const std::map<std::string, std::vector<std::int64_t>>& all_ints() const { return ints_; }
  const std::map<std::string, std::string>& all_texts() const { return texts_; }

  /// Where the archive came from, for messages ("run.checkpoint.h5"); empty in memory.
  std::string source;

 private:
  [[noreturn]] void missing(const std::string& key, const char* kind) const;
  std::map<std::string, std::vector<double>> reals_;
  std::map<std::string, std::vector<std::int64_t>> ints_;
  std::map<std::string, std::string> texts_;
};

}  // namespace tbc
