// The whole `pack` job as one call: discs over a domain, labels, boundary sets, bonds, quality.
#pragma once
#include <string>
#include <vector>

#include "tbc/core/packing.hpp"
#include "tbc/packing/bond_network.hpp"
#include "tbc/packing/domain.hpp"
#include "tbc/packing/rcp.hpp"

namespace tbc {

/// A packing graded towards the interfaces: the local mean radius is r_far / ratio at an interface
/// and blends to r_far at `width` from the nearest one (smoothstep in the distance, so the fine
/// size holds flat next to the interface, where the stress gradients are steepest). The count
/// is kept: r_far follows from it and the target fraction. ratio == 1 is the uniform packing.
struct Grading {
  double ratio = 1;
  double width = 1e-6;  ///< [m]
  bool enabled() const { return ratio != 1; }
  /// Local mean radius / r_far at distance d [m] from the nearest interface.
  double size_at(double d) const;
};

/// Parses "RATIO[,WIDTH]" (RATIO in [1, 10], WIDTH > 0 m); InputError naming `flag` on error.
Grading parse_grading(const std::string& text, const std::string& flag);

struct PackOptions {
  RcpOptions rcp;              ///< particles = discs wanted on material (pores excluded)
  BondNetworkOptions bonds;
  Grading grading;             ///< needs a domain with interfaces (has_interface_distance: curves or a two-material mask)
};

/// Figures of one zone of a graded packing (by distance from the nearest interface).
struct ZoneQuality {
  std::string name;             ///< "near", "blend", "far"
  double d_min = 0, d_max = 0;  ///< distance range [m] (d_max infinite for "far")
  std::int64_t particles = 0;
  double mean_radius = 0;       ///< [m]
  double target_mean_radius = 0;///< mean of r_far * size_at(d) over the zone's discs [m]
  double packing_fraction = 0;  ///< over Delaunay faces whose centroid lies in the zone (edges, pores left out)
  double coordination = 0;      ///< mean bonds of the zone's discs off the domain edges
};

/// What a graded packing adds to the quality figures.
struct GradingReport {
  double far_radius = 0;        ///< [m]
  std::vector<ZoneQuality> zones;
};

/// Packs the domain's bounding box (graded with pores: the box count scaled by the share of the
/// 1 / g^2 number density on material, so that the count on material stays), drops discs whose centre lies in a pore, bonds the rest,
/// keeps the largest bonded component, tags the boundary sets and computes the quality figures
/// (per zone into `grading_report` when graded and given). Throws InputError for impossible inputs.
Packing make_packing(const Domain& domain, const PackOptions& options, GradingReport* grading_report = nullptr);

}  // namespace tbc
