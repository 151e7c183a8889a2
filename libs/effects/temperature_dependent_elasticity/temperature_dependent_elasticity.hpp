// temperature_dependent_elasticity: the beams' modulus follows the layer's E_M(T) through the
// calibration, E_mu(T) = Q(r_mu) E_M(T) (paper eq. 1-2, section 1.1), r_mu fixed: since the
// lattice is linear in E_mu, E_mu(T) = E_mu(25 degC) E_M(T) / E_M(25 degC) per half-beam, two
// halves in series. Sections change, so the solver refactorises; while the largest relative change
// of a bond's modulus since the last factorisation stays below refactor_threshold, the old factor
// is reused with iterative refinement (exact to the refinement tolerance). Units: Pa, degC.
// Usage (scene):
//   [effects.temperature_dependent_elasticity]
//   refactor_threshold = 0.01
#pragma once
#include "tbc/effects/effect.hpp"

namespace tbc {

/// E_mu follows E_M(T) of each layer.
class TemperatureDependentElasticity : public Effect {
 public:
  explicit TemperatureDependentElasticity(const EffectParams& params);
  static std::vector<ParamSpec> schema();
  std::string name() const override { return "temperature_dependent_elasticity"; }
  unsigned hooks() const override { return kHookTemperature; }
  std::vector<std::string> required_fields() const override { return {"temperature"}; }
  /// The scene's refactor_threshold [-].
  double refactor_threshold() const override { return params_.number("refactor_threshold"); }
  void init(EffectContext& ctx) override;
  void on_temperature(EffectContext& ctx, double T) override;
  std::vector<std::string> describe() const override;
  void save(Archive& a, const std::string& prefix) const override { a.put(prefix + "last_T", {last_T_, first_ ? 1.0 : 0.0}); }
  void restore(EffectContext&, const Archive& a, const std::string& prefix) override {
    const auto& v = a.reals(prefix + "last_T", 2);
    last_T_ = v[0], first_ = v[1] != 0;
  }

 private:
  EffectParams params_;
  double last_T_ = kReferenceTemperature;
  bool first_ = true;
};

}  // namespace tbc
