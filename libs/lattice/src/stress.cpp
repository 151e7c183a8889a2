// Zhou's stress, the particle areas Omega_i (Laguerre cells or pi r^2 / phi), von Mises,
// principal stresses, region averages of stress and strain.
// The strain of a region is the least-squares displacement gradient (no particle-level strain is
// defined in a lattice); with a uniform field it is exact.
#include "tbc/lattice/stress.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "tbc/core/errors.hpp"

namespace tbc {

ParticleVolume particle_volume_from_name(const std::string& name) {
  if (name == "laguerre") return ParticleVolume::kLaguerreCell;
  if (name == "packing_fraction") return ParticleVolume::kPackingFraction;
  throw InputError("stress volume '" + name + "': expected laguerre or packing_fraction");
}

const char* particle_volume_name(ParticleVolume v) {
  return v == ParticleVolume::kLaguerreCell ? "laguerre" : "packing_fraction";
}

namespace {

struct Point {
  double x, y;
};
using Polygon = std::vector<Point>;

/// The part of the convex polygon `poly` where a x + b y <= c (Sutherland-Hodgman, one edge).
Polygon clip(const Polygon& poly, double a, double b, double c) {
  Polygon out;
  out.reserve(poly.size() + 1);
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Point& p = poly[k];
    const Point& q = poly[(k + 1) % poly.size()];
    const double fp = a * p.x + b * p.y - c, fq = a * q.x + b * q.y - c;
    if (fp <= 0) out.push_back(p);
    if ((fp < 0 && fq > 0) || (fp > 0 && fq < 0)) {
      const double t = fp / (fp - fq);
      out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
    }
  }
  return out;
}

double polygon_area(const Polygon& poly) {
  double a = 0;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Point& p = poly[k];
    const Point& q = poly[(k + 1) % poly.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * std::abs(a);
}

double farthest_vertex(const Polygon& poly) {
  double d = 0;
  for (const Point& p : poly) d = std::max(d, std::hypot(p.x, p.y));
  return d;
}

/// Candidate neighbours on a square grid: every particle whose power bisector with p can cut a
/// disc of radius reach around p lies within cutoff of it.
struct NeighbourGrid {
  double x0 = 0, y0 = 0, h = 1;
  long nx = 1, ny = 1;
  std::vector<std::vector<std::int32_t>> cells;
  NeighbourGrid(const Lattice& lat, double cutoff) : x0(lat.x_min), y0(lat.y_min), h(cutoff) {
    for (std::size_t p = 0; p < lat.particles(); ++p) x0 = std::min(x0, lat.x0[p]), y0 = std::min(y0, lat.y0[p]);
    double x1 = x0, y1 = y0;
    for (std::size_t p = 0; p < lat.particles(); ++p) x1 = std::max(x1, lat.x0[p]), y1 = std::max(y1, lat.y0[p]);
    nx = std::max(1L, long((x1 - x0) / h) + 1);
    ny = std::max(1L, long((y1 - y0) / h) + 1);
    cells.resize(std::size_t(nx * ny));
    for (std::size_t p = 0; p < lat.particles(); ++p) cells[std::size_t(index(lat.x0[p], lat.y0[p]))].push_back(std::int32_t(p));
  }
  long cx(double x) const { return std::clamp(long((x - x0) / h), 0L, nx - 1); }
  long cy(double y) const { return std::clamp(long((y - y0) / h), 0L, ny - 1); }
  long index(double x, double y) const { return cy(y) * nx + cx(x); }
};

/// Starting polygon of a cell: the regular 48-gon around the disc of radius `reach` (local frame).
Polygon reach_polygon(double reach) {
  constexpr int kSides = 48;
  const double R = reach / std::cos(std::numbers::pi / kSides);  // circumscribed: contains the disc
  Polygon poly(kSides);
  for (int k = 0; k < kSides; ++k) {
    const double a = 2 * std::numbers::pi * (k + 0.5) / kSides;
    poly[std::size_t(k)] = {R * std::cos(a), R * std::sin(a)};
  }
  return poly;
}

/// The box and the mirror bonds' symmetry lines, as half-planes in the frame of particle p. The
/// body lies on the side of a line where the particles' centroid (cx, cy) is (a particle may sit
/// on the line).
Polygon clip_to_body(const Lattice& lat, std::size_t p, double cx, double cy, Polygon poly) {
  const double x = lat.x0[p], y = lat.y0[p];
  if (lat.x_max > lat.x_min && lat.y_max > lat.y_min) {
    poly = clip(poly, -1, 0, x - lat.x_min);  // X >= x_min - x
    poly = clip(poly, 1, 0, lat.x_max - x);
    poly = clip(poly, 0, -1, y - lat.y_min);
    poly = clip(poly, 0, 1, lat.y_max - y);
  }
  for (const MirrorLine& m : lat.mirrors) {
    const double own = m.axis == 0 ? x : y, d = m.coord - own;  // the line at local coordinate d
    const bool body_below = (m.axis == 0 ? cx : cy) < m.coord;
    const double a = m.axis == 0 ? 1 : 0, b = m.axis == 0 ? 0 : 1;
    poly = body_below ? clip(poly, a, b, d) : clip(poly, -a, -b, -d);
  }
  return poly;
}

std::vector<double> laguerre_areas(const Lattice& lat, const std::vector<CentreSide>& sides) {
  const std::size_t n = lat.particles();
  if (n == 0) return {};
  double r_max = 0;
  for (double r : lat.radius) r_max = std::max(r_max, r);
  const double r_mean = lat.mean_radius > 0 ? lat.mean_radius : r_max;
  // With reach R = r + r_mean, j's bisector (at (d^2 + r_i^2 - r_j^2) / 2d from c_i) can cut the
  // disc of radius R only if d < R + sqrt(R^2 - r_i^2 + r_j^2): at most this cutoff.
  const double R_max = r_max + r_mean, cutoff = R_max + std::sqrt(R_max * R_max + r_max * r_max);
  const NeighbourGrid grid(lat, cutoff);
  double cx = 0, cy = 0;
  for (std::size_t p = 0; p < n; ++p) cx += lat.x0[p] / double(n), cy += lat.y0[p] / double(n);
  std::vector<double> omega(n, 0.0);
  std::vector<std::vector<std::array<double, 2>>> centre_clips(n);  // outward normals
  for (const CentreSide& side : sides)
    for (auto p : side.ids) centre_clips[std::size_t(p)].push_back({side.nx, side.ny});
#pragma omp parallel for schedule(static)
  for (std::size_t p = 0; p < n; ++p) {
    const double x = lat.x0[p], y = lat.y0[p], ri = lat.radius[p];
    Polygon cell = clip_to_body(lat, p, cx, cy, reach_polygon(ri + r_mean));
    for (const auto& nrm : centre_clips[p]) cell = clip(cell, nrm[0], nrm[1], 0.0);
    std::vector<std::pair<double, std::int32_t>> near;  // by distance: near ones shrink the cell first
    for (long gy = grid.cy(y) - 1; gy <= grid.cy(y) + 1; ++gy)
      for (long gx = grid.cx(x) - 1; gx <= grid.cx(x) + 1; ++gx) {
        if (gx < 0 || gy < 0 || gx >= grid.nx || gy >= grid.ny) continue;
        for (std::int32_t q : grid.cells[std::size_t(gy * grid.nx + gx)]) {
          const double d = std::hypot(lat.x0[q] - x, lat.y0[q] - y);
          if (std::size_t(q) != p && d < cutoff) near.emplace_back(d, q);
        }
      }
    std::sort(near.begin(), near.end());
    for (const auto& [d, q] : near) {
      const double Dx = lat.x0[q] - x, Dy = lat.y0[q] - y, rq = lat.radius[q];
      const double c = 0.5 * (d * d + ri * ri - rq * rq);  // power bisector: X . D <= c
      if (c >= d * farthest_vertex(cell)) continue;          // misses the cell
      cell = clip(cell, Dx, Dy, c);
    }
    omega[p] = polygon_area(cell);
  }
  return omega;
}

}  // namespace

std::vector<double> particle_volumes(const Lattice& lat, ParticleVolume v, const std::vector<CentreSide>& sides) {
  if (v == ParticleVolume::kLaguerreCell) return laguerre_areas(lat, sides);
  if (!sides.empty()) throw InputError("particle areas: cells ending at the centres need the Laguerre cells (laguerre)");
  std::vector<double> omega(lat.particles());
  for (std::size_t p = 0; p < omega.size(); ++p)
    omega[p] = std::numbers::pi * lat.radius[p] * lat.radius[p] / lat.packing_fraction;
  return omega;
}

ParticleStress zhou_stress(const Lattice& lat, const std::vector<double>& u,
                           const std::vector<BondForces>& bond_forces, ParticleVolume volume) {
  return zhou_stress(lat, u, bond_forces, particle_volumes(lat, volume));
}

ParticleStress zhou_stress(const Lattice& lat, const std::vector<double>& u,
                           const std::vector<BondForces>& bond_forces, const std::vector<double>& omega) {
  const std::size_t n = lat.particles();
  if (omega.size() != n)
    throw InputError("zhou_stress: " + std::to_string(omega.size()) + " particle areas for " + std::to_string(n) + " particles");
  ParticleStress s;
  s.omega = omega;
  s.xx.assign(n, 0.0);
  s.yy.assign(n, 0.0);
  s.xy.assign(n, 0.0);
  for (std::size_t k = 0; k < lat.bonds.size(); ++k) {
    const BeamBond& b = lat.bonds[k];
    const BondForces& f = bond_forces[k];
    const GhostEnd g = ghost_end(lat, b, u);
    const double xj = g.x0 + g.u[0], yj = g.y0 + g.u[1];
    // A mirror bond's end j is the image of j: its share of j's stress is the image of the share
    // the image would get (xx, yy unchanged, xy changes sign in a mirror).
    const double sign_xy = b.mirror >= 0 ? 1.0 : -1.0;
    const double dx = xj - lat.x0[b.i] - u[3 * b.i];
    const double dy = yj - lat.y0[b.i] - u[3 * b.i + 1];
    // on i: f_i (x) d_ij; on j: f_j (x) d_ji = f_j (x) (-d)
    s.xx[b.i] += f[0] * dx;
    s.yy[b.i] += f[1] * dy;
    s.xy[b.i] += 0.5 * (f[0] * dy + f[1] * dx);
    s.xx[b.j] -= f[3] * dx;
    s.yy[b.j] -= f[4] * dy;
    s.xy[b.j] += sign_xy * 0.5 * (f[3] * dy + f[4] * dx);
  }
  for (std::size_t p = 0; p < n; ++p) {
    if (!(omega[p] > 0)) throw NumericalError("particle " + std::to_string(p) + " has no area (Omega = 0)");
    const double c = 1.0 / (2.0 * omega[p] * lat.thickness);
    s.xx[p] *= c;
    s.yy[p] *= c;
    s.xy[p] *= c;
    if (!std::isfinite(s.xx[p] + s.yy[p] + s.xy[p]))
      throw NumericalError("non-finite stress at particle " + std::to_string(p));
  }
  return s;
}

BondResultants bond_resultants(const Lattice& lat, const std::vector<BondForces>& bond_forces, std::size_t count) {
  if (count > lat.bonds.size() || bond_forces.size() < count)
    throw InputError("bond_resultants: " + std::to_string(count) + " bonds asked of " + std::to_string(bond_forces.size()));
  BondResultants r;
  r.axial.resize(count), r.shear.resize(count), r.moment.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double c = std::cos(lat.bonds[k].angle0), s = std::sin(lat.bonds[k].angle0);
    const BondForces& f = bond_forces[k];
    r.axial[k] = f[0] * c + f[1] * s;
    r.shear[k] = -f[3] * s + f[4] * c;
    r.moment[k] = 0.5 * (f[5] - f[2]);
  }
  return r;
}

