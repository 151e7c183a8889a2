// tgo_growth: oxidation time accumulated over increments (trapezoid of the indicator T >= onset,
// exact for a dwell), conversions in order of distance, sections and half-beam references updated.
#include "tgo_growth/tgo_growth.hpp"

TBC_EFFECT("tgo_growth", TgoGrowth)

#include <algorithm>
#include <cmath>

#include "tbc/core/errors.hpp"
#include "tbc/core/log.hpp"
#include "tbc/effects/registry.hpp"
#include "thermal_expansion/thermal_expansion.hpp"

namespace tbc {

TgoGrowth::TgoGrowth(const EffectParams& p) : params_(p) {
  K_ = p.number("growth_constant");
  onset_ = p.number("onset_temperature");
  t0_ = p.number("initial_exposure");
  batch_ = p.number("conversion_step");
}

std::vector<ParamSpec> TgoGrowth::schema() {
  std::vector<ParamSpec> s(4);
  s[3].key = "conversion_step";
  s[3].unit = "-";
  s[3].min = 0;
  s[3].default_number = 1.0;
  s[3].doc = "convert in batches, each time h has grown by this times the mean particle radius "
             "(and when oxidation stops); 0: at every increment";
  s[0].key = "growth_constant";
  s[0].unit = "m s^-0.5";
  s[0].min = 0;
  s[0].default_number = 0.3646e-6 / 60.0;  // 0.3646 um h^-0.5
  s[0].doc = "K of h = K sqrt(t) (0.3646 um h^-0.5, Liu et al. 2016)";
  s[1].key = "onset_temperature";
  s[1].unit = "degC";
  s[1].min = -273.15;
  s[1].default_number = 1100;
  s[1].doc = "oxidation time counts while T >= this";
  s[2].key = "initial_exposure";
  s[2].unit = "s";
  s[2].min = 0;
  s[2].default_number = 0;
  s[2].doc = "oxidation time before the simulation (h = K (sqrt(t + t0) - sqrt(t0)))";
  return s;
}

std::vector<std::string> TgoGrowth::describe() const { return describe_params(schema(), params_); }

double TgoGrowth::thickening(double t_ox) const { return K_ * (std::sqrt(t_ox + t0_) - std::sqrt(t0_)); }

std::vector<std::array<double, 2>> oxide_interface(const Lattice& lat) {
  std::vector<std::array<double, 2>> pts;
  for (const BeamBond& b : lat.bonds) {
    const auto li = lat.layer[std::size_t(b.i)], lj = lat.layer[std::size_t(b.j)];
    if ((li == kOxide && lj == kTopCoat) || (li == kTopCoat && lj == kOxide)) {
      const auto pj = ghost_position0(lat, b);  // the image of j for a mirror bond
      pts.push_back({0.5 * (lat.x0[b.i] + pj[0]), 0.5 * (lat.y0[b.i] + pj[1])});
    }
  }
  std::sort(pts.begin(), pts.end());
  return pts;
}

InterfacePoint nearest_on_interface(const std::vector<std::array<double, 2>>& pts, double x, double y, double smoothing) {
  InterfacePoint best;
  double d2 = 1e300, fx = x, fy = y;
  for (std::size_t q = 0; q < pts.size(); ++q) {
    // Distance to the segment q, q+1 of the polyline (or to the point when it is the last).
    const auto [ax, ay] = pts[q];
    const auto [bx, by] = q + 1 < pts.size() ? pts[q + 1] : pts[q];
    const double ex = bx - ax, ey = by - ay, L2 = ex * ex + ey * ey;
    const double s = L2 > 0 ? std::clamp(((x - ax) * ex + (y - ay) * ey) / L2, 0.0, 1.0) : 0.0;
    const double dx = x - ax - s * ex, dy = y - ay - s * ey;
    if (dx * dx + dy * dy < d2) {
      d2 = dx * dx + dy * dy;
      fx = ax + s * ex, fy = ay + s * ey;
      if (L2 > 0) best.tangent = {ex / std::sqrt(L2), ey / std::sqrt(L2)};
    }
  }
  best.distance = std::sqrt(d2);
  if (smoothing > 0) {  // principal axis of the points near the foot
    double mx = 0, my = 0, n = 0;
    for (const auto& [px, py] : pts)
      if ((px - fx) * (px - fx) + (py - fy) * (py - fy) <= smoothing * smoothing) mx += px, my += py, ++n;
    if (n >= 2) {
      mx /= n, my /= n;
      double sxx = 0, syy = 0, sxy = 0;
      for (const auto& [px, py] : pts)
        if ((px - fx) * (px - fx) + (py - fy) * (py - fy) <= smoothing * smoothing)
          sxx += (px - mx) * (px - mx), syy += (py - my) * (py - my), sxy += (px - mx) * (py - my);
      const double a = 0.5 * std::atan2(2 * sxy, sxx - syy);
      best.tangent = {std::cos(a), std::sin(a)};
    }
  }
  return best;
}

void TgoGrowth::init(EffectContext& ctx) {
  const Lattice& lat = *ctx.lattice;
  if (!ctx.materials->has_label(kOxide)) throw InputError("tgo_growth: the materials have no TGO layer (label 2)");
  if (!ctx.micro.count(kOxide)) throw InputError("tgo_growth: no beam parameters (E_mu, r_mu) for the TGO layer");
  bonds_of_.assign(lat.particles(), {});
  for (std::size_t k = 0; k < lat.bonds.size(); ++k) {
    const BeamBond& b = lat.bonds[k];
    bonds_of_[std::size_t(b.i)].push_back(k);
    if (b.j != b.i) bonds_of_[std::size_t(b.j)].push_back(k);  // a disc bonded to its own image: once
  }
  const auto pts = oxide_interface(lat);
  if (pts.empty()) throw InputError("tgo_growth: the lattice has no TGO/TC interface (no TGO-TC bond)");
  distance_.assign(lat.particles(), -1.0);
  for (std::size_t p = 0; p < lat.particles(); ++p) {
    if (lat.layer[p] != kTopCoat) continue;
    distance_[p] = nearest_on_interface(pts, lat.x0[p], lat.y0[p]).distance;
    order_.push_back(p);
  }
  std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) { return distance_[a] < distance_[b]; });
  last_T_ = ctx.temperature;
  last_t_ = ctx.time;
}

