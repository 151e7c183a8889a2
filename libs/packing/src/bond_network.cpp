// CGAL Delaunay triangulation of the centres -> candidate edges -> bonds by gap order.
#include "tbc/packing/bond_network.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace tbc {
namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<std::int32_t, Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;

struct Edge {
  double gap;
  std::int32_t a, b;  // a < b
};

bool edge_less(const Edge& e, const Edge& f) {
  if (e.gap != f.gap) return e.gap < f.gap;
  return std::tie(e.a, e.b) < std::tie(f.a, f.b);
}
}  // namespace

BondNetwork build_bond_network(const std::vector<double>& x, const std::vector<double>& y,
                               const std::vector<double>& r, const BondNetworkOptions& o,
                               const std::vector<char>& on_edge) {
  const std::size_t n = x.size();
  BondNetwork net;
  if (n < 2) return net;
  std::vector<std::pair<Delaunay::Point, std::int32_t>> pts;
  pts.reserve(n);
  for (std::size_t k = 0; k < n; ++k) pts.emplace_back(Delaunay::Point(x[k], y[k]), std::int32_t(k));
  Delaunay dt;
  dt.insert(pts.begin(), pts.end());  // spatially sorted insertion, O(N log N)

  auto gap_of = [&](std::int32_t a, std::int32_t b) {
    const double d = std::hypot(x[b] - x[a], y[b] - y[a]);
    return (d - r[a] - r[b]) / std::min(r[a], r[b]);
  };
  std::vector<Edge> edges;
  edges.reserve(3 * n);
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    auto a = e->first->vertex(Delaunay::cw(e->second))->info();
    auto b = e->first->vertex(Delaunay::ccw(e->second))->info();
    if (a > b) std::swap(a, b);
    edges.push_back({gap_of(a, b), a, b});
  }
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    std::array<std::int32_t, 3> t{f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
    net.triangles.push_back(t);
    net.triangle_max_gap.push_back(std::max({gap_of(t[0], t[1]), gap_of(t[1], t[2]), gap_of(t[0], t[2])}));
  }
  std::sort(edges.begin(), edges.end(), edge_less);

  // 1. Each disc keeps its closest edges (min_bonds), when close enough to be a contact.
  std::vector<std::vector<std::size_t>> incident(n);
  for (std::size_t k = 0; k < edges.size(); ++k) {
    incident[edges[k].a].push_back(k);
    incident[edges[k].b].push_back(k);
  }
  std::vector<char> taken(edges.size(), 0);
  std::vector<int> degree(n, 0);
  for (std::size_t p = 0; p < n; ++p) {
    for (std::size_t k : incident[p]) {  // incident lists are in gap order
      if (degree[p] >= o.min_bonds || edges[k].gap > o.max_gap_ratio) break;
      if (taken[k]) continue;
      taken[k] = 1;
      ++degree[edges[k].a];
      ++degree[edges[k].b];
    }
  }
  // 2. Then the globally smallest gaps until the target coordination is met (see the header).
  const bool have_edges = on_edge.size() == n;
  std::size_t bulk_n = 0;
  for (std::size_t p = 0; p < n; ++p) bulk_n += have_edges ? !on_edge[p] : 1;
  std::size_t count = 0, bulk_degree = 0;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (!taken[e]) continue;
    ++count;
    bulk_degree += (have_edges ? !on_edge[edges[e].a] + !on_edge[edges[e].b] : 2);
  }
  auto reached = [&] {
    const double z_all = 2.0 * double(count) / double(n);
    const double z_bulk = bulk_n ? double(bulk_degree) / double(bulk_n) : z_all;
    return 0.5 * (z_all + z_bulk) >= o.target_coordination;
  };
  std::size_t k = 0;
  for (; k < edges.size() && !reached(); ++k) {
    if (edges[k].gap > o.max_gap_ratio) break;
    if (taken[k]) continue;
    taken[k] = 1;
    ++count;
    bulk_degree += (have_edges ? !on_edge[edges[k].a] + !on_edge[edges[k].b] : 2);
  }
  net.gap_tolerance = k > 0 ? edges[k - 1].gap : 0.0;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (!taken[e]) continue;
    if (edges[e].gap > net.gap_tolerance) ++net.kept_for_min_bonds;
    net.i.push_back(edges[e].a);
    net.j.push_back(edges[e].b);
  }
  // Sort bonds by (i, j) so that the file does not depend on CGAL's traversal order.
  std::vector<std::size_t> order(net.i.size());
  for (std::size_t e = 0; e < order.size(); ++e) order[e] = e;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return std::tie(net.i[a], net.j[a]) < std::tie(net.i[b], net.j[b]); });
  std::vector<std::int32_t> bi(order.size()), bj(order.size());
  for (std::size_t e = 0; e < order.size(); ++e) {
    bi[e] = net.i[order[e]];
    bj[e] = net.j[order[e]];
  }
  net.i.swap(bi);
  net.j.swap(bj);
  // Triangles likewise (each rotated so its smallest id comes first, then sorted).
  for (std::size_t t = 0; t < net.triangles.size(); ++t) {
    auto& tri = net.triangles[t];
    std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
  }
  std::vector<std::size_t> torder(net.triangles.size());
  for (std::size_t t = 0; t < torder.size(); ++t) torder[t] = t;
  std::sort(torder.begin(), torder.end(), [&](auto a, auto b) { return net.triangles[a] < net.triangles[b]; });
  std::vector<std::array<std::int32_t, 3>> tris(torder.size());
  std::vector<double> tgap(torder.size());
  for (std::size_t t = 0; t < torder.size(); ++t) {
    tris[t] = net.triangles[torder[t]];
    tgap[t] = net.triangle_max_gap[torder[t]];
  }
  net.triangles.swap(tris);
  net.triangle_max_gap.swap(tgap);
  return net;
}

