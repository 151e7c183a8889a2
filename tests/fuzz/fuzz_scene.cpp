// Fuzzes the scene reader: any bytes as scene.toml must give a Scene or an InputError/IoError,
// never a crash, a sanitizer report or another exception type.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "tbc/core/errors.hpp"
#include "tbc/scene/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto path = std::filesystem::temp_directory_path() / ("fuzz_scene_" + std::to_string(::getpid()) + ".toml");
  {
    std::ofstream f(path, std::ios::binary);
    f.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    tbc::read_scene(path);
  } catch (const tbc::InputError&) {
  } catch (const tbc::IoError&) {
  }
  return 0;
}
