// Fuzzes the results reader with well-formed HDF5 files of wrong content: each input is a list of
// mutations (h5_mutate.hpp) applied to a valid results file, one of the templates named by the
// environment variable TBC_FUZZ_TEMPLATE (':'-separated; set by the ctest test), then read as a
// tool reads it.
// The reader must accept the file or refuse it with IoError/InputError: never crash, hang or
// allocate without bound.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "h5_mutate.hpp"
#include "readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto templates = tbc_fuzz::templates_from_environment("fuzz_results_content");
  static const auto path = std::filesystem::temp_directory_path() / ("fuzz_results_content_" + std::to_string(::getpid()) + ".h5");
  FuzzedDataProvider fdp(data, size);
  tbc_fuzz::mutate_template(path, templates, fdp);
  tbc_fuzz::read_whole_results(path);
  return 0;
}
