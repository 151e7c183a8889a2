// Fracture validation of bond_failure (issue 21): a double-cantilever beam (DCB) along a cohesive
// interface in mode I, mode II and mixed mode against the corrected beam theory, and a
// single-edge-notched tension (SENT) strip of brittle bonds against linear elastic fracture
// mechanics (docs/effects.md, "Fracture validation"; pipelines/validation: `make fracture`).
#pragma once
#include <cstdint>
#include <string>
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
  /// "I": the arms' ends pulled apart by +-delta, the right end on symmetry (ux = 0). "II": both
  /// arms' ends moved by the same +delta (pure mode II for equal arms: each arm carries the same
  /// load, so the crack neither opens nor needs contact), the right end clamped. "mixed": the top
  /// arm's end moved by +delta, the bottom arm's end free (P_I = P_II = P / 2), the right end
  /// clamped.
  std::string mode = "I";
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
  /// Modes II and mixed: the arms' reactions at the peak of the total load [N], and the theory's
  /// energy release rates at P_peak (corrected beam theory, a + chi H in mode I, a + 0.42 chi H in
  /// mode II) and the mode mix G_II / G at the peak; G_c the Benzeggagh-Kenane toughness there.
  double P_top_at_peak = 0, P_bottom_at_peak = 0, G_I_at_peak = 0, G_II_at_peak = 0, mode_mix = 0, G_c_mix = 0;
  std::vector<double> load_bottom;  ///< the bottom arm's reaction along the curve [N] (modes II, mixed)
};

/// A regular triangular packing of ny rows of equal discs filling a w x h box (r = h / (2 +
/// sqrt(3) (ny - 1))), bonded to its six neighbours; rows below `rows_bc` BC, above TC; sets left,
/// right, bottom, top.
Packing triangular_packing(double w, double h, int ny, int rows_bc);

/// Runs the DCB: two arms (BC below, TC above, the same beams) joined by cohesive interface bonds
/// (bond_failure, interfaces = "BC_TC", the layers unbreakable) beyond the pre-crack, the left ends
/// of the arms pulled apart by +-delta (uy prescribed), the right end on symmetry (ux = 0).
/// options.mode selects the loading (DcbOptions::mode); the theory of the mode II and mixed cases is
/// the corrected beam theory with the mode partition of equal arms (symmetric / antisymmetric end
/// loads P_I = (P_t - P_b) / 2 opening, P_II = (P_t + P_b) / 2 sliding, P_t, P_b the arms' upward
/// end loads): G_I = 12 P_I^2 (a + chi H)^2 / (E b^2 H^3), G_II = 9 P_II^2 (a + 0.42 chi H)^2 /
/// (E b^2 H^3) (Wang and Williams 1992), critical when G_I + G_II = G_Ic + (G_IIc - G_Ic)
/// (G_II / G)^eta (Benzeggagh-Kenane, eta = 2, the effect's default). P_theory: the critical
/// total load P_t + P_b of that loading.
DcbResult dcb_mode_I(const DcbOptions& options = {});

struct SentOptions {
  int particles = 4000;            ///< discs of the whole strip
  double width = 40e-6;            ///< W [m]
  double height = 120e-6;          ///< the strip's length along the load [m]
  double grip = 10e-6;             ///< each end's band of unbreakable bonds (BC) [m]
  double notch = 0.4;              ///< a / W: the bonds that cross the line y = height / 2 from x = 0 to a removed
  double E_mu = 100e9, r_mu = 0.5; ///< beams of the whole strip
  double strength = 300e6;         ///< the bonds' tensile strength and cohesion [Pa]
  double G_c = 1.0;                ///< the bonds' G_Ic = G_IIc [J/m^2]
  double load_max = 1.4;           ///< the traction ramp's end over the LEFM failure stress
  int increments = 280;            ///< output increments of the ramp
  std::uint64_t seed = 31;
  bool fracture = true;            ///< false: the elastic notch only (release_*), no traction ramp
};

struct SentResult {
  double E = 0;                   ///< E' of the unnotched strip: sigma over its mean strain between y = H/2 +- W/2
  double F = 0;                   ///< the geometry factor F(a/W) (Gross, Srawley and Brown 1964; Tada)
  double K_Ic = 0;                ///< sqrt(E' G_c) [Pa m^0.5]
  double sigma_theory = 0;        ///< K_Ic / (F sqrt(pi a)) [Pa]
  double sigma_peak = 0;          ///< the largest traction with an equilibrium [Pa]
  double rel_error = 0;           ///< sigma_peak / sigma_theory - 1
  double a = 0;                   ///< notch length [m]
  /// The elastic energy the notch releases at the unit traction sigma = 1 Pa, W_notched - W_unnotched
  /// (W = f.u / 2 of the same end forces), against LEFM, int_0^a G t da' = (pi sigma^2 t / E')
  /// int_0^a a' F(a'/W)^2 da' [J]; its tolerance: d ln W / d ln a (= 3.33 at a/W = 0.4) times one
  /// mean radius over a, the notch tip's position to within a disc (the last removed and the first
  /// kept crossing bond).
  double release = 0, release_theory = 0, release_rel_error = 0, release_tolerance = 0;
  std::size_t particles = 0, bonds = 0, notch_bonds = 0, broken = 0, damaged = 0, snapped = 0, increments = 0;
  double mean_radius = 0;
  double wall_seconds = 0;
  std::string end;                ///< how the ramp ended (the loop's message when it stopped)
  std::vector<double> traction, strain, broken_history;  ///< per frame: applied sigma, mean strain of the gauge, broken bonds
};

/// A SENT strip under uniform traction at both ends (centred shares, free rotation; the rigid-body
/// motion held by the bottom-centre disc in x and y and the top-centre disc in x), bond_failure in
/// the TC between the grips (layers = "TC"; the grips BC and their bonds to the TC unbreakable).
/// Traction ramp under load control: the peak is the last traction with an equilibrium.
SentResult sent_tension(const SentOptions& options = {});

}  // namespace tbc::validation
