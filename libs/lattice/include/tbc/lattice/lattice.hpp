// The beam lattice built from a packing: particles (mass, rotational inertia, layer) and bonds
// (BeamBond with its section), and the internal force of the whole lattice for a DOF vector.
// DOFs are interleaved per particle: (ux, uy, theta) at 3 p + {0, 1, 2}, in SI (m, rad).
// Effects (issue 4) act through the per-bond rest_length / eigen_axial and per-layer materials;
// the lattice itself holds no effect state.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "tbc/core/packing.hpp"
#include "tbc/lattice/beam_bond.hpp"

namespace tbc {

/// Microscopic beam parameters of one material (one layer label).
struct MicroMaterial {
  double E_mu = 0;      ///< microscopic Young's modulus [Pa]
  double r_mu = 0;      ///< dimensionless beam radius (h = 2 r_mu r_mean)
  double density = 1;   ///< [kg/m^3], for the explicit solver's masses
};

/// Which bond kernel a solver uses.
enum class Kinematics { kLinear, kCorotational };

/// The lattice. Structure of arrays; index = particle id of the packing.
struct Lattice {
  std::vector<double> x0, y0, radius;  ///< reference centres and radii [m]
  std::vector<std::uint8_t> layer;
  std::vector<double> mass, inertia;   ///< [kg], [kg m^2] (disc of thickness t)
  std::vector<BeamBond> bonds;
  std::map<std::string, std::vector<std::int32_t>> sets;  ///< boundary sets of the packing
  double thickness = 1.0;              ///< out-of-plane thickness [m]
  double packing_fraction = 0.85;      ///< phi for Zhou's Omega_i = pi r_i^2 / phi
  double mean_radius = 0;              ///< [m]
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  ///< domain box of the packing [m]

  std::size_t particles() const { return x0.size(); }
  std::size_t dofs() const { return 3 * x0.size(); }
};

/// Builds the lattice: one beam per packing bond, E per bond end from the layer's material (two
/// half-beams in series across an interface), r_mu the mean of the two ends' r_mu.
/// Throws InputError if a layer present in the packing has no material, or a value is not > 0.
Lattice build_lattice(const Packing& packing, const std::map<std::uint8_t, MicroMaterial>& materials,
                      double thickness = 1.0);

/// Internal forces (on particles, by the bonds) for total displacements u (size dofs()); f is
/// overwritten. If bond_forces is given it receives the 6 end forces of every bond.
/// Throws NumericalError naming the bond if a force is not finite.
void internal_forces(const Lattice& lat, const std::vector<double>& u, Kinematics kin,
                     std::vector<double>& f, std::vector<BondForces>* bond_forces = nullptr);

/// Elastic energy of the linear lattice 1/2 u^T K u is not stored; this gives the sum over bonds
/// of the co-rotational/linear beam energies (for the energy check of the dynamic mode).
double elastic_energy(const Lattice& lat, const std::vector<double>& u, Kinematics kin);

}  // namespace tbc
