// stress_calibration: a per-particle correction of the stress the Norton law sees, from the
// lattice's own response to uniform stress states.
//
// Why: Zhou's stress of a particle scatters about the continuum stress by the particle's geometry
// (its bonds and cell), also after the halo mean. A law driven by it creeps as a body with a
// scattered Norton factor: (1 + beta)^n on average is 1 + n (n - 1) / 2 <beta^2> > 1 (Jensen), and
// the scatter that creep cannot even out (compatible rate patterns) stays for the whole history.
// How: three elastic solves of the lattice under unit uniform stress states (xx, yy, xy: tractions
// on the four box sides, one particle held). Their measured stresses (Zhou, then the halo mean
// when on) form a 3 x 3 response M_i per particle; the law sees C_i s_i with C_i = Mbar M_i^-1,
// Mbar the Omega-weighted body mean of M_i. So a uniform stress state reads as the same stress in
// every particle, and the body mean of the measure is kept (C_i maps the mean response onto itself).
// Then a uniform load creeps uniformly, which is stress-free, and stays so for all time.
// Mirror sides: the normal states keep the mirror (a symmetry plane of theirs); the shear state,
// antisymmetric across it, is solved on the box without the mirror bonds.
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
  /// Solves the three reference states on `lat` (its sections as now, no eigen-elongations).
  void prepare(const Lattice& lat);
  bool prepared() const { return !u_[0].empty(); }
  /// Builds C_i with the areas `omega` and the smoothing `halo` (empty: none); frees the states.
  void build(const std::vector<double>& omega, const HaloSmoothing& halo);
  bool built() const { return !c_.empty(); }
  /// s <- C_i s per particle (xx, yy, xy).
  void apply(ParticleStress& s) const;
  /// Largest |C_i - I| entry (a report of how far the correction reaches).
  double largest_correction() const { return largest_; }

 private:
  std::array<Lattice, 3> lattice_;  ///< per state (the shear state without mirror bonds)
  std::array<std::vector<double>, 3> u_;
  std::vector<std::array<double, 9>> c_;  ///< row-major C_i
  double largest_ = 0;
};

}  // namespace tbc
