// The Effect interface: an optional physics module (thermal expansion, creep, oxide growth, ...)
// that a scene switches on by giving its table, [effects.<name>] (docs/effects.md). An effect
// changes the lattice only through the bonds' stress-free geometry (rest_length, eigen_axial,
// eigen_transverse), their sections, and the particles' layer labels; the time loop
// (time_loop.hpp) calls only the hooks an effect declares in hooks(), like LAMMPS' setmask().
// Registration: a line TBC_EFFECT("name", Class) at the top of libs/effects/<name>/<name>.cpp,
// gathered by CMake into effects_list.inc (registry.hpp). Units: SI, temperatures in degC.
#pragma once
#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "tbc/core/archive.hpp"
#include "tbc/core/field_spec.hpp"
#include "tbc/lattice/lattice.hpp"
#include "tbc/lattice/stress.hpp"
#include "tbc/materials/material_table.hpp"

/// Registration marker read by CMake (file(STRINGS ... REGEX)); expands to nothing in the effect.
#define TBC_EFFECT(name, cls)

namespace tbc {

/// Hook bits: which calls of the time loop an effect takes part in.
enum EffectHook : unsigned {
  kHookTemperature = 1u << 0,  ///< on_temperature(): stress-free lengths / sections follow T
  kHookIncrement = 1u << 1,    ///< end_increment(): discrete changes over an accepted increment
  kHookRate = 1u << 2,         ///< rate-type internal state integrated in time (state/rate/apply)
  kHookUpdate = 1u << 3,       ///< update_state(): after an accepted equilibrium
  kHookDamage = 1u << 4,       ///< update_damage(): after every equilibrium of an increment's end
                               ///< (the loop re-equilibrates until nothing changes: a cascade)
};

/// What update_damage() changed at one equilibrium.
struct DamageUpdate {
  std::size_t changed = 0;       ///< bonds whose stiffness changed (the loop re-equilibrates)
  std::size_t newly_broken = 0;  ///< of those, bonds that broke (D reached 1)
};

/// Type of a scene parameter.
enum class ParamType { kNumber, kString, kBool };

/// One entry of an effect's parameter schema.
struct ParamSpec {
  std::string key;                 ///< scene key (snake_case, no unit in it)
  ParamType type = ParamType::kNumber;
  std::string unit;                ///< SI unit ("-" if none), for messages and docs
  double min = -std::numeric_limits<double>::infinity();  ///< allowed range (numbers)
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;      ///< value must be > min (else >= min)
  double default_number = 0;
  std::string default_string;      ///< default (strings); one of choices if choices is not empty
  std::vector<std::string> choices;
  bool default_bool = false;
  std::string doc;                 ///< one line
};

/// Resolved parameters of one effect (validated against its schema, defaults filled in).
struct EffectParams {
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> strings;
  std::map<std::string, bool> bools;
  std::string source;  ///< "scene.toml:12" of the table, or "defaults"
  double number(const std::string& k) const { return numbers.at(k); }
  const std::string& string(const std::string& k) const { return strings.at(k); }
  bool flag(const std::string& k) const { return bools.at(k); }
};

/// The linear map of rotation_gradient: per particle p the terms (q, image, kx, ky) such that
/// d eps_c / dx at p = sum kx (eps_q,c - eps_p,c) (an image's exy flipped), likewise y. It depends
/// on the geometry and on the layer labels it was built for.
struct GradientStencil {
  struct Term {
    std::size_t q;
    bool image;
    double kx, ky;
  };
  std::vector<std::size_t> start;  ///< terms of particle p: [start[p], start[p + 1])
  std::vector<Term> terms;
  std::vector<std::uint8_t> layers;  ///< the labels it was built for
};
GradientStencil gradient_stencil(const Lattice& lat);

class Effect;
struct EffectContext;

/// E_mu [Pa] of a layer at T [degC] from its value at 25 degC `E_mu_ref`, for an effect that makes
/// the beams' moduli follow the temperature (EffectContext::beam_modulus).
using BeamModulusLaw = double (*)(const EffectContext& ctx, std::uint8_t layer, double T, double E_mu_ref);

/// The shared state the effects act on and read, owned by the time loop. Arrays that only some
/// effects need are allocated only when an effect lists them in required_fields().
struct EffectContext {
  Lattice* lattice = nullptr;                          ///< bonds are changed in place
  const MaterialSet* materials = nullptr;              ///< temperature-dependent tables per layer
  std::map<std::uint8_t, MicroMaterial> micro;         ///< beam parameters per layer at 25 degC
  double time = 0;                                     ///< current time [s]
  double temperature = kReferenceTemperature;          ///< current uniform temperature [degC]
  const std::vector<double>* u = nullptr;              ///< last equilibrium displacements [m, rad]
  const ParticleStress* stress = nullptr;              ///< last equilibrium Zhou stress [Pa]
  /// The last equilibrium's bond forces (of u; nullptr outside the time loop: compute them)
  const std::vector<BondForces>* bond_forces = nullptr;
  /// Equilibria the time loop has published so far (u, stress, bond_forces change with it; 0
  /// outside the time loop): effects may keep what they derive from one equilibrium until it moves.
  std::uint64_t equilibrium_count = 0;
  /// "bond_half_reference": per bond, the two halves' stress-free lengths at 25 degC [m]
  /// (length0 / 2 each at start; tgo_growth rescales a converted particle's half).
  std::vector<std::array<double, 2>> half_reference;
  /// Plane strain (scene key plane = "strain"): thermal strains act in-plane as (1 + nu) eps_th,
  /// moduli as E / (1 - nu^2), and sigma_zz = nu (sxx + syy) - E eps_zz^0, eps_zz^0 the sum of
  /// the effects' out-of-plane eigenstrains (Effect::add_out_of_plane_eigenstrain).
  bool plane_strain = false;
  /// The effects of the run, in the scene's order (set by the time loop before init).
  std::vector<const Effect*> effects;
  /// Per-particle in-plane eigenstrains (xx, yy, xy) that effects keep (creep strain, oxide growth
  /// strain), registered at init(); set_bond_eigenstrains() maps their sum onto the bonds.
  std::vector<const std::vector<std::array<double, 3>>*> eigenstrain_sources;
  /// set_bond_eigenstrains() also gives each bond the compatible rotation difference of the
  /// eigenstrain field (eigen_rotation), from its least-squares gradient within each layer.
  bool compatible_eigen_rotation = false;
  /// The gradient fit of the eigen-rotation, shared by set_bond_eigenstrains and the creep law's
  /// conjugate stress (current_stencil rebuilds it when the labels change).
  mutable GradientStencil rotation_stencil;
  /// How beam moduli follow the temperature (layer_beam_modulus), set at init by the effect that
  /// makes them; null: E_mu stays at its 25 degC value.
  BeamModulusLaw beam_modulus = nullptr;
  bool sections_changed = false;                       ///< set by an effect that changed sections
  bool geometry_changed = false;                       ///< set by an effect that changed rest lengths
  /// Damage (set by a kHookDamage effect, which owns the arrays and checkpoints them; null
  /// otherwise): per bond the stiffness factor (1 - D, floored at a residual fraction), and the
  /// modulus the bond would have undamaged [Pa]. update_bond_section keeps the latter and applies
  /// the former, so that moduli that follow the temperature or a relabelled layer keep their damage.
  std::vector<double>* bond_stiffness_factor = nullptr;
  std::vector<double>* bond_undamaged_E = nullptr;
  /// Largest relative change of a bond's modulus since the last factorisation for which the time
  /// loop reuses the old factor with iterative refinement: the largest Effect::refactor_threshold()
  /// of the run, set by the loop after init (0: refactorise on every change).
  double refactor_threshold = 0.0;
  /// Material of a particle's layer.
  const MaterialTable& material_of(std::size_t particle) const {
    return materials->by_label(int(lattice->layer[particle]));
  }
};

/// Beam modulus E_mu [Pa] of a layer at T [degC]: the 25 degC value of ctx.micro, through
/// ctx.beam_modulus when an effect set one (temperature_dependent_elasticity: E_M(T) / E_M(25 degC)).
double layer_beam_modulus(const EffectContext& ctx, std::uint8_t layer, double T);

/// Thermal strain of material m at T as the lattice sees it: alpha_sec(T) (T - 25), times (1 + nu)
/// in plane strain (the out-of-plane constraint adds nu eps_th in-plane).
double effective_thermal_strain(const EffectContext& ctx, const MaterialTable& m, double T);

/// sigma_zz [Pa] per particle: 0 in plane stress; in plane strain nu (sxx + syy) - E eps_zz^0 at the
/// context's temperature, eps_zz^0 the sum of the effects' add_out_of_plane_eigenstrain (thermal
/// strain, creep eps_zz^c).
std::vector<double> out_of_plane_stress(const EffectContext& ctx, const ParticleStress& s);

/// The bonds' eigen-elongations from the particles' eigenstrains (paper eq. 8): the bond's strain
/// is the mean of its two ends' (the sum over ctx.eigenstrain_sources; a mirror bond's far end
/// mirrored, exy flipped), U = eps . d with d the reference branch vector, eigen_axial and
/// eigen_transverse its components along and across the reference direction. A uniform
/// eigenstrain so applied is stress-free (docs/effects.md). With ctx.compatible_eigen_rotation,
/// each bond also gets eigen_rotation = (g_i + g_j) / 2 . d, g the gradient of the compatible
/// rotation, (d exy/dx - d exx/dy, d eyy/dx - d exy/dy), at each end from a least-squares fit of
/// the eigenstrain over the particles of its own layer within two bonds (rotation_gradient): then an eigenstrain
/// linear in x and y is stress-free as well (a creep curvature, docs/effects.md). Sets
/// ctx.geometry_changed.
void set_bond_eigenstrains(EffectContext& ctx);

/// The gradient of the compatible rotation of the eigenstrain field eps (xx, yy, xy per particle)
/// at each particle: (d exy/dx - d exx/dy, d eyy/dx - d exy/dy) from a weighted least-squares fit
/// (weights 1 / max(|d|^2, r^2)) over the particles of its own layer within two bonds of it (a mirror bond's
/// far end the image, exy flipped). Zero where those bonds do not span the plane well (eigenvalue
/// ratio of the fit's normal matrix below 1/10).
std::vector<std::array<double, 2>> rotation_gradient(const GradientStencil& stencil,
                                                     const std::vector<std::array<double, 3>>& eps);

/// The stencil of the current labels: `cache` as it is when built for lat.layer, else rebuilt
/// (gradient_stencil; tgo_growth relabels).
const GradientStencil& current_stencil(const Lattice& lat, GradientStencil& cache);

/// dW/d eps per particle (xx, yy, xy, the tensor's components as independent variables) of the
/// beams' energy through their eigen_rotation (set_bond_eigenstrains with the compatible rotation),
/// from the bonds' end forces `forces` (internal_forces' per-bond output) at equilibrium: the
/// part of the stress conjugate to the creep strain that Zhou's stress does not hold,
/// sigma_rot = -(1 / (Omega t)) dW/d eps (xy: half of it).
std::vector<std::array<double, 3>> rotation_conjugate(const Lattice& lat, const GradientStencil& stencil,
                                                      const std::vector<BondForces>& forces);

/// Recomputes the section of bond k from its two particles' layers at T (series modulus, mean
/// r_mu, as build_lattice does) and sets ctx.sections_changed when it changed.
void update_bond_section(EffectContext& ctx, std::size_t k, double T);

/// Base of every effect. All hooks are empty by default; hooks() says which ones are used.
class Effect {
 public:
  virtual ~Effect() = default;
  /// Keys an effect no longer takes, each with where its setting went: a scene giving one is
  /// refused with that text (the registry reads it as Class::retired_keys(); hide this to list any).
  static std::vector<std::pair<std::string, std::string>> retired_keys() { return {}; }
  /// Registered name ("norton_creep").
  virtual std::string name() const = 0;
  /// Bitmask of EffectHook values.
  virtual unsigned hooks() const = 0;
  /// Shared fields this effect needs ("bond_half_reference", "creep_strain", "temperature").
  virtual std::vector<std::string> required_fields() const { return {}; }
  /// Largest relative modulus change for which this effect asks the loop to reuse the old factor
  /// (EffectContext::refactor_threshold); 0: none asked.
  virtual double refactor_threshold() const { return 0.0; }
  /// Called once before the first solve (context arrays allocated).
  virtual void init(EffectContext&) {}
  /// kHookTemperature: the uniform temperature is now T [degC].
  virtual void on_temperature(EffectContext&, double /*T*/) {}
  /// kHookIncrement: the increment from t0 to t1 [s] was accepted (context at t1); discrete
  /// changes (oxide growth) happen here, and the loop re-equilibrates at t1 afterwards.
  virtual void end_increment(EffectContext&, double /*t0*/, double /*t1*/) {}
  /// kHookRate: size of the internal state vector.
  virtual std::size_t state_size() const { return 0; }
  /// kHookRate: copies the internal state out.
  virtual void get_state(std::vector<double>& /*s*/) const {}
  /// kHookRate: sets the internal state and applies it to the bonds.
  virtual void set_state(EffectContext&, const std::vector<double>& /*s*/) {}
  /// kHookRate: time derivative of the state at the context's stress and temperature [1/s].
  virtual void rate(const EffectContext&, std::vector<double>& /*r*/) const {}
  /// kHookRate: the largest stable explicit step at the context's state [s] (inf if none).
  virtual double stable_step(const EffectContext&) const { return std::numeric_limits<double>::infinity(); }
  /// kHookRate: a bound of the spectral radius of d(rate)/d(state) at the context's state [1/s]
  /// (for creep: the largest inverse relaxation time); 0 if unknown. The Runge-Kutta-Chebyshev
  /// integrator of the time loop picks its number of stages from it, so that any step is stable.
  virtual double spectral_radius(const EffectContext&) const { return 0.0; }
  /// kHookRate: false if the state cannot change at temperature T [degC] (creep below its onset
  /// in every layer present): the loop then takes the increment without integrating it.
  virtual bool rate_active(const EffectContext&, double /*T*/) const { return true; }
  /// kHookRate: a scale of the state for the error control (same unit as the state).
  virtual double state_scale(const EffectContext&) const { return 1.0; }
  /// kHookUpdate: an equilibrium at time t was accepted.
  virtual void update_state(EffectContext&) {}
  /// kHookDamage: evaluates damage at the current equilibrium (ctx.u) and changes the sections of
  /// the bonds whose damage grew; the loop re-equilibrates while changed > 0.
  virtual DamageUpdate update_damage(EffectContext&) { return {}; }
  /// kHookDamage: largest number of bonds that may break within one increment (the loop shortens
  /// an increment beyond it).
  virtual std::size_t max_breaks_per_increment() const { return std::numeric_limits<std::size_t>::max(); }
  /// The output fields this effect adds to every frame, with unit and description (the results
  /// file stores both; docs/formats.md): per particle, filled by frame_fields(), and per bond,
  /// filled by bond_frame_fields(), one array per dataset (FieldSpec::datasets()). The time loop
  /// checks that what they fill is what is declared here.
  virtual std::vector<FieldSpec> output_fields() const { return {}; }
  /// Per-bond fields this effect adds to every output frame (name -> one value per bond of the
  /// lattice, mirror bonds included; declared in output_fields()).
  virtual void bond_frame_fields(const EffectContext&, std::map<std::string, std::vector<double>>& /*out*/) const {}
  /// One line on the state for the log of an output frame ("" for none).
  virtual std::string frame_note(const EffectContext&) const { return ""; }
  /// Counts of the state for the summary of an output frame (group -> name -> count, e.g.
  /// "broken_bonds" -> {"TC": 12, "TGO_TC": 3}); none by default.
  virtual void frame_counts(const EffectContext&, std::map<std::string, std::map<std::string, std::size_t>>& /*out*/) const {}
  /// Per-particle fields this effect adds to every output frame (name -> values; declared in
  /// output_fields()).
  virtual void frame_fields(const EffectContext&, std::map<std::string, std::vector<double>>& /*out*/) const {}
  /// Plane strain: adds this effect's out-of-plane eigenstrain per particle at the context's
  /// state and temperature (thermal strain, creep eps_zz^c) to `ezz` (out_of_plane_stress).
  virtual void add_out_of_plane_eigenstrain(const EffectContext&, std::vector<double>& /*ezz*/) const {}
  /// kHookRate: what entry i of the state is, for messages ("particle 12, creep strain xy").
  virtual std::string state_entry(std::size_t i) const { return "state entry " + std::to_string(i); }
  /// Checkpoint: puts the effect's own state under `prefix` ("effect/0_norton_creep/"): what
  /// it keeps beyond the lattice and the context, which the time loop saves itself. The default
  /// saves the rate state (get_state).
  virtual void save(Archive& a, const std::string& prefix) const;
  /// Restores what save() wrote, after init() on the initial lattice; the loop restores the
  /// lattice and the context after this (so changes set_state makes to the bonds are overwritten
  /// by their saved values). The default restores the rate state (set_state).
  virtual void restore(EffectContext& ctx, const Archive& a, const std::string& prefix);
  /// Resolved parameters with units, one "key = value unit" per entry (for the log/provenance).
  virtual std::vector<std::string> describe() const { return {}; }
};

}  // namespace tbc
