// The scene: what `simulate` runs. Read from TOML (docs/formats.md, "Scene file"); every key is
// checked, and an unknown key is an InputError "file:line: [table] key: unknown key; did you
// mean ...?" naming the closest valid key. Paths in the file are relative to the scene file.
// SI units throughout.
#pragma once
#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tbc/lattice/lattice.hpp"
#include "tbc/lattice/stress.hpp"
#include "tbc/lattice/stress_recovery.hpp"
#include "tbc/solver/boundary.hpp"

namespace tbc {

/// Macroscopic (E, nu, through the calibration) or microscopic (E_mu, r_mu) material of a layer.
struct SceneMaterial {
  std::optional<double> E, nu, E_mu, r_mu;
  double density = 1000;  ///< [kg/m^3]
};

/// Load factor over time: constant 1, linear ramp t / end_time, amplitude sin(2 pi t / period),
/// or a piecewise-linear table (times, values), constant beyond its ends.
struct TimeFunction {
  std::string kind = "constant";  ///< constant | ramp | sine | table
  double period = 1.0;
  std::vector<double> times, values;
  double operator()(double t, double end_time) const;
};

/// Uniform temperature history of a scene: none (effects that need one refuse to run), a
/// constant, a piecewise-linear table, or a preset ("reference_cycle"); a table or the preset
/// may be repeated `cycles` times (TemperatureHistory::repeat).
struct TemperatureSpec {
  std::string kind = "none";           ///< none | constant | table | preset
  double constant = 25;                ///< [degC]
  std::vector<double> times, values;   ///< [s], [degC]
  std::string preset;
  int cycles = 1;                      ///< the preset or the table repeated back to back
};

/// Default averaging radius of a probe [m] (0.25 um: about 20 discs of the 45,000-disc cell).
inline constexpr double kDefaultProbeRadius = 2.5e-7;
/// Default recovery of a probe's value (docs/probes.md, "The recovery"): a quadratic fit over
/// kDefaultFitRadii probe radii (0.75 um by default), and at least kMinFitDiscRadii mean disc
/// radii, so that a coarse packing still gives the fit about 50 particles (8^2 phi).
inline constexpr RecoveryFit kDefaultProbeFit = RecoveryFit::kQuadratic;
inline constexpr double kDefaultFitRadii = 3.0;
inline constexpr double kMinFitDiscRadii = 8.0;

/// A probe point. Its stress series in the results file are the values recovered at (x, y) from
/// the particles of its layer (in each frame's labels: TGO growth turns TC into TGO) with their
/// standard errors; beside them the mean over the particles within `radius` of (x, y), with their
/// count and standard deviation ("scatter"); docs/formats.md.
struct Probe {
  std::string name;
  double x = 0, y = 0;                 ///< [m]
  double radius = kDefaultProbeRadius; ///< averaging radius [m], > 0
  std::uint8_t layer = 0;              ///< 1 BC, 2 TGO, 3 TC; 0: the layer of the particle nearest to (x, y)
  /// The recovered value at the point (tbc/lattice/stress_recovery.hpp): the fit's polynomial and
  /// radius [m]; fit_radius 0: probe_fit_radius()'s default.
  RecoveryFit fit = kDefaultProbeFit;
  double fit_radius = 0;
  bool fit_interface = false;  ///< keep the particles bonded across an interface in the fit
};

/// The fit radius [m] of probe p on a packing of mean disc radius r_mean [m].
inline double probe_fit_radius(const Probe& p, double r_mean) {
  return p.fit_radius > 0 ? p.fit_radius : std::max(kDefaultFitRadii * p.radius, kMinFitDiscRadii * r_mean);
}

/// [checkpoint]: how often `simulate` writes its restart file (docs/formats.md, "Checkpoint
/// file"); a checkpoint is due after an accepted increment once either count is reached.
struct CheckpointSpec {
  std::int64_t every_steps = 0;  ///< accepted increments between checkpoints; 0: not by count
  double every_minutes = 0;      ///< wall-clock minutes between checkpoints; 0: not by time
  bool enabled() const { return every_steps > 0 || every_minutes > 0; }
};

/// Default [output] max_gb of a scene [GB].
inline constexpr double kDefaultOutputBudgetGb = 20.0;

struct Scene {
  std::filesystem::path file;        ///< the scene file itself
  std::filesystem::path packing;     ///< resolved against the scene's folder
  std::filesystem::path calibration; ///< empty when every material gives E_mu and r_mu
  double thickness = 1.0;
  /// Plane strain (eps_zz = 0): the lattice is calibrated to E' = E / (1 - nu^2), nu' = nu / (1 - nu),
  /// thermal strains act as (1 + nu) alpha dT, sigma_zz is computed and written (docs/effects.md).
  bool plane_strain = false;
  /// stress_volume: Omega_i of Zhou's stress in every output stress and in the creep law
  /// (tbc/lattice/stress.hpp): Laguerre cells ("laguerre", "laguerre_load_centres") or the paper's
  /// pi r^2 / phi ("packing_fraction"). zhou_areas() (run.hpp) gives the areas.
  ParticleVolume particle_volume = kDefaultParticleVolume;
  /// stress_volume = "laguerre_load_centres": Laguerre cells, and those of the particles of a box
  /// side ("left", "right", "bottom", "top") that carries a load or a support other than a mirror
  /// end at their centres, where the forces act (CentreSide; docs/effects.md, creep accuracy).
  bool cells_end_at_load_centres = false;
  std::map<std::uint8_t, SceneMaterial> materials;  ///< by layer label
  std::vector<BoundaryCondition> bcs;
  std::vector<Load> loads;
  TimeFunction load_function;
  std::string solver = "implicit";   ///< implicit | explicit
  Kinematics kinematics = Kinematics::kLinear;
  double tolerance = 1e-8;           ///< explicit: relative residual of each relaxed increment
  double safety = 0.8;               ///< explicit: fraction of the critical time step
  std::int64_t max_steps = 10'000'000;
  double end_time = 1.0;             ///< [s]
  std::vector<double> output_times;  ///< default {end_time}
  /// [output] bond_fields: write each frame's bond resultants (axial and shear force, midpoint
  /// moment) of the packing's bonds (docs/formats.md); default true.
  bool bond_fields = true;
  /// [output] max_gb: the most a run may write [GB, 1e9 bytes] (its results file; the frame spool
  /// holds as much again while it runs); a scene whose estimate exceeds it is refused before the
  /// first frame. Default kDefaultOutputBudgetGb.
  double max_output_gb = kDefaultOutputBudgetGb;
  CheckpointSpec checkpoint;
  std::vector<Probe> probes;
  // Effects (docs/effects.md): on iff the scene has an [effects] table; then the quasi-static time
  // loop of libs/effects runs instead of the elastic load loop.
  std::string text;                        ///< the scene file's text (the effects parse their own tables)
  bool has_effects = false;
  std::filesystem::path material_tables;   ///< temperature-dependent tables (libs/materials)
  TemperatureSpec temperature;
  double step_tolerance = 1e-3;            ///< effects: error per rate step / its scale
  std::string creep_integrator = "rkc";    ///< effects: rkc (Runge-Kutta-Chebyshev) | heun
};

/// Reads and checks a scene file; InputError (file:line: key: reason) or IoError.
Scene read_scene(const std::filesystem::path& path);

}  // namespace tbc
