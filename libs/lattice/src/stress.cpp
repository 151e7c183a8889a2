// Zhou's stress, von Mises, principal stresses, region averages of stress and strain.
// The strain of a region is the least-squares displacement gradient (no particle-level strain is
// defined in a lattice); with a uniform field it is exact.
#include "tbc/lattice/stress.hpp"

#include <cmath>
#include <numbers>

#include "tbc/core/errors.hpp"

namespace tbc {

ParticleStress zhou_stress(const Lattice& lat, const std::vector<double>& u,
                           const std::vector<BondForces>& bond_forces) {
  const std::size_t n = lat.particles();
  ParticleStress s;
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
    const double omega = std::numbers::pi * lat.radius[p] * lat.radius[p] / lat.packing_fraction;
    const double c = 1.0 / (2.0 * omega * lat.thickness);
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
  auto add = [&](std::size_t p) {
    const double omega = std::numbers::pi * lat.radius[p] * lat.radius[p] / lat.packing_fraction;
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
