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
// Layered bodies: a uniform stress state is an equilibrium state of a homogeneous body only (under
// uniform tractions a layered body's stress is not uniform, and calibrating on it would remove its
// interface stresses). So the states are solved on homogeneous copies of the lattice, every bond
// with one layer's beam (beam_section of that layer's E_mu and r_mu, section_share kept), and
// particle i takes M_i from the copy of its own layer: its reading corrected as if the material
// around it were its own. M_i does not depend on the E_mu of the copy (scaling every stiffness
// scales the displacements and leaves the forces of a traction state as they are), only on r_mu
// and the geometry, so there is one copy per distinct r_mu. A single-layer body is its own copy.
// Layer changes (tgo_growth turns top coat into oxide): C_i is a function of the particle's
// current layer and of the halo (which never crosses a layer interface), so it is rebuilt from the
// copies' stored readings whenever the labels change; a layer whose r_mu had no copy gets its copy
// then (1-2 factorisations). The t = 0 correction of a converted particle would be the top coat's
// (its geometry in a top-coat body), and a resumed run, which builds on the lattice it resumes,
// would not repeat it.
// Plane strain: the lattice carries the in-plane response, so the correction applies to the
// in-plane reading (xx, yy, xy); norton_creep then takes sigma_zz from the corrected in-plane
// stress (out_of_plane_stress).
// Mirror sides: the normal states keep the mirror (a symmetry plane of theirs); the shear state,
// antisymmetric across it, is solved on the box without the mirror bonds.
// Stability: C_i is not symmetric, so the halo's proof (a self-adjoint S dg S, real non-negative
// eigenvalues) no longer covers the creep operator; the step control bounds the error per step,
// and every validation packing tried (1000-16000 discs, n = 1, 3, 5) ran stable. An unbalanced
// reference load did not: a held particle taking a reaction made a neighbour's det M_i < 0 and
// the creep grew without bound (docs/effects.md).
// Limits: the copies are the lattice at t = 0 (sections of later changes, such as the
// temperature's E_mu, do not enter: they scale E only), with the loop's particle areas of the first
// rate call. Near an interface the particle's real neighbourhood is not its own material, so
// there a uniform state is read exactly only where the layers' beams agree.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include "norton_creep/halo_smoothing.hpp"
#include "tbc/lattice/lattice.hpp"
#include "tbc/lattice/stress.hpp"

namespace tbc {

class UniformStateCalibration {
 public:
  /// Keeps `lat` (its sections as now, no eigen-elongations) and solves the three reference
  /// states for every layer present: on `lat` itself for a single-layer body, else on one
  /// homogeneous copy per distinct r_mu of `micro` (the beams of each layer; InputError if a
  /// layer present has none). Each copy: one factorisation, or two with mirror lines.
  void prepare(const Lattice& lat, const std::map<std::uint8_t, MicroMaterial>& micro);
  bool prepared() const { return !base_.bonds.empty(); }
  /// Builds C_i for the current layer labels of `lat` with the areas `omega` (kept from the first
  /// call) and the smoothing `halo` (empty: none), when not built yet or when the labels changed
  /// since (solving a copy for a layer new to the body). Returns whether it (re)built.
  bool update(const Lattice& lat, const std::vector<double>& omega, const HaloSmoothing& halo);
  bool built() const { return !c_.empty(); }
  /// s <- C_i s per particle (xx, yy, xy).
  void apply(ParticleStress& s) const;
  /// Number of homogeneous copies solved so far (one per distinct r_mu; 1 for a single-layer body).
  std::size_t copies() const { return copies_.size(); }
  /// Particles left uncorrected (C_i = I) at the last update: a rank-deficient response (smallest
  /// singular value of M_i below kDegenerate times its largest: a disc with one bond or two in
  /// line), an inverted one (det M_i <= 0), or a correction of gain (below) above kLargestGain.
  /// More than kMostUncorrected of all singular or inverted: NumericalError.
  std::size_t uncorrected() const { return uncorrected_; }
  static constexpr double kDegenerate = 1e-3;
  static constexpr double kLargestGain = 10;
  static constexpr double kMostUncorrected = 0.05;
  /// Whether particle p's reading is corrected (false: left as it is, see uncorrected()).
  bool corrects(std::size_t p) const { return !degenerate_[p]; }
  /// max(1, |C_i|_inf) (largest row sum of |C_i|): how much the correction can raise a stress
  /// read at particle p, and with it the law's sensitivity to the stress (the creep operator's
  /// spectral radius bound, norton_creep.cpp).
  double gain(std::size_t p) const {
    const auto& C = c_[p];
    double g = 1;
    for (int r = 0; r < 3; ++r) g = std::max(g, std::abs(C[3 * r]) + std::abs(C[3 * r + 1]) + std::abs(C[3 * r + 2]));
    return g;
  }
  /// Row-major C_i of particle p (after update).
  const std::array<double, 9>& correction(std::size_t p) const { return c_[p]; }

 private:
  /// One homogeneous copy: its raw readings (Zhou, before the halo) of the three states.
  struct Copy {
    std::uint8_t layer = 0;  ///< the layer it was built from
    double r_mu = 0;         ///< its beams' r_mu (NaN: a single-layer body without beam parameters)
    std::array<std::vector<double>, 3> u;  ///< the states' displacements, until read
    std::array<ParticleStress, 3> raw;     ///< the states' Zhou stresses with omega_
  };
  Lattice base_;  ///< the lattice at t = 0 without eigen-elongations (the single-layer body's copy)
  std::map<std::uint8_t, MicroMaterial> micro_;
  bool single_ = false;  ///< the body had one layer at t = 0: base_ is the copy of that layer
  std::uint8_t single_layer_ = 0;
  std::vector<Copy> copies_;
  std::vector<double> omega_;
  std::vector<std::uint8_t> layers_;       ///< the labels c_ was built for
  std::vector<std::array<double, 9>> c_;   ///< row-major C_i
  std::vector<std::uint8_t> degenerate_;  ///< 1: C_i = I (rank-deficient response)
  std::size_t uncorrected_ = 0;

  /// Whether copy c serves layer l (its own layer, or the same r_mu).
  bool same_beam(const Copy& c, std::uint8_t l) const;
  /// Index in copies_ of the copy for layer l, solving it when missing.
  std::size_t copy_of(std::uint8_t l);
  /// base_ with every bond given layer l's beam (or base_ itself for the single-layer body's layer).
  Lattice homogeneous(std::uint8_t l) const;
  void solve(Copy& c, const Lattice& lat) const;
  void read(Copy& c, const Lattice& lat) const;
};

}  // namespace tbc
