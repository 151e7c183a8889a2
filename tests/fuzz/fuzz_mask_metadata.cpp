// Fuzzes the sem2mesh metadata reader (labels.json beside a valid mask): any bytes must give a mask
// or an InputError/IoError.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "tbc/core/errors.hpp"
#include "tbc/image/label_mask.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("fuzz_meta_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    cv::Mat labels(8, 8, CV_8UC1, cv::Scalar(1));
    labels.rowRange(0, 4).setTo(3);
    cv::imwrite((d / "labels.png").string(), labels);
    return d;
  }();
  {
    std::ofstream f(dir / "labels.json", std::ios::binary);
    f.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    tbc::read_label_mask_from_metadata(dir / "labels.json");
  } catch (const tbc::InputError&) {
  } catch (const tbc::IoError&) {
  }
  return 0;
}
