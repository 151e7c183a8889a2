// Halo (mesoscale) stress by a uniform cell grid of cell size R: each particle looks at the 3 x 3
// cells around its own, so the cost is O(N) times the particles per halo.
#include "tbc/post/halo.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tbc/core/errors.hpp"

namespace tbc::post {

HaloStress halo_stress(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& r,
                       const std::vector<std::uint8_t>& layer, const std::vector<double>& sxx,
                       const std::vector<double>& syy, const std::vector<double>& sxy, const HaloOptions& opt) {
  if (!(opt.radius > 0)) throw InputError("halo radius " + std::to_string(opt.radius) + ": must be > 0 (m)");
  const std::size_t n = x.size();
  HaloStress h;
  h.xx.assign(n, 0), h.yy.assign(n, 0), h.xy.assign(n, 0), h.count.assign(n, 0);
  if (n == 0) return h;
  const double R = opt.radius, R2 = R * R;
  const double xmin = *std::min_element(x.begin(), x.end()), ymin = *std::min_element(y.begin(), y.end());
  const double xmax = *std::max_element(x.begin(), x.end()), ymax = *std::max_element(y.begin(), y.end());
  const auto nx = std::size_t(std::floor((xmax - xmin) / R)) + 1, ny = std::size_t(std::floor((ymax - ymin) / R)) + 1;
  if (double(nx) * double(ny) > 4.0 * double(n) + 1e6)
    throw InputError("halo radius " + std::to_string(R) + " m: too small for the domain (more cells than particles)");
  // Counting sort of the particles by cell.
  std::vector<std::size_t> start(nx * ny + 1, 0), order(n), cell(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell[i] = std::min(nx - 1, std::size_t((x[i] - xmin) / R)) + nx * std::min(ny - 1, std::size_t((y[i] - ymin) / R));
    ++start[cell[i] + 1];
  }
  for (std::size_t c = 0; c < nx * ny; ++c) start[c + 1] += start[c];
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order[fill[cell[i]]++] = i;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t cx = cell[i] % nx, cy = cell[i] / nx;
    double w = 0, ax = 0, ay = 0, axy = 0;
    std::int32_t cnt = 0;
    for (std::size_t gy = cy ? cy - 1 : 0; gy <= std::min(ny - 1, cy + 1); ++gy)
      for (std::size_t gx = cx ? cx - 1 : 0; gx <= std::min(nx - 1, cx + 1); ++gx) {
        const std::size_t c = gx + nx * gy;
        for (std::size_t q = start[c]; q < start[c + 1]; ++q) {
          const std::size_t j = order[q];
          if (opt.same_layer && layer[j] != layer[i]) continue;
          const double dx = x[j] - x[i], dy = y[j] - y[i];
          if (dx * dx + dy * dy > R2) continue;
          const double wj = r[j] * r[j];  // pi r^2 up to the common factor pi
          w += wj, ax += wj * sxx[j], ay += wj * syy[j], axy += wj * sxy[j];
          ++cnt;
        }
      }
    h.xx[i] = ax / w, h.yy[i] = ay / w, h.xy[i] = axy / w, h.count[i] = cnt;  // w > 0: i is its own neighbour
  }
  return h;
}

RegionMean region_mean(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& r,
                       const std::vector<std::uint8_t>& layer, const std::vector<double>& v, const Region& reg) {
  double w = 0, s = 0;
  RegionMean m;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (reg.contains(x[i], y[i], layer[i])) w += r[i] * r[i], s += r[i] * r[i] * v[i], ++m.count;
  m.mean = m.count ? s / w : std::numeric_limits<double>::quiet_NaN();
  return m;
}

double coefficient_of_variation(const std::vector<double>& v, const std::vector<char>& mask) {
  double s = 0, s2 = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (mask.empty() || mask[i]) s += v[i], ++n;
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  const double mean = s / double(n);
  for (std::size_t i = 0; i < v.size(); ++i)
    if (mask.empty() || mask[i]) s2 += (v[i] - mean) * (v[i] - mean);
  if (mean == 0) return std::numeric_limits<double>::quiet_NaN();
  return std::sqrt(s2 / double(n - 1)) / std::abs(mean);
}

}  // namespace tbc::post
