// swelling: eps_s grows by rate dt over every accepted increment (end_increment), so that it is
// state the effect owns and checkpoints; the in-plane eigenstrain it registers is eps_s (plane
// stress) or (1 + nu(T)) eps_s (plane strain, the out-of-plane constraint), xy = 0.
#include "swelling/swelling.hpp"

TBC_EFFECT("swelling", Swelling)

#include "tbc/effects/registry.hpp"

namespace tbc {

Swelling::Swelling(const EffectParams& p) : params_(p), rate_(p.number("rate")) {}

std::vector<ParamSpec> Swelling::schema() {
  ParamSpec s;
  s.key = "rate";
  s.unit = "1/s";
  s.min = -1.0;
  s.max = 1.0;
  s.default_number = 0;
  s.doc = "rate of the isotropic swelling strain (negative: shrinkage)";
  return {s};
}

std::vector<std::string> Swelling::describe() const { return describe_params(schema(), params_); }

void Swelling::init(EffectContext& ctx) {
  strain_.assign(ctx.lattice->particles(), 0.0);
  inplane_.assign(ctx.lattice->particles(), {0.0, 0.0, 0.0});
  ctx.eigenstrain_sources.push_back(&inplane_);
}

void Swelling::apply(const EffectContext& ctx, double T) {
  for (std::size_t p = 0; p < strain_.size(); ++p) {
    const double e = strain_[p] * (ctx.plane_strain ? 1.0 + ctx.material_of(p).nu(T) : 1.0);
    inplane_[p] = {e, e, 0.0};
  }
}

void Swelling::end_increment(EffectContext& ctx, double t0, double t1) {
  if (rate_ == 0) return;
  for (double& e : strain_) e += rate_ * (t1 - t0);
  apply(ctx, ctx.temperature);
  set_bond_eigenstrains(ctx);  // sets geometry_changed: the loop re-equilibrates
}

void Swelling::add_out_of_plane_eigenstrain(const EffectContext&, std::vector<double>& ezz) const {
  for (std::size_t p = 0; p < ezz.size(); ++p) ezz[p] += strain_[p];
}

std::vector<FieldSpec> Swelling::output_fields() const {
  return {{"swelling_strain", "1", "isotropic swelling eigenstrain eps_s = rate t", FieldSpec::Site::kParticle}};
}

void Swelling::frame_fields(const EffectContext&, std::map<std::string, std::vector<double>>& out) const {
  out["swelling_strain"] = strain_;
}

void Swelling::save(Archive& a, const std::string& prefix) const {
  a.put(prefix + "strain", strain_);
  // The in-plane eigenstrain as applied (plane strain: at the temperature of its increment),
  // which other effects' set_bond_eigenstrains read before this effect's next increment.
  std::vector<double> in(3 * inplane_.size());
  for (std::size_t p = 0; p < inplane_.size(); ++p) in[3 * p] = inplane_[p][0], in[3 * p + 1] = inplane_[p][1], in[3 * p + 2] = inplane_[p][2];
  a.put(prefix + "inplane", std::move(in));
}

void Swelling::restore(EffectContext& ctx, const Archive& a, const std::string& prefix) {
  // The bonds' eigen-elongations come back with the lattice (restored by the loop after this).
  const std::size_t n = ctx.lattice->particles();
  strain_ = a.reals(prefix + "strain", n);
  const auto& in = a.reals(prefix + "inplane", 3 * n);
  for (std::size_t p = 0; p < n; ++p) inplane_[p] = {in[3 * p], in[3 * p + 1], in[3 * p + 2]};
}

}  // namespace tbc
