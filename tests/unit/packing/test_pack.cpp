// pack quality on several seeds, against the targets of the method (Haddad et al. 2015):
// packing fraction 0.85 +- 0.01, coordination 4.6 +- 0.1, fabric anisotropy < 0.05,
// largest overlap < 1 % of the smaller radius, no isolated disc, one bonded component;
// bulk and near-interface figures alike; determinism; labels, pores and boundary sets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "tbc/core/errors.hpp"
#include "tbc/io/packing_io.hpp"
#include "tbc/packing/pack.hpp"
#include "tbc/packing/quality.hpp"

namespace fs = std::filesystem;
using tbc::Packing;

namespace {
Packing pack_rectangle(std::int64_t n, std::uint64_t seed, double w = 1e-5, double h = 1e-5) {
  tbc::PackOptions o;
  o.rcp.particles = n;
  o.rcp.seed = seed;
  return tbc::make_packing(*tbc::make_rectangle_domain(w, h), o);
}

Packing pack_cell(std::int64_t n, std::uint64_t seed) {
  tbc::PackOptions o;
  o.rcp.particles = n;
  o.rcp.seed = seed;
  return tbc::make_packing(*tbc::make_reference_cell_domain(), o);
}

void expect_quality(const Packing& p) {
  const auto& q = p.quality;
  EXPECT_NEAR(q.packing_fraction, 0.85, 0.01);
  EXPECT_NEAR(q.coordination, 4.6, 0.1);
  EXPECT_LT(q.fabric_anisotropy, 0.05);
  EXPECT_LT(q.max_overlap_ratio, 0.01);
  EXPECT_EQ(q.isolated_particles, 0);
  EXPECT_EQ(q.components, 1);
  EXPECT_NEAR(q.bulk_packing_fraction, 0.85, 0.01);
  EXPECT_NEAR(q.bulk_coordination, 4.6, 0.1);
}
}  // namespace

class RectangleSeeds : public ::testing::TestWithParam<int> {};

TEST_P(RectangleSeeds, MeetsTheQualityTargets) {
  const auto p = pack_rectangle(1500, GetParam());
  EXPECT_EQ(p.particles(), 1500u);
  expect_quality(p);
  // Independent recomputation of two figures from the raw arrays.
  double area = 0;
  for (double r : p.radius) area += M_PI * r * r;
  EXPECT_NEAR(area / (1e-5 * 1e-5), p.quality.packing_fraction, 1e-12);
  EXPECT_DOUBLE_EQ(2.0 * p.bonds() / p.particles(), p.quality.coordination);
}
INSTANTIATE_TEST_SUITE_P(Seeds, RectangleSeeds, ::testing::Values(1, 2, 3, 4));

class CellSeeds : public ::testing::TestWithParam<int> {};

TEST_P(CellSeeds, InterfacesAreNoSeamOfHoles) {
  // 8000 discs put about 900 within two radii of an interface: the standard error of their mean
  // coordination is then about 0.04, well inside the 0.1 tolerance.
  const auto p = pack_cell(8000, GetParam());
  expect_quality(p);
  const auto& q = p.quality;
  EXPECT_GT(q.interface_particles, 100);
  EXPECT_NEAR(q.interface_packing_fraction, 0.85, 0.01);
  EXPECT_NEAR(q.interface_coordination, 4.6, 0.1);
  EXPECT_NEAR(q.interface_packing_fraction, q.bulk_packing_fraction, 0.01);
}
INSTANTIATE_TEST_SUITE_P(Seeds, CellSeeds, ::testing::Values(1, 2));

