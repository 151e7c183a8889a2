// Pixel size from the metadata a microscope or an image program writes into the file.
//
// TIFF (through libtiff), in this order, the first found wins:
//   1. FEI / Thermo Fisher text tag 34682: "PixelWidth=" and "PixelHeight=" in metres (its [Scan]
//      section);
//   2. Zeiss SmartSEM text tag 34118: "Image Pixel Size = 2.5 nm" (pm, nm, um / micron / µm, mm);
//   3. ImageJ: ImageDescription "ImageJ=..." with "unit=micron" (nm, um, mm, cm, m) and
//      XResolution / YResolution in pixels per unit;
//   4. XResolution / YResolution with ResolutionUnit inch or centimetre.
// PNG: the pHYs chunk with unit metre. JPEG: the JFIF density with unit dots per inch or per cm.
// Resolution fields (4., PNG, JPEG) are written by every image program, mostly with the screen
// or print defaults of 72, 96 or 300 dpi; a resolution giving pixels larger than 10 um is taken as
// such a default, not as a microscope scale, and ignored (`ignored` says so).
#pragma once
#include <filesystem>
#include <optional>
#include <string>

namespace tbc {

/// What read_pixel_size found.
struct PixelSizeLookup {
  std::optional<double> metres;  ///< edge of one (square) pixel [m]; empty if the file has none
  std::string source;            ///< where it came from, e.g. "TIFF XResolution 25400000 per cm"
  std::string ignored;           ///< a resolution field that was there but not taken, and why
};

/// Largest pixel size taken from a resolution field [m] (coarser is a display default).
constexpr double kMaxResolutionPixelSize = 10e-6;

/// Reads the pixel size from the metadata of the image file at `path` (TIFF, PNG or JPEG; other
/// formats: none). Throws InputError naming the file when a field is there but unusable: pixels
/// not square (width and height differ by more than 1 %), a size that is not a positive number.
PixelSizeLookup read_pixel_size(const std::filesystem::path& path);

}  // namespace tbc
