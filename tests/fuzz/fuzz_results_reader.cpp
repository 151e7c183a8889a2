// Fuzzes the results reader with raw bytes: any bytes as results.h5 must give a ResultsFile whose
// frames, fields and probes read back, or an IoError/InputError; never a crash, a hang or an
// unbounded allocation. Not run in CI (HDF5 1.10.8's own use-after-free, tests/fuzz/CMakeLists.txt);
// fuzz_results_content is its CI twin.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>

#include "readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto path = std::filesystem::temp_directory_path() / ("fuzz_results_" + std::to_string(::getpid()) + ".h5");
  {
    std::ofstream f(path, std::ios::binary);
    f.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  tbc_fuzz::read_whole_results(path);
  return 0;
}