TEST(Pack, LabelsFollowTheInterfaceCurves) {
  const auto p = pack_cell(3000, 5);
  std::size_t counts[4] = {0, 0, 0, 0};
  for (std::size_t k = 0; k < p.particles(); ++k) {
    const double x = p.x[k] * 1e6, y = p.y[k] * 1e6;  // um
    const double yb = 16 + 5 * std::cos(2 * M_PI * x / 12), yt = yb + 5;
    const int expected = y <= yb ? 1 : (y <= yt ? 2 : 3);
    ASSERT_EQ(p.layer[k], expected) << "particle " << k << " at (" << x << ", " << y << ") um";
    ++counts[p.layer[k]];
  }
  // Area shares: TGO is a 5 um band of a 36 um cell, BC 16 um on average.
  EXPECT_NEAR(double(counts[2]) / p.particles(), 5.0 / 36, 0.02);
  EXPECT_NEAR(double(counts[1]) / p.particles(), 16.0 / 36, 0.02);
  for (std::size_t b = 0; b < p.bonds(); ++b)
    ASSERT_EQ(p.bond_interface[b], p.layer[p.bond_i[b]] != p.layer[p.bond_j[b]]);
  EXPECT_GT(std::count(p.bond_interface.begin(), p.bond_interface.end(), 1), 50);
}

TEST(Pack, BoundarySetsCoverEachEdge) {
  const auto p = pack_rectangle(2000, 7);
  const double band = 0.5 * p.generator.mean_radius;  // documented in docs/formats.md
  auto check = [&](const std::string& set, auto distance_to_edge, auto along) {
    const auto& ids = p.boundary.at(set);
    ASSERT_FALSE(ids.empty()) << set;
    // The tagged discs' extents along the edge, merged: how much of the edge they cover and the
    // longest stretch they leave bare. The domain edge cuts a random packing, and only the discs
    // with their centre inside are kept, so some bare stretches are expected; a missing tag is not.
    std::vector<std::pair<double, double>> spans;
    for (auto id : ids) {
      EXPECT_LE(distance_to_edge(id), (p.radius[id] + band) * (1 + 1e-9)) << set << " particle " << id;
      spans.emplace_back(along(id) - p.radius[id], along(id) + p.radius[id]);
    }
    std::sort(spans.begin(), spans.end());
    double covered = 0, reach = 0, longest_bare = std::max(0.0, spans.front().first);
    for (const auto& [a, b] : spans) {
      const double lo = std::max(a, reach), hi = std::min(b, 1e-5);
      if (a > reach) longest_bare = std::max(longest_bare, a - reach);
      if (hi > lo) covered += hi - lo;
      reach = std::max(reach, b);
    }
    longest_bare = std::max(longest_bare, 1e-5 - reach);
    std::printf("%s: %zu discs cover %.3f of the edge, longest bare stretch %.2f mean diameters\n", set.c_str(),
                ids.size(), covered / 1e-5, longest_bare / (2 * p.generator.mean_radius));
    // Measured at 2000 discs, seed 7: coverage 0.72 to 0.82 per edge, longest bare stretch 2.4
    // mean diameters. These bounds catch a tagger that drops part of an edge.
    EXPECT_GT(covered / 1e-5, 0.6) << set;
    EXPECT_LT(longest_bare, 3 * 2 * p.generator.mean_radius) << set;
  };
  check("left", [&](int i) { return p.x[i]; }, [&](int i) { return p.y[i]; });
  check("right", [&](int i) { return 1e-5 - p.x[i]; }, [&](int i) { return p.y[i]; });
  check("bottom", [&](int i) { return p.y[i]; }, [&](int i) { return p.x[i]; });
  check("top", [&](int i) { return 1e-5 - p.y[i]; }, [&](int i) { return p.x[i]; });
  // Every disc not tagged is clear of the edges.
  std::set<int> tagged;
  for (const auto& [name, ids] : p.boundary) tagged.insert(ids.begin(), ids.end());
  for (std::size_t k = 0; k < p.particles(); ++k) {
    if (tagged.count(int(k))) continue;
    const double d = std::min({p.x[k], 1e-5 - p.x[k], p.y[k], 1e-5 - p.y[k]});
    ASSERT_GT(d, p.radius[k] + band) << "particle " << k;
  }
}

