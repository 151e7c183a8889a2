// Zhou's particle areas Omega_i (stress.hpp): the Laguerre cells of a regular hexagonal packing
// tile its box, interior cells are the hexagon 2 sqrt(3) r^2, the paper's pi r^2 / phi stays
// available, and what each area makes of the stress of edge particles under a uniform strain.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "tbc/lattice/lattice.hpp"
#include "tbc/lattice/stress.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/packing/pack.hpp"

namespace {

constexpr double kR = 1e-7;  // disc radius [m]
constexpr int kColumns = 12, kRows = 11;

// Hexagonal packing of touching equal discs: rows at y = r + sqrt(3) r j, even rows at
// x = r + 2 r i, odd rows at x = 2 r i. Box [0, 2 r kColumns - r] x [0, y_last + r]: the odd rows'
// first centres lie on the left side and the even rows' last centres on the right side (the
// way a load or a support at the centres ends the body), the bottom and top sides touch the discs
// (free edges). Bonds between touching discs.
tbc::Packing hexagonal_packing() {
  tbc::Packing p;
  const double dy = std::sqrt(3.0) * kR;
  for (int j = 0; j < kRows; ++j)
    for (int i = 0; i < kColumns; ++i) {
      p.x.push_back(j % 2 ? 2 * kR * i : kR + 2 * kR * i);
      p.y.push_back(kR + dy * j);
      p.radius.push_back(kR);
      p.layer.push_back(tbc::kBondCoat);
    }
  for (std::size_t a = 0; a < p.particles(); ++a)
    for (std::size_t b = a + 1; b < p.particles(); ++b)
      if (std::hypot(p.x[a] - p.x[b], p.y[a] - p.y[b]) < 2.001 * kR) {
        p.bond_i.push_back(std::int32_t(a));
        p.bond_j.push_back(std::int32_t(b));
        p.bond_interface.push_back(0);
      }
  for (int j = 0; j < kRows; ++j) p.boundary["left"].push_back(std::int32_t(j * kColumns));
  p.domain = {"rectangle", "hexagonal test packing", 0, 2 * kR * kColumns - kR, 0, kR + dy * (kRows - 1) + kR, 0};
  p.domain.material_area = (p.domain.x_max - p.domain.x_min) * (p.domain.y_max - p.domain.y_min);
  double discs = 0;
  for (double r : p.radius) discs += std::numbers::pi * r * r;
  p.quality.packing_fraction = discs / p.domain.material_area;
  p.generator.mean_radius = kR;
  return p;
}

tbc::Lattice hexagonal_lattice() {
  return tbc::build_lattice(hexagonal_packing(), {{tbc::kBondCoat, {1e11, 0.3, 1000}}});
}

// kOnSide: centre on the left or right side (3 bonds); kRecessed: one radius inside it (5 bonds);
// kFree: bottom or top row (4 bonds, the discs touch the side).
enum class Edge { kInterior, kOnSide, kRecessed, kFree, kCorner };
Edge edge_of(int i, int j) {
  const bool on_side = (j % 2 == 1 && i == 0) || (j % 2 == 0 && i == kColumns - 1);
  const bool recessed = (j % 2 == 0 && i == 0) || (j % 2 == 1 && i == kColumns - 1);
  const bool end = j == 0 || j == kRows - 1;
  if ((on_side || recessed) && end) return Edge::kCorner;
  if (end) return Edge::kFree;
  if (on_side) return Edge::kOnSide;
  if (recessed) return Edge::kRecessed;
  return Edge::kInterior;
}

TEST(ParticleVolume, LaguerreCellsOfAHexagonalPackingAreHexagonsAndTileTheBox) {
  const tbc::Lattice lat = hexagonal_lattice();
  const std::vector<double> omega = tbc::particle_volumes(lat, tbc::ParticleVolume::kLaguerreCell);
  const double hexagon = 2 * std::sqrt(3.0) * kR * kR;
  double sum = 0;
  int interior = 0;
  for (int j = 0; j < kRows; ++j)
    for (int i = 0; i < kColumns; ++i) {
      const double w = omega[std::size_t(j * kColumns + i)];
      sum += w;
      if (edge_of(i, j) == Edge::kInterior) {
        EXPECT_NEAR(w / hexagon, 1.0, 1e-12) << "particle " << i << ", " << j;
        ++interior;
      }
    }
  EXPECT_EQ(interior, (kColumns - 2) * (kRows - 2));
  const double box = (lat.x_max - lat.x_min) * (lat.y_max - lat.y_min);
  EXPECT_NEAR(sum / box, 1.0, 1e-12);
}

TEST(ParticleVolume, PackingFractionIsThePapersFormula) {
  const tbc::Lattice lat = hexagonal_lattice();
  const std::vector<double> omega = tbc::particle_volumes(lat, tbc::ParticleVolume::kPackingFraction);
  for (std::size_t p = 0; p < lat.particles(); ++p)
    EXPECT_DOUBLE_EQ(omega[p], std::numbers::pi * kR * kR / lat.packing_fraction);
  EXPECT_EQ(tbc::particle_volume_from_name("laguerre"), tbc::ParticleVolume::kLaguerreCell);
  EXPECT_EQ(tbc::particle_volume_from_name("packing_fraction"), tbc::ParticleVolume::kPackingFraction);
  EXPECT_THROW(tbc::particle_volume_from_name("voronoi"), tbc::InputError);
}

TEST(ParticleVolume, ASymmetryLineIsACellEdge) {
  // Mirror bonds across the left side: the cells are clipped at the line, as by the box.
  tbc::Lattice lat = hexagonal_lattice();
  const std::vector<double> before = tbc::particle_volumes(lat);
  lat.x_min -= 3 * kR;  // the box alone would now give the left particles more
  std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
  for (auto p : lat.sets.at("left")) pairs.emplace_back(p, p);
  tbc::add_mirror_bonds(lat, {{tbc::kBondCoat, {1e11, 0.3, 1000}}}, "left", false, pairs);
  lat.mirrors.back().coord = 0;
  const std::vector<double> after = tbc::particle_volumes(lat);
  for (std::size_t p = 0; p < lat.particles(); ++p) EXPECT_NEAR(after[p] / before[p], 1.0, 1e-12) << p;
}

// CentreSide: the cells of listed particles end at their centres. A recessed particle (one radius
// inside the side, whole hexagon) keeps half a hexagon; one whose centre is on the side keeps its
// half hexagon; the others are unchanged.
TEST(ParticleVolume, CellsEndAtTheCentresOfListedParticles) {
  const tbc::Lattice lat = hexagonal_lattice();
  tbc::CentreSide left{{}, -1, 0};
  for (int j = 1; j + 1 < kRows; ++j) left.ids.push_back(std::int32_t(j * kColumns));  // i = 0
  const std::vector<double> plain = tbc::particle_volumes(lat, tbc::ParticleVolume::kLaguerreCell);
  const std::vector<double> clipped = tbc::particle_volumes(lat, tbc::ParticleVolume::kLaguerreCell, {left});
  const double hexagon = 2 * std::sqrt(3.0) * kR * kR;
  for (int j = 1; j + 1 < kRows; ++j) {
    const std::size_t p = std::size_t(j * kColumns);
    EXPECT_NEAR(clipped[p] / (0.5 * hexagon), 1.0, 1e-12) << "row " << j;
    EXPECT_NEAR(plain[p] / (j % 2 ? 0.5 * hexagon : hexagon), 1.0, 1e-12) << "row " << j;
  }
  for (std::size_t p = 0; p < lat.particles(); ++p)
    if (p % kColumns != 0) EXPECT_EQ(clipped[p], plain[p]) << p;
}

// Uniform strain eps_xx (u = eps x, no rotation): the stress each area gives edge particles,
// relative to the interior's. The bounds state what the areas do (measured: see the messages).
TEST(ParticleVolume, EdgeParticlesUnderUniformStrain) {
  const tbc::Lattice lat = hexagonal_lattice();
  std::vector<double> u(lat.dofs(), 0.0);
  const double eps = 1e-4;
  for (std::size_t p = 0; p < lat.particles(); ++p) u[3 * p] = eps * lat.x0[p];
  std::vector<double> f;
  std::vector<tbc::BondForces> bf;
  tbc::internal_forces(lat, u, tbc::Kinematics::kLinear, f, &bf);
  for (tbc::ParticleVolume v : {tbc::ParticleVolume::kLaguerreCell, tbc::ParticleVolume::kPackingFraction}) {
    const tbc::ParticleStress s = tbc::zhou_stress(lat, u, bf, v);
    double interior = 0;
    std::map<Edge, std::pair<double, double>> range;  // min, max of sxx / interior
    for (int j = 0; j < kRows; ++j)
      for (int i = 0; i < kColumns; ++i)
        if (edge_of(i, j) == Edge::kInterior) interior = s.xx[std::size_t(j * kColumns + i)];
    for (int j = 0; j < kRows; ++j)
      for (int i = 0; i < kColumns; ++i) {
        const double r = s.xx[std::size_t(j * kColumns + i)] / interior;
        auto [it, fresh] = range.try_emplace(edge_of(i, j), r, r);
        it->second = {std::min(it->second.first, r), std::max(it->second.second, r)};
      }
    std::printf("%s: sxx / interior sxx: centre on the side %.4f..%.4f, recessed %.4f..%.4f, free edge %.4f..%.4f\n",
                tbc::particle_volume_name(v), range[Edge::kOnSide].first, range[Edge::kOnSide].second,
                range[Edge::kRecessed].first, range[Edge::kRecessed].second, range[Edge::kFree].first,
                range[Edge::kFree].second);
    if (v == tbc::ParticleVolume::kLaguerreCell) {
      // Centre on the side (where a load or support at the centres ends the body): half a
      // hexagon and half the bonds' virial: the interior stress.
      EXPECT_NEAR(range[Edge::kOnSide].first, 1.0, 1e-12);
      EXPECT_NEAR(range[Edge::kOnSide].second, 1.0, 1e-12);
      // One radius inside the side (a disc touching a loaded wall): a whole hexagon, one of the
      // two horizontal bonds: it reads low (the loaded-edge deficit a geometric area cannot mend).
      EXPECT_LT(range[Edge::kRecessed].second, 0.7);
      // Free edge along the strain: the cell reaches the discs' outer side, (sqrt(3) + 2) r^2,
      // and the edge's horizontal bonds carry their full share.
      EXPECT_GT(range[Edge::kFree].first, 0.8);
      EXPECT_LT(range[Edge::kFree].second, 1.2);
    }
  }
}

}  // namespace

