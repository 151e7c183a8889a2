// Label masks: one byte per pixel, 0 pore, 1 BC, 2 TGO, 3 TC (docs/formats.md, "Label mask").
// Row 0 of the image is the top of the coating; the physical y axis points up from the bottom row.
#pragma once
#include <cstdint>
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

/// Distance to the nearest interface between two different material labels of a mask (BC/TGO,
/// TGO/TC, BC/TC). Pores (label 0) and the image edge are not interfaces: a material pixel next to a
/// pore or the edge is no nearer to an interface for it.
///
/// The interface is the staircase of pixel edges between two 4-adjacent pixels of different
/// materials; the field holds the exact Euclidean distance (cv::distanceTransform, DIST_L2,
/// DIST_MASK_PRECISE) to that staircase sampled every half pixel (each edge's ends and midpoint),
/// on a grid of half the pixel spacing (pixel centres, edge midpoints and pixel corners), and is
/// bilinear between. The staircase is all a mask knows of the boundary: against the smooth curve
/// the labels were drawn from (each pixel labelled by its centre), the field is within half a
/// pixel, no better (tests/unit/image/test_interface_distance.cpp). Memory: 16 bytes per mask
/// pixel (20 while it is built).
struct InterfaceDistanceField {
  cv::Mat distance;          ///< CV_32FC1, (2 rows - 1) x (2 cols - 1) [m]; empty when interfaces == 0
  double pixel_size = 0;     ///< of the mask [m]
  int rows = 0;              ///< of the mask
  std::int64_t interfaces = 0;  ///< pixel edges between two different materials
  /// Distance [m] at physical (x, y) (origin at the bottom-left corner, as LabelMask::label_at),
  /// bilinear between grid points, clamped to the nearest grid point outside the pixel centres'
  /// hull. Needs interfaces > 0.
  double at(double x, double y) const;
};

/// The interface distance field of `mask` (interfaces == 0 and an empty field when no two
/// different materials touch).
InterfaceDistanceField interface_distance_field(const LabelMask& mask);

}  // namespace tbc
