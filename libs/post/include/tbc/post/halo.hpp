// Region averages and the mesoscale "halo" stress: at each particle, the area-weighted mean of
// the Zhou stress over the particles whose centres lie within a radius R of it (Moukadiri et al.,
// cited in the paper), which smooths the particle-scale fluctuation of a random packing. Stresses
// in Pa, lengths in m.
#pragma once
#include <cstdint>
#include <vector>

namespace tbc::post {

/// Options of the halo average.
struct HaloOptions {
  double radius = 0;        ///< halo radius R [m], > 0
  bool same_layer = true;   ///< average only over particles of the same layer (no smearing across interfaces)
};

/// The smoothed stress [Pa] and the number of particles in each halo.
struct HaloStress {
  std::vector<double> xx, yy, xy;
  std::vector<std::int32_t> count;
};

/// Halo average of (sxx, syy, sxy), weights pi r_j^2, over |x_j - x_i| <= R. O(N) with a cell grid.
HaloStress halo_stress(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& radius,
                       const std::vector<std::uint8_t>& layer, const std::vector<double>& sxx,
                       const std::vector<double>& syy, const std::vector<double>& sxy, const HaloOptions& options);

/// Axis-aligned box [m] and an optional layer filter (0 = all layers).
struct Region {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::uint8_t layer = 0;
  /// True when particle (x, y) of layer `l` is in the region.
  bool contains(double x, double y, std::uint8_t l) const {
    return x >= x0 && x <= x1 && y >= y0 && y <= y1 && (layer == 0 || l == layer);
  }
};

/// Area-weighted (pi r^2) mean and the count over a region.
struct RegionMean {
  double mean = 0;
  std::size_t count = 0;
};
RegionMean region_mean(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& radius,
                       const std::vector<std::uint8_t>& layer, const std::vector<double>& values, const Region& region);

/// Coefficient of variation std / |mean| of `values` over the particles with mask[i] (all when
/// mask is empty); plain (unweighted) statistics. Returns NaN for fewer than 2 values or mean 0.
double coefficient_of_variation(const std::vector<double>& values, const std::vector<char>& mask = {});

}  // namespace tbc::post