namespace {

// A random close packing with walls (1000 discs, as the creep bars): the cells tile the box but
// for the bits of corners and gaps farther than r + r_mean from every centre, and the interior's
// disc area over its cell area is the packing's bulk fraction (Delaunay triangles away from the
// edges), above the global one that pi r^2 / phi uses.
TEST(ParticleVolume, LaguerreCellsOfARandomPackingTileItsBox) {
  tbc::PackOptions opt;
  opt.rcp.particles = 1000;
  opt.rcp.seed = 3;
  const tbc::Packing pk = tbc::make_packing(*tbc::make_rectangle_domain(1e-5, 6.67e-6), opt);
  const tbc::Lattice lat = tbc::build_lattice(pk, {{tbc::kBondCoat, {1e11, 0.5, 1000}}});
  const std::vector<double> omega = tbc::particle_volumes(lat, tbc::ParticleVolume::kLaguerreCell);
  double sum = 0, discs = 0, cells = 0;
  const double m = 3 * lat.mean_radius;
  for (std::size_t p = 0; p < lat.particles(); ++p) {
    sum += omega[p];
    if (lat.x0[p] > lat.x_min + m && lat.x0[p] < lat.x_max - m && lat.y0[p] > lat.y_min + m && lat.y0[p] < lat.y_max - m)
      discs += std::numbers::pi * lat.radius[p] * lat.radius[p], cells += omega[p];
  }
  const double box = (lat.x_max - lat.x_min) * (lat.y_max - lat.y_min);
  std::printf("sum Omega / box %.8f; interior disc / cell area %.5f, bulk fraction %.5f, global %.5f\n", sum / box,
              discs / cells, pk.quality.bulk_packing_fraction, pk.quality.packing_fraction);
  EXPECT_NEAR(sum / box, 1.0, 1e-3);
  EXPECT_NEAR(discs / cells, pk.quality.bulk_packing_fraction, 1e-3);  // measured 4e-4: triangles vs cells
  EXPECT_GT(discs / cells, pk.quality.packing_fraction);
}

}  // namespace
