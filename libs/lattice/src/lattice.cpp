// Building the lattice from a packing and the whole-lattice internal force loop.
// The bond loop scatters into per-particle forces; with OpenMP each thread accumulates into its own
// buffer only when the lattice is large enough to pay for it.
#include "tbc/lattice/lattice.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "tbc/core/errors.hpp"

namespace tbc {

Lattice build_lattice(const Packing& packing, const std::map<std::uint8_t, MicroMaterial>& materials,
                      double thickness) {
  if (!(thickness > 0)) throw InputError("thickness = " + std::to_string(thickness) + ": must be > 0 (m)");
  Lattice lat;
  const std::size_t n = packing.particles();
  lat.x0 = packing.x;
  lat.y0 = packing.y;
  lat.radius = packing.radius;
  lat.layer = packing.layer.empty() ? std::vector<std::uint8_t>(n, kBondCoat) : packing.layer;
  lat.sets = packing.boundary;
  lat.thickness = thickness;
  lat.packing_fraction = packing.quality.packing_fraction > 0 ? packing.quality.packing_fraction : 0.85;
  lat.x_min = packing.domain.x_min;
  lat.x_max = packing.domain.x_max;
  lat.y_min = packing.domain.y_min;
  lat.y_max = packing.domain.y_max;
  lat.mass.resize(n);
  lat.inertia.resize(n);
  double rsum = 0;
  for (std::size_t p = 0; p < n; ++p) {
    auto it = materials.find(lat.layer[p]);
    if (it == materials.end()) {
      std::ostringstream os;
      os << "particle " << p << " has layer " << layer_name(lat.layer[p]) << " (" << int(lat.layer[p])
         << ") but no material is given for it";
      throw InputError(os.str());
    }
    const MicroMaterial& m = it->second;
    if (!(m.E_mu > 0) || !(m.r_mu > 0) || !(m.density > 0))
      throw InputError(std::string("material of layer ") + layer_name(lat.layer[p]) +
                       ": E_mu, r_mu and density must be > 0");
    const double r = lat.radius[p];
    lat.mass[p] = m.density * std::numbers::pi * r * r * thickness;
    lat.inertia[p] = 0.5 * lat.mass[p] * r * r;
    rsum += r;
  }
  lat.mean_radius = n ? rsum / double(n) : 0;
  lat.bonds.reserve(packing.bonds());
  for (std::size_t k = 0; k < packing.bonds(); ++k) {
    BeamBond b;
    b.i = packing.bond_i[k];
    b.j = packing.bond_j[k];
    const double dx = lat.x0[b.j] - lat.x0[b.i], dy = lat.y0[b.j] - lat.y0[b.i];
    b.length0 = std::sqrt(dx * dx + dy * dy);
    if (!(b.length0 > 0)) throw InputError("bond " + std::to_string(k) + " joins coincident centres");
    b.angle0 = std::atan2(dy, dx);
    b.rest_length = b.length0;
    const MicroMaterial& mi = materials.at(lat.layer[b.i]);
    const MicroMaterial& mj = materials.at(lat.layer[b.j]);
    b.section = beam_section(series_modulus(mi.E_mu, mj.E_mu), 0.5 * (mi.r_mu + mj.r_mu),
                             lat.radius[b.i], lat.radius[b.j], thickness);
    lat.bonds.push_back(b);
  }
  return lat;
}

std::array<double, 2> ghost_position0(const Lattice& lat, const BeamBond& b) {
  std::array<double, 2> p{lat.x0[b.j], lat.y0[b.j]};
  if (b.mirror >= 0) {
    const MirrorLine& m = lat.mirrors[std::size_t(b.mirror)];
    p[std::size_t(m.axis)] = 2 * m.coord - p[std::size_t(m.axis)];
  }
  return p;
}

GhostEnd ghost_end(const Lattice& lat, const BeamBond& b, const std::vector<double>& u) {
  const double* uj = &u[3 * std::size_t(b.j)];
  const auto p = ghost_position0(lat, b);
  GhostEnd g{p[0], p[1], {uj[0], uj[1], uj[2]}};
  if (b.mirror < 0) return g;
  const MirrorLine& m = lat.mirrors[std::size_t(b.mirror)];
  g.u[2] = -uj[2];  // a rotation changes sense in a mirror
  const int a = m.axis;
  g.u[a] = -g.u[a] + (m.line_dof >= 0 ? 2 * u[std::size_t(m.line_dof)] : 0.0);
  return g;
}

BondDofs bond_dofs(const Lattice& lat, const BeamBond& b) {
  BondDofs d;
  for (int c = 0; c < 3; ++c) {
    d.dof[c][0] = 3 * std::int64_t(b.i) + c;
    d.coef[c][0] = 1;
    d.terms[c] = 1;
    d.dof[3 + c][0] = 3 * std::int64_t(b.j) + c;
    d.coef[3 + c][0] = 1;
    d.terms[3 + c] = 1;
  }
  if (b.mirror >= 0) {
    const MirrorLine& m = lat.mirrors[std::size_t(b.mirror)];
    d.coef[3 + m.axis][0] = -1;
    d.coef[5][0] = -1;
    if (m.line_dof >= 0) {
      d.dof[3 + m.axis][1] = m.line_dof;
      d.coef[3 + m.axis][1] = 2;
      d.terms[3 + m.axis] = 2;
    }
  }
  return d;
}

int add_mirror_bonds(Lattice& lat, const std::map<std::uint8_t, MicroMaterial>& materials,
                     const std::string& set, bool moving,
                     const std::vector<std::pair<std::int32_t, std::int32_t>>& pairs) {
  MirrorLine m;
  m.set = set;
  if (set == "left" || set == "right") m.axis = 0, m.coord = set == "left" ? lat.x_min : lat.x_max;
  else if (set == "bottom" || set == "top") m.axis = 1, m.coord = set == "bottom" ? lat.y_min : lat.y_max;
  else throw InputError("mirror condition on \"" + set + "\": only on the edges left, right, bottom, top");
  if (lat.mirrors.size() >= 127) throw InputError("too many mirror lines");
  if (moving) m.line_dof = std::int64_t(lat.dofs()), ++lat.extra_dofs;
  const int line = int(lat.mirrors.size());
  lat.mirrors.push_back(m);
  for (const auto& [i, j] : pairs) {
    BeamBond b;
    b.i = i;
    b.j = j;
    b.mirror = std::int8_t(line);
    const auto g = ghost_position0(lat, b);
    const double dx = g[0] - lat.x0[i], dy = g[1] - lat.y0[i];
    b.length0 = std::sqrt(dx * dx + dy * dy);
    if (!(b.length0 > 0)) throw InputError("mirror bond of particle " + std::to_string(i) + " has zero length");
    b.angle0 = std::atan2(dy, dx);
    b.rest_length = b.length0;
    b.section_share = i == j ? 0.5f : 1.0f;
    const MicroMaterial& mi = materials.at(lat.layer[i]);
    const MicroMaterial& mj = materials.at(lat.layer[j]);
    b.section = beam_section(series_modulus(mi.E_mu, mj.E_mu), 0.5 * (mi.r_mu + mj.r_mu), lat.radius[i],
                             lat.radius[j], lat.thickness);
    b.section.A *= b.section_share;
    b.section.I *= b.section_share;
    lat.bonds.push_back(b);
  }
  return line;
}

namespace {
BondForces bond_force_ends(const Lattice& lat, const BeamBond& b, const double* ui, const double* uj,
                           double xj0, double yj0, Kinematics kin) {
  if (kin == Kinematics::kLinear) return beam_forces_linear(b, ui, uj);
  // relative coordinates: the kernel is translation invariant, and this keeps the round-off of
  // L - rest_length at the size of the bond, not of the domain
  return beam_forces_corotational(b, 0.0, 0.0, ui[2], (xj0 - lat.x0[b.i]) + (uj[0] - ui[0]),
                                  (yj0 - lat.y0[b.i]) + (uj[1] - ui[1]), uj[2]);
}

/// Forces of bond b; a mirror bond's j-end forces are those on the image (mirror_back maps them).
BondForces bond_force(const Lattice& lat, const BeamBond& b, const std::vector<double>& u, Kinematics kin) {
  if (b.mirror < 0)  // the common case, without the copy of ghost_end
    return bond_force_ends(lat, b, &u[3 * b.i], &u[3 * b.j], lat.x0[b.j], lat.y0[b.j], kin);
  const GhostEnd g = ghost_end(lat, b, u);
  return bond_force_ends(lat, b, &u[3 * b.i], g.u, g.x0, g.y0, kin);
}

/// Adds the image's end forces (fe[3..5]) of mirror bond b to particle j and the line DOF: the
/// transpose of the map in ghost_end.
void mirror_back(const Lattice& lat, const BeamBond& b, const BondForces& fe, std::vector<double>& f) {
  const MirrorLine& m = lat.mirrors[std::size_t(b.mirror)];
  double* fj = &f[3 * std::size_t(b.j)];
  fj[0] += m.axis == 0 ? -fe[3] : fe[3];
  fj[1] += m.axis == 1 ? -fe[4] : fe[4];
  fj[2] -= fe[5];
  if (m.line_dof >= 0) f[std::size_t(m.line_dof)] += 2 * fe[3 + m.axis];
}
[[noreturn]] void throw_bad_bond(const Lattice& lat, std::size_t k) {
  std::ostringstream os;
  os << "non-finite force in bond " << k << " (particles " << lat.bonds[k].i << ", " << lat.bonds[k].j << ")";
  throw NumericalError(os.str());
}
}  // namespace

void internal_forces(const Lattice& lat, const std::vector<double>& u, Kinematics kin,
                     std::vector<double>& f, std::vector<BondForces>* bond_forces) {
  f.assign(lat.dofs(), 0.0);
  if (bond_forces) bond_forces->resize(lat.bonds.size());
  bool bad = false;
  std::size_t bad_k = 0;
  for (std::size_t k = 0; k < lat.bonds.size(); ++k) {
    const BeamBond& b = lat.bonds[k];
    const BondForces fe = bond_force(lat, b, u, kin);
    double* fi = &f[3 * b.i];
    fi[0] += fe[0]; fi[1] += fe[1]; fi[2] += fe[2];
    if (b.mirror < 0) {
      double* fj = &f[3 * b.j];
      fj[0] += fe[3]; fj[1] += fe[4]; fj[2] += fe[5];
    } else {
      mirror_back(lat, b, fe, f);
    }
    if (bond_forces) (*bond_forces)[k] = fe;
    if (!bad && !std::isfinite(fe[0] + fe[1] + fe[2] + fe[3] + fe[4] + fe[5])) {
      bad = true;
      bad_k = k;
    }
  }
  if (bad) throw_bad_bond(lat, bad_k);
}

double elastic_energy(const Lattice& lat, const std::vector<double>& u, Kinematics kin) {
  double e = 0;
  for (const BeamBond& b : lat.bonds) {
    const double* ui = &u[3 * b.i];
    const GhostEnd g = ghost_end(lat, b, u);
    const double* uj = g.u;
    if (kin == Kinematics::kCorotational) {
      e += beam_energy_corotational(b, lat.x0[b.i] + ui[0], lat.y0[b.i] + ui[1], ui[2],
                                    g.x0 + uj[0], g.y0 + uj[1], uj[2]);
    } else {
      BeamBond z = b;  // energy 1/2 u_e.K_e u_e of the elastic part (eigen-elongation left out)
      z.rest_length = z.length0;
      z.eigen_axial = 0;
      z.eigen_transverse = 0;
      const BondForces fk = beam_forces_linear(z, ui, uj);
      e += -0.5 * (fk[0] * ui[0] + fk[1] * ui[1] + fk[2] * ui[2] + fk[3] * uj[0] + fk[4] * uj[1] + fk[5] * uj[2]);
    }
  }
  return e;
}

}  // namespace tbc
