// halo_smoothing: the stress the Norton law sees, averaged over a halo of each particle.
//
// Why: Zhou's per-particle stress scatters (CoV of sigma_e 20-30 % in a random packing), and a
// creep law driven by it creeps where the stress happens to be high. By reciprocity the body's
// creep is the stress-weighted mean of the particle rates, so it runs fast by the variance of the
// field: a clamped bar relaxes 10 % fast, and sigma^n (n = 3, 5) amplifies the scatter (Jensen).
// Averaging over a few particle diameters (the halo of Moukadiri et al. 2019) removes the
// particle-scale part of the scatter and keeps the layer-scale field.
//
// How, so that the creep update stays stable and a uniform stress still creeps uniformly:
//   rate = S g(S sigma),  g the Norton law per particle,
// with one symmetric smoothing operator S = D K D W: K_ij = (1 - d_ij^2 / h^2)^2 for particles of
// the same layer within the halo radius h (never across a layer interface: the stress jumps there),
// W = diag(Omega_j / mean Omega), and D the diagonal that makes every row sum to one (symmetric
// Sinkhorn scaling). Then S maps a uniform field onto itself, keeps the Omega-weighted total, and is
// self-adjoint in the Omega-weighted product, so S dg/dsigma S is positive semi-definite: the creep
// operator has real, non-negative eigenvalues (the RKC and Heun bounds hold), and the scheme is the
// gradient flow of a smoothed Norton potential. A one-sided mean (rate = g(S sigma)) has complex
// eigenvalues near edges and interfaces and was unstable.
#pragma once
#include <cstdint>
#include <vector>

#include "tbc/lattice/lattice.hpp"

namespace tbc {

class HaloSmoothing {
 public:
  HaloSmoothing() = default;
  /// Neighbours within `radius` (in mean particle radii) of each particle, by reference position.
  HaloSmoothing(const Lattice& lat, double radius_in_mean_radii);

  /// Rebuilds the row scaling when the layer labels or the areas differ from the last call's
  /// (tgo_growth converts particles); cheap otherwise.
  void update(const Lattice& lat, const std::vector<double>& omega);
  /// out = S in (one scalar field, one value per particle): apply_interleaved with one field.
  void apply(const std::vector<double>& in, std::vector<double>& out) const;
  /// S applied to each of the `fields` components of an interleaved field (value c of particle p
  /// at v[fields * p + c]; 1 to 4 fields), in place: one pass over the halos.
  void apply_interleaved(std::vector<double>& v, std::size_t fields) const;
  /// Mean number of same-layer particles in a halo (the particle included).
  double mean_halo_size() const;
  bool empty() const { return offset_.empty(); }

 private:
  std::vector<std::size_t> offset_;  ///< CSR rows: particle p's halo is [offset_[p], offset_[p+1])
  std::vector<std::int32_t> index_;  ///< neighbours (the particle itself included)
  std::vector<double> kernel_;       ///< K_ij (any layer)
  std::vector<double> weight_;       ///< S_ij of the current layers and areas
  std::vector<std::uint8_t> layers_;  ///< the labels weight_ was built for
  std::vector<double> omega_;
};

}  // namespace tbc
