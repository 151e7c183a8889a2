// Functions shared by the effects: the temperature-dependent beam modulus of a layer and the
// re-computation of a bond's section (the same rules as build_lattice: two half-beams in series,
// mean r_mu).
#include "tbc/effects/effect.hpp"

#include <algorithm>
#include <cmath>

#include "tbc/core/errors.hpp"

namespace tbc {

double layer_beam_modulus(const EffectContext& ctx, std::uint8_t layer, double T) {
  auto it = ctx.micro.find(layer);
  if (it == ctx.micro.end())
    throw InputError("no beam parameters (E_mu, r_mu) for layer " + std::string(layer_name(layer)));
  return ctx.beam_modulus ? ctx.beam_modulus(ctx, layer, T, it->second.E_mu) : it->second.E_mu;
}

double effective_thermal_strain(const EffectContext& ctx, const MaterialTable& m, double T) {
  return m.thermal_strain(T) * (ctx.plane_strain ? 1.0 + m.nu(T) : 1.0);
}

std::vector<double> out_of_plane_stress(const EffectContext& ctx, const ParticleStress& s) {
  const std::size_t n = s.xx.size();
  std::vector<double> zz(n, 0.0);
  if (!ctx.plane_strain) return zz;
  const double T = ctx.temperature;
  std::vector<double> ezz(n, 0.0);
  for (const Effect* e : ctx.effects) e->add_out_of_plane_eigenstrain(ctx, ezz);
  for (std::size_t p = 0; p < n; ++p) {
    const MaterialTable& m = ctx.material_of(p);
    zz[p] = m.nu(T) * (s.xx[p] + s.yy[p]) - m.E(T) * ezz[p];
  }
  return zz;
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
  if (ctx.bond_stiffness_factor) {  // a damaged bond keeps its damage
    (*ctx.bond_undamaged_E)[k] = s.E;
    s.E *= (*ctx.bond_stiffness_factor)[k];
  }
  if (s.E != b.section.E || s.A != b.section.A || s.I != b.section.I) {
    b.section = s;
    ctx.sections_changed = true;
  }
}

namespace {
/// The image of (vx, vy) across mirror line m (a vector: the line's offset plays no part).
std::array<double, 2> mirrored(const MirrorLine& m, double vx, double vy) {
  return m.axis == 0 ? std::array<double, 2>{-vx, vy} : std::array<double, 2>{vx, -vy};
}

/// det / tr^2 of a 2 x 2 normal matrix whose eigenvalue ratio is 1/10: (1/10) / (11/10)^2.
constexpr double kWellSpread = 0.1 / 1.21;
}  // namespace

GradientStencil gradient_stencil(const Lattice& lat) {
  const std::size_t n = lat.particles();
  // A neighbour of p: a particle of p's layer (or its image across a mirror line) at branch
  // vector d from p.
  struct Near {
    std::size_t q;
    double dx, dy;
    bool image;
  };
  std::vector<std::vector<Near>> ring(n);
  for (const BeamBond& b : lat.bonds) {
    const std::size_t i = std::size_t(b.i), j = std::size_t(b.j);
    if (lat.layer[i] != lat.layer[j]) continue;  // the eigenstrain jumps across an interface
    const auto pj = ghost_position0(lat, b);
    const double dx = pj[0] - lat.x0[i], dy = pj[1] - lat.y0[i];
    if (b.mirror < 0) {
      ring[i].push_back({j, dx, dy, false});
      ring[j].push_back({i, -dx, -dy, false});
    } else {
      // j sees the image of i across the same line: branch vector -(image of d)
      ring[i].push_back({j, dx, dy, true});
      const auto md = mirrored(lat.mirrors[std::size_t(b.mirror)], dx, dy);
      if (j != i) ring[j].push_back({i, -md[0], -md[1], true});
    }
  }
  GradientStencil st;
  st.start.assign(n + 1, 0);
  std::vector<Near> hood;
  for (std::size_t p = 0; p < n; ++p) {
    st.start[p] = st.terms.size();
    // The fit's neighbourhood: the bonded neighbours and theirs (two rings, ~15 discs), so that
    // it spans the plane also at a layer's edge and the gradient does not follow one disc's
    // scatter. Through an image no further (its own neighbours would need mirroring).
    hood.assign(ring[p].begin(), ring[p].end());
    for (const Near& a : ring[p]) {
      if (a.image) continue;
      for (const Near& c : ring[a.q])
        if (c.q != p && !c.image) hood.push_back({c.q, a.dx + c.dx, a.dy + c.dy, false});
    }
    std::sort(hood.begin(), hood.end(), [](const Near& l, const Near& r) {
      return l.q != r.q ? l.q < r.q : (l.image != r.image ? r.image : (l.dx != r.dx ? l.dx < r.dx : l.dy < r.dy));
    });
    hood.erase(std::unique(hood.begin(), hood.end(),  // reached by two paths: once
                           [](const Near& l, const Near& r) { return l.q == r.q && l.image == r.image; }),
               hood.end());
    // Weights 1 / |d|^2, floored at the disc's radius: a disc next to a mirror line is bonded to
    // its own image at a distance that can be a small fraction of a radius, and would carry the
    // fit (a fit of a linear field is exact with any weights).
    const double r2 = lat.radius[p] * lat.radius[p];
    auto weight = [r2](const Near& h) { return 1.0 / std::max(h.dx * h.dx + h.dy * h.dy, r2); };
    double A[3] = {0, 0, 0};
    for (const Near& h : hood) {
      const double w = weight(h);
      A[0] += w * h.dx * h.dx, A[1] += w * h.dx * h.dy, A[2] += w * h.dy * h.dy;
    }
    const double det = A[0] * A[2] - A[1] * A[1], tr = A[0] + A[2];
    if (!(det > kWellSpread * tr * tr)) continue;  // too few or collinear neighbours: no gradient
    for (const Near& h : hood) {  // the gradient's weights: A^-1 w d
      const double w = weight(h);
      st.terms.push_back({h.q, h.image, w * (A[2] * h.dx - A[1] * h.dy) / det, w * (A[0] * h.dy - A[1] * h.dx) / det});
    }
  }
  st.start[n] = st.terms.size();
  st.layers = lat.layer;
  return st;
}

const GradientStencil& current_stencil(const Lattice& lat, GradientStencil& cache) {
  if (cache.layers != lat.layer || cache.start.size() != lat.particles() + 1) cache = gradient_stencil(lat);
  return cache;
}

std::vector<std::array<double, 2>> rotation_gradient(const GradientStencil& st, const std::vector<std::array<double, 3>>& eps) {
  const std::size_t n = eps.size();
  std::vector<std::array<double, 2>> g(n, {0.0, 0.0});
  for (std::size_t p = 0; p < n; ++p) {
    double D[3][2] = {{0, 0}, {0, 0}, {0, 0}};  // (d eps_c/dx, d eps_c/dy)
    for (std::size_t k = st.start[p]; k < st.start[p + 1]; ++k) {
      const GradientStencil::Term& t = st.terms[k];
      const double flip = t.image ? -1.0 : 1.0;  // an image's exy
      const double de[3] = {eps[t.q][0] - eps[p][0], eps[t.q][1] - eps[p][1], flip * eps[t.q][2] - eps[p][2]};
      for (int c = 0; c < 3; ++c) D[c][0] += t.kx * de[c], D[c][1] += t.ky * de[c];
    }
    g[p] = {D[2][0] - D[0][1], D[1][0] - D[2][1]};
  }
  return g;
}

std::vector<std::array<double, 3>> rotation_conjugate(const Lattice& lat, const GradientStencil& st,
                                                      const std::vector<BondForces>& forces) {
  const std::size_t n = lat.particles();
  // mu_p = dW/dg_p: each bond's eigen_rotation is (g_i + g_j~) / 2 . d, and dU/d eigen_rotation
  // = (M1 - M2) / 2 with M1 = dU/dt1, M2 = dU/dt2 (the moments on the ends are -M1, -M2).
  std::vector<std::array<double, 2>> mu(n, {0.0, 0.0});
  for (std::size_t k = 0; k < lat.bonds.size(); ++k) {
    const BeamBond& b = lat.bonds[k];
    const double m = 0.25 * (-forces[k][2] + forces[k][5]);  // (M1 - M2) / 2, times the 1/2 of the mean
    const auto pj = ghost_position0(lat, b);
    const double dx = pj[0] - lat.x0[std::size_t(b.i)], dy = pj[1] - lat.y0[std::size_t(b.i)];
    mu[std::size_t(b.i)][0] += m * dx, mu[std::size_t(b.i)][1] += m * dy;
    if (b.mirror < 0) {
      mu[std::size_t(b.j)][0] += m * dx, mu[std::size_t(b.j)][1] += m * dy;
    } else {  // g_j~ . d = -(image of g_j) . d = g_j . -(image of d)
      const auto md = mirrored(lat.mirrors[std::size_t(b.mirror)], dx, dy);
      mu[std::size_t(b.j)][0] -= m * md[0], mu[std::size_t(b.j)][1] -= m * md[1];
    }
  }
  // dW/d eps = sum_p mu_p . dg_p/d eps, g_p = (Dx[xy] - Dy[xx], Dx[yy] - Dy[xy]).
  std::vector<std::array<double, 3>> G(n, {0.0, 0.0, 0.0});
  for (std::size_t p = 0; p < n; ++p) {
    const double mx = mu[p][0], my = mu[p][1];
    for (std::size_t k = st.start[p]; k < st.start[p + 1]; ++k) {
      const GradientStencil::Term& t = st.terms[k];
      const double flip = t.image ? -1.0 : 1.0;
      const double cxx = -mx * t.ky, cyy = my * t.kx, cxy = mx * t.kx - my * t.ky;
      G[t.q][0] += cxx, G[p][0] -= cxx;
      G[t.q][1] += cyy, G[p][1] -= cyy;
      G[t.q][2] += flip * cxy, G[p][2] -= cxy;
    }
  }
  return G;
}

void set_bond_eigenstrains(EffectContext& ctx) {
  Lattice& lat = *ctx.lattice;
  std::vector<std::array<double, 3>> eps(lat.particles(), {0.0, 0.0, 0.0});
  for (const auto* src : ctx.eigenstrain_sources)
    for (std::size_t p = 0; p < eps.size(); ++p)
      for (std::size_t c = 0; c < 3; ++c) eps[p][c] += (*src)[p][c];
  std::vector<std::array<double, 2>> g;
  if (ctx.compatible_eigen_rotation) g = rotation_gradient(current_stencil(lat, ctx.rotation_stencil), eps);
  for (BeamBond& b : lat.bonds) {
    const std::size_t i = std::size_t(b.i), j = std::size_t(b.j);
    // A mirror bond's far end is the image of j: its strain is j's mirrored (exy flips).
    const double flip = b.mirror >= 0 ? -1.0 : 1.0;
    const double exx = 0.5 * (eps[i][0] + eps[j][0]);
    const double eyy = 0.5 * (eps[i][1] + eps[j][1]);
    const double exy = 0.5 * (eps[i][2] + flip * eps[j][2]);
    const auto pj = ghost_position0(lat, b);
    const double dx = pj[0] - lat.x0[b.i], dy = pj[1] - lat.y0[b.i];
    const double Ux = exx * dx + exy * dy, Uy = exy * dx + eyy * dy;  // U = eps . d (eq. 8)
    const double c = std::cos(b.angle0), sn = std::sin(b.angle0);
    b.eigen_axial = c * Ux + sn * Uy;
    b.eigen_transverse = -sn * Ux + c * Uy;
    b.eigen_rotation = 0;
    if (g.empty()) continue;
    // The image's rotation is minus the mirrored one, so its gradient is -(image of g_j).
    std::array<double, 2> gj = g[j];
    if (b.mirror >= 0) {
      const auto m = mirrored(lat.mirrors[std::size_t(b.mirror)], gj[0], gj[1]);
      gj = {-m[0], -m[1]};
    }
    b.eigen_rotation = 0.5 * ((g[i][0] + gj[0]) * dx + (g[i][1] + gj[1]) * dy);
  }
  ctx.geometry_changed = true;
}

void Effect::save(Archive& a, const std::string& prefix) const {
  if (state_size() == 0) return;
  std::vector<double> s;
  get_state(s);
  a.put(prefix + "state", std::move(s));
}

void Effect::restore(EffectContext& ctx, const Archive& a, const std::string& prefix) {
  if (state_size() == 0) return;
  set_state(ctx, a.reals(prefix + "state", state_size()));
}

}  // namespace tbc
