// Fuzzes the label-mask reader: any bytes as labels.png must give a mask or an InputError/IoError;
// a mask read gives an interface distance field that is non-negative (NaN fails) where it exists.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>

#include "tbc/core/errors.hpp"
#include "tbc/image/label_mask.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto path = std::filesystem::temp_directory_path() / ("fuzz_mask_" + std::to_string(::getpid()) + ".png");
  {
    std::ofstream f(path, std::ios::binary);
    f.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    auto m = tbc::read_label_mask(path, 1e-7);
    (void)m.label_at(0.5e-7, 0.5e-7);
    if (m.labels.total() <= (1u << 16)) {  // the interface distance field (16 grid points per pixel) on small masks
      const auto f = tbc::interface_distance_field(m);
      if (f.interfaces > 0 && !(f.at(0.5e-7, 0.5e-7) >= 0 && f.at(1e-3, -1e-3) >= 0)) __builtin_trap();
    }
  } catch (const tbc::InputError&) {
  } catch (const tbc::IoError&) {
  }
  return 0;
}