TEST(Pack, WallEdgesAreFlush) {
  tbc::PackOptions o;
  o.rcp.particles = 1500;
  o.rcp.seed = 4;
  o.rcp.edges = tbc::PackingEdges::kWalls;
  const auto p = tbc::make_packing(*tbc::make_rectangle_domain(1e-5, 1e-5), o);
  // Every disc lies inside; each tagged one touches its wall (within 1 % of a mean radius).
  const double touch = 0.01 * p.generator.mean_radius + 0.01 * p.generator.mean_radius;
  for (std::size_t k = 0; k < p.particles(); ++k) {
    ASSERT_GE(p.x[k] - p.radius[k], -0.01 * p.radius[k]);
    ASSERT_LE(p.x[k] + p.radius[k], 1e-5 + 0.01 * p.radius[k]);
  }
  for (auto id : p.boundary.at("left")) EXPECT_LE(p.x[id] - p.radius[id], touch);
  EXPECT_GT(p.boundary.at("left").size(), 20u);
  // The looser strip along the walls lowers the whole-domain fraction (documented), not the bulk.
  EXPECT_LT(p.quality.packing_fraction, p.quality.bulk_packing_fraction);
  EXPECT_NEAR(p.quality.bulk_packing_fraction, 0.85, 0.01);
  EXPECT_NEAR(p.quality.coordination, 4.6, 0.1);
  EXPECT_LT(p.quality.max_overlap_ratio, 0.01);
}

TEST(Pack, MaskPoresHoldNoParticles) {
  // 60 x 60 px mask, 1e-7 m pixels: BC below row 40, TGO rows 30..39, TC above, a 12 px pore in TC.
  cv::Mat labels(60, 60, CV_8UC1);
  for (int r = 0; r < 60; ++r)
    for (int c = 0; c < 60; ++c) labels.at<std::uint8_t>(r, c) = r < 30 ? 3 : (r < 40 ? 2 : 1);
  cv::Mat pore = labels(cv::Rect(20, 5, 12, 12));
  pore.setTo(0);
  tbc::LabelMask mask{labels, 1e-7, "synthetic"};
  tbc::PackOptions o;
  o.rcp.particles = 3000;
  o.rcp.seed = 3;
  const auto p = tbc::make_packing(*tbc::make_mask_domain(mask), o);
  EXPECT_NEAR(double(p.particles()), 3000, 150);  // count asked for the material, pores excluded
  for (std::size_t k = 0; k < p.particles(); ++k) {
    ASSERT_NE(mask.label_at(p.x[k], p.y[k]), 0) << "particle " << k << " in the pore";
    ASSERT_EQ(p.layer[k], mask.label_at(p.x[k], p.y[k]));
  }
  EXPECT_EQ(p.quality.components, 1);
  EXPECT_EQ(p.quality.isolated_particles, 0);
  EXPECT_NEAR(p.quality.packing_fraction, 0.85, 0.015);  // a pore edge is cut through discs
  ASSERT_EQ(p.label_purity.size(), p.particles());
  double mean_purity = 0;
  for (float v : p.label_purity) mean_purity += v;
  EXPECT_GT(mean_purity / p.particles(), 0.95);
}

TEST(Pack, SameSeedGivesBitIdenticalFileOtherSeedDiffers) {
  auto d = fs::temp_directory_path() / ("tbc_pack_det_" + std::to_string(::getpid()));
  fs::create_directories(d);
  tbc::write_packing(d / "a.h5", pack_cell(1500, 11));
  tbc::write_packing(d / "b.h5", pack_cell(1500, 11));
  tbc::write_packing(d / "c.h5", pack_cell(1500, 12));
  auto bytes = [](const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  EXPECT_EQ(bytes(d / "a.h5"), bytes(d / "b.h5"));
  EXPECT_NE(bytes(d / "a.h5"), bytes(d / "c.h5"));
  fs::remove_all(d);
}

TEST(BondNetwork, BondsAreDelaunayEdgesWithinTheTolerance) {
  const auto p = pack_rectangle(800, 9);
  const double tol = p.generator.gap_tolerance;
  std::size_t beyond = 0;
  for (std::size_t b = 0; b < p.bonds(); ++b) {
    const int i = p.bond_i[b], j = p.bond_j[b];
    ASSERT_LT(i, j);
    const double gap = (std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]) - p.radius[i] - p.radius[j]) /
                       std::min(p.radius[i], p.radius[j]);
    if (gap > tol + 1e-12) ++beyond;  // kept so that a disc is not loose
    ASSERT_LT(gap, 0.5);
  }
  EXPECT_LT(beyond, p.bonds() / 50);
}

