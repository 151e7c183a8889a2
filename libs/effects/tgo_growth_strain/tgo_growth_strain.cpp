// tgo_growth_strain: the growth strain of each newly converted oxide particle, in the frame of the
// initial TGO/TC interface (tgo_growth's polyline), as an eigenstrain of the bonds.
#include "tgo_growth_strain/tgo_growth_strain.hpp"

TBC_EFFECT("tgo_growth_strain", TgoGrowthStrain)

#include "tbc/core/errors.hpp"
#include "tbc/effects/registry.hpp"
#include "tgo_growth/tgo_growth.hpp"

namespace tbc {
namespace {
/// The interface direction is taken over +-6 mean radii: the bond-midpoint polyline zigzags by
/// about a radius, which over that window turns the tangent by a few degrees at most.
constexpr double kSmoothing = 6.0;
}  // namespace

TgoGrowthStrain::TgoGrowthStrain(const EffectParams& p) : params_(p) {
  lateral_ = p.number("lateral_strain");
  normal_ = p.number("normal_strain");
}

std::vector<ParamSpec> TgoGrowthStrain::schema() {
  std::vector<ParamSpec> s(2);
  s[0].key = "lateral_strain";
  s[0].unit = "-";
  s[0].min = -0.1;
  s[0].max = 0.1;
  s[0].default_number = 0;
  s[0].doc = "stress-free strain of new oxide along the TGO/TC interface";
  s[1].key = "normal_strain";
  s[1].unit = "-";
  s[1].min = -0.1;
  s[1].max = 0.1;
  s[1].default_number = 0;
  s[1].doc = "stress-free strain of new oxide across the TGO/TC interface";
  return s;
}

std::vector<std::string> TgoGrowthStrain::describe() const { return describe_params(schema(), params_); }

void TgoGrowthStrain::init(EffectContext& ctx) {
  const Lattice& lat = *ctx.lattice;
  const auto pts = oxide_interface(lat);
  if (pts.empty()) throw InputError("tgo_growth_strain: the lattice has no TGO/TC interface (no TGO-TC bond)");
  growth_.assign(lat.particles(), {0.0, 0.0, 0.0});
  tangent_.assign(lat.particles(), {1.0, 0.0});
  for (std::size_t p = 0; p < lat.particles(); ++p)
    if (lat.layer[p] == kTopCoat) tangent_[p] = nearest_on_interface(pts, lat.x0[p], lat.y0[p], kSmoothing * lat.mean_radius).tangent;
  was_oxide_.assign(lat.particles(), 0);
  for (std::size_t p = 0; p < lat.particles(); ++p) was_oxide_[p] = lat.layer[p] == kOxide;
  ctx.eigenstrain_sources.push_back(&growth_);
}

void TgoGrowthStrain::end_increment(EffectContext& ctx, double, double) {
  const Lattice& lat = *ctx.lattice;
  bool any = false;
  for (std::size_t p = 0; p < lat.particles(); ++p) {
    if (was_oxide_[p] || lat.layer[p] != kOxide) continue;
    was_oxide_[p] = 1;  // converted in this increment: eps = e_n n n + e_l t t, n = t turned by 90 degrees
    const double tx = tangent_[p][0], ty = tangent_[p][1], nx = -ty, ny = tx;
    growth_[p] = {normal_ * nx * nx + lateral_ * tx * tx, normal_ * ny * ny + lateral_ * ty * ty,
                  normal_ * nx * ny + lateral_ * tx * ty};
    any = true;
  }
  if (any) set_bond_eigenstrains(ctx);  // sets geometry_changed: the loop re-equilibrates
}

void TgoGrowthStrain::frame_fields(const EffectContext& ctx, std::map<std::string, std::vector<double>>& out) const {
  const std::size_t n = ctx.lattice->particles();
  std::vector<double> xx(n), yy(n), xy(n);
  for (std::size_t p = 0; p < n; ++p) xx[p] = growth_[p][0], yy[p] = growth_[p][1], xy[p] = growth_[p][2];
  out["growth_exx"] = std::move(xx);
  out["growth_eyy"] = std::move(yy);
  out["growth_exy"] = std::move(xy);
}

void TgoGrowthStrain::save(Archive& a, const std::string& prefix) const {
  std::vector<double> g(3 * growth_.size());
  for (std::size_t p = 0; p < growth_.size(); ++p) g[3 * p] = growth_[p][0], g[3 * p + 1] = growth_[p][1], g[3 * p + 2] = growth_[p][2];
  a.put(prefix + "strain", std::move(g));
  a.put_ints(prefix + "converted", std::vector<std::int64_t>(was_oxide_.begin(), was_oxide_.end()));
}

void TgoGrowthStrain::restore(EffectContext&, const Archive& a, const std::string& prefix) {
  const auto& g = a.reals(prefix + "strain", 3 * growth_.size());
  for (std::size_t p = 0; p < growth_.size(); ++p) growth_[p] = {g[3 * p], g[3 * p + 1], g[3 * p + 2]};
  const auto& w = a.ints(prefix + "converted");
  if (w.size() != was_oxide_.size()) throw IoError(a.source + ": " + prefix + "converted: not a state of this lattice");
  for (std::size_t p = 0; p < w.size(); ++p) was_oxide_[p] = std::uint8_t(w[p] != 0);
}

}  // namespace tbc
