// Helpers shared by the effects: the temperature-dependent beam modulus of a layer and the
// re-computation of a bond's section (the same rules as build_lattice: two half-beams in series,
// mean r_mu).
#include "tbc/effects/effect.hpp"

#include "tbc/core/errors.hpp"

namespace tbc {

double layer_beam_modulus(const EffectContext& ctx, std::uint8_t layer, double T) {
  auto it = ctx.micro.find(layer);
  if (it == ctx.micro.end())
    throw InputError("no beam parameters (E_mu, r_mu) for layer " + std::string(layer_name(layer)));
  if (!ctx.elasticity_follows_temperature) return it->second.E_mu;
  const MaterialTable& m = ctx.materials->by_label(int(layer));
  if (ctx.plane_strain) {  // the lattice carries E' = E / (1 - nu^2)
    const double nu = m.nu(T), nu0 = m.nu(kReferenceTemperature);
    return it->second.E_mu * (m.E(T) / (1 - nu * nu)) / (m.E(kReferenceTemperature) / (1 - nu0 * nu0));
  }
  return it->second.E_mu * m.E(T) / m.E(kReferenceTemperature);
}

double effective_thermal_strain(const EffectContext& ctx, const MaterialTable& m, double T) {
  return m.thermal_strain(T) * (ctx.plane_strain ? 1.0 + m.nu(T) : 1.0);
}

std::vector<double> out_of_plane_stress(const EffectContext& ctx, const ParticleStress& s) {
  const std::size_t n = s.xx.size();
  std::vector<double> zz(n, 0.0);
  if (!ctx.plane_strain) return zz;
  const double T = ctx.temperature;
  for (std::size_t p = 0; p < n; ++p) {
    const MaterialTable& m = ctx.material_of(p);
    const double eps = (ctx.thermal_expansion ? m.thermal_strain(T) : 0.0) + (ctx.creep_ezz.empty() ? 0.0 : ctx.creep_ezz[p]);
    zz[p] = m.nu(T) * (s.xx[p] + s.yy[p]) - m.E(T) * eps;
  }
  return zz;
}

void update_bond_section(EffectContext& ctx, std::size_t k, double T) {
  Lattice& lat = *ctx.lattice;
  BeamBond& b = lat.bonds[k];
  const std::uint8_t li = lat.layer[std::size_t(b.i)], lj = lat.layer[std::size_t(b.j)];
  const double Ei = layer_beam_modulus(ctx, li, T), Ej = layer_beam_modulus(ctx, lj, T);
  const double r_mu = 0.5 * (ctx.micro.at(li).r_mu + ctx.micro.at(lj).r_mu);
  BeamSection s = beam_section(series_modulus(Ei, Ej), r_mu, lat.radius[std::size_t(b.i)],
                               lat.radius[std::size_t(b.j)], lat.thickness);
  s.A *= b.section_share;  // a disc bonded to its own mirror image carries half a beam
  s.I *= b.section_share;
  if (s.E != b.section.E || s.A != b.section.A || s.I != b.section.I) {
    b.section = s;
    ctx.sections_changed = true;
  }
}

void Effect::save(Archive& a, const std::string& prefix) const {
  if (state_size() == 0) return;
  std::vector<double> s;
  get_state(s);
  a.put(prefix + "state", std::move(s));
}

void Effect::restore(EffectContext& ctx, const Archive& a, const std::string& prefix) {
  if (state_size() == 0) return;
  set_state(ctx, a.reals(prefix + "state", state_size()));
}

}  // namespace tbc
