// norton_creep: per-particle Norton creep from Zhou's stress (paper eq. 6-8, docs/conventions.md):
//   eps_dot_c = f B(T) sigma_e^(n-1) dev(sigma),  f = 3/2 (von Mises form: uniaxial rate B sigma^n)
//   or f = 2 (the paper's eq. 7 literally: uniaxial rate (4/3) B sigma^n); plane stress, or plane
//   strain with sigma_zz from the constraint and eps_zz^c tracked (effect.hpp, out_of_plane_stress),
// active only at T >= the layer's creep onset; zero where sigma_e = 0 (no NaN). A bond's creep
// strain is the mean of its two particles'; it enters the beam as the creep displacement
// U^c = eps_c . (x_j - x_i) (eq. 8): axial part n.U^c -> eigen_axial, transverse part t.U^c ->
// eigen_transverse, so a uniform creep strain is stress-free. Units: B in s^-1 Pa^-n, strain [-].
// The stress is Zhou's with the scene's particle areas (stress_volume, tbc/lattice/stress.hpp).
// Usage (scene):
//   [effects.norton_creep]
//   safety = 0.5               # step <= safety * smallest relaxation time (the step's error
//                              # is the scene's [solver] step_tolerance)
//   boundary_stress = "zhou"   # or "love_weber": loaded/supported particles add F_ext (x) r n_out
//   stress_smoothing = "none"  # or "halo": rate = S g(S sigma) over halo_radius (halo_smoothing.hpp)
//   halo_radius = 4            # mean particle radii
//   stress_calibration = "none"  # or "uniform_states": readings corrected on uniform states
//                                # (stress_calibration.hpp; per layer, on homogeneous copies)
//   eigen_rotation = "none"      # or "compatible": beams' stress-free end rotations follow the
//                                # creep strain's compatible rotation (set_bond_eigenstrains)
#pragma once
#include <array>
#include <memory>

#include "norton_creep/halo_smoothing.hpp"
#include "norton_creep/stress_calibration.hpp"

#include "tbc/effects/effect.hpp"

namespace tbc {

/// Norton creep of the particles, applied to the beams as creep displacements.
class NortonCreep : public Effect {
 public:
  explicit NortonCreep(const EffectParams& params);
  static std::vector<ParamSpec> schema();
  /// `tolerance`: the step error is the time loop's [solver] step_tolerance.
  static std::vector<std::pair<std::string, std::string>> retired_keys();
  std::string name() const override { return "norton_creep"; }
  unsigned hooks() const override { return kHookRate; }
  std::vector<std::string> required_fields() const override { return {"creep_strain", "temperature"}; }
  void init(EffectContext& ctx) override;
  std::size_t state_size() const override { return strain_.size(); }
  void get_state(std::vector<double>& s) const override { s = strain_; }
  void set_state(EffectContext& ctx, const std::vector<double>& s) override;
  void rate(const EffectContext& ctx, std::vector<double>& r) const override;
  double stable_step(const EffectContext& ctx) const override;
  double spectral_radius(const EffectContext& ctx) const override;
  double state_scale(const EffectContext& ctx) const override;
  bool rate_active(const EffectContext& ctx, double T) const override;
  std::vector<std::string> describe() const override;
  std::string state_entry(std::size_t i) const override {
    static const char* c[] = {"xx", "yy", "xy", "zz"};
    return "particle " + std::to_string(i / nc_) + ", creep strain " + c[i % nc_];
  }
  /// Plane strain: eps_zz^0 += eps_zz^c (the fourth component of the state).
  void add_out_of_plane_eigenstrain(const EffectContext& ctx, std::vector<double>& ezz) const override;
  /// creep_exx, creep_eyy, creep_exy, creep_ezz (tensor components) and creep_eq (equivalent) [1].
  std::vector<FieldSpec> output_fields() const override {
    return {{"creep_e", "1", "creep strain, tensor components", FieldSpec::Site::kParticle, {"xx", "yy", "xy", "zz"}},
            {"creep_eq", "1", "equivalent (von Mises) creep strain", FieldSpec::Site::kParticle, {}, false, true}};
  }
  void frame_fields(const EffectContext& ctx, std::map<std::string, std::vector<double>>& out) const override;

  /// Creep strain of particle p: (xx, yy, xy) tensor components [-].
  std::array<double, 3> strain(std::size_t p) const { return {strain_[nc_ * p], strain_[nc_ * p + 1], strain_[nc_ * p + 2]}; }
  /// Mean creep strain (xx, yy, xy) over `ids` (all particles if empty) weighted by the particle
  /// areas `omega` (those of Zhou's stress, ParticleStress::omega): the region's mean strain.
  std::array<double, 3> mean_strain(const std::vector<double>& omega, const std::vector<std::int32_t>& ids = {}) const;

 private:
  EffectParams params_;
  double factor_ = 1.5;     ///< f of the rate law
  double safety_ = 0.5;     ///< step <= safety * smallest relaxation time
  bool boundary_forces_ = false;  ///< boundary_stress = "love_weber": the external forces' term
  /// The stress the rate law sees: Zhou's, plus the boundary term at loaded/supported particles.
  ParticleStress creep_stress(const EffectContext& ctx) const;
  /// The stress of the rate law (creep_stress, halo-smoothed when asked, then calibrated when
  /// asked) and its sigma_zz (plane strain: of the in-plane stress as calibrated).
  ParticleStress law_stress(const EffectContext& ctx, std::vector<double>& szz) const;
  /// law_stress, kept from the last call while the equilibrium (EffectContext::equilibrium_count),
  /// the temperature, the layers and this effect's state are those it was computed at: the time
  /// loop asks it for a step's first rate and spectral radius, and the last stage's rate is the
  /// next step's first.
  struct LawStress {
    std::uint64_t equilibrium = 0, state = 0;
    double temperature = 0;
    std::vector<std::uint8_t> layers;
    ParticleStress st;
    std::vector<double> szz;
  };
  const LawStress& law(const EffectContext& ctx) const;
  mutable LawStress law_;
  std::uint64_t state_count_ = 1;  ///< set_state calls (+1), the key of law_
  double halo_radius_ = 0;  ///< 0: no smoothing; else the halo radius in mean particle radii
  bool compatible_rotation_ = false;  ///< eigen_rotation = "compatible"
  /// Adds to st the stress conjugate to the creep strain through the bonds' eigen_rotation.
  void add_rotation_conjugate(const EffectContext& ctx, ParticleStress& st) const;
  bool calibrate_ = false;  ///< stress_calibration = "uniform_states"
  mutable UniformStateCalibration calibration_;
  mutable HaloSmoothing halo_;  ///< rebuilt when the layers change (tgo_growth)
  std::size_t nc_ = 3;          ///< state components per particle: xx, yy, xy (+ zz in plane strain)
  std::vector<double> strain_;  ///< nc_ per particle
  std::vector<std::array<double, 3>> inplane_;  ///< the in-plane eigenstrain the lattice sees, per particle
};

}  // namespace tbc
