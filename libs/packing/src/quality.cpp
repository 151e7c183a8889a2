// Packing statistics: fraction, coordination, fabric, connectivity, bulk vs near-interface.
#include "tbc/packing/quality.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tbc {

std::vector<int> bond_components(std::size_t n, const std::vector<std::int32_t>& bi, const std::vector<std::int32_t>& bj,
                                 int* count) {
  std::vector<std::int32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::int32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (std::size_t b = 0; b < bi.size(); ++b) {
    auto a = find(bi[b]), c = find(bj[b]);
    if (a != c) parent[std::max(a, c)] = std::min(a, c);
  }
  std::vector<std::int64_t> size(n, 0);
  for (std::size_t k = 0; k < n; ++k) ++size[find(std::int32_t(k))];
  // Number components by decreasing size (ties: smallest root first), so 0 is the largest.
  std::vector<std::int32_t> roots;
  for (std::size_t k = 0; k < n; ++k)
    if (find(std::int32_t(k)) == std::int32_t(k)) roots.push_back(std::int32_t(k));
  std::stable_sort(roots.begin(), roots.end(), [&](auto a, auto b) { return size[a] > size[b]; });
  std::vector<int> id_of_root(n, -1), comp(n);
  for (std::size_t c = 0; c < roots.size(); ++c) id_of_root[roots[c]] = int(c);
  for (std::size_t k = 0; k < n; ++k) comp[k] = id_of_root[find(std::int32_t(k))];
  if (count) *count = int(roots.size());
  return comp;
}

double fabric_anisotropy(const Packing& p) {
  double fxx = 0, fyy = 0, fxy = 0;
  for (std::size_t b = 0; b < p.bonds(); ++b) {
    const double dx = p.x[p.bond_j[b]] - p.x[p.bond_i[b]], dy = p.y[p.bond_j[b]] - p.y[p.bond_i[b]];
    const double d2 = dx * dx + dy * dy;
    fxx += dx * dx / d2;
    fyy += dy * dy / d2;
    fxy += dx * dy / d2;
  }
  const double m = std::max<std::size_t>(1, p.bonds());
  fxx /= m;
  fyy /= m;
  fxy /= m;
  const double half_diff = 0.5 * (fxx - fyy);  // dev F = [[h, fxy], [fxy, -h]]
  return std::sqrt(2 * half_diff * half_diff + 2 * fxy * fxy);
}

namespace {
/// Disc area inside a Delaunay face: the sectors r^2 theta / 2 at its three corners.
void face_areas(const Packing& p, const std::array<std::int32_t, 3>& t, double* covered, double* area) {
  double sectors = 0;
  for (int c = 0; c < 3; ++c) {
    const auto a = t[c], b = t[(c + 1) % 3], d = t[(c + 2) % 3];
    const double ux = p.x[b] - p.x[a], uy = p.y[b] - p.y[a], vx = p.x[d] - p.x[a], vy = p.y[d] - p.y[a];
    const double theta = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
    sectors += 0.5 * p.radius[a] * p.radius[a] * theta;
  }
  const auto a = t[0], b = t[1], d = t[2];
  *covered = sectors;
  *area = 0.5 * std::abs((p.x[b] - p.x[a]) * (p.y[d] - p.y[a]) - (p.y[b] - p.y[a]) * (p.x[d] - p.x[a]));
}
}  // namespace

void compute_quality(Packing& p, const BondNetwork& net, double max_overlap_ratio, double mean_overlap_ratio,
                     const std::vector<char>& near_interface_flags) {
  auto& q = p.quality;
  const std::size_t n = p.particles();
  q.packing_fraction = 0;
  // Whole discs: where the domain edge cuts a periodic packing, the parts of edge discs beyond it
  // balance, on average, the parts of discs whose centres fell outside (stereology); against walls
  // every disc lies inside.
  for (std::size_t k = 0; k < n; ++k) q.packing_fraction += M_PI * p.radius[k] * p.radius[k];
  q.packing_fraction /= p.domain.material_area;
  q.coordination = n ? 2.0 * double(p.bonds()) / double(n) : 0.0;
  q.fabric_anisotropy = fabric_anisotropy(p);
  q.max_overlap_ratio = max_overlap_ratio;
  q.mean_overlap_ratio = mean_overlap_ratio;

  std::vector<int> degree(n, 0);
  for (std::size_t b = 0; b < p.bonds(); ++b) {
    ++degree[p.bond_i[b]];
    ++degree[p.bond_j[b]];
  }
  q.isolated_particles = std::count(degree.begin(), degree.end(), 0);
  q.min_bonds = n ? *std::min_element(degree.begin(), degree.end()) : 0;
  int comps = 0;
  bond_components(n, p.bond_i, p.bond_j, &comps);
  q.components = comps;

  std::vector<char> on_boundary(n, 0), near_interface = near_interface_flags;
  near_interface.resize(n, 0);
  for (const auto& [name, ids] : p.boundary)
    for (auto id : ids) on_boundary[id] = 1;

  // Faces with a gap wider than a disc span a pore and belong to neither statistic.
  constexpr double kHoleGap = 2.0;  // a gap that could hold a disc: a pore, not the packing
  double bulk_cov = 0, bulk_area = 0, intf_cov = 0, intf_area = 0;
  for (std::size_t f = 0; f < net.triangles.size(); ++f) {
    const auto& t = net.triangles[f];
    if (net.triangle_max_gap[f] > kHoleGap) continue;
    if (on_boundary[t[0]] || on_boundary[t[1]] || on_boundary[t[2]]) continue;
    double cov, area;
    face_areas(p, t, &cov, &area);
    if (near_interface[t[0]] || near_interface[t[1]] || near_interface[t[2]]) {
      intf_cov += cov;
      intf_area += area;
    } else {
      bulk_cov += cov;
      bulk_area += area;
    }
  }
  q.bulk_packing_fraction = bulk_area > 0 ? bulk_cov / bulk_area : 0.0;
  q.interface_packing_fraction = intf_area > 0 ? intf_cov / intf_area : 0.0;
  double bulk_deg = 0, intf_deg = 0;
  std::int64_t bulk_n = 0, intf_n = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (on_boundary[k]) continue;
    if (near_interface[k]) {
      intf_deg += degree[k];
      ++intf_n;
    } else {
      bulk_deg += degree[k];
      ++bulk_n;
    }
  }
  q.bulk_coordination = bulk_n ? bulk_deg / bulk_n : 0.0;
  q.interface_coordination = intf_n ? intf_deg / intf_n : 0.0;
  q.interface_particles = intf_n;
}

}  // namespace tbc