double von_mises(double sxx, double syy, double sxy) {
  return std::sqrt(std::max(0.0, sxx * sxx - sxx * syy + syy * syy + 3.0 * sxy * sxy));
}

double von_mises_3d(double sxx, double syy, double szz, double sxy) {
  const double a = sxx - syy, b = syy - szz, c = szz - sxx;
  return std::sqrt(std::max(0.0, 0.5 * (a * a + b * b + c * c) + 3.0 * sxy * sxy));
}

void principal_stresses(double sxx, double syy, double sxy, double& s1, double& s2) {
  const double m = 0.5 * (sxx + syy), r = std::hypot(0.5 * (sxx - syy), sxy);
  s1 = m + r;
  s2 = m - r;
}

AverageStress average_stress(const Lattice& lat, const ParticleStress& s,
                             const std::vector<std::int32_t>& ids) {
  AverageStress a;
  const std::vector<double> fallback = s.omega.empty() ? particle_volumes(lat) : std::vector<double>{};
  const std::vector<double>& omegas = s.omega.empty() ? fallback : s.omega;
  auto add = [&](std::size_t p) {
    const double omega = omegas[p];
    a.xx += omega * s.xx[p];
    a.yy += omega * s.yy[p];
    a.xy += omega * s.xy[p];
    a.area += omega;
    ++a.particles;
  };
  if (ids.empty()) {
    for (std::size_t p = 0; p < lat.particles(); ++p) add(p);
  } else {
    for (auto p : ids) add(std::size_t(p));
  }
  if (a.area > 0) {
    a.xx /= a.area;
    a.yy /= a.area;
    a.xy /= a.area;
  }
  return a;
}