std::vector<std::pair<std::int32_t, std::int32_t>> mirror_bond_pairs(const std::vector<double>& x,
                                                                     const std::vector<double>& y,
                                                                     const std::vector<double>& r, int axis,
                                                                     double coord, double gap_tolerance) {
  const std::vector<double>& normal = axis == 0 ? x : y;
  double r_max = 0;
  for (double ri : r) r_max = std::max(r_max, ri);
  // Discs within three of the largest diameters of the line: the Delaunay edges that cross the
  // line between the discs and their images involve only these.
  std::vector<std::pair<Delaunay::Point, std::int32_t>> pts;  // info k >= 0: disc k; -1 - k: its image
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double off = normal[k] - coord;
    if (std::abs(off) > 6 * r_max) continue;
    pts.emplace_back(Delaunay::Point(x[k], y[k]), std::int32_t(k));
    const double xm = axis == 0 ? 2 * coord - x[k] : x[k], ym = axis == 1 ? 2 * coord - y[k] : y[k];
    pts.emplace_back(Delaunay::Point(xm, ym), -1 - std::int32_t(k));
  }
  std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
  if (pts.size() < 2) return pairs;
  Delaunay dt;
  dt.insert(pts.begin(), pts.end());
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    auto a = e->first->vertex(Delaunay::cw(e->second))->info();
    auto b = e->first->vertex(Delaunay::ccw(e->second))->info();
    if ((a >= 0) == (b >= 0)) continue;  // both real or both images: not across the line
    if (a < 0) std::swap(a, b);
    const std::int32_t j = -1 - b;
    const double xm = axis == 0 ? 2 * coord - x[j] : x[j], ym = axis == 1 ? 2 * coord - y[j] : y[j];
    const double d = std::hypot(xm - x[a], ym - y[a]);
    const double gap = (d - r[a] - r[j]) / std::min(r[a], r[j]);
    if (gap <= gap_tolerance) pairs.emplace_back(std::min(a, j), std::max(a, j));
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

}  // namespace tbc
