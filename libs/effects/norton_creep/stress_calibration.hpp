// stress_calibration: a per-particle correction of the stress the Norton law sees, from the
// lattice's own response to uniform stress states.
//
// Why: Zhou's stress of a particle scatters about the continuum stress by the particle's geometry
// (its bonds and cell), also after the halo mean. A law driven by it creeps as a body with a
// scattered Norton factor: (1 + beta)^n on average is 1 + n (n - 1) / 2 <beta^2> > 1 (Jensen), and
// the scatter that creep cannot even out (compatible rate patterns) stays for the whole history.
// How: three elastic solves of the lattice under unit uniform stress states (xx, yy, xy: centred
// tractions on the box sides, rigid motion held by one particle). Their measured stresses (Zhou,
// then the halo mean when on) form a 3 x 3 response M_i per particle; the law sees C_i s_i with
// C_i = N M_i^-1. N: 1 for the normal states (their nominal stress on the box: the body fills it),
// and for the shear state its Omega-mean reading (the virial of its forces over the particle
// areas; its load points, the side particles' centres, lie inside the box). So a uniform stress
// state reads as that state in every particle; then a uniform load creeps uniformly, which is
// stress-free, and stays so for all time (the patch test of finite elements).
// Mirror sides: the normal states keep the mirror (a symmetry plane of theirs); the shear state,
// antisymmetric across it, is solved on the box without the mirror bonds.
// Stability: C_i is not symmetric, so the halo's proof (a self-adjoint S dg S, real non-negative
// eigenvalues) no longer covers the creep operator; the step control bounds the error per step,
// and every validation packing tried (1000-16000 discs, n = 1, 3, 5) ran stable. An unbalanced
// reference load did not: a held particle taking a reaction made a neighbour's det M_i < 0 and
// the creep grew without bound (docs/effects.md).
// Limits: computed once, on the lattice at t = 0 and the loop's particle areas of the first rate
// call; sections that change later keep the t = 0 correction; single-layer bodies, plane stress.
#pragma once
#include <array>
#include <vector>

#include "norton_creep/halo_smoothing.hpp"
#include "tbc/lattice/lattice.hpp"
#include "tbc/lattice/stress.hpp"

namespace tbc {

class UniformStateCalibration {
 public:
  /// Solves the three reference states on `lat` (its sections as now, no eigen-elongations): one
  /// factorisation, or two with mirror lines (the shear state's lattice has none).
  void prepare(const Lattice& lat);
  bool prepared() const { return !u_[0].empty(); }
  /// Builds C_i with the areas `omega` and the smoothing `halo` (empty: none); frees the states.
  void build(const std::vector<double>& omega, const HaloSmoothing& halo);
  bool built() const { return !c_.empty(); }
  /// s <- C_i s per particle (xx, yy, xy).
  void apply(ParticleStress& s) const;

 private:
  Lattice normal_;  ///< the lattice of the normal states (and of the shear state without mirror lines)
  Lattice shear_;   ///< with mirror lines: the shear state's lattice, without its mirror bonds
  const Lattice& state_lattice(std::size_t k) const { return k == 2 && !normal_.mirrors.empty() ? shear_ : normal_; }
  std::array<std::vector<double>, 3> u_;
  std::vector<std::array<double, 9>> c_;  ///< row-major C_i
};

}  // namespace tbc
