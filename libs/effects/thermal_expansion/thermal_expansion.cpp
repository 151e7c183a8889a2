// thermal_expansion: rest_length = sum of the two half-beams' L_h(T0) (1 + alpha_h(T)(T - T0))
// (paper eq. 3; docs/conventions.md: secant CTE, T0 25 degC). The loop runs on_temperature at every
// increment; a temperature outside a layer's table is warned once per property (MaterialTable).
#include "thermal_expansion/thermal_expansion.hpp"

TBC_EFFECT("thermal_expansion", ThermalExpansion)

#include <set>

namespace tbc {

ThermalExpansion::ThermalExpansion(const EffectParams&) {}

std::vector<ParamSpec> ThermalExpansion::schema() { return {}; }

void ThermalExpansion::add_out_of_plane_eigenstrain(const EffectContext& ctx, std::vector<double>& ezz) const {
  for (std::size_t p = 0; p < ezz.size(); ++p) ezz[p] += ctx.material_of(p).thermal_strain(ctx.temperature);
}

double half_stress_free_length(const EffectContext& ctx, std::size_t k, int end, double T) {
  const BeamBond& b = ctx.lattice->bonds[k];
  const double ref = ctx.half_reference.empty() ? 0.5 * b.length0 : ctx.half_reference[k][std::size_t(end)];
  const MaterialTable& m = ctx.material_of(std::size_t(end == 0 ? b.i : b.j));
  return ref * (1.0 + effective_thermal_strain(ctx, m, T));
}

void ThermalExpansion::on_temperature(EffectContext& ctx, double T) {
  Lattice& lat = *ctx.lattice;
  // Warn once per layer and property if T is outside the data (the end value is used).
  std::set<std::uint8_t> layers(lat.layer.begin(), lat.layer.end());
  for (auto l : layers) ctx.materials->by_label(int(l)).warn_out_of_range(T);
  for (std::size_t k = 0; k < lat.bonds.size(); ++k)
    lat.bonds[k].rest_length = half_stress_free_length(ctx, k, 0, T) + half_stress_free_length(ctx, k, 1, T);
  ctx.geometry_changed = true;
}

}  // namespace tbc
