// Fuzzes the packing reader with raw bytes: any bytes as packing.h5 must give a packing or an
// IoError. Not run in CI (HDF5 1.10.8's own use-after-free, tests/fuzz/CMakeLists.txt);
// fuzz_packing_content is its CI twin.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>

#include "readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto path = std::filesystem::temp_directory_path() / ("fuzz_packing_" + std::to_string(::getpid()) + ".h5");
  {
    std::ofstream f(path, std::ios::binary);
    f.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  tbc_fuzz::read_whole_packing(path);
  return 0;
}
