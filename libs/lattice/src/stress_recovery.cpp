// Stress recovery at a point by a weighted least-squares polynomial fit (header comment).
#include "tbc/lattice/stress_recovery.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "tbc/core/errors.hpp"

namespace tbc {

RecoveryFit recovery_fit_from_name(const std::string& name) {
  if (name == "mean") return RecoveryFit::kMean;
  if (name == "linear") return RecoveryFit::kLinear;
  if (name == "quadratic") return RecoveryFit::kQuadratic;
  throw InputError("recovery fit '" + name + "': expected mean, linear or quadratic");
}

const char* recovery_fit_name(RecoveryFit f) {
  switch (f) {
    case RecoveryFit::kMean: return "mean";
    case RecoveryFit::kLinear: return "linear";
    case RecoveryFit::kQuadratic: return "quadratic";
  }
  return "?";
}

std::vector<SymmetryLine> symmetry_lines(const Lattice& lat) {
  std::vector<SymmetryLine> lines;
  for (const MirrorLine& m : lat.mirrors) lines.push_back({m.axis, m.coord});
  return lines;
}

std::vector<char> interface_particles(const Lattice& lat, const std::vector<std::uint8_t>& labels) {
  std::vector<char> mark(lat.particles(), 0);
  for (const BeamBond& b : lat.bonds)
    if (labels[std::size_t(b.i)] != labels[std::size_t(b.j)]) mark[std::size_t(b.i)] = mark[std::size_t(b.j)] = 1;
  return mark;
}

namespace {

std::size_t terms_of(RecoveryFit f) { return f == RecoveryFit::kMean ? 1 : f == RecoveryFit::kLinear ? 3 : 6; }

void basis(RecoveryFit f, double dx, double dy, double* row) {
  row[0] = 1;
  if (f == RecoveryFit::kMean) return;
  row[1] = dx, row[2] = dy;
  if (f == RecoveryFit::kLinear) return;
  row[3] = dx * dx, row[4] = dx * dy, row[5] = dy * dy;
}

RecoveryFit lower(RecoveryFit f) { return f == RecoveryFit::kQuadratic ? RecoveryFit::kLinear : RecoveryFit::kMean; }

}  // namespace

PointRecovery::PointRecovery(double px, double py, double radius, RecoveryFit fit, std::uint8_t layer,
                             const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& r,
                             const std::vector<std::uint8_t>& labels, const std::vector<SymmetryLine>& lines,
                             double mean_radius, const std::vector<char>& skip)
    : fit_(fit), scale_(radius) {
  if (!(radius > 0)) throw InputError("stress recovery: the radius must be > 0");
  // The point's images across the lines that pass within the radius: a sample at distance d of an
  // image of the point is the image of a particle at distance d of the point.
  struct Image {
    double px, py, parity;
    bool flip_x, flip_y;
  };
  std::vector<Image> images = {{px, py, 1.0, false, false}};
  for (const SymmetryLine& l : lines) {
    const double own = l.axis == 0 ? px : py;
    if (std::abs(own - l.coord) >= radius) continue;
    const std::size_t n = images.size();
    for (std::size_t k = 0; k < n; ++k) {
      Image im = images[k];
      (l.axis == 0 ? im.px : im.py) = 2 * l.coord - (l.axis == 0 ? im.px : im.py);
      im.parity = -im.parity;
      (l.axis == 0 ? im.flip_x : im.flip_y) = true;
      images.push_back(im);
    }
  }
  const double R2 = radius * radius;
  std::vector<long> member_of(x.size(), -1);
  for (std::size_t p = 0; p < x.size(); ++p) {
    if (labels[p] != layer || (!skip.empty() && skip[p])) continue;
    for (const Image& im : images) {
      // particle p seen from the point's image im = p's image seen from the point
      const double dx = x[p] - im.px, dy = y[p] - im.py, d2 = dx * dx + dy * dy;
      if (d2 > R2) continue;
      if (member_of[p] < 0) member_of[p] = long(ids_.size()), ids_.push_back(p);
      const double q = 1 - d2 / R2;
      // in the point's frame the image sample sits at the reflection of (dx, dy)
      const double sx = im.flip_x ? -dx : dx, sy = im.flip_y ? -dy : dy;
      samples_.push_back({std::size_t(member_of[p]), sx, sy, r[p] * r[p] * q * q, im.parity, !im.flip_x && !im.flip_y});
    }
  }
  const double near = kNeighbourDistance * mean_radius;
  for (std::size_t a = 0; a < ids_.size(); ++a)
    for (std::size_t b = a + 1; b < ids_.size(); ++b)
      if (std::hypot(x[ids_[a]] - x[ids_[b]], y[ids_[a]] - y[ids_[b]]) < near) near_pairs_.emplace_back(a, b);
  // The projection of the weighted fit, lowering the degree until the samples determine it.
  for (;;) {
    terms_ = terms_of(fit_);
    const std::size_t K = samples_.size();
    if (K == 0) {
      terms_ = 0;
      return;
    }
    Eigen::MatrixXd A(K, terms_);
    Eigen::VectorXd sw(K);
    double row[6];
    for (std::size_t k = 0; k < K; ++k) {
      const Sample& s = samples_[k];
      basis(fit_, s.dx / radius, s.dy / radius, row);  // scaled: a well-conditioned matrix
      sw[Eigen::Index(k)] = std::sqrt(s.w);
      for (std::size_t t = 0; t < terms_; ++t) A(Eigen::Index(k), Eigen::Index(t)) = sw[Eigen::Index(k)] * row[t];
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
    qr.setThreshold(1e-8);
    if ((qr.rank() == Eigen::Index(terms_) && K >= 2 * terms_) || fit_ == RecoveryFit::kMean) {
      // coefficients = (A^T A)^-1 A^T diag(sw) data: a terms x K matrix (never K x K; the
      // basis is scaled by the radius and the rank checked, so the normal equations are sound)
      const Eigen::MatrixXd At = A.transpose() * sw.asDiagonal();
      const Eigen::MatrixXd P = (A.transpose() * A).ldlt().solve(At);
      projection_.resize(terms_ * K);
      for (std::size_t t = 0; t < terms_; ++t)
        for (std::size_t k = 0; k < K; ++k) projection_[t * K + k] = P(Eigen::Index(t), Eigen::Index(k));
      return;
    }
    fit_ = lower(fit_);
  }
}

RecoveredValue PointRecovery::evaluate(const std::vector<double>& s, bool odd) const {
  RecoveredValue out;
  out.particles = ids_.size();
  const std::size_t K = samples_.size();
  if (K == 0) return out;
  std::vector<double> data(K);
  for (std::size_t k = 0; k < K; ++k) data[k] = (odd ? samples_[k].parity_odd : 1.0) * s[ids_[samples_[k].member]];
  std::vector<double> c(terms_, 0.0);
  for (std::size_t t = 0; t < terms_; ++t)
    for (std::size_t k = 0; k < K; ++k) c[t] += projection_[t * K + k] * data[k];
  out.value = c[0];
  // Residuals per real particle (an image's residual is its particle's up to parity: take the
  // particle's own sample), and each particle's total share of the value (own and images').
  std::vector<double> resid(ids_.size(), 0.0), share(ids_.size(), 0.0);
  double sw = 0, swe2 = 0;
  double row[6];
  for (std::size_t k = 0; k < K; ++k) {
    const Sample& sm = samples_[k];
    share[sm.member] += projection_[k] * (odd ? sm.parity_odd : 1.0);
    basis(fit_, sm.dx / scale_, sm.dy / scale_, row);
    double fitted = 0;
    for (std::size_t t = 0; t < terms_; ++t) fitted += c[t] * row[t];
    const double e = data[k] - fitted;
    if (sm.own) resid[sm.member] = e;
    sw += sm.w;
    swe2 += sm.w * e * e;
  }
  const double sigma2 = sw > 0 ? swe2 / sw : 0;
  out.scatter = std::sqrt(sigma2);
  // rho: the residuals' correlation over the near pairs
  double e2 = 0, cross = 0, own = 0, covar = 0;
  for (std::size_t m = 0; m < ids_.size(); ++m) e2 += resid[m] * resid[m], own += share[m] * share[m];
  for (const auto& [a, b] : near_pairs_) cross += resid[a] * resid[b], covar += 2 * share[a] * share[b];
  double rho = 0;
  if (e2 > 0 && !near_pairs_.empty())
    rho = std::clamp((cross / double(near_pairs_.size())) / (e2 / double(ids_.size())), 0.0, 1.0);
  out.standard_error = std::sqrt(std::max(0.0, sigma2 * (own + rho * covar)));
  return out;
}

}  // namespace tbc
