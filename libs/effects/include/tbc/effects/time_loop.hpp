// The quasi-static time loop over the effects a scene lists. It knows no effect by name: it walks
// the effects present per hook (effect.hpp), brings every increment to equilibrium with the
// implicit solver (one back-substitution per solve while the stiffness does not change), and
// integrates the rate-type states (creep) with Heun's method, its embedded Euler error estimate
// and the effects' stable-step bounds: any requested output interval is split automatically and
// the split is reported. Integration point for `simulate`: run_time_loop() (docs/effects.md).
#pragma once
#include <functional>
#include <limits>
#include <memory>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tbc/effects/effect.hpp"
#include "tbc/effects/temperature_history.hpp"
#include "tbc/solver/boundary.hpp"

namespace tbc {

/// External loading f_ext(t) = factor(t) f_unit; the prescribed displacements of the DofMap are
/// scaled by the same factor.
struct MechanicalLoad {
  std::vector<double> f_unit;                                      ///< full DOF vector [N, N m]
  std::function<double(double)> factor = [](double) { return 1.0; };  ///< of time [s]
};

/// What the loop hands out at each output time.
struct TimeLoopFrame {
  double time = 0;          ///< [s]
  double temperature = 0;   ///< [degC]
  const std::vector<double>* u = nullptr;               ///< displacements [m, rad]
  const ParticleStress* stress = nullptr;               ///< Zhou stress [Pa]
  const std::vector<BondForces>* bond_forces = nullptr; ///< [N, N m]
  const std::vector<std::unique_ptr<Effect>>* effects = nullptr;
  const EffectContext* context = nullptr;               ///< the effects' shared state
};

/// The output fields the effects declare (Effect::output_fields), in the effects' order; for
/// ResultsWriter::declare_fields. InputError when two effects declare the same dataset.
std::vector<FieldSpec> effect_output_fields(const std::vector<std::unique_ptr<Effect>>& effects);

/// The effects' per-particle output fields of a frame (Effect::frame_fields) and, in plane strain,
/// szz (out_of_plane_stress) and von_mises with szz: merged into `fields`.
void add_effect_fields(const TimeLoopFrame& frame, std::map<std::string, std::vector<double>>& fields);

/// The effects' per-bond output fields of a frame (Effect::bond_frame_fields: bond_damage,
/// bond_broken), one value per bond of the lattice, merged into `fields`.
void add_effect_bond_fields(const TimeLoopFrame& frame, std::map<std::string, std::vector<double>>& fields);

/// The effects' lines on the state for the log of a frame (Effect::frame_note), "; "-joined.
std::string effect_frame_notes(const TimeLoopFrame& frame);

/// How rate states (creep) advance: Runge-Kutta-Chebyshev (stable for any step: its stages grow
/// with the step over the relaxation time) or Heun (steps below the effects' stable_step).
enum class CreepIntegrator { kRungeKuttaChebyshev, kHeun };

/// How each increment is brought to equilibrium: the implicit sparse solve (factor reused, CG
/// with the old factor), or dynamic relaxation (damped velocity-Verlet with the fictitious
/// Gershgorin masses of ExplicitSolver::relax, from the previous equilibrium).
enum class EquilibriumRoute { kImplicit, kDynamicRelaxation };

struct TimeLoopOptions {
  CreepIntegrator integrator = CreepIntegrator::kRungeKuttaChebyshev;
  EquilibriumRoute equilibrium = EquilibriumRoute::kImplicit;
  /// Dynamic relaxation: relative residual, against the external and eigen-forces (thermal,
  /// creep, growth) of the increment, with rotations weighted by the mean radius.
  double relaxation_tolerance = 1e-8;
  std::int64_t relaxation_max_steps = 10'000'000;
  bool plane_strain = false;         ///< EffectContext::plane_strain
  /// Omega_i of Zhou's stress, which the frames and the rate laws (creep) see (stress.hpp).
  ParticleVolume particle_volume = kDefaultParticleVolume;
  std::vector<double> particle_areas;  ///< explicit Omega_i [m^2]; overrides particle_volume when set
  std::vector<double> output_times;  ///< strictly increasing, >= 0 [s]; 0 gives the initial state
  double tolerance = 1e-3;           ///< error per step of the rate states / their scale (2nd vs 1st order)
  double first_step = 0;             ///< first trial step [s]; 0: the stable-step bound
  double min_step = 1e-9;            ///< NumericalError below this step [s]
  std::size_t max_steps = 10000000;  ///< NumericalError beyond this number of steps
  /// Largest increment without rate states [s] (increments end at the temperature table points
  /// and output times anyway); also caps rate steps.
  double max_increment = std::numeric_limits<double>::infinity();
  /// Largest temperature change [degC] of an increment in which a rate state is active (and of
  /// every increment when a damage effect is present: damage is path-dependent). The error
  /// estimate sees the rates at the two ends of a step only: a step across a whole cooling ramp
  /// starts relaxed (rate 0) and ends below the creep onset (rate 0), and would pass unseen.
  double max_temperature_step = 25;
  double refinement_tolerance = 1e-11;  ///< |du|_inf / |u|_inf of iterative refinement
  std::function<void(const TimeLoopFrame&)> on_output;  ///< called at every output time
  /// Checkpoints (docs/formats.md, "Checkpoint file"). Between increments, when
  /// checkpoint_due(accepted increments) is true or a stop was requested, the loop puts its whole
  /// state into an Archive (the bonds and labels, the context, the effects' states, the last
  /// equilibrium and the sections of its factor, the step control and the report so far) and
  /// hands it to on_checkpoint, which adds its own and writes the file. Saving changes nothing,
  /// so a run with checkpoints equals one without, and a resumed run the uninterrupted one.
  std::function<bool(std::size_t steps)> checkpoint_due;
  std::function<void(Archive&)> on_checkpoint;
  /// Polled between increments: a non-zero signal number (tbc::stop_signal) writes a checkpoint
  /// (when on_checkpoint is set) and throws Interrupted.
  std::function<int()> stop_requested;
  /// Continue from a state on_checkpoint received (same lattice, effects, history and options);
  /// the effects must have been created afresh. nullptr: start at t = 0.
  const Archive* resume = nullptr;
};

/// Wall time and number of calls of one phase of the time loop.
struct PhaseTime {
  double seconds = 0;
  std::size_t count = 0;
};

/// Where the time loop's wall time went (this process: a resumed run counts from the resume).
/// factorisation: assembly and Cholesky factorisation (count: factorisations); solve: direct
/// solves with their right-hand side and the bond forces and Zhou stress of the result (count:
/// solves); cg: conjugate-gradient iterations on a stale factor with their preconditioner solves
/// (count: iterations); creep_law: the rate effects' rates, spectral radii, stable steps and
/// scales (count: calls); effects: temperature, rate-state, increment and update hooks (count:
/// calls); output: frames (count: frames); checkpoint (count: checkpoints); other: the rest
/// (step control, the section-change scan, the damage cascade's bookkeeping).
struct TimeLoopTimings {
  PhaseTime factorisation, solve, cg, creep_law, effects, output, checkpoint, other;
};

/// What ran and how: for the summary JSON (effects, creep_steps, the step history).
struct TimeLoopReport {
  std::vector<std::string> effects;             ///< names, in scene order
  std::size_t steps = 0;                        ///< accepted increments
  std::size_t rejected = 0;                     ///< rejected rate steps (error too large)
  std::vector<double> step_end, step_size;      ///< history of accepted increments [s]
  /// Per output interval: number of increments it was split into.
  std::vector<std::size_t> interval_steps;
  std::size_t solves = 0, factorisations = 0, refinement_iterations = 0;
  std::size_t relaxation_steps = 0;             ///< dynamic relaxation: velocity-Verlet steps in all
  std::string integrator;                       ///< "rkc" or "heun"
  std::size_t stages = 0;                       ///< RKC stages in all (accepted and rejected steps)
  double smallest_step = std::numeric_limits<double>::infinity(), largest_step = 0;  ///< [s]
  double wall_seconds = 0;
  TimeLoopTimings timings;  ///< by phase ("timings" of the summary)
  /// Human-readable lines ("output interval [0, 36000] s split into 874 steps (0.12 .. 61 s)").
  std::vector<std::string> notes;
};

/// Runs the effects over the temperature history and the load to the last output time. After each
/// accepted increment, NaN or Inf in the displacements, the stress, the rate states or the bonds
/// stops the run with a NumericalError naming the field, the particle or bond, and the time
/// (before any checkpoint could keep the bad state).
/// `lattice` is changed in place (rest lengths, eigen-displacements, sections, layers); `micro`
/// are the beam parameters per layer the lattice was built with (at 25 degC). Throws
/// NumericalError (step too small, too many steps, no convergence) and InputError (effects).
TimeLoopReport run_time_loop(Lattice& lattice, const DofMap& map, const MaterialSet& materials,
                             const std::map<std::uint8_t, MicroMaterial>& micro,
                             const MechanicalLoad& load, const TemperatureHistory& history,
                             std::vector<std::unique_ptr<Effect>>& effects,
                             const TimeLoopOptions& options);

/// The summary JSON keys of issue 4 for `simulate --summary`: "effects" (names that ran),
/// "creep_steps" (accepted increments), "rejected_steps", "time_steps" ({"end": [...], "size":
/// [...]} in s), "interval_steps", "factorisations", "solves", "refinement_iterations", "notes",
/// "timings" ({phase: {"seconds", "count"}}, TimeLoopTimings).
nlohmann::json summary_json(const TimeLoopReport& report);

}  // namespace tbc
