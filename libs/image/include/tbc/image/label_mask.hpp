// Label masks: one byte per pixel, 0 pore, 1 BC, 2 TGO, 3 TC (docs/formats.md, "Label mask").
// Row 0 of the image is the top of the coating; the physical y axis points up from the bottom row.
#pragma once
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

namespace tbc {

/// A label mask with its pixel size.
struct LabelMask {
  cv::Mat labels;           ///< CV_8UC1, values 0..3
  double pixel_size = 0;    ///< edge of one square pixel [m]
  std::string source;       ///< file it came from (for messages)

  int width() const { return labels.cols; }
  int height() const { return labels.rows; }
  /// Label at physical point (x, y) [m], origin at the bottom-left corner; 0 outside.
  std::uint8_t label_at(double x, double y) const;
};

/// Reads a mask image. `pixel_size` (metres) if given, else from the JSON metadata beside it
/// (same stem, .json, key "pixel_size"). Throws InputError / IoError naming the file and problem:
/// not an image, empty, not one 8-bit channel, labels other than 0..3, no material, no pixel size.
LabelMask read_label_mask(const std::filesystem::path& path, std::optional<double> pixel_size = std::nullopt);

/// The mask a sem2mesh metadata JSON names ("mask", beside the JSON; default: the JSON's name
/// with .png). InputError/IoError naming the JSON when it cannot be read.
std::filesystem::path label_mask_path_from_metadata(const std::filesystem::path& json_path);

/// Reads the "pixel_size" and "mask" entries of a sem2mesh metadata JSON, then the mask.
LabelMask read_label_mask_from_metadata(const std::filesystem::path& json_path);

}  // namespace tbc
