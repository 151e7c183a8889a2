// tgo_growth_strain: the growth strain of new oxide (off unless listed). When tgo_growth turns a
// top-coat particle into oxide, the oxide it becomes takes more room than the top coat it
// replaces (aluminium oxidising; finite-element TBC studies model this as a stress-free growth
// strain of the oxide, swelling across the interface and along it). Each particle converted gets
// the stress-free strain
//   eps_g = normal_strain n (x) n + lateral_strain t (x) t,
// with n and t the normal and the tangent of the initial TGO/TC interface (the polyline of
// tgo_growth) at the point nearest to the particle, the tangent averaged over +-6 mean radii of
// the interface (the polyline of bond midpoints zigzags on the particle scale). The strain acts as an eigenstrain through the
// bonds' eigen-elongations (set_bond_eigenstrains, added to any creep strain), from the increment
// of the conversion on; creep may then relax the stress it makes. Frames get growth_exx,
// growth_eyy, growth_exy.
// Usage (scene), after [effects.tgo_growth]:
//   [effects.tgo_growth_strain]
//   lateral_strain = 1e-3
//   normal_strain = 5e-3
#pragma once
#include <array>
#include <vector>

#include "tbc/effects/effect.hpp"

namespace tbc {

class TgoGrowthStrain : public Effect {
 public:
  explicit TgoGrowthStrain(const EffectParams& params);
  static std::vector<ParamSpec> schema();
  std::string name() const override { return "tgo_growth_strain"; }
  unsigned hooks() const override { return kHookIncrement; }
  void init(EffectContext& ctx) override;
  void end_increment(EffectContext& ctx, double t0, double t1) override;
  /// growth_exx, growth_eyy, growth_exy: the oxide growth eigenstrain, tensor components [1].
  std::vector<FieldSpec> output_fields() const override {
    return {{"growth_e", "1", "oxide growth strain, tensor components", FieldSpec::Site::kParticle, {"xx", "yy", "xy"}}};
  }
  void frame_fields(const EffectContext& ctx, std::map<std::string, std::vector<double>>& out) const override;
  void save(Archive& a, const std::string& prefix) const override;
  void restore(EffectContext& ctx, const Archive& a, const std::string& prefix) override;
  std::vector<std::string> describe() const override;

  const std::array<double, 3>& strain(std::size_t p) const { return growth_[p]; }

 private:
  EffectParams params_;
  double lateral_ = 0, normal_ = 0;
  std::vector<std::array<double, 3>> growth_;      ///< eps_g (xx, yy, xy) per particle
  std::vector<std::array<double, 2>> tangent_;     ///< interface tangent nearest to each TC particle
  std::vector<std::uint8_t> was_oxide_;            ///< labels seen at the last increment
};

}  // namespace tbc
