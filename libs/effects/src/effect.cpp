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
  return it->second.E_mu * m.E(T) / m.E(kReferenceTemperature);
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

}  // namespace tbc
