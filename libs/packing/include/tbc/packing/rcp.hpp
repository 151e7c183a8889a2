// Random close packing of polydisperse discs in a rectangle (Haddad et al. 2015 targets:
// packing fraction 0.85, radius spread 0.3, isotropic).
//
// Method: radii uniform in [(1-s) r_m, (1+s) r_m]; centres uniform at random in a periodic box;
// then the overlap energy sum (1/2) k delta^2 is minimised with FIRE (Bitzek et al. 2006), which
// jams the discs into an isotropic, disordered state. The box is periodic so that the density is
// that of the bulk up to the domain edges (walls would leave a loose strip along each edge). If the jammed state holds overlaps above the
// allowed ratio, all radii shrink a little and FIRE runs again (a slow approach to the jamming point
// from above). Deterministic for a seed: one thread, a fixed order of operations.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

namespace tbc {

/// How the packing meets the domain edges.
enum class PackingEdges {
  kPeriodicCut,  ///< packed periodic, cut by the edges: bulk density everywhere, rough edges
  kWalls,        ///< packed against flat walls: every edge disc touches its edge, a looser edge strip
};

/// Inputs of the random close packing.
struct RcpOptions {
  std::int64_t particles = 0;       ///< number of discs; if 0, derived from mean_radius
  double mean_radius = 0;           ///< [m]; if 0, derived from particles
  double radius_spread = 0.3;       ///< s in [0, 0.9]
  double packing_fraction = 0.85;   ///< target disc area / box area
  double max_overlap_ratio = 0.009; ///< allowed largest overlap / min(r_i, r_j) after relaxation
  std::uint64_t seed = 1;
  bool progress = false;            ///< report relaxation progress on stderr
  PackingEdges edges = PackingEdges::kPeriodicCut;
  /// Graded packings: the local mean radius over the far-field mean radius at a point (x, y) [m]
  /// of the box, in (0, 1]; each disc's radius is this times its polydisperse factor (1 + s u), so
  /// the spread stays s around the local mean. Empty: uniform. Needs `particles` (the count is
  /// what is kept; the far-field radius follows from the target fraction).
  std::function<double(double, double)> size_field;
};

/// Discs of a packing (metres) and how the relaxation went.
struct DiscSet {
  std::vector<double> x, y, r;
  double mean_radius = 0;        ///< r_m after any shrinking [m]; graded: the mean over all discs
  double far_radius = 0;         ///< mean radius where the size field is 1 [m] (uniform: mean_radius)
  double packing_fraction = 0;   ///< sum pi r^2 / box area
  double max_overlap_ratio = 0;  ///< over disc pairs (minimum image)
  double mean_overlap_ratio = 0; ///< over overlapping pairs
  std::int64_t iterations = 0;   ///< FIRE iterations in all
  int shrink_rounds = 0;
  int size_resets = 0;           ///< graded: radii re-set to the size field at the discs' positions
};

/// Packs disc centres into [0, width) x [0, height) (discs on an edge reach past it). Throws InputError for impossible inputs (box too
/// small for one disc, spread out of range, no particle count or radius).
DiscSet random_close_packing(double width, double height, const RcpOptions& options);

}  // namespace tbc
