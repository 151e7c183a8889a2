// Structured mesh of the layered cell, mapped between the interface curves (cell_mesh.hpp).
// Nodes live on one global grid of columns c and rows r; layer k owns rows [R_k, R_k + m n_k]
// (m = 2 for 8-node elements, 1 for 4-node ones) and shares its first and last row with the
// layers below and above. The centre nodes of 8-node elements are not created (serendipity).
#include "tbc/fem/cell_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "tbc/core/errors.hpp"

namespace tbc::fem {

double CosineCurve::y_at(double x) const {
  return y0 + amplitude * std::cos(2 * std::numbers::pi * x / wavelength + phase);
}

// ---
double CellGeometry::y_lo(std::size_t k, double x) const { return k == 0 ? 0.0 : curves[k - 1].y_at(x); }
double CellGeometry::y_hi(std::size_t k, double x) const { return k == curves.size() ? height : curves[k].y_at(x); }
double CellGeometry::map_y(std::size_t k, double x, double eta) const {
  const double lo = y_lo(k, x);
  return lo + eta * (y_hi(k, x) - lo);
}
double CellGeometry::eta_of(std::size_t k, double x, double y) const {
  const double lo = y_lo(k, x);
  return (y - lo) / (y_hi(k, x) - lo);
}

// ---
std::size_t CellGeometry::layer_at(double x, double y) const {
  if (!(x >= 0 && x <= width && y >= 0 && y <= height)) {
    std::ostringstream m;
    m << "point (" << x << ", " << y << ") m lies outside the cell [0, " << width << "] x [0, " << height << "] m";
    throw InputError(m.str());
  }
  for (std::size_t k = 0; k < labels.size(); ++k)
    if (y <= y_hi(k, x)) return k;
  return labels.size() - 1;
}

// ---
void CellGeometry::validate() const {
  if (!(width > 0 && height > 0)) throw InputError("cell: width and height must be > 0 (m)");
  if (labels.size() != curves.size() + 1) throw InputError("cell: need one more layer label than interface curves");
  // The layers must keep a positive thickness everywhere (checked on 1000 points, both ends included).
  for (int i = 0; i <= 1000; ++i) {
    const double x = width * i / 1000.0;
    for (std::size_t k = 0; k < labels.size(); ++k)
      if (!(y_hi(k, x) > y_lo(k, x))) {
        std::ostringstream m;
        m << "cell: layer " << k << " (label " << labels[k] << ") has no thickness at x = " << x
          << " m (interface curves cross, touch or leave [0, height])";
        throw InputError(m.str());
      }
  }
}

// ---
CellGeometry reference_cell_geometry() {
  const double um = 1e-6;
  CellGeometry g;
  g.width = 12 * um;
  g.height = 36 * um;
  g.curves = {{16 * um, 5 * um, 12 * um, 0}, {21 * um, 5 * um, 12 * um, 0}};
  g.labels = {1, 2, 3};
  return g;
}

int nodes_per_element(ElementKind kind) { return kind == ElementKind::kQuad4 ? 4 : 8; }

// ---
double graded_eta(double s, double beta) { return s - beta / (2 * std::numbers::pi) * std::sin(2 * std::numbers::pi * s); }

// ---
CellMesh build_cell_mesh(const CellGeometry& g, double element_size, ElementKind kind, double grading) {
  g.validate();
  if (!(element_size > 0) || !std::isfinite(element_size))
    throw InputError("--element-size: expected a positive length in metres");
  if (!(grading >= 0 && grading < 1)) throw InputError("--grading: expected a value in [0, 1)");
  CellMesh mesh;
  mesh.kind = kind;
  mesh.grading = grading;
  const int m = kind == ElementKind::kQuad4 ? 1 : 2;
  mesh.nx = std::max(2, 2 * int(std::lround(g.width / element_size / 2)));
  const std::size_t nl = g.labels.size();
  std::vector<int> row0(nl + 1, 0);  // first global node row of each layer
  for (std::size_t k = 0; k < nl; ++k) {
    // Mean thickness by the trapezoidal rule on 200 intervals (enough for a few cosine periods).
    double mean = 0;
    for (int i = 0; i <= 200; ++i) {
      const double x = g.width * i / 200.0;
      mean += (i == 0 || i == 200 ? 0.5 : 1.0) * (g.y_hi(k, x) - g.y_lo(k, x));
    }
    mean /= 200.0;
    const int rows = std::max(1, int(std::ceil(mean / element_size - 1e-9)));
    mesh.rows.push_back(rows);
    row0[k + 1] = row0[k] + m * rows;
  }
  if (long(mesh.nx) * row0[nl] > 20'000'000L) throw InputError("--element-size: too fine (more than ~10 million nodes)");
  const int ncol = m * mesh.nx + 1, nrow = row0[nl] + 1;
  std::vector<int> id(std::size_t(ncol) * nrow, 0);
  auto at = [&](int c, int r) -> int& { return id[std::size_t(r) * ncol + c]; };
  for (int c = 0; c <= m * mesh.nx; c += m) mesh.x_lines.push_back(g.width * c / (m * mesh.nx));
  // Nodes, row by row; a row belongs to the highest layer whose range holds it (interfaces are shared).
  int next = 1;
  for (int r = 0; r < nrow; ++r) {
    std::size_t k = 0;
    while (k + 1 < nl && r >= row0[k + 1]) ++k;
    const int local = r - row0[k];
    for (int c = 0; c < ncol; ++c) {
      const bool centre = m == 2 && (c % 2 == 1) && (local % 2 == 1);
      if (centre) continue;
      const double x = c == ncol - 1 ? g.width : g.width * c / (m * mesh.nx);
      const double eta = graded_eta(double(local) / (m * mesh.rows[k]), grading);
      double y = g.map_y(k, x, eta);
      if (r == nrow - 1) y = g.height;
      at(c, r) = next;
      mesh.nodes.push_back({next++, x, y});
      if (r == 0) mesh.bottom.push_back(at(c, r));
      if (r == nrow - 1) mesh.top.push_back(at(c, r));
      if (c == 0) mesh.left.push_back(at(c, r));
      if (c == ncol - 1) mesh.right.push_back(at(c, r));
    }
  }
  mesh.corner_bottom_right = at(ncol - 1, 0);
  mesh.corner_top_left = at(0, nrow - 1);
  mesh.corner_top_right = at(ncol - 1, nrow - 1);
  int eid = 1;
  for (std::size_t k = 0; k < nl; ++k)
    for (int j = 0; j < mesh.rows[k]; ++j)
      for (int i = 0; i < mesh.nx; ++i) {
        const int c0 = m * i, c1 = c0 + m, r0 = row0[k] + m * j, r1 = r0 + m;
        CellMesh::Element e{eid++, int(k), i, j, {at(c0, r0), at(c1, r0), at(c1, r1), at(c0, r1)}};
        if (m == 2) e.nodes.insert(e.nodes.end(), {at(c0 + 1, r0), at(c1, r0 + 1), at(c0 + 1, r1), at(c0, r0 + 1)});
        mesh.elements.push_back(std::move(e));
      }
  return mesh;
}

// ---
std::vector<int> CellMesh::elements_at(const CellGeometry& g, std::size_t layer, double x, double y) const {
  const double eta = g.eta_of(layer, x, y);
  const double tol = 1e-9;  // relative to a cell's width or to eta's unit range
  std::vector<int> cols, rws;
  for (int i = 0; i < nx; ++i) {
    const double a = x_lines[std::size_t(i)], b = x_lines[std::size_t(i) + 1];
    if (x >= a - tol * (b - a) && x <= b + tol * (b - a)) cols.push_back(i);
  }
  const int n = rows[layer];
  for (int j = 0; j < n; ++j)
    if (eta >= graded_eta(double(j) / n, grading) - tol && eta <= graded_eta(double(j + 1) / n, grading) + tol) rws.push_back(j);
  int first = 0;  // id offset of the layer's first element
  for (std::size_t k = 0; k < layer; ++k) first += rows[k] * nx;
  std::vector<int> out;
  for (int j : rws)
    for (int i : cols) out.push_back(elements[std::size_t(first + j * nx + i)].id);
  return out;
}

}  // namespace tbc::fem
