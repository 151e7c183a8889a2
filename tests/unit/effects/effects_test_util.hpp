// Shared helpers of the effects tests: in-memory packings, one-layer material sets, a lattice whose
// macroscopic modulus is set by one tensile test (the lattice is linear in E_mu).
#pragma once
#include <cmath>
#include <map>
#include <memory>
#include <vector>

#include "tbc/lattice/lattice.hpp"
#include "tbc/lattice/stress.hpp"
#include "tbc/materials/material_table.hpp"
#include "tbc/packing/pack.hpp"
#include "tbc/solver/calibration.hpp"

namespace tbc::test {

/// A packing of a w x h rectangle (flush walls) of one layer label, or two layers split at y_split.
inline Packing rectangle_packing(double w, double h, int particles, std::uint64_t seed = 7,
                                 double y_split = -1, PackingEdges edges = PackingEdges::kWalls) {
  PackOptions opt;
  opt.rcp.particles = particles;
  opt.rcp.seed = seed;
  opt.rcp.edges = edges;
  if (y_split > 0)
    return make_packing(*make_layered_domain(w, h, {InterfaceCurve{y_split, 0, 1, 0}}, {kBondCoat, kTopCoat}), opt);
  return make_packing(*make_rectangle_domain(w, h), opt);
}

/// A layer with constant properties (SI); B = 0 means no creep data.
inline MaterialTable constant_layer(const std::string& name, int label, double E, double nu, double alpha,
                                    double B = 0, double n = 1, double onset = 700) {
  return MaterialTable(name, label, PiecewiseLinear(E), PiecewiseLinear(nu), PiecewiseLinear(alpha),
                       B > 0 ? PiecewiseLinear(B) : PiecewiseLinear(), B > 0 ? PiecewiseLinear(n) : PiecewiseLinear(),
                       onset);
}

/// E_mu / E of a packing at r_mu, from one implicit tensile test (interior stress / strain).
inline double micro_ratio(const Packing& pk, double r_mu, double* nu = nullptr) {
  const Lattice probe = build_lattice(pk, {{kBondCoat, {1e9, r_mu, 1.0}}, {kOxide, {1e9, r_mu, 1.0}}, {kTopCoat, {1e9, r_mu, 1.0}}});
  const TensileResult t = tensile_test(probe, 1e6);
  if (nu) *nu = t.nu;
  return 1e9 / t.E;
}

}  // namespace tbc::test
