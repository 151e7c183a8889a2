// make_packing: RCP in the box -> pore removal -> Delaunay bonds -> largest component -> sets.
#include "tbc/packing/pack.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "tbc/core/errors.hpp"
#include "tbc/core/log.hpp"
#include "tbc/core/resources.hpp"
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

/// Discs whose surface reaches within `band[k]` of an edge of the box (the boundary sets' rule).
std::vector<char> edge_flags(const DiscSet& d, const Domain& domain, const std::vector<double>& band) {
  std::vector<char> flags(d.x.size());
  for (std::size_t k = 0; k < flags.size(); ++k) {
    const double reach = d.r[k] + band[k];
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

/// A disc belongs to an edge's set when it reaches within `band[k]` of the edge line.
void tag_boundaries(Packing& p, const std::vector<double>& band) {
  const auto& d = p.domain;
  for (const auto& name : kBoundarySetNames) p.boundary[name].clear();
  for (std::size_t k = 0; k < p.particles(); ++k) {
    const double reach = (p.radius[k] + band[k]) * (1 + 1e-9);
    const auto id = std::int32_t(k);
    if (p.x[k] - d.x_min <= reach) p.boundary["left"].push_back(id);
    if (d.x_max - p.x[k] <= reach) p.boundary["right"].push_back(id);
    if (p.y[k] - d.y_min <= reach) p.boundary["bottom"].push_back(id);
    if (d.y_max - p.y[k] <= reach) p.boundary["top"].push_back(id);
  }
}
/// Figures per zone of distance from the nearest interface: near (the flat fine size, d < width / 10),
/// blend, far (d >= width, the far-field size).
std::vector<ZoneQuality> zone_quality(const Packing& p, const BondNetwork& net, const Domain& domain, const Grading& grading,
                                      double far_radius) {
  const double w = grading.width;
  std::vector<ZoneQuality> zones = {{"near", 0, 0.1 * w}, {"blend", 0.1 * w, w}, {"far", w, INFINITY}};
  auto zone_of = [&](double d) { return d < 0.1 * w ? 0 : d < w ? 1 : 2; };
  const std::size_t n = p.particles();
  std::vector<char> on_boundary(n, 0);
  for (const auto& [name, ids] : p.boundary)
    for (auto id : ids) on_boundary[id] = 1;
  std::vector<int> degree(n, 0);
  for (std::size_t b = 0; b < p.bonds(); ++b) ++degree[p.bond_i[b]], ++degree[p.bond_j[b]];
  std::vector<double> bonds(3, 0), counted(3, 0), covered(3, 0), area(3, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const double d = domain.interface_distance(p.x[k], p.y[k], w);
    auto& z = zones[zone_of(d)];
    ++z.particles;
    z.mean_radius += p.radius[k];
    z.target_mean_radius += far_radius * grading.size_at(d);
    if (!on_boundary[k]) bonds[zone_of(d)] += degree[k], ++counted[zone_of(d)];
  }
  constexpr double kHoleGap = 2.0;  // as compute_quality: a face that could hold a disc spans a pore
  for (std::size_t f = 0; f < net.triangles.size(); ++f) {
    const auto& t = net.triangles[f];
    if (net.triangle_max_gap[f] > kHoleGap || on_boundary[t[0]] || on_boundary[t[1]] || on_boundary[t[2]]) continue;
    double sectors = 0;
    for (int c = 0; c < 3; ++c) {
      const auto a = t[c], b = t[(c + 1) % 3], e = t[(c + 2) % 3];
      const double ux = p.x[b] - p.x[a], uy = p.y[b] - p.y[a], vx = p.x[e] - p.x[a], vy = p.y[e] - p.y[a];
      sectors += 0.5 * p.radius[a] * p.radius[a] * std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
    }
    const auto a = t[0], b = t[1], e = t[2];
    const double face = 0.5 * std::abs((p.x[b] - p.x[a]) * (p.y[e] - p.y[a]) - (p.y[b] - p.y[a]) * (p.x[e] - p.x[a]));
    const int z = zone_of(domain.interface_distance((p.x[a] + p.x[b] + p.x[e]) / 3, (p.y[a] + p.y[b] + p.y[e]) / 3, w));
    covered[z] += sectors;
    area[z] += face;
  }
  for (int z = 0; z < 3; ++z) {
    auto& q = zones[z];
    if (q.particles) q.mean_radius /= double(q.particles), q.target_mean_radius /= double(q.particles);
    q.coordination = counted[z] > 0 ? bonds[z] / counted[z] : 0.0;
    q.packing_fraction = area[z] > 0 ? covered[z] / area[z] : 0.0;
  }
  return zones;
}
}  // namespace

double Grading::size_at(double d) const {
  const double t = std::clamp(d / width, 0.0, 1.0);
  return 1 / ratio + (1 - 1 / ratio) * t * t * (3 - 2 * t);
}

Grading parse_grading(const std::string& text, const std::string& flag) {
  const std::string expected = "expected RATIO[,WIDTH]: RATIO in [1, 10] (far-field radius / interface radius), WIDTH > 0 m";
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError(flag + " '" + text + "': '" + item + "' is not a number; " + expected);
    }
  }
  if (v.empty() || v.size() > 2) throw InputError(flag + " '" + text + "': " + expected);
  Grading g;
  g.ratio = v[0];
  if (v.size() == 2) g.width = v[1];
  if (!(g.ratio >= 1 && g.ratio <= 10)) throw InputError(flag + " '" + text + "': ratio out of range; " + expected);
  if (!(g.width > 0) || !std::isfinite(g.width)) throw InputError(flag + " '" + text + "': width must be positive; " + expected);
  return g;
}

