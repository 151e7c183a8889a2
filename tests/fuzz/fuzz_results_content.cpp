// Fuzzes the results reader with well-formed HDF5 files of wrong content: each input is a list of
// mutations (h5_mutate.hpp) applied to a valid results file, the template named by the
// environment variable TBC_FUZZ_TEMPLATE (set by the ctest test), then read as a tool reads it.
// The reader must accept the file or refuse it with IoError/InputError: never crash, hang or
// allocate without bound.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "h5_mutate.hpp"
#include "readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<char> original = [] {
    const char* name = std::getenv("TBC_FUZZ_TEMPLATE");
    if (!name || !std::filesystem::is_regular_file(name)) {
      std::fprintf(stderr, "fuzz_results_content: TBC_FUZZ_TEMPLATE must name a valid results file\n");
      std::abort();
    }
    return tbc_fuzz::read_bytes(name);
  }();
  static const auto path = std::filesystem::temp_directory_path() / ("fuzz_results_content_" + std::to_string(::getpid()) + ".h5");
  tbc_fuzz::write_bytes(path, original);
  FuzzedDataProvider fdp(data, size);
  tbc_fuzz::mutate(path, fdp);
  tbc_fuzz::read_whole_results(path);
  return 0;
}
