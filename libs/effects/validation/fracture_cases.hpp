// Fracture validation of bond_failure (issue 21): a double-cantilever beam (DCB) along a cohesive
// interface in mode I against the corrected beam theory of the DCB (docs/effects.md, "Fracture
// validation"; pipelines/validation: `make fracture`).
#pragma once
#include <cstdint>
#include <vector>

#include "tbc/core/packing.hpp"

namespace tbc::validation {

struct DcbOptions {
  int particles = 2000;            ///< discs of the whole specimen
  double length = 40e-6;           ///< L [m]
  double arm = 4e-6;               ///< H, each arm's height [m]
  double crack = 10e-6;            ///< a0, the pre-crack from the loaded end [m]
  double E_mu = 100e9, r_mu = 0.5; ///< beams of both arms
  double strength = 200e6;         ///< the interface's normal and shear strength [Pa]
  double G_Ic = 1.0, G_IIc = 2.0;  ///< the interface's fracture energies [J/m^2]
  int increments = 300;            ///< opening ramp, equal output increments up to 3 x the theory's
  std::uint64_t seed = 11;
  /// false: a random packing (rectangle_packing), the validation. true: a regular triangular
  /// packing (rows of equal discs, the interface between two rows); measured at 624 discs (6 rows
  /// per arm) its initial compliance is 0.57 of the beam theory's (the coarse arms bend stiffer
  /// than a continuum beam): not used for the validation.
  bool regular = false;
};

struct DcbResult {
  double E = 0, nu = 0;           ///< the arms' modulus and Poisson ratio (tensile test of the packing)
  double chi = 0;                 ///< crack-length correction a + chi H (Williams, isotropic)
  double P_theory = 0;            ///< b sqrt(E G_Ic H^3 / 12) / (a0 + chi H) [N]
  double P_theory_effective = 0;  ///< the same with G_eff = G_Ic sum(h) / (L - a0) of the crossing bonds
  double section_per_length = 0;  ///< sum of the crossing bonds' widths h over the ligament / its length
  double P_peak = 0;              ///< the largest reaction at the loaded end [N]
  double opening_at_peak = 0;     ///< 2 delta at P_peak [m]
  double rel_error = 0;           ///< P_peak / P_theory - 1
  double rel_error_effective = 0; ///< P_peak / P_theory_effective - 1
  double initial_compliance = 0, theory_compliance = 0;  ///< 2 delta / P before damage; 8 (a0 + chi H)^3 / (E b H^3)
  std::size_t particles = 0, interface_bonds = 0, broken = 0, increments = 0;
  std::vector<double> opening, load;  ///< the load-opening curve [m, N]
  /// Along the curve: the effective crack length from the secant compliance (beam theory,
  /// a_eff = (C E b H^3 / 8)^(1/3)) and the energy release rate G = 12 P^2 a_eff^2 / (E b^2 H^3).
  std::vector<double> crack_length, release_rate;
};

/// A regular triangular packing of ny rows of equal discs filling a w x h box (r = h / (2 +
/// sqrt(3) (ny - 1))), bonded to its six neighbours; rows below `rows_bc` BC, above TC; sets left,
/// right, bottom, top.
Packing triangular_packing(double w, double h, int ny, int rows_bc);

/// Runs the DCB: two arms (BC below, TC above, the same beams) joined by cohesive interface bonds
/// (bond_failure, interfaces = "BC_TC", the layers unbreakable) beyond the pre-crack, the left ends
/// of the arms pulled apart by +-delta (uy prescribed), the right end on symmetry (ux = 0).
DcbResult dcb_mode_I(const DcbOptions& options = {});

}  // namespace tbc::validation
