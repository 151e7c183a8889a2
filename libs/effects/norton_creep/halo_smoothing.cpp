// halo_smoothing: neighbour lists by a uniform grid (tbc/core/point_grid.hpp), the symmetric Sinkhorn scaling of the kernel.
// Scaling: with w_j = Omega_j / mean Omega and x_i = d_i w_i, "every row of S = D K D W sums to one"
// reads x_i (K x)_i = w_i, a symmetric matrix balancing; x <- sqrt(x w / (K x)) converges to it for
// a symmetric K with a positive diagonal (the damped fixed point of Knight and Ruiz, 2013).
#include "norton_creep/halo_smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "tbc/core/errors.hpp"
#include "tbc/core/point_grid.hpp"

namespace tbc {

HaloSmoothing::HaloSmoothing(const Lattice& lat, double radius_in_mean_radii) {
  const std::size_t n = lat.particles();
  if (n == 0) return;
  const double rmean = std::accumulate(lat.radius.begin(), lat.radius.end(), 0.0) / double(n);
  const double h = radius_in_mean_radii * rmean;
  const PointGrid grid(lat.x0.data(), lat.y0.data(), n, h);
  offset_.assign(n + 1, 0);
  for (std::size_t p = 0; p < n; ++p) {
    grid.for_each_within(lat.x0[p], lat.y0[p], h, true, [&](std::size_t q, double dx, double dy) {
      const double s = (dx * dx + dy * dy) / (h * h);
      index_.push_back(std::int32_t(q));
      kernel_.push_back((1.0 - s) * (1.0 - s));
    });
    offset_[p + 1] = index_.size();
  }
}

void HaloSmoothing::update(const Lattice& lat, const std::vector<double>& omega) {
  if (offset_.empty() || (lat.layer == layers_ && omega == omega_)) return;
  layers_ = lat.layer;
  omega_ = omega;
  const std::size_t n = offset_.size() - 1;
  const double mean = std::accumulate(omega.begin(), omega.end(), 0.0) / double(n);
  std::vector<double> w(n), x(n), kx(n);
  for (std::size_t p = 0; p < n; ++p) w[p] = omega[p] / mean, x[p] = std::sqrt(w[p]);
  auto same = [&](std::size_t p, std::size_t k) { return lat.layer[std::size_t(index_[k])] == lat.layer[p]; };
  auto multiply = [&] {
    for (std::size_t p = 0; p < n; ++p) {
      double s = 0;
      for (std::size_t k = offset_[p]; k < offset_[p + 1]; ++k)
        if (same(p, k)) s += kernel_[k] * x[std::size_t(index_[k])];
      kx[p] = s;
    }
  };
  double worst = 1;
  for (int it = 0; it < 5000 && worst > 1e-13; ++it) {
    multiply();
    worst = 0;
    for (std::size_t p = 0; p < n; ++p) worst = std::max(worst, std::abs(x[p] * kx[p] / w[p] - 1.0));
    for (std::size_t p = 0; p < n; ++p) x[p] = std::sqrt(x[p] * w[p] / kx[p]);
  }
  if (!(worst <= 1e-9))
    throw NumericalError("norton_creep: the halo smoothing's row scaling did not converge (row sums off by " +
                         std::to_string(worst) + ")");
  weight_.assign(index_.size(), 0.0);
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t k = offset_[p]; k < offset_[p + 1]; ++k)
      if (same(p, k)) weight_[k] = x[p] / w[p] * kernel_[k] * x[std::size_t(index_[k])];
}

void HaloSmoothing::apply(const std::vector<double>& in, std::vector<double>& out) const {
  out = in;
  apply_interleaved(out, 1);
}
void HaloSmoothing::apply_interleaved(std::vector<double>& v, std::size_t fields) const {
  constexpr std::size_t kMax = 4;  // the stress components with sigma_zz
  if (fields == 0 || fields > kMax)
    throw std::invalid_argument("HaloSmoothing::apply_interleaved: 1 to 4 fields, not " + std::to_string(fields));
  const std::size_t n = offset_.size() - 1;
  std::vector<double> out(v.size(), 0.0);
  for (std::size_t p = 0; p < n; ++p) {
    double s[kMax] = {0, 0, 0, 0};
    for (std::size_t k = offset_[p]; k < offset_[p + 1]; ++k) {
      const double w = weight_[k];
      const double* x = &v[fields * std::size_t(index_[k])];
      for (std::size_t c = 0; c < fields; ++c) s[c] += w * x[c];
    }
    for (std::size_t c = 0; c < fields; ++c) out[fields * p + c] = s[c];
  }
  v.swap(out);
}

double HaloSmoothing::mean_halo_size() const {
  if (offset_.empty()) return 0;
  std::size_t c = 0;
  for (std::size_t k = 0; k < weight_.size(); ++k) c += weight_[k] > 0;
  return double(c) / double(offset_.size() - 1);
}

}  // namespace tbc