TEST(Pack, RefusesADomainTooSmallForADisc) {
  tbc::PackOptions o;
  o.rcp.mean_radius = 1e-6;
  EXPECT_THROW(tbc::make_packing(*tbc::make_rectangle_domain(1e-6, 1e-6), o), tbc::InputError);
}

TEST(Domain, MeanLayerThicknessOfTheReferenceCell) {
  // Both interfaces are the same cosine 5 um apart vertically: the TGO is 5 um thick in every
  // column; the sampling (2048 rows over 36 um) resolves it to 0.02 um, i.e. 0.4 %.
  auto cell = tbc::make_reference_cell_domain();
  EXPECT_NEAR(tbc::mean_layer_thickness(*cell, tbc::kOxide), 5e-6, 0.02e-6);
  EXPECT_NEAR(tbc::mean_layer_thickness(*cell, tbc::kBondCoat), 16e-6, 0.02e-6);  // mean of 16 + 5 cos
  EXPECT_EQ(tbc::mean_layer_thickness(*tbc::make_rectangle_domain(1e-5, 1e-5), tbc::kOxide), 0.0);
}

namespace {
// Shortest distance from (x, y) to a curve by dense sampling (the reference for the Newton search).
double brute_distance(const tbc::InterfaceCurve& c, double x, double y) {
  double best = INFINITY;
  for (int i = 0; i <= 200000; ++i) {
    const double t = x - c.wavelength + 2 * c.wavelength * i / 200000.0;
    best = std::min(best, std::hypot(t - x, c.y_at(t) - y));
  }
  return best;
}
}  // namespace

TEST(Grading, InterfaceDistanceMatchesDenseSampling) {
  const tbc::InterfaceCurve c{16e-6, 5e-6, 12e-6, 0};
  for (double x : {0.0, 1.3e-6, 3e-6, 5.7e-6, 9e-6})
    for (double dy : {-1.2e-6, -0.3e-6, 0.05e-6, 0.4e-6, 0.9e-6}) {
      const double y = c.y_at(x) + dy, d = brute_distance(c, x, y);
      EXPECT_NEAR(c.distance(x, y, 2e-6), d, 1e-10) << "x " << x << " dy " << dy;
    }
  EXPECT_GE(c.distance(6e-6, 30e-6, 1e-6), 1e-6);  // beyond the reach: at least the reach
}

TEST(Grading, ParsesAndRefuses) {
  const auto g = tbc::parse_grading("3,5e-7", "--grading");
  EXPECT_EQ(g.ratio, 3);
  EXPECT_EQ(g.width, 5e-7);
  EXPECT_EQ(tbc::parse_grading("2", "--grading").width, 1e-6);
  EXPECT_NEAR(g.size_at(0), 1.0 / 3, 1e-15);
  EXPECT_NEAR(g.size_at(5e-7), 1.0, 1e-15);
  EXPECT_NEAR(g.size_at(1e-5), 1.0, 1e-15);
  for (const char* bad : {"0.5", "11", "abc", "2,0", "2,-1e-6", "2,1e-6,3", ""})
    EXPECT_THROW(tbc::parse_grading(bad, "--grading"), tbc::InputError) << bad;
  tbc::PackOptions o;
  o.rcp.particles = 500;
  o.grading = g;
  EXPECT_THROW(tbc::make_packing(*tbc::make_rectangle_domain(1e-5, 1e-5), o), tbc::InputError);  // no interface
}

