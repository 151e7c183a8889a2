// PointGrid: the points of a 2D set sorted into square cells of a given size, for "all points within
// distance R" queries in O(points per cell) (a counting sort; no tree). The halo smoothing of the
// Norton law (libs/effects/norton_creep) and post's halo stress (libs/post) both use it with the
// cell size equal to their radius, so the 3 x 3 cells around a point hold every point within R.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <vector>

namespace tbc {

class PointGrid {
 public:
  /// Sorts the n points (x[i], y[i]) into cells of side `cell` (> 0). The caller bounds the cell
  /// count (a cell far smaller than the point spacing wastes memory: nx * ny cells).
  PointGrid(const double* x, const double* y, std::size_t n, double cell) : x_(x), y_(y), h_(cell) {
    if (n == 0) return;
    xmin_ = *std::min_element(x, x + n), ymin_ = *std::min_element(y, y + n);
    const double xmax = *std::max_element(x, x + n), ymax = *std::max_element(y, y + n);
    nx_ = std::size_t((xmax - xmin_) / h_) + 1, ny_ = std::size_t((ymax - ymin_) / h_) + 1;
    start_.assign(nx_ * ny_ + 1, 0);
    order_.resize(n);
    for (std::size_t i = 0; i < n; ++i) ++start_[cell_of(x[i], y[i]) + 1];
    std::partial_sum(start_.begin(), start_.end(), start_.begin());
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order_[fill[cell_of(x[i], y[i])]++] = i;
  }

  /// The number of cells a grid of side `cell` over these points would have (to check before
  /// building one).
  static double cells_for(const double* x, const double* y, std::size_t n, double cell) {
    if (n == 0) return 0;
    const auto [x0, x1] = std::minmax_element(x, x + n);
    const auto [y0, y1] = std::minmax_element(y, y + n);
    return (std::floor((*x1 - *x0) / cell) + 1) * (std::floor((*y1 - *y0) / cell) + 1);
  }

  /// Calls f(j, dx, dy) for every point j within distance r (<= the cell size) of (px, py),
  /// (dx, dy) = (x[j] - px, y[j] - py), in cell order; `strict` leaves out the points at exactly r.
  template <class F>
  void for_each_within(double px, double py, double r, bool strict, F&& f) const {
    if (order_.empty()) return;
    const double r2 = r * r;
    const std::size_t cx = std::min(nx_ - 1, std::size_t(std::max(0.0, (px - xmin_) / h_)));
    const std::size_t cy = std::min(ny_ - 1, std::size_t(std::max(0.0, (py - ymin_) / h_)));
    for (std::size_t gy = cy ? cy - 1 : 0; gy <= std::min(ny_ - 1, cy + 1); ++gy)
      for (std::size_t gx = cx ? cx - 1 : 0; gx <= std::min(nx_ - 1, cx + 1); ++gx) {
        const std::size_t c = gx + nx_ * gy;
        for (std::size_t q = start_[c]; q < start_[c + 1]; ++q) {
          const std::size_t j = order_[q];
          const double dx = x_[j] - px, dy = y_[j] - py, d2 = dx * dx + dy * dy;
          if (strict ? d2 >= r2 : d2 > r2) continue;
          f(j, dx, dy);
        }
      }
  }

 private:
  std::size_t cell_of(double x, double y) const {
    return std::min(nx_ - 1, std::size_t((x - xmin_) / h_)) + nx_ * std::min(ny_ - 1, std::size_t((y - ymin_) / h_));
  }
  const double* x_;
  const double* y_;
  double h_;
  double xmin_ = 0, ymin_ = 0;
  std::size_t nx_ = 0, ny_ = 0;
  std::vector<std::size_t> start_;  ///< cell c holds order_[start_[c] .. start_[c + 1])
  std::vector<std::size_t> order_;
};

}  // namespace tbc
