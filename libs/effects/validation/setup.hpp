// Set-ups shared by the effects validation cases and the effects tests: in-memory packings, layers
// with constant properties, the E_mu / E ratio of a packing from one tensile test (the lattice is
// linear in E_mu), and a heating run with thermal_expansion alone.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "tbc/lattice/stress.hpp"
#include "tbc/materials/material_table.hpp"
#include "tbc/packing/pack.hpp"
#include "tbc/solver/boundary.hpp"

namespace tbc::validation {

/// A packing of a w x h rectangle of one layer (BC), or BC below TC split at y_split [m].
Packing rectangle_packing(double w, double h, int particles, std::uint64_t seed = 7, double y_split = -1,
                          PackingEdges edges = PackingEdges::kWalls);

/// A layer with constant properties (SI); B = 0 means no creep data.
MaterialTable constant_layer(const std::string& name, int label, double E, double nu, double alpha,
                             double B = 0, double n = 1, double onset = 700);

/// E_mu / E of a packing at r_mu (interior modulus of one tensile test); `nu` receives its nu.
/// Zhou's stress with `volume` measures the interior stress.
double micro_ratio(const Packing& pk, double r_mu, double* nu = nullptr, ParticleVolume volume = kDefaultParticleVolume);

/// Final state of a heating run.
struct ThermalRun {
  std::vector<double> u;
  ParticleStress stress;
};

/// Heats `lat` from 25 degC to T1 [degC] in 100 s with thermal_expansion only.
ThermalRun heat(Lattice& lat, const std::vector<BoundaryCondition>& bcs, const MaterialSet& mats,
                const std::map<std::uint8_t, MicroMaterial>& micro, double T1);

}  // namespace tbc::validation
