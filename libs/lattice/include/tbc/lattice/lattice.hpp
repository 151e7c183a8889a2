// The beam lattice built from a packing: particles (mass, rotational inertia, layer) and bonds
// (BeamBond with its section), and the internal force of the whole lattice for a DOF vector.
// DOFs are interleaved per particle: (ux, uy, theta) at 3 p + {0, 1, 2}, in SI (m, rad).
// Effects (issue 4) act through the per-bond rest_length / eigen_axial and per-layer materials;
// the lattice itself holds no effect state.
#pragma once
#include <array>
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

/// A symmetry line realised by mirror images (exact symmetry of a lattice whose discs do not sit
/// on the line): bonds whose end j is the image of particle j across the line. Normal axis 0 is
/// the line x = coord, 1 the line y = coord. A moving line (mirror_coupled) has its own normal
/// displacement U as the extra DOF line_dof, so the image of j is displaced by 2 U - u_j along the
/// normal; a fixed line has line_dof = -1.
struct MirrorLine {
  int axis = 0;
  double coord = 0;              ///< [m]
  std::int64_t line_dof = -1;    ///< full DOF index (>= 3 particles) or -1
  std::string set;               ///< the boundary set it was made for (messages)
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

  std::vector<MirrorLine> mirrors;     ///< symmetry lines of the mirror-image bonds
  std::size_t extra_dofs = 0;          ///< DOFs after the particles' (moving mirror lines)

  std::size_t particles() const { return x0.size(); }
  std::size_t dofs() const { return 3 * x0.size() + extra_dofs; }
};

/// End j of a bond as the kernel sees it: reference position and (ux, uy, theta) from the full DOF
/// vector u; for a mirror bond those of the image of particle j across the bond's line.
struct GhostEnd {
  double x0 = 0, y0 = 0;
  double u[3] = {0, 0, 0};
};
GhostEnd ghost_end(const Lattice& lat, const BeamBond& b, const std::vector<double>& u);
/// Reference position (x, y) [m] of end j of a bond (the image of particle j for a mirror bond).
std::array<double, 2> ghost_position0(const Lattice& lat, const BeamBond& b);

/// The element DOFs of bond b (ux_i, uy_i, t_i, ux_j, uy_j, t_j) as combinations of full DOFs:
/// element DOF e = sum over t < terms[e] of coef[e][t] * u[dof[e][t]]. An ordinary bond has one
/// term of coefficient 1 each; a mirror bond's image end has -1 on the normal and the rotation,
/// plus 2 times the line DOF on the normal of a moving line. Assembly: K += T^T K_e T.
struct BondDofs {
  std::int64_t dof[6][2] = {};
  double coef[6][2] = {};
  int terms[6] = {};
};
BondDofs bond_dofs(const Lattice& lat, const BeamBond& b);

/// Adds the mirror line across `set`'s edge of the domain box (left/right: x, bottom/top: y) and
/// one bond per pair (i, j): from particle i to the image of particle j; a pair with i == j gets
/// section_share 0.5. `moving`: the line gets its own free normal displacement (an extra DOF).
/// Sections from the materials as build_lattice makes them. Returns the line's index.
int add_mirror_bonds(Lattice& lat, const std::map<std::uint8_t, MicroMaterial>& materials,
                     const std::string& set, bool moving,
                     const std::vector<std::pair<std::int32_t, std::int32_t>>& pairs);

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
