// make_packing: RCP in the box -> pore removal -> Delaunay bonds -> largest component -> sets.
#include "tbc/packing/pack.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tbc/core/errors.hpp"
#include "tbc/core/log.hpp"
#include "tbc/core/version.hpp"
#include "tbc/packing/quality.hpp"

namespace tbc {
namespace {

/// Keeps the discs flagged in `keep`, in their order.
void filter_discs(std::vector<double>& x, std::vector<double>& y, std::vector<double>& r, const std::vector<char>& keep) {
  std::size_t m = 0;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (keep[k]) {
      x[m] = x[k];
      y[m] = y[k];
      r[m] = r[k];
      ++m;
    }
  x.resize(m);
  y.resize(m);
  r.resize(m);
}

/// Discs whose surface reaches within `band` of an edge of the box (the boundary sets' rule).
std::vector<char> edge_flags(const DiscSet& d, const Domain& domain, double band) {
  std::vector<char> flags(d.x.size());
  for (std::size_t k = 0; k < flags.size(); ++k) {
    const double reach = d.r[k] + band;
    flags[k] = d.x[k] <= reach || domain.width() - d.x[k] <= reach || d.y[k] <= reach || domain.height() - d.y[k] <= reach;
  }
  return flags;
}

/// Discs with another layer's material within `band` of their centre (16 directions sampled).
std::vector<char> near_interface_flags(const Packing& p, const Domain& domain, double band) {
  std::vector<char> flags(p.particles(), 0);
  for (std::size_t k = 0; k < p.particles(); ++k)
    for (int a = 0; a < 16 && !flags[k]; ++a) {
      const double phi = a * M_PI / 8;
      const auto l = domain.label_at(p.x[k] + band * std::cos(phi), p.y[k] + band * std::sin(phi));
      flags[k] = l != kPore && l != p.layer[k];
    }
  return flags;
}

/// A disc belongs to an edge's set when it reaches within `band` of the edge line.
void tag_boundaries(Packing& p, double band) {
  const auto& d = p.domain;
  for (const auto& name : kBoundarySetNames) p.boundary[name].clear();
  for (std::size_t k = 0; k < p.particles(); ++k) {
    const double reach = (p.radius[k] + band) * (1 + 1e-9);
    const auto id = std::int32_t(k);
    if (p.x[k] - d.x_min <= reach) p.boundary["left"].push_back(id);
    if (d.x_max - p.x[k] <= reach) p.boundary["right"].push_back(id);
    if (p.y[k] - d.y_min <= reach) p.boundary["bottom"].push_back(id);
    if (d.y_max - p.y[k] <= reach) p.boundary["top"].push_back(id);
  }
}
}  // namespace

Packing make_packing(const Domain& domain, const PackOptions& options) {
  const double box_area = domain.width() * domain.height();
  const double material_share = domain.material_area() / box_area;
  if (!(material_share > 0)) throw InputError("domain holds no material");
  RcpOptions rcp = options.rcp;
  if (rcp.particles > 0) rcp.particles = std::max<std::int64_t>(1, std::llround(rcp.particles / material_share));
  DiscSet discs = random_close_packing(domain.width(), domain.height(), rcp);

  std::vector<char> keep(discs.x.size());
  for (std::size_t k = 0; k < keep.size(); ++k) keep[k] = domain.label_at(discs.x[k], discs.y[k]) != kPore;
  const std::size_t generated = discs.x.size();
  filter_discs(discs.x, discs.y, discs.r, keep);
  if (discs.x.empty()) throw InputError("no disc centre falls on material; the mask is all pores at this particle size");

  // The domain edge cuts the periodic packing, so few discs touch it exactly: a set takes the discs
  // that reach within half a mean radius of its edge (they cover about 3/4 of the edge line).
  // Against walls a set takes the discs touching the wall. The bond selection uses the same rule
  // for its bulk coordination, so that the bulk it balances is the bulk that is reported.
  constexpr double kEdgeBand = 0.5, kWallTouch = 0.01;
  const bool cut = options.rcp.edges == PackingEdges::kPeriodicCut;
  const double band = (cut ? kEdgeBand : kWallTouch) * discs.mean_radius;
  BondNetwork net = build_bond_network(discs.x, discs.y, discs.r, options.bonds, edge_flags(discs, domain, band));
  int comps = 0;
  auto comp = bond_components(discs.x.size(), net.i, net.j, &comps);
  if (comps > 1) {  // fragments cut off by pores (or loose discs) cannot carry load: drop them
    for (std::size_t k = 0; k < keep.size() && k < comp.size(); ++k) keep[k] = comp[k] == 0;
    keep.resize(comp.size());
    filter_discs(discs.x, discs.y, discs.r, keep);
    net = build_bond_network(discs.x, discs.y, discs.r, options.bonds, edge_flags(discs, domain, band));
    std::ostringstream m;
    m << "dropped " << (comp.size() - discs.x.size()) << " discs in " << (comps - 1)
      << " fragment(s) not bonded to the main body";
    log_info(m.str());
  }

  Packing p;
  p.domain = domain.info();
  p.x = std::move(discs.x);
  p.y = std::move(discs.y);
  p.radius = std::move(discs.r);
  const std::size_t n = p.particles();
  p.layer.resize(n);
  for (std::size_t k = 0; k < n; ++k) p.layer[k] = domain.label_at(p.x[k], p.y[k]);
  if (p.domain.kind != "rectangle") {
    p.label_purity.resize(n);
    for (std::size_t k = 0; k < n; ++k) p.label_purity[k] = float(domain.label_purity(p.x[k], p.y[k], p.radius[k], p.layer[k]));
  }
  p.bond_i = std::move(net.i);
  p.bond_j = std::move(net.j);
  p.bond_interface.resize(p.bonds());
  for (std::size_t b = 0; b < p.bonds(); ++b) p.bond_interface[b] = p.layer[p.bond_i[b]] != p.layer[p.bond_j[b]];
  tag_boundaries(p, band);

  auto& g = p.generator;
  g.seed = options.rcp.seed;
  g.particles_requested = options.rcp.particles;
  g.mean_radius = discs.mean_radius;
  g.radius_spread = options.rcp.radius_spread;
  g.target_packing_fraction = options.rcp.packing_fraction;
  g.target_coordination = options.bonds.target_coordination;
  g.gap_tolerance = net.gap_tolerance;
  g.version = version();
  net.i.clear();
  const double interface_band = 2 * discs.mean_radius;  // about two discs on each side of an interface
  compute_quality(p, net, discs.max_overlap_ratio, discs.mean_overlap_ratio, near_interface_flags(p, domain, interface_band));
  p.quality.removed_particles = std::int64_t(generated - n);
  return p;
}

}  // namespace tbc
