// What the fuzzers do with a file once it is on disk: read everything a tool would read. A reader
// may only refuse with IoError or InputError; anything else escapes and the fuzzer reports it.
#pragma once
#include <cstddef>
#include <filesystem>

#include "tbc/core/errors.hpp"
#include "tbc/io/packing_io.hpp"
#include "tbc/io/results_io.hpp"

namespace tbc_fuzz {

inline void read_whole_results(const std::filesystem::path& path) {
  try {
    const tbc::ResultsFile res(path);
    (void)res.attribute("tool");
    (void)res.thickness();
    (void)res.has_temperature();
    (void)res.effects();
    for (std::size_t k = 0; k < res.frames() && k < 4; ++k) {
      (void)res.read_frame(k);
      (void)res.layer(k);
      for (const auto& b : res.bond_fields(k)) (void)res.read_bond_field(k, b);
    }
    if (res.frames() > 0) (void)res.select_frame("last"), (void)res.nearest_frame(0.0);
    for (const auto& n : res.probe_names()) (void)res.read_probe(n);
  } catch (const tbc::IoError&) {
  } catch (const tbc::InputError&) {
  }
}

inline void read_whole_packing(const std::filesystem::path& path) {
  try {
    (void)tbc::read_packing(path);
  } catch (const tbc::IoError&) {
  } catch (const tbc::InputError&) {
  }
}

}  // namespace tbc_fuzz
