// Halo (mesoscale) stress by a uniform cell grid of cell size R (tbc/core/point_grid.hpp): each
// particle looks at the 3 x 3 cells around its own, so the cost is O(N) times the particles per halo.
#include "tbc/post/halo.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tbc/core/errors.hpp"
#include "tbc/core/point_grid.hpp"

namespace tbc::post {

HaloStress halo_stress(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& r,
                       const std::vector<std::uint8_t>& layer, const std::vector<double>& sxx,
                       const std::vector<double>& syy, const std::vector<double>& sxy, const HaloOptions& opt) {
  if (!(opt.radius > 0)) throw InputError("halo radius " + std::to_string(opt.radius) + ": must be > 0 (m)");
  const std::size_t n = x.size();
  HaloStress h;
  h.xx.assign(n, 0), h.yy.assign(n, 0), h.xy.assign(n, 0), h.count.assign(n, 0);
  if (n == 0) return h;
  const double R = opt.radius;
  if (PointGrid::cells_for(x.data(), y.data(), n, R) > 4.0 * double(n) + 1e6)
    throw InputError("halo radius " + std::to_string(R) + " m: too small for the domain (more cells than particles)");
  const PointGrid grid(x.data(), y.data(), n, R);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double w = 0, ax = 0, ay = 0, axy = 0;
    std::int32_t cnt = 0;
    grid.for_each_within(x[i], y[i], R, false, [&](std::size_t j, double, double) {
      if (opt.same_layer && layer[j] != layer[i]) return;
      const double wj = r[j] * r[j];  // pi r^2 up to the common factor pi
      w += wj, ax += wj * sxx[j], ay += wj * syy[j], axy += wj * sxy[j];
      ++cnt;
    });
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