namespace {

constexpr double kMinMaterialShare = 0.01;   // material / bounding box below which a mask is refused
constexpr double kPackBytesPerDisc = 600;    // measured peak: 500 B per disc at 20k..80k discs
constexpr double kPackBaseBytes = 1e8;       // the process and its libraries (measured 74 MB)
constexpr double kPackAnnounceDiscs = 1e6;   // above this the estimate is printed before packing

/// Every option of a packing checked before anything is allocated: finite numbers in their range,
/// a domain whose material is worth packing its bounding box for, and the memory the box's discs
/// need against what the machine has.
void check_pack_request(const Domain& domain, const PackOptions& o, double material_share) {
  const RcpOptions& r = o.rcp;
  const double c = o.bonds.target_coordination;
  if (!std::isfinite(c) || !(c > 0 && c < 6)) {
    std::ostringstream m;
    m << "--coordination " << c << ": expected a target mean coordination (bonds per disc) in (0, 6)";
    throw InputError(m.str());
  }
  if (r.mean_radius != 0 && !(std::isfinite(r.mean_radius) && r.mean_radius > 0)) {
    std::ostringstream m;
    m << "--mean-radius " << r.mean_radius << ": expected a positive finite length in metres";
    throw InputError(m.str());
  }
  if (!(r.radius_spread >= 0 && r.radius_spread <= 0.9))
    throw InputError("--radius-spread " + std::to_string(r.radius_spread) + ": expected a value in [0, 0.9]");
  if (!(r.packing_fraction > 0.1 && r.packing_fraction < 0.91))
    throw InputError("--packing-fraction " + std::to_string(r.packing_fraction) + ": expected a value in (0.1, 0.91)");
  if (material_share < kMinMaterialShare) {
    std::ostringstream m;
    m << domain.info().description << ": material covers " << 100 * material_share
      << " % of the bounding box; the packer fills the whole box (at least " << 100 * kMinMaterialShare
      << " % material is needed): crop the mask to its material";
    throw InputError(m.str());
  }
  // Discs in the box: the count on material over the material share, or the box area over one
  // disc's mean area at the target fraction.
  const double area = domain.width() * domain.height(), s = r.radius_spread;
  const double box_discs = r.particles > 0 ? double(r.particles) / material_share
                                           : r.packing_fraction * area / (3.14159265358979 * r.mean_radius * r.mean_radius * (1 + s * s / 3));
  const double bytes = kPackBaseBytes + kPackBytesPerDisc * box_discs;
  std::ostringstream what;
  what.precision(3);
  what << "packing " << box_discs << " discs (in the bounding box)";
  if (!(box_discs < 1e12)) {
    std::ostringstream m;
    m << what.str() << ": too many; expected fewer than 1e12 (" << (r.particles > 0 ? "--particles" : "--mean-radius") << ")";
    throw InputError(m.str());
  }
  require_memory(bytes, what.str(), "use fewer particles (--particles) or a larger --mean-radius");
  if (box_discs > kPackAnnounceDiscs) {
    // Measured on one core: 80,000 discs in 140 s, the time growing as about N^1.4.
    const double seconds = 140 * std::pow(box_discs / 8e4, 1.4);
    std::ostringstream m;
    m.precision(2);
    m << what.str() << " will take about " << format_bytes(bytes) << " of memory and of the order of " << seconds / 3600
      << " h on one core";
    log_warning(m.str());
  }
}

/// Share of a graded packing's discs whose centres land on material: the number density is
/// proportional to 1 / g^2 (g the size field), summed over a 512 x 512 grid of the box.
double graded_disc_share(const Domain& domain, const std::function<double(double, double)>& size_field) {
  constexpr int kGrid = 512;
  double on_material = 0, all = 0;
  for (int a = 0; a < kGrid; ++a)
    for (int b = 0; b < kGrid; ++b) {
      const double x = (a + 0.5) * domain.width() / kGrid, y = (b + 0.5) * domain.height() / kGrid;
      const double g = size_field(x, y), density = 1 / (g * g);
      all += density;
      if (domain.label_at(x, y) != kPore) on_material += density;
    }
  if (!(on_material > 0)) throw InputError(domain.info().description + ": no material under a 512 x 512 grid of the box");
  return on_material / all;
}

}  // namespace

