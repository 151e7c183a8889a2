// bond_failure: brittle failure of the beams inside a layer and a mixed-mode cohesive law on the
// beams that cross an interface, both with linear softening regularised by the fracture energy
// (a crack band of the bond's length), damage that only grows, stiffness E (1 - D), broken at D = 1
// (README.md has the derivation). Per bond, from its elastic (undamaged) deformation at the last
// equilibrium (linear beam, docs/beam_model.md):
//   sigma = N / A (tension > 0),  sigma_b = max(|M_i|, |M_j|) (h / 2) / I,  tau = |V| / A,
//   W = the beam's elastic energy.
// Inside a layer (strength s_t, cohesion c, friction coefficient mu = tan(phi)):
//   lambda = max( <sigma + sigma_b> / s_t,  tau / (c - mu min(sigma, s_t)) ),  G_c = G_Ic or G_IIc
//   (the criterion that governs; c - mu s_t > 0 is required: the tension cut-off);
// across an interface (normal strength N0, shear strength S0; quadratic onset, Benzeggagh-Kenane)
// on the tractions of opening and sliding, sigma and tau:
//   lambda = sqrt( (<sigma> / N0)^2 + (tau / S0)^2 ),
//   G_c = G_Ic + (G_IIc - G_Ic) B^eta,  B = tau^2 / (<sigma>^2 + tau^2);
// <x> = max(x, 0): pure compression never damages. Onset at lambda = 1, where the bond's energy
// is W0 = W / lambda^2; from then on kappa = the history maximum of sqrt(W+ / W0) (W+: W with the
// axial part in tension only), and D = kappa_f (kappa - 1) / (kappa (kappa_f - 1)), kappa_f =
// G_c A / W0: along a proportional path the force falls linearly to zero, and along any path the
// energy dissipated, the integral of W dD, is kappa_f W0 = G_c A, A = h t the section (the crack
// area the bond carries), whatever its length (crack band) or mode. kappa_f <= 1 (a bond too long for its
// G_c: snap-back) breaks at onset and is counted. Units: Pa, J/m^2. Usage (scene):
//   [effects.bond_failure]
//   layers = "TC,TGO"              # layers whose bonds can break (data: [layers.X.fracture])
//   interfaces = "BC_TGO,TGO_TC"   # interfaces whose bonds can debond (data: [interfaces.X])
//   friction_coefficient = 0.5     # mu of the Mohr-Coulomb shear strength inside a layer
//   bk_exponent = 2                # eta of Benzeggagh-Kenane
//   max_breaks_per_increment = 20  # the loop shortens an increment in which more bonds break
//   tc_tensile_strength = 20e6     # overrides of the materials file: <layer or interface>_<key>
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tbc/effects/effect.hpp"

