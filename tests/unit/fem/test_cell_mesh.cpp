// The structured mesh of the reference cell: nodes on the interface curves, the mapping
// x by eta in [0, 1] between the bounding curves, element orientation, probe location.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "tbc/core/errors.hpp"
#include "tbc/fem/cell_mesh.hpp"
#include "tbc/fem/probes.hpp"

namespace {

using tbc::fem::CellMesh;
using tbc::fem::ElementKind;

TEST(FemCellMesh, MappingBetweenInterfaceCurves) {
  const auto g = tbc::fem::reference_cell_geometry();
  const double um = 1e-6;
  // y_b(x) = 16 + 5 cos(2 pi x / 12) um; y_t = y_b + 5 um (hand values; 1e-12 relative is rounding).
  EXPECT_NEAR(g.y_hi(0, 0.0), 21 * um, 21 * um * 1e-12);
  EXPECT_NEAR(g.y_hi(0, 6 * um), 11 * um, 11 * um * 1e-12);
  EXPECT_NEAR(g.y_hi(1, 3 * um), 21 * um, 21 * um * 1e-12);  // cos(pi/2) = 0: 16 + 5
  EXPECT_NEAR(g.map_y(1, 6 * um, 0.5), 13.5 * um, 13.5 * um * 1e-12);  // P4: mid-TGO at the valley
  EXPECT_NEAR(g.map_y(2, 0.0, 1.0), 36 * um, 36 * um * 1e-12);
  EXPECT_NEAR(g.eta_of(0, 0.0, 20.7 * um), 20.7 / 21.0, 1e-12);
  // The probes lie in their layers: P1, P2 BC; P3, P4 TGO; P5, P6 TC.
  const std::map<std::string, std::size_t> layer = {{"P1", 0}, {"P2", 0}, {"P3", 1}, {"P4", 1}, {"P5", 2}, {"P6", 2}};
  for (const auto& p : tbc::fem::reference_probes()) EXPECT_EQ(g.layer_at(p.x, p.y), layer.at(p.name)) << p.name;
  EXPECT_THROW(g.layer_at(13 * um, 1 * um), tbc::InputError);
}

TEST(FemCellMesh, NodesOnTheCurvesAndPositiveElements) {
  const auto g = tbc::fem::reference_cell_geometry();
  for (ElementKind kind : {ElementKind::kQuad8Reduced, ElementKind::kQuad4}) {
    const CellMesh m = tbc::fem::build_cell_mesh(g, 1e-6, kind);
    ASSERT_EQ(m.nx, 12);
    ASSERT_EQ(m.rows, (std::vector<int>{16, 5, 15}));  // ceil(mean thickness / 1 um)
    EXPECT_EQ(m.elements.size(), std::size_t(12 * 36));
    // Node count: quad8 without centre nodes = (2nx+1)(2ny+1) - nx*ny; quad4 = (nx+1)(ny+1).
    const std::size_t ny = 36, nx = 12;
    EXPECT_EQ(m.nodes.size(), kind == ElementKind::kQuad4 ? (nx + 1) * (ny + 1) : (2 * nx + 1) * (2 * ny + 1) - nx * ny);
    std::map<int, const CellMesh::Node*> by_id;
    for (const auto& n : m.nodes) by_id[n.id] = &n;
    for (const auto& e : m.elements) {
      ASSERT_EQ(int(e.nodes.size()), tbc::fem::nodes_per_element(kind));
      // Counter-clockwise corners: positive shoelace area.
      double area = 0;
      for (int i = 0; i < 4; ++i) {
        const auto* a = by_id.at(e.nodes[std::size_t(i)]);
        const auto* b = by_id.at(e.nodes[std::size_t((i + 1) % 4)]);
        area += a->x * b->y - b->x * a->y;
      }
      EXPECT_GT(area, 0.0) << "element " << e.id;
      // The bottom corners of the first row of a layer lie on its lower curve (1e-12 of the height).
      if (e.ieta == 0)
        for (int i = 0; i < 2; ++i) {
          const auto* n = by_id.at(e.nodes[std::size_t(i)]);
          EXPECT_NEAR(n->y, g.y_lo(std::size_t(e.layer), n->x), 36e-6 * 1e-12);
        }
    }
    // Edge sets: the bottom at y = 0, the top at y = H, the right at x = W.
    for (int id : m.bottom) EXPECT_EQ(by_id.at(id)->y, 0.0);
    for (int id : m.top) EXPECT_EQ(by_id.at(id)->y, g.height);
    for (int id : m.right) EXPECT_EQ(by_id.at(id)->x, g.width);
    EXPECT_EQ(m.right.size(), m.left.size());
  }
}

TEST(FemCellMesh, ProbeElementsHoldTheProbe) {
  const auto g = tbc::fem::reference_cell_geometry();
  const CellMesh m = tbc::fem::build_cell_mesh(g, 1e-6, ElementKind::kQuad8Reduced);
  for (const auto& p : tbc::fem::reference_probes()) {
    const std::size_t k = g.layer_at(p.x, p.y);
    const auto ids = m.elements_at(g, k, p.x, p.y);
    ASSERT_FALSE(ids.empty()) << p.name;
    // x = 6 um is a column boundary (nx even): the valley probes touch two columns.
    EXPECT_EQ(ids.size(), p.x == 0 ? 1u : 2u) << p.name;
    for (int id : ids) {
      const auto& e = m.elements[std::size_t(id - 1)];
      EXPECT_EQ(e.layer, int(k));
      const double eta = g.eta_of(k, p.x, p.y);
      EXPECT_GE(eta, double(e.ieta) / m.rows[k] - 1e-9);
      EXPECT_LE(eta, double(e.ieta + 1) / m.rows[k] + 1e-9);
    }
  }
}

TEST(FemCellMesh, GradedRowsKeepTheCurvesAndFindTheProbes) {
  // graded_eta: fixed ends and middle, monotone, first row (1 - beta) of the mean (hand values).
  EXPECT_DOUBLE_EQ(tbc::fem::graded_eta(0.0, 0.75), 0.0);
  EXPECT_NEAR(tbc::fem::graded_eta(1.0, 0.75), 1.0, 1e-15);
  EXPECT_NEAR(tbc::fem::graded_eta(0.5, 0.75), 0.5, 1e-15);
  for (int i = 0; i < 100; ++i) EXPECT_LT(tbc::fem::graded_eta(i / 100.0, 0.75), tbc::fem::graded_eta((i + 1) / 100.0, 0.75));
  // Taylor at 0: (1 - beta) s + beta (2 pi)^2 s^3 / 6, so the first of 100 rows is ~0.25 / 100;
  // the next term, beta (2 pi)^4 s^5 / 120, is 1e-11 here (tolerance 1e-9).
  const double s = 0.01, tp2 = 4 * std::numbers::pi * std::numbers::pi;
  EXPECT_NEAR(tbc::fem::graded_eta(s, 0.75), 0.25 * s + 0.75 * tp2 * s * s * s / 6, 1e-9);
  const auto g = tbc::fem::reference_cell_geometry();
  const CellMesh m = tbc::fem::build_cell_mesh(g, 1e-6, ElementKind::kQuad8Reduced, 0.75);
  std::map<int, const CellMesh::Node*> by_id;
  for (const auto& n : m.nodes) by_id[n.id] = &n;
  for (const auto& e : m.elements)
    if (e.ieta == 0)
      for (int i = 0; i < 2; ++i) {
        const auto* n = by_id.at(e.nodes[std::size_t(i)]);
        EXPECT_NEAR(n->y, g.y_lo(std::size_t(e.layer), n->x), 36e-6 * 1e-12);
      }
  for (const auto& p : tbc::fem::reference_probes()) {
    const std::size_t k = g.layer_at(p.x, p.y);
    const auto ids = m.elements_at(g, k, p.x, p.y);
    ASSERT_FALSE(ids.empty()) << p.name;
    for (int id : ids) {
      const auto& e = m.elements[std::size_t(id - 1)];
      const double eta = g.eta_of(k, p.x, p.y);
      EXPECT_GE(eta, tbc::fem::graded_eta(double(e.ieta) / m.rows[k], 0.75) - 1e-9) << p.name;
      EXPECT_LE(eta, tbc::fem::graded_eta(double(e.ieta + 1) / m.rows[k], 0.75) + 1e-9) << p.name;
    }
  }
  EXPECT_THROW(tbc::fem::build_cell_mesh(g, 1e-6, ElementKind::kQuad8, 1.0), tbc::InputError);
}

TEST(FemCellMesh, RefusesBadSizesAndGeometry) {
  const auto g = tbc::fem::reference_cell_geometry();
  EXPECT_THROW(tbc::fem::build_cell_mesh(g, 0.0, ElementKind::kQuad8), tbc::InputError);
  EXPECT_THROW(tbc::fem::build_cell_mesh(g, -1e-6, ElementKind::kQuad8), tbc::InputError);
  auto crossing = g;
  crossing.curves[1].y0 = 15e-6;  // TGO/TC below BC/TGO
  EXPECT_THROW(crossing.validate(), tbc::InputError);
}

TEST(FemProbes, ParseProbeLists) {
  const auto p = tbc::fem::parse_probes("reference,FBC:6e-6:2e-6", "--probes");
  ASSERT_EQ(p.size(), 7u);
  EXPECT_EQ(p[0].name, "P1");
  EXPECT_DOUBLE_EQ(p[0].y, 20.7e-6);
  EXPECT_EQ(p[6].name, "FBC");
  EXPECT_DOUBLE_EQ(p[6].x, 6e-6);
  EXPECT_THROW(tbc::fem::parse_probes("P1:0", "--probes"), tbc::InputError);
  EXPECT_THROW(tbc::fem::parse_probes("P1:0:x", "--probes"), tbc::InputError);
  EXPECT_THROW(tbc::fem::parse_probes("reference,P1:0:1e-6", "--probes"), tbc::InputError);  // P1 twice
}

}  // namespace
