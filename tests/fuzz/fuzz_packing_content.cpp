// Fuzzes the packing reader with well-formed HDF5 files of wrong content: each input is a list of
// mutations (h5_mutate.hpp) applied to a valid packing file, one of the templates named by the
// environment variable TBC_FUZZ_TEMPLATE (':'-separated; set by the ctest test), then read as a
// tool reads it.
// The reader must accept the file or refuse it with IoError/InputError: never crash, hang or
// allocate without bound.
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "h5_mutate.hpp"
#include "readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::vector<char>> templates = [] {
    std::vector<std::vector<char>> files;
    const char* names = std::getenv("TBC_FUZZ_TEMPLATE");
    std::string list = names ? names : "";
    for (std::size_t a = 0; a <= list.size();) {
      const std::size_t b = std::min(list.find(':', a), list.size());
      const std::string name = list.substr(a, b - a);
      if (!name.empty() && std::filesystem::is_regular_file(name)) files.push_back(tbc_fuzz::read_bytes(name));
      a = b + 1;
    }
    if (files.empty()) {
      std::fprintf(stderr, "fuzz_packing_content: TBC_FUZZ_TEMPLATE must name valid packing files (separated by ':')\n");
      std::abort();
    }
    return files;
  }();
  static const auto path = std::filesystem::temp_directory_path() / ("fuzz_packing_content_" + std::to_string(::getpid()) + ".h5");
  FuzzedDataProvider fdp(data, size);
  tbc_fuzz::write_bytes(path, templates[fdp.ConsumeIntegralInRange<std::size_t>(0, templates.size() - 1)]);
  tbc_fuzz::mutate(path, fdp);
  tbc_fuzz::read_whole_packing(path);
  return 0;
}