void TgoGrowth::on_temperature(EffectContext&, double) {}

// The distances and the conversion order follow from the initial lattice (init); what changes is
// the oxidation clock and how far down the order the front has gone.
void TgoGrowth::save(Archive& a, const std::string& prefix) const {
  a.put(prefix + "clock", {t_ox_, h_, last_T_, last_t_, h_batch_});
  a.put_ints(prefix + "front", {std::int64_t(converted_), std::int64_t(next_)});
}

void TgoGrowth::restore(EffectContext&, const Archive& a, const std::string& prefix) {
  const auto& c = a.reals(prefix + "clock", 5);
  t_ox_ = c[0], h_ = c[1], last_T_ = c[2], last_t_ = c[3], h_batch_ = c[4];
  const auto& f = a.ints(prefix + "front");
  if (f.size() != 2 || f[1] < 0 || std::size_t(f[1]) > order_.size())
    throw IoError(a.source + ": " + prefix + "front: not a state of this lattice's oxide front");
  converted_ = std::size_t(f[0]);
  next_ = std::size_t(f[1]);
}

void TgoGrowth::end_increment(EffectContext& ctx, double t0, double t1) {
  // Oxidation time: the part of [t0, t1] at T >= onset (T linear over an increment).
  const double Ta = last_T_, Tb = ctx.temperature;
  if (Ta >= onset_ && Tb >= onset_) t_ox_ += t1 - t0;
  else if (Ta >= onset_ || Tb >= onset_) {
    const double tc = t0 + (onset_ - Ta) / (Tb - Ta) * (t1 - t0);
    t_ox_ += Ta >= onset_ ? tc - t0 : t1 - tc;
  }
  last_T_ = Tb;
  last_t_ = t1;
  h_ = thickening(t_ox_);
  Lattice& lat = *ctx.lattice;
  // Batches: every conversion changes the stiffness (a refactorisation); the particle size
  // resolves the oxide front to about a radius anyway. Flushed when oxidation stops.
  const bool oxidising = Tb >= onset_;
  if (oxidising && h_ - h_batch_ < batch_ * lat.mean_radius) return;
  h_batch_ = h_;
  const double T = ctx.temperature;
  std::size_t now = 0;
  while (next_ < order_.size() && distance_[order_[next_]] <= h_) {
    const std::size_t p = order_[next_++];
    const MaterialTable& tc = ctx.materials->by_label(kTopCoat);
    const MaterialTable& ox = ctx.materials->by_label(kOxide);
    for (std::size_t k : bonds_of_[p]) {
      // Keep the half's current stress-free length: ref' (1 + eps_ox(T)) = ref (1 + eps_tc(T)).
      const BeamBond& b = lat.bonds[k];
      const double f = (1.0 + effective_thermal_strain(ctx, tc, T)) / (1.0 + effective_thermal_strain(ctx, ox, T));
      if (!ctx.half_reference.empty())  // read by thermal_expansion only
        for (int end = 0; end < 2; ++end)
          if ((end == 0 ? b.i : b.j) == int(p)) ctx.half_reference[k][std::size_t(end)] *= f;
    }
    lat.layer[p] = kOxide;
    for (std::size_t k : bonds_of_[p]) update_bond_section(ctx, k, T);
    ++now;
  }
  converted_ += now;
  if (now) ctx.geometry_changed = true;
}

}  // namespace tbc
