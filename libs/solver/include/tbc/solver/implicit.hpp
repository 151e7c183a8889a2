// Implicit quasi-static solver: global sparse stiffness of the linear lattice on the reduced DOFs,
// symmetric Jacobi scaling for conditioning, then a sparse Cholesky factorisation (CHOLMOD
// supernodal when built with it, Eigen SimplicialLDLT otherwise), reused for every solve while
// the stiffness does not change.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "tbc/lattice/lattice.hpp"
#include "tbc/solver/boundary.hpp"

namespace tbc {

/// Timings of the last operations [s].
struct ImplicitTimings {
  double assembly = 0, factorisation = 0, solve = 0;
};

class ImplicitSolver {
 public:
  /// Checks rigid-body modes (InputError naming the free motion), assembles and factorises.
  ImplicitSolver(const Lattice& lattice, DofMap map);
  ~ImplicitSolver();
  ImplicitSolver(const ImplicitSolver&) = delete;
  ImplicitSolver& operator=(const ImplicitSolver&) = delete;

  /// Re-assembles and refactorises (after the bonds' sections changed).
  void refactorise();
  /// Displacements (full DOF vector) for external forces f_ext (full) and prescribed DOFs scaled
  /// by `factor`; includes the bonds' eigen-elongations. NumericalError if not finite.
  std::vector<double> solve(const std::vector<double>& f_ext, double factor = 1.0);
  /// K^-1 r on the reduced unknowns alone (r and the result one value per reduced unknown): the
  /// substitutions without the right-hand side's loads and eigen-elongations.
  std::vector<double> solve_reduced(const std::vector<double>& r) const;

  /// Geometrically nonlinear equilibrium: Newton iterations on the co-rotational lattice from the
  /// state u0 (full; empty: the reference state), each with the co-rotational tangent at the
  /// current state assembled and factorised (the factor is then that tangent, not the linear
  /// stiffness: call refactorise() before using solve() again). Converged when the reduced residual
  /// (rotations weighted by the mean radius) is below `tolerance` of the external load (or of the
  /// first residual, for displacement loading), or when an update falls to 1e-10 of the largest
  /// unknown (at small strain the residual has a round-off floor: L - rest_length from positions of
  /// the bond's size). NumericalError if not within max_iterations or if the tangent is not
  /// positive definite (buckling). `iterations` receives the count.
  std::vector<double> solve_corotational(const std::vector<double>& f_ext, double factor,
                                         const std::vector<double>& u0 = {}, double tolerance = 1e-10,
                                         int max_iterations = 50, int* iterations = nullptr);

  /// "cholmod-supernodal" or "eigen-simplicial-ldlt".
  static std::string backend();
  const ImplicitTimings& timings() const { return timings_; }
  /// Operation counts of the current factor: floating-point operations of the factorisation and
  /// of one solve (forward and back substitution, 4 per nonzero of L). Deterministic, unlike the
  /// timings, so that decisions taken on them repeat exactly (a resumed run equals an
  /// uninterrupted one).
  double factorisation_flops() const { return factorisation_flops_; }
  double solve_flops() const { return solve_flops_; }
  std::size_t nonzeros() const;
  const DofMap& dof_map() const { return map_; }

 private:
  void assemble_and_factorise(const std::vector<double>* u);  // u: co-rotational tangent at u
  struct Impl;
  const Lattice& lat_;
  DofMap map_;
  std::unique_ptr<Impl> impl_;
  ImplicitTimings timings_;
  double factorisation_flops_ = 0, solve_flops_ = 0;
};

}  // namespace tbc
