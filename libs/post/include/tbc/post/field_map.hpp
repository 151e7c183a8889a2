// PNG field maps of one frame, drawn headless with OpenCV: discs at their size coloured by a
// per-particle quantity (fields.hpp), a colour bar with units (MPa for stresses), axes in um with
// ticks, the layer interfaces drawn where the layer changes, the time in the title; optionally the
// frame's broken bonds (bond_failure) as crack segments over the field.
#pragma once
#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "tbc/core/packing.hpp"
#include "tbc/io/results_io.hpp"

namespace tbc::post {

struct MapOptions {
  std::string field = "sxx";
  std::optional<std::array<double, 4>> zoom;   ///< x0, y0, x1, y1 [m]; default the whole packing
  std::optional<std::array<double, 2>> range;  ///< colour range in display units (MPa); default robust
  int max_width = 1400, max_height = 1100;     ///< plot area limits [px]
  double halo_radius = 0;                      ///< > 0: colour by the halo-smoothed stress [m]
  bool interfaces = true;
  std::string title_suffix;                    ///< e.g. "(A)"
  /// The run's packing: draws the frame's broken bonds (bond_broken = 1, effect bond_failure) over
  /// the field, each as the crack it stands for: a black segment across the bond at its midpoint,
  /// perpendicular to it, as long as the two discs' mean diameter (the facet between them), so
  /// that the broken bonds of a crack join into its path. InputError when the frame holds no
  /// bond_broken or its length is not the packing's bond count.
  const Packing* cracks = nullptr;
};

/// What was drawn (for logs and tests).
struct MapInfo {
  int width = 0, height = 0;      ///< image size [px]
  double vmin = 0, vmax = 0;      ///< colour range, display units
  std::size_t discs = 0;          ///< discs drawn (inside the zoom box)
  std::string unit;               ///< display unit
  std::size_t cracks = 0;         ///< broken bonds drawn (with MapOptions::cracks)
};

/// Draws frame k of `results` to `png` (written atomically).
MapInfo write_field_map(const std::filesystem::path& png, const ResultsFile& results, std::size_t k,
                        const MapOptions& options);

/// Interface lines between consecutive layer labels: for each of `bins` columns, the height y
/// that best separates label a (below) from label b (above). Points {x, y} [m] per (a, b) pair
/// present; columns without both labels are skipped.
std::vector<std::vector<std::array<double, 2>>> layer_interfaces(const std::vector<double>& x, const std::vector<double>& y,
                                                                 const std::vector<std::uint8_t>& layer, int bins);

}  // namespace tbc::post
