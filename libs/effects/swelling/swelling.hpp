// swelling: a constant-rate isotropic eigenstrain of every particle (moisture uptake, irradiation
// swelling: a stress-free volume change that grows linearly in time),
//   eps_s(t) = rate t,   eps^0 = eps_s I (in plane), eps_zz^0 = eps_s (plane strain),
// applied through the bonds' eigen-elongations (set_bond_eigenstrains, added to creep and growth
// strains). In plane strain the lattice carries (1 + nu) eps_s in plane, as for thermal strain.
// Free, the body grows by eps_s without stress; clamped along x (free in y, plane stress) it
// carries sigma_xx = -E eps_s. Units: 1/s, s. The effect owns its state (the swelling strain per
// particle: saved and restored through save/restore) and its output field swelling_strain [1].
// Usage (scene):
//   [effects.swelling]
//   rate = 1e-6
#pragma once
#include <array>
#include <vector>

#include "tbc/effects/effect.hpp"

namespace tbc {

/// Constant-rate isotropic swelling eigenstrain.
class Swelling : public Effect {
 public:
  explicit Swelling(const EffectParams& params);
  /// rate [1/s].
  static std::vector<ParamSpec> schema();
  std::string name() const override { return "swelling"; }
  unsigned hooks() const override { return kHookIncrement; }
  void init(EffectContext& ctx) override;
  /// eps_s += rate (t1 - t0) per particle; the bonds' eigen-elongations follow.
  void end_increment(EffectContext& ctx, double t0, double t1) override;
  /// Plane strain: eps_zz^0 += eps_s.
  void add_out_of_plane_eigenstrain(const EffectContext& ctx, std::vector<double>& ezz) const override;
  /// swelling_strain [1] per particle.
  std::vector<FieldSpec> output_fields() const override;
  void frame_fields(const EffectContext& ctx, std::map<std::string, std::vector<double>>& out) const override;
  /// The swelling strain per particle (prefix + "strain") and the in-plane eigenstrain applied
  /// (prefix + "inplane", xx, yy, xy per particle).
  void save(Archive& a, const std::string& prefix) const override;
  void restore(EffectContext& ctx, const Archive& a, const std::string& prefix) override;
  std::vector<std::string> describe() const override;

  /// Swelling strain eps_s of particle p [1].
  double strain(std::size_t p) const { return strain_[p]; }

 private:
  /// The in-plane eigenstrain the lattice sees from strain_ at temperature T.
  void apply(const EffectContext& ctx, double T);
  EffectParams params_;
  double rate_ = 0;                              ///< [1/s]
  std::vector<double> strain_;                   ///< eps_s per particle [1]
  std::vector<std::array<double, 3>> inplane_;   ///< (xx, yy, xy) per particle, in ctx.eigenstrain_sources
};

}  // namespace tbc
