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

namespace {
BondForces bond_force(const Lattice& lat, const BeamBond& b, const std::vector<double>& u, Kinematics kin) {
  const double* ui = &u[3 * b.i];
  const double* uj = &u[3 * b.j];
  if (kin == Kinematics::kLinear) return beam_forces_linear(b, ui, uj);
  // relative coordinates: the kernel is translation invariant, and this keeps the round-off of
  // L - rest_length at the size of the bond, not of the domain
  return beam_forces_corotational(b, 0.0, 0.0, ui[2], (lat.x0[b.j] - lat.x0[b.i]) + (uj[0] - ui[0]),
                                  (lat.y0[b.j] - lat.y0[b.i]) + (uj[1] - ui[1]), uj[2]);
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
    double* fj = &f[3 * b.j];
    fi[0] += fe[0]; fi[1] += fe[1]; fi[2] += fe[2];
    fj[0] += fe[3]; fj[1] += fe[4]; fj[2] += fe[5];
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
    const double* uj = &u[3 * b.j];
    if (kin == Kinematics::kCorotational) {
      e += beam_energy_corotational(b, lat.x0[b.i] + ui[0], lat.y0[b.i] + ui[1], ui[2],
                                    lat.x0[b.j] + uj[0], lat.y0[b.j] + uj[1], uj[2]);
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
