// Stress recovery at a point: the value a continuum field takes at (x, y), estimated from the
// scattered per-particle stresses of a lattice, as finite elements recover stresses from a patch.
//
// A particle's stress carries a particle-scale scatter (its own bond fabric) of tens of percent
// that does not shrink with the packing; the mean over the discs of a small disc around the point
// keeps that scatter, and where the disc is cut (a symmetry line, a layer boundary) it also keeps
// the field's gradient as a bias. Here the field is fitted instead:
//   s(x) ~ c0 + c1 dx + c2 dy [+ c3 dx^2 + c4 dx dy + c5 dy^2],  dx = x_i - x_p, dy = y_i - y_p,
// by weighted least squares over the particles of the point's layer within the recovery radius R,
// weights w_i = r_i^2 (1 - (d_i / R)^2)^2 (area times a smooth window), and s(x_p) = c0.
// Symmetry lines within R add the mirror images of the particles, with the component's parity
// (sigma_xx, sigma_yy, sigma_zz even, sigma_xy odd across either line): the fit then honours the
// symmetry exactly (sigma_xy = 0 on the line) and a point on the line is not one-sided.
// The fit is a fixed linear combination of the particles' values, value = sum_i a_i s_i, so its
// weights are computed once per particle set.
//
// Standard error: neighbouring particles' stresses are correlated (they share bonds), so the
// residuals' scatter over sqrt(n) understates the error of a mean. The residuals e_i of the fit give
// sigma^2 = sum w e^2 / sum w and the correlation rho of the residuals of near pairs (centres closer
// than kNeighbourDistance mean radii); the variance of the estimate is
//   sigma^2 (sum_i a_i^2 + rho sum_{i != j near} a_i a_j),
// (covariance rho sigma^2 between near pairs, none beyond). rho is clamped to [0, 1].
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "tbc/lattice/lattice.hpp"

namespace tbc {

/// Polynomial of the fit: the plain mean over the set (degree 0), affine (1) or quadratic (2).
enum class RecoveryFit { kMean = 0, kLinear = 1, kQuadratic = 2 };
/// "mean" | "linear" | "quadratic"; InputError for another name.
RecoveryFit recovery_fit_from_name(const std::string& name);
const char* recovery_fit_name(RecoveryFit f);

/// Near pairs for the correlation of the standard error: centres within this many mean radii.
inline constexpr double kNeighbourDistance = 2.5;

/// A symmetry line of the body (x = coord for axis 0, y = coord for axis 1).
struct SymmetryLine {
  int axis = 0;
  double coord = 0;
};
/// The symmetry lines of a lattice's mirror bonds (reference positions).
std::vector<SymmetryLine> symmetry_lines(const Lattice& lat);

/// Particles bonded to a particle of another label. Zhou's stress of such a particle is the virial
/// of its bonds, half of which cross the interface: it reads a blend of the two layers' stresses
/// (at the bond coat's peak of the reference cell: -180 MPa below the interface, +1,580 MPa in the
/// oxide above), not the stress of its own layer at its centre.
std::vector<char> interface_particles(const Lattice& lat, const std::vector<std::uint8_t>& labels);

/// One recovered value.
struct RecoveredValue {
  double value = 0;
  double standard_error = 0;  ///< correlated standard error (header); 0 when it cannot be estimated
  double scatter = 0;         ///< weighted standard deviation of the residuals
  std::size_t particles = 0;  ///< real particles in the fit (images not counted)
};

/// The recovery of one point over a fixed particle set (those of `layer` within `radius`).
class PointRecovery {
 public:
  /// `x`, `y`, `r`: the particles' reference centres and radii [m]; `labels` their layer labels;
  /// `lines`: the body's symmetry lines. The set is those of `layer` within `radius` of (px, py).
  /// `mean_radius` sets the near-pair distance. With too few particles for the polynomial the fit
  /// falls back to a lower degree (affine, then the mean); `degree()` says which ran.
  /// `skip` (empty, or one flag per particle): particles left out of the set, such as those whose
  /// reading blends two layers (interface_particles()).
  PointRecovery(double px, double py, double radius, RecoveryFit fit, std::uint8_t layer,
                const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& r,
                const std::vector<std::uint8_t>& labels, const std::vector<SymmetryLine>& lines, double mean_radius,
                const std::vector<char>& skip = {});
  /// The value at the point of field `s` (per particle), `odd` for a component that changes sign
  /// across a symmetry line (sigma_xy).
  RecoveredValue evaluate(const std::vector<double>& s, bool odd) const;
  std::size_t particles() const { return ids_.size(); }
  RecoveryFit degree() const { return fit_; }

 private:
  struct Sample {
    std::size_t member;  ///< index into ids_
    double dx, dy, w;
    double parity_odd;   ///< sigma_xy's sign: +1 for the particle and its double image, -1 across one line
    bool own;            ///< the particle itself (not an image)
  };
  std::vector<std::size_t> ids_;                                 ///< real particles of the set
  std::vector<Sample> samples_;                                  ///< particles and images
  std::vector<std::pair<std::size_t, std::size_t>> near_pairs_;  ///< indices into ids_
  RecoveryFit fit_ = RecoveryFit::kLinear;
  std::size_t terms_ = 0;
  double scale_ = 1;                ///< the basis's length unit (the radius)
  std::vector<double> projection_;  ///< terms_ x samples_: coefficients = projection * data
};

}  // namespace tbc