Packing make_packing(const Domain& domain, const PackOptions& options, GradingReport* grading_report) {
  const double box_area = domain.width() * domain.height();
  const double material_share = domain.material_area() / box_area;
  if (!(material_share > 0)) throw InputError("domain holds no material");
  check_pack_request(domain, options, material_share);
  const Grading& grading = options.grading;
  const bool graded = grading.enabled();
  if (graded && !domain.has_interface_distance())
    throw InputError(domain.info().description +
                     ": no interface to grade towards (--grading); a graded packing needs two different materials side "
                     "by side (BC/TGO, TGO/TC or BC/TC; pores and the domain edges are not interfaces): the reference "
                     "cell, interface curves, or a label mask holding at least two materials that touch");
  auto size_field = [&](double x, double y) { return grading.size_at(domain.interface_distance(x, y, grading.width)); };
  RcpOptions rcp = options.rcp;
  // The box holds the count over the share of the discs that land on material: the area share for a
  // uniform packing; for a graded one with pores, the share of the number density 1 / g^2.
  const double disc_share = graded && material_share < 1 ? graded_disc_share(domain, size_field) : material_share;
  if (rcp.particles > 0) rcp.particles = std::max<std::int64_t>(1, std::llround(rcp.particles / disc_share));
  if (graded) rcp.size_field = size_field;
  DiscSet discs = random_close_packing(domain.width(), domain.height(), rcp);
  // The local mean radius of each disc, which sets its edge band: on a graded packing a band of
  // the far-field size would take several rows of the fine discs into an edge's set.
  auto local_means = [&](const DiscSet& d) {
    std::vector<double> m(d.x.size(), discs.far_radius);
    if (graded)
      for (std::size_t k = 0; k < m.size(); ++k) m[k] *= size_field(d.x[k], d.y[k]);
    return m;
  };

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
  const double band_share = cut ? kEdgeBand : kWallTouch;
  auto bands = [&](const DiscSet& d) {
    auto b = local_means(d);
    for (auto& v : b) v *= band_share;
    return b;
  };
  BondNetwork net = build_bond_network(discs.x, discs.y, discs.r, options.bonds, edge_flags(discs, domain, bands(discs)));
  int comps = 0;
  auto comp = bond_components(discs.x.size(), net.i, net.j, &comps);
  if (comps > 1) {  // fragments cut off by pores (or loose discs) cannot carry load: drop them
    for (std::size_t k = 0; k < keep.size() && k < comp.size(); ++k) keep[k] = comp[k] == 0;
    keep.resize(comp.size());
    filter_discs(discs.x, discs.y, discs.r, keep);
    net = build_bond_network(discs.x, discs.y, discs.r, options.bonds, edge_flags(discs, domain, bands(discs)));
    std::ostringstream m;
    m << "dropped " << (comp.size() - discs.x.size()) << " discs in " << (comps - 1)
      << " fragment(s) not bonded to the main body";
    log_info(m.str());
  }

  const std::vector<double> band = bands(discs);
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
  // About two discs on each side of an interface (graded: of the fine discs there).
  const double interface_band = 2 * (graded ? discs.far_radius / grading.ratio : discs.mean_radius);
  compute_quality(p, net, discs.max_overlap_ratio, discs.mean_overlap_ratio, near_interface_flags(p, domain, interface_band));
  p.quality.removed_particles = std::int64_t(generated - n);
  if (graded && grading_report) {
    grading_report->far_radius = discs.far_radius;
    grading_report->zones = zone_quality(p, net, domain, grading, discs.far_radius);
  }
  return p;
}

}  // namespace tbc