namespace tbc {

/// Strengths and fracture energies of one kind of bond, SI.
struct BondStrength {
  bool interface = false;     ///< mixed-mode cohesive law (else brittle with Mohr-Coulomb)
  double tensile = 0;         ///< tensile strength; of an interface its normal strength [Pa]
  double shear = 0;           ///< cohesion (layer) or shear strength (interface) [Pa]
  double friction = 0;        ///< mu = tan(phi), layers only [-]
  double G_I = 0, G_II = 0;   ///< fracture energies [J/m^2]
  double bk_eta = 2;          ///< Benzeggagh-Kenane exponent (interfaces)
};

/// The elastic state of one bond: stresses [Pa] and energy [J] of its undamaged beam.
struct BondLoading {
  double sigma = 0;    ///< N / A, tension > 0
  double bending = 0;  ///< max(|M_i|, |M_j|) (h / 2) / I
  double tau = 0;      ///< |V| / A
  double energy = 0;   ///< elastic energy of the beam
};

/// lambda (the loading over the strength; 1 at onset) and the fracture energy of the present mode.
struct BondCriterion {
  double lambda = 0;
  double G_c = 0;
};
BondCriterion bond_criterion(const BondStrength& s, const BondLoading& l);

/// Damage of linear softening at the history maximum kappa of lambda: 0 up to 1, then
/// kappa_f (kappa - 1) / (kappa (kappa_f - 1)), 1 from kappa_f on (and for kappa_f <= 1).
double softening_damage(double kappa, double kappa_f);

/// The elastic state of bond k of the lattice at displacements u, with modulus E (undamaged).
BondLoading bond_loading(const Lattice& lat, std::size_t k, const std::vector<double>& u, double E);

/// Bond failure by strength and fracture energy (see above).
class BondFailure : public Effect {
 public:
  explicit BondFailure(const EffectParams& params);
  static std::vector<ParamSpec> schema();
  std::string name() const override { return "bond_failure"; }
  unsigned hooks() const override { return kHookDamage; }
  void init(EffectContext& ctx) override;
  DamageUpdate update_damage(EffectContext& ctx) override;
  std::size_t max_breaks_per_increment() const override { return max_breaks_; }
  /// bond_damage (D) and bond_broken (0/1) per bond [1].
  std::vector<FieldSpec> output_fields() const override {
    return {{"bond_damage", "1", "bond damage D in [0, 1]", FieldSpec::Site::kBond, {}, false, true},
            {"bond_broken", "1", "1 where the bond is broken (D = 1), else 0", FieldSpec::Site::kBond, {}, false, true}};
  }
  void bond_frame_fields(const EffectContext& ctx, std::map<std::string, std::vector<double>>& out) const override;
  /// Broken bonds per layer and interface ("broken bonds: TC 3, TGO_TC 12").
  std::string frame_note(const EffectContext& ctx) const override;
  /// "broken_bonds" and "damaged_bonds" (D > 0): broken_counts().
  void frame_counts(const EffectContext& ctx, std::map<std::string, std::map<std::string, std::size_t>>& out) const override {
    out["broken_bonds"] = broken_counts(ctx);
    out["damaged_bonds"] = broken_counts(ctx, 0.0);
  }
  void save(Archive& a, const std::string& prefix) const override;
  void restore(EffectContext& ctx, const Archive& a, const std::string& prefix) override;
  std::vector<std::string> describe() const override;

  /// Damage of bond k [-].
  double damage(std::size_t k) const { return damage_[k]; }
  /// kappa_f of bond k (0 before onset).
  double kappa_final(std::size_t k) const { return kappa_f_[k]; }
  /// Broken bonds (D = 1) per region name (layers and interfaces that can fail); with
  /// `threshold` = 0: damaged bonds (D > 0).
  std::map<std::string, std::size_t> broken_counts(const EffectContext& ctx, double threshold = 1.0) const;
  /// Bonds that broke at onset because kappa_f <= 1 (too long for their G_c).
  std::size_t snapped() const { return snapped_; }
  /// The strength data of a bond between layers li and lj, or nullptr when it cannot fail.
  const BondStrength* strength(std::uint8_t li, std::uint8_t lj) const;

 private:
  EffectParams params_;
  std::vector<std::string> layer_names_, interface_names_;
  std::map<std::uint8_t, BondStrength> layer_;                         ///< by label
  std::map<std::pair<std::uint8_t, std::uint8_t>, BondStrength> iface_;  ///< by (lower, higher) label
  std::size_t max_breaks_ = 20;
  double tolerance_ = 1e-3, residual_ = 1e-6;
  std::vector<double> kappa_, kappa_f_, damage_, onset_energy_;
  /// Per bond the stiffness factor max(1 - D, residual) and the modulus undamaged [Pa]: owned
  /// here, shared through EffectContext::bond_stiffness_factor / bond_undamaged_E.
  std::vector<double> stiffness_factor_, undamaged_E_;
  std::size_t snapped_ = 0;
};

}  // namespace tbc
