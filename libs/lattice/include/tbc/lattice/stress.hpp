// Zhou's per-particle stress (paper eq. 4-5) and its derived measures and averages.
//   sigma_i = 1 / (2 Omega_i t) sum_j (f_ij (x) d_ij + d_ij (x) f_ij) / 2,  Omega_i = pi r_i^2 / phi,
// f_ij the force on i by bond ij, d_ij = x_j - x_i (current positions), t the thickness, phi the
// packing fraction. The average over a region weighted by Omega_i is the virial of the region.
#pragma once
#include <cstdint>
#include <vector>

#include "tbc/lattice/lattice.hpp"

namespace tbc {

/// Per-particle 2D stress [Pa], plane stress (sigma_zz = 0).
struct ParticleStress {
  std::vector<double> xx, yy, xy;
};

/// Zhou's stress from the bond end forces of internal_forces() and the displacements u.
ParticleStress zhou_stress(const Lattice& lat, const std::vector<double>& u,
                           const std::vector<BondForces>& bond_forces);

/// A bond's section resultants (reference direction e = (cos angle0, sin angle0), normal n = e
/// turned by +90 degrees): axial force N = f_i . e (tension positive), shear force V = f_j . n,
/// bending moment at the midpoint 0.5 (m_j - m_i), with f and m what the beam exerts on its ends.
struct BondResultants {
  std::vector<double> axial, shear, moment;  ///< [N], [N], [N m]
};
/// Resultants of the first `count` bonds (the packing's bonds; mirror bonds follow them).
BondResultants bond_resultants(const Lattice& lat, const std::vector<BondForces>& bond_forces, std::size_t count);

/// Von Mises stress in plane stress, sqrt(sxx^2 - sxx syy + syy^2 + 3 sxy^2).
double von_mises(double sxx, double syy, double sxy);
/// Von Mises stress with an out-of-plane normal stress szz (plane strain).
double von_mises_3d(double sxx, double syy, double szz, double sxy);
/// Principal stresses (s1 >= s2).
void principal_stresses(double sxx, double syy, double sxy, double& s1, double& s2);

/// Omega-weighted average stress over the particles listed (all when ids is empty).
struct AverageStress {
  double xx = 0, yy = 0, xy = 0;
  double area = 0;  ///< sum of Omega_i [m^2]
  std::size_t particles = 0;
};
AverageStress average_stress(const Lattice& lat, const ParticleStress& s,
                             const std::vector<std::int32_t>& ids = {});
/// Average over the particles of one layer label.
AverageStress layer_average_stress(const Lattice& lat, const ParticleStress& s, std::uint8_t layer);

/// Least-squares affine fit u = u0 + G (x - x_c) over the particles listed: the average strain
/// eps = sym(G) of a region (exx, eyy, exy tensor component). Throws InputError for < 3 particles.
struct AverageStrain {
  double xx = 0, yy = 0, xy = 0;
};
AverageStrain average_strain(const Lattice& lat, const std::vector<double>& u,
                             const std::vector<std::int32_t>& ids = {});

}  // namespace tbc
