// thermal_expansion: the stress-free length of every beam follows the temperature, per half-beam
// (paper eq. 3, secant CTE referred to T0 = 25 degC, docs/conventions.md):
//   L(T) = sum over the two halves h of L_h(T0) (1 + alpha_h(T) (T - T0)),
// alpha_h of the layer of the half's particle, so a bond between two layers grows by the sum of
// its two halves. Units: m, degC, 1/K. Usage (scene):
//   [effects.thermal_expansion]
#pragma once
#include "tbc/effects/effect.hpp"

namespace tbc {

/// Thermal expansion of the beams' rest lengths (paper eq. 3).
class ThermalExpansion : public Effect {
 public:
  explicit ThermalExpansion(const EffectParams& params);
  /// No keys.
  static std::vector<ParamSpec> schema();
  std::string name() const override { return "thermal_expansion"; }
  unsigned hooks() const override { return kHookTemperature; }
  std::vector<std::string> required_fields() const override { return {"bond_half_reference", "temperature"}; }
  /// Plane strain: eps_zz^0 += alpha_sec(T) (T - 25) of each particle's layer.
  void add_out_of_plane_eigenstrain(const EffectContext& ctx, std::vector<double>& ezz) const override;
  void on_temperature(EffectContext& ctx, double T) override;
};

/// Stress-free length [m] at T [degC] of half `end` (0: i, 1: j) of bond k, from its reference
/// length at 25 degC and its particle's layer (used by thermal_expansion and tgo_growth).
double half_stress_free_length(const EffectContext& ctx, std::size_t k, int end, double T);

}  // namespace tbc
