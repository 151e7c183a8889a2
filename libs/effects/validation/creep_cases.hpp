// The creep and thermal validation cases of issue 4 (docs/conventions.md cases 1 and 2, Norton
// exponents 3 and 5, stress relaxation), shared by tests/unit/effects and the validation program
// (effects_validation, pipelines/validation/effects.mk). Each case builds a packing in memory, runs
// the time loop with norton_creep and compares with the analytic solution.
//
// Measured creep strain (the tested quantity): the Omega-weighted mean of the particles' creep
// strains over the gauge section (particles more than 3 mean radii inside the loaded edges; full
// height for the bars). It is what the creep law integrates from Zhou's stress, so it checks the
// law, the stress and the time integration. Reported beside it, from the displacement field: the
// least-squares displacement gradient of the gauge minus the elastic one at the same load (an
// extensometer) and the loaded edge's creep displacement over the gauge length; these differ from
// the particle mean by the lattice's own viscous homogenisation (1-3 %, docs/effects.md).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "tbc/effects/time_loop.hpp"
#include "tbc/packing/rcp.hpp"

namespace tbc::validation {

struct CreepCaseOptions {
  int particles = 1000;
  std::uint64_t seed = 3;
  double tolerance = 1e-3;   ///< the time loop's step tolerance of the creep cases
  double safety = 0.5;       ///< norton_creep safety
  int outputs = 10;          ///< output times over the history
  PackingEdges edges = PackingEdges::kWalls;  ///< packing edges of the tensile bar
  /// Edge loads shared by the edge particles in proportion to their diameters (a uniform traction:
  /// each particle's share of the edge); false: equal shares (external_forces).
  bool load_by_diameter = false;
  /// Edge loads with their resultant at the side's midpoint (Load::centred); before load_by_diameter.
  bool centred_loads = false;
  /// Ends held in x by mirror images (end_support in creep_cases.cpp): the tensile bar's left end
  /// (a fixed mirror line), the relaxation bar's two (the right line moved by eps0 L).
  bool mirror_ends = false;
  std::string boundary_stress = "zhou";  ///< norton_creep boundary_stress (zhou | love_weber)
  std::string stress_smoothing = "none";  ///< norton_creep stress_smoothing (none | halo)
  double halo_radius = 4;                 ///< norton_creep halo_radius [mean radii]
  std::string stress_calibration = "none";  ///< norton_creep stress_calibration (none | uniform_states)
  std::string eigen_rotation = "none";      ///< norton_creep eigen_rotation (none | compatible)
  double relaxation_times = 3;            ///< stress_relaxation: the history's length in tau = 1 / (E B)
  /// stress_relaxation's norton_creep tolerance. Its error is against the current, decaying
  /// stress (5 % of sigma0 at 3 tau), while the step control holds the creep-strain error per step
  /// to the tolerance of the strain scale: an absolute error that the measure magnifies 20-fold by
  /// the end; 1e-5 is converged (docs/decisions.md). The study's `tolerance` key sets both.
  double relaxation_case_tolerance = 1e-5;
  /// stress_relaxation's E_mu: "interior" (the calibration of every case, the interior modulus is E)
  /// or "specimen" (rescaled so that the bar between the clamp centres has the modulus E).
  std::string relaxation_modulus = "interior";
  /// Omega_i of Zhou's stress, for the creep law, the gauge means and the E_mu calibration.
  ParticleVolume particle_volume = kDefaultParticleVolume;
  /// Laguerre cells of the loaded and supported edge particles end at their centres (CentreSide).
  bool cells_end_at_load_centres = false;
  /// Equilibrium of each increment: implicit (factorised) or dynamic relaxation (the explicit
  /// route of simulate), relaxed to relaxation_tolerance (TimeLoopOptions).
  EquilibriumRoute equilibrium = EquilibriumRoute::kImplicit;
  double relaxation_tolerance = 1e-8;
  CreepIntegrator integrator = CreepIntegrator::kRungeKuttaChebyshev;
  /// tensile_creep only: plane strain (eps_zz = 0; the lattice carries E / (1 - nu^2), sigma_zz
  /// follows the constraint and relaxes by creep). Its theory: the material point under the same
  /// sigma_xx with eps_zz = 0, integrated (RK4, 1 s steps).
  bool plane_strain = false;
};

/// The creep-accuracy configuration (docs/effects.md, "Creep accuracy"): the rate law sees the
/// halo-smoothed stress (norton_creep stress_smoothing = "halo", 4 mean radii) on Laguerre cells
/// that end at the centres of the loaded and supported particles (scene stress_volume =
/// "laguerre_load_centres"), with `particles` discs.
CreepCaseOptions halo_cells_options(int particles = 1000);

struct CreepCaseResult {
  std::string name;
  std::vector<double> time;                ///< output times [s]
  std::vector<double> sim_x, sim_y;        ///< measured creep strain (tensile: xx, yy; shear: gamma, -)
  std::vector<double> theory_x, theory_y;  ///< analytic
  std::vector<double> disp_x, disp_y;      ///< extensometer: gauge displacement gradient minus elastic
  std::vector<double> stress_xx, stress_yy, stress_xy, stress_cov;  ///< gauge Omega-mean stress [Pa], CoV of sigma_e
  std::vector<std::array<double, 6>> probe_vm;  ///< von Mises at DE1..DE6 (nearest particles) [Pa]
  std::vector<double> mean_vm, theory_vm;       ///< mean von Mises over all particles, theory [Pa]
  double probe_vm_max_rel_error = 0, mean_vm_max_rel_error = 0;  ///< reported (not a criterion)
  std::vector<double> body_sxx, body_syy;  ///< Omega-mean stress over all particles [Pa]
  double sigma_nominal = 0;                ///< F / (t b) (tensile), tau (shear), sigma0 (relaxation) [Pa]
  std::vector<double> edge_x;              ///< loaded edge creep displacement / gauge length (tensile)
  double max_rel_error = 0, max_rel_error_x = 0, max_rel_error_y = 0;  ///< particle mean vs theory
  /// relaxation only: max |sigma/sigma0 - exp(-E B t)|, the error as a fraction of the initial
  /// stress (the relative error above divides by a value that falls to 5 %); -1 for the other cases
  double max_error_of_initial = -1;
  /// relaxation only (-1 otherwise), the lattice's elastic share of max_rel_error:
  /// uniform_creep_relief_ratio: the gauge stress a uniform creep strain eps0 relieves, over
  /// sigma0 (with the clamps at the end particles' centres: their distance over L,
  /// clamp_length_ratio); specimen_modulus_ratio: sigma0 / (E eps0) times it, the modulus a creep
  /// strain acts against (the bar between the clamp centres); uniform_creep_rel_error: the error
  /// at the last output of a bar whose creep strain stayed uniform at the rate B sigma_gauge,
  /// exp(-m E B t) against exp(-E B t), which no creep law read from the gauge stress removes.
  double specimen_modulus_ratio = -1, uniform_creep_relief_ratio = -1, uniform_creep_rel_error = -1;
  double clamp_length_ratio = -1;
  double disp_rel_error_x = 0, disp_rel_error_y = 0, edge_rel_error = 0;  ///< displacement-based
  std::string error_measure;               ///< how the relative error is normalised
  TimeLoopReport report;
  std::size_t particles = 0;
  double wall_seconds = 0;
};

/// The patch-test configuration (docs/effects.md, "Patch test of the creep law"): the halo cells
/// above, with the rate law's stress calibrated on the lattice's response to uniform stress states
/// (norton_creep stress_calibration = "uniform_states"), end loads centred on their sides, the
/// held ends as mirror lines, and the relaxation bar's E_mu set for the modulus E between them.
CreepCaseOptions calibrated_options(int particles = 1000);

/// The main job's creep law in the validation cases' set-up: the halo cells above with the
/// compatible eigen-rotation (norton_creep eigen_rotation = "compatible"), end loads centred on
/// their sides and the held ends as mirror lines; E_mu the interior calibration's in every case (no
/// constant set on the case it is tested on).
CreepCaseOptions default_model_options(int particles = 4000);

/// What a bare [effects.norton_creep] gets, in the validation cases' set-up: the halo-smoothed
/// stress and the compatible eigen-rotation (the effect's defaults) on the scene's default
/// particle volume (packing fraction), end loads centred on their sides, held ends as mirror lines.
CreepCaseOptions scene_default_options(int particles = 4000);

/// Case 1, tensile creep of BC at 1100 degC for 10 h: load "constant", "linear" or "cyclic"
/// (paper 2.2.1), Norton exponent n (1: the paper's BC; 3, 5: B chosen for 2 % at 10 h).
CreepCaseResult tensile_creep(const std::string& load, double n, const CreepCaseOptions& opt);
/// Pure bending of the case-1 bar by an end moment (outer-fibre elastic stress 5 MPa), a stress
/// field that is not uniform: creep curvature of the middle half against the steady Norton beam,
/// kappa_dot = B (M (2 + 1/n) / (2 t c^(2 + 1/n)))^n (n = 1: B M / I), c the half height.
CreepCaseResult bending_creep(double n, const CreepCaseOptions& opt);
/// Case 2, pure shear creep of BC at 1100 degC for 10 h: gamma_dot = 3 B tau (n = 1).
CreepCaseResult shear_creep(const CreepCaseOptions& opt);
/// Stress relaxation of a bar held at a fixed length (n = 1): sigma = sigma0 exp(-E B t).
CreepCaseResult stress_relaxation(const CreepCaseOptions& opt);

/// Thermal validation errors (the three thermal_expansion tests of issue 4).
struct ThermalResult {
  double free_expansion_rel_error = 0, free_max_stress_ratio = 0, clamped_stress_rel_error = 0, bimetal_rel_error = 0;
};
ThermalResult thermal_cases(int particles = 1000);

}  // namespace tbc::validation
