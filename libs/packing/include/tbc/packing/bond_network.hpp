// The bond network of a packing, from a CGAL 2D Delaunay triangulation of the disc centres.
//
// Each Delaunay edge has a normalised gap g = (d - r_i - r_j) / min(r_i, r_j) (negative where the
// discs overlap). Edges are taken in order of increasing g until the mean coordination reaches
// the target; the gap of the last one taken is the gap tolerance. So the tolerance is chosen by the
// target coordination, as Haddad et al. (2015) do. Discs on a domain edge lost their neighbours
// beyond it, so the mean over all discs lies below the mean over the bulk; the target is met by
// the average of the two, which keeps both within a few hundredths of it. Before that, each disc keeps its `min_bonds`
// closest edges (if their gap is below `max_gap_ratio`) so that no disc is left loose.
#pragma once
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace tbc {

struct BondNetworkOptions {
  double target_coordination = 4.6;
  int min_bonds = 2;            ///< bonds every disc keeps if it can
  double max_gap_ratio = 0.5;   ///< never bond across a gap wider than this times the smaller radius
};

struct BondNetwork {
  std::vector<std::int32_t> i, j;                ///< bonds, i < j, sorted
  std::vector<std::array<std::int32_t, 3>> triangles;  ///< finite Delaunay faces (for local statistics)
  std::vector<double> triangle_max_gap;          ///< largest normalised edge gap of each face
  double gap_tolerance = 0;                      ///< normalised gap of the last edge taken
  std::int64_t kept_for_min_bonds = 0;           ///< bonds beyond the tolerance kept so that no disc is loose
};

/// Builds the network for discs (x, y, r). Deterministic for the same input.
/// `on_edge` (optional, one flag per disc) marks the discs on a domain edge.
BondNetwork build_bond_network(const std::vector<double>& x, const std::vector<double>& y,
                               const std::vector<double>& r, const BondNetworkOptions& options,
                               const std::vector<char>& on_edge = {});

/// Bonds across a symmetry line to the mirror images of the discs: the Delaunay edges between
/// the discs near the line x = coord (axis 0) or y = coord (axis 1) and their images across it,
/// kept where the normalised gap is at most gap_tolerance (the packing's own bond rule). Each
/// pair (i, j), i <= j, stands for the bond from disc i to the image of disc j and, by symmetry,
/// from j to the image of i; i == j is a disc bonded to its own image. Sorted, no repeats.
std::vector<std::pair<std::int32_t, std::int32_t>> mirror_bond_pairs(const std::vector<double>& x,
                                                                     const std::vector<double>& y,
                                                                     const std::vector<double>& r, int axis,
                                                                     double coord, double gap_tolerance);

}  // namespace tbc
