// Fuzzes the packing reader: any bytes as packing.h5 must give a packing or an IoError.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>

#include "tbc/core/errors.hpp"
#include "tbc/io/packing_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto path = std::filesystem::temp_directory_path() / ("fuzz_packing_" + std::to_string(::getpid()) + ".h5");
  {
    std::ofstream f(path, std::ios::binary);
    f.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    tbc::read_packing(path);
  } catch (const tbc::IoError&) {
  }
  return 0;
}