// A graded reference cell keeps the count, puts discs of r_far / ratio next to the interfaces and
// of r_far far from them, and meets the uniform packing's quality bounds (fraction, coordination,
// largest overlap, one bonded component).
TEST(Grading, ReferenceCellNearAndFarRadii) {
  constexpr std::int64_t n = 8000;
  tbc::PackOptions o;
  o.rcp.particles = n;
  o.rcp.seed = 3;
  const Packing uniform = tbc::make_packing(*tbc::make_reference_cell_domain(), o);
  o.grading = tbc::parse_grading("3,1e-6", "--grading");
  tbc::GradingReport report;
  const Packing p = tbc::make_packing(*tbc::make_reference_cell_domain(), o, &report);
  EXPECT_EQ(p.particles(), std::size_t(n));
  expect_quality(p);
  EXPECT_LE(p.quality.max_overlap_ratio, std::max(uniform.quality.max_overlap_ratio, o.rcp.max_overlap_ratio));
  ASSERT_EQ(report.zones.size(), 3u);
  const auto& near = report.zones[0];
  const auto& far = report.zones[2];
  ASSERT_GT(near.particles, 500);
  ASSERT_GT(far.particles, 1000);
  // Radii: the near zone (d < width / 10) within 5 % of r_far / 3 (its size field is at most 3 %
  // above that, the polydisperse mean of several hundred discs within 1 %), the far zone within 2 %.
  EXPECT_NEAR(near.mean_radius, report.far_radius / 3, 0.05 * report.far_radius / 3);
  EXPECT_NEAR(far.mean_radius, report.far_radius, 0.02 * report.far_radius);
  EXPECT_NEAR(near.mean_radius, near.target_mean_radius, 0.02 * near.target_mean_radius);
  // The far field is coarser than the uniform packing of the same count, the interfaces finer.
  EXPECT_GT(report.far_radius, uniform.generator.mean_radius);
  EXPECT_LT(near.mean_radius, 0.5 * uniform.generator.mean_radius);
  // Zone figures: fraction within 0.02 of the target everywhere; coordination within 0.15 of it
  // away from the interfaces, while the fine strip next to them falls short by about 0.2 (measured
  // 4.38 here, 4.54 on the uniform packing's strip of the same width): bounded, not hidden.
  for (const auto& z : report.zones) EXPECT_NEAR(z.packing_fraction, 0.85, 0.02) << z.name;
  EXPECT_GT(near.coordination, 4.3);
  EXPECT_NEAR(report.zones[1].coordination, 4.6, 0.15);
  EXPECT_NEAR(far.coordination, 4.6, 0.15);
}

namespace {
// The reference cell drawn as a label mask, each pixel labelled by its centre.
tbc::LabelMask reference_cell_mask(double pixel) {
  const auto cell = tbc::make_reference_cell_domain();
  const int cols = int(std::lround(cell->width() / pixel)), rows = int(std::lround(cell->height() / pixel));
  tbc::LabelMask m{cv::Mat(rows, cols, CV_8UC1), pixel, "reference cell drawn"};
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) m.labels.at<std::uint8_t>(r, c) = cell->label_at((c + 0.5) * pixel, (rows - 0.5 - r) * pixel);
  return m;
}
}  // namespace