AverageStress layer_average_stress(const Lattice& lat, const ParticleStress& s, std::uint8_t layer) {
  std::vector<std::int32_t> ids;
  for (std::size_t p = 0; p < lat.particles(); ++p)
    if (lat.layer[p] == layer) ids.push_back(std::int32_t(p));
  if (ids.empty()) return {};
  return average_stress(lat, s, ids);
}

AverageStrain average_strain(const Lattice& lat, const std::vector<double>& u,
                             const std::vector<std::int32_t>& ids_in) {
  std::vector<std::int32_t> ids = ids_in;
  if (ids.empty())
    for (std::size_t p = 0; p < lat.particles(); ++p) ids.push_back(std::int32_t(p));
  if (ids.size() < 3) throw InputError("average strain needs at least 3 particles");
  double xc = 0, yc = 0;
  for (auto p : ids) {
    xc += lat.x0[p];
    yc += lat.y0[p];
  }
  xc /= double(ids.size());
  yc /= double(ids.size());
  double sxx = 0, sxy = 0, syy = 0, ux_x = 0, ux_y = 0, uy_x = 0, uy_y = 0, mux = 0, muy = 0;
  for (auto p : ids) {
    mux += u[3 * p];
    muy += u[3 * p + 1];
  }
  mux /= double(ids.size());
  muy /= double(ids.size());
  for (auto p : ids) {
    const double X = lat.x0[p] - xc, Y = lat.y0[p] - yc;
    const double ux = u[3 * p] - mux, uy = u[3 * p + 1] - muy;
    sxx += X * X; sxy += X * Y; syy += Y * Y;
    ux_x += ux * X; ux_y += ux * Y; uy_x += uy * X; uy_y += uy * Y;
  }
  const double det = sxx * syy - sxy * sxy;
  if (!(det > 0)) throw InputError("average strain: the particles are collinear");
  // [G_a1 G_a2] = [ua_x ua_y] * inv([[sxx sxy][sxy syy]])
  const double i11 = syy / det, i12 = -sxy / det, i22 = sxx / det;
  const double g11 = ux_x * i11 + ux_y * i12, g12 = ux_x * i12 + ux_y * i22;
  const double g21 = uy_x * i11 + uy_y * i12, g22 = uy_x * i12 + uy_y * i22;
  return {g11, g22, 0.5 * (g12 + g21)};
}

}  // namespace tbc
