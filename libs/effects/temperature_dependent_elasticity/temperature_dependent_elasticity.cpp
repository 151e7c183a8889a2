// temperature_dependent_elasticity: every bond's section from its layers' E_M(T) (effect.cpp,
// update_bond_section); the time loop decides between factor reuse and refactorisation from
// refactor_threshold and counts both (TimeLoopReport::factorisations, refinement_iterations).
#include "temperature_dependent_elasticity/temperature_dependent_elasticity.hpp"

TBC_EFFECT("temperature_dependent_elasticity", TemperatureDependentElasticity)

#include <set>

#include "tbc/effects/registry.hpp"

namespace tbc {

TemperatureDependentElasticity::TemperatureDependentElasticity(const EffectParams& p) : params_(p) {}

std::vector<ParamSpec> TemperatureDependentElasticity::schema() {
  ParamSpec s;
  s.key = "refactor_threshold";
  s.unit = "-";
  s.min = 0;
  s.max = 0.2;
  s.default_number = 0.1;
  s.doc = "largest relative modulus change served by the old factor as CG preconditioner (0: always refactorise)";
  return {s};
}

std::vector<std::string> TemperatureDependentElasticity::describe() const {
  return describe_params(schema(), params_);
}

namespace {
/// E_mu(T) = E_mu(25 degC) E_M(T) / E_M(25 degC); in plane strain of E' = E / (1 - nu^2).
double modulus_at(const EffectContext& ctx, std::uint8_t layer, double T, double E_mu) {
  const MaterialTable& m = ctx.materials->by_label(int(layer));
  if (ctx.plane_strain) {  // the lattice carries E' = E / (1 - nu^2)
    const double nu = m.nu(T), nu0 = m.nu(kReferenceTemperature);
    return E_mu * (m.E(T) / (1 - nu * nu)) / (m.E(kReferenceTemperature) / (1 - nu0 * nu0));
  }
  return E_mu * m.E(T) / m.E(kReferenceTemperature);
}
}  // namespace

void TemperatureDependentElasticity::init(EffectContext& ctx) {
  ctx.beam_modulus = &modulus_at;
}

void TemperatureDependentElasticity::on_temperature(EffectContext& ctx, double T) {
  if (!first_ && T == last_T_) return;  // a dwell changes nothing
  first_ = false;
  last_T_ = T;
  std::set<std::uint8_t> layers(ctx.lattice->layer.begin(), ctx.lattice->layer.end());
  for (auto l : layers) ctx.materials->by_label(int(l)).warn_out_of_range(T);
  for (std::size_t k = 0; k < ctx.lattice->bonds.size(); ++k) update_bond_section(ctx, k, T);
}

}  // namespace tbc