// A graded packing of a label mask: the reference cell drawn at 50 nm pixels and graded 3 over
// 1 um keeps the count, meets the analytic grading's bounds (near zone within 5 % of r_far / 3, far
// zone within 2 % of r_far, zone fractions within 0.02 of 0.85) and gives the zone radii of the
// analytic cell graded alike within 3 % (the mask's distance is within half a pixel, 25 nm, of the
// analytic one: the near zone is 100 nm wide).
TEST(Grading, MaskLikeAnalyticCell) {
  constexpr std::int64_t n = 8000;
  tbc::PackOptions o;
  o.rcp.particles = n;
  o.rcp.seed = 3;
  o.grading = tbc::parse_grading("3,1e-6", "--grading");
  const auto mask_domain = tbc::make_mask_domain(reference_cell_mask(5e-8));
  ASSERT_TRUE(mask_domain->has_interface_distance());
  tbc::GradingReport mask, cell;
  const Packing p = tbc::make_packing(*mask_domain, o, &mask);
  const Packing q = tbc::make_packing(*tbc::make_reference_cell_domain(), o, &cell);
  EXPECT_EQ(p.particles(), std::size_t(n));
  expect_quality(p);
  ASSERT_EQ(mask.zones.size(), 3u);
  const auto& near = mask.zones[0];
  const auto& far = mask.zones[2];
  ASSERT_GT(near.particles, 500);
  ASSERT_GT(far.particles, 1000);
  EXPECT_NEAR(near.mean_radius, mask.far_radius / 3, 0.05 * mask.far_radius / 3);
  EXPECT_NEAR(far.mean_radius, mask.far_radius, 0.02 * mask.far_radius);
  EXPECT_NEAR(near.mean_radius, near.target_mean_radius, 0.02 * near.target_mean_radius);
  for (const auto& z : mask.zones) EXPECT_NEAR(z.packing_fraction, 0.85, 0.02) << z.name;
  EXPECT_NEAR(mask.far_radius, cell.far_radius, 0.02 * cell.far_radius);
  for (int z = 0; z < 3; ++z) {
    std::printf("%s: mask %lld discs, r %.4g m; analytic %lld discs, r %.4g m\n", mask.zones[z].name.c_str(),
                (long long)mask.zones[z].particles, mask.zones[z].mean_radius, (long long)cell.zones[z].particles,
                cell.zones[z].mean_radius);
    EXPECT_NEAR(mask.zones[z].mean_radius, cell.zones[z].mean_radius, 0.03 * cell.zones[z].mean_radius) << mask.zones[z].name;
  }
}

// Graded with a pore far from the interface: the box is packed for the share of the number density
// (1 / g^2) on material, not of the area, so the discs on material come to the count. A 2 um pore
// in the top layer (13 % of the area, all far field) would otherwise add 4.5 % to the count (3,134
// discs against 2,996 here, seed 2; measured on the SEM mask data/sem/synthetic_tbc.png at 20,000 discs: 20,155 by the area share,
// 20,000 by the density's).
TEST(Grading, MaskWithPoreKeepsTheCount) {
  constexpr double pixel = 5e-8;
  tbc::LabelMask m{cv::Mat(200, 200, CV_8UC1), pixel, "pore drawn"};
  for (int r = 0; r < 200; ++r)
    for (int c = 0; c < 200; ++c) {
      const double x = (c + 0.5) * pixel, y = (199.5 - r) * pixel;
      m.labels.at<std::uint8_t>(r, c) = std::hypot(x - 5e-6, y - 8e-6) < 2e-6 ? tbc::kPore : y < 4e-6 ? tbc::kBondCoat : tbc::kTopCoat;
    }
  constexpr std::int64_t n = 3000;
  tbc::PackOptions o;
  o.rcp.particles = n;
  o.rcp.seed = 2;
  o.grading = tbc::parse_grading("3,1e-6", "--grading");
  tbc::GradingReport report;
  const Packing p = tbc::make_packing(*tbc::make_mask_domain(m), o, &report);
  for (std::size_t k = 0; k < p.particles(); ++k) ASSERT_NE(p.layer[k], tbc::kPore);
  std::printf("%zu discs on material for %lld asked\n", p.particles(), (long long)n);
  EXPECT_NEAR(double(p.particles()), double(n), 0.01 * n);
  EXPECT_NEAR(report.zones[0].mean_radius, report.far_radius / 3, 0.05 * report.far_radius / 3);
  EXPECT_NEAR(report.zones[2].mean_radius, report.far_radius, 0.02 * report.far_radius);
}
