// Assembly of the reduced stiffness K_red = T^T K T (triplets; prescribed columns go to the right
// hand side) and its factorisation. The Jacobi scaling D K D with D = diag(K)^-1/2 makes the
// translational and rotational unknowns comparable whatever the units.
#include "tbc/solver/implicit.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <chrono>
#include <cmath>
#include <sstream>

#include "tbc/core/errors.hpp"
#ifdef TBC_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif
#ifdef _OPENMP
#include <omp.h>
#endif

namespace tbc {

namespace {
using SpMat = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// OpenMP regions run on the calling thread alone while it lives. CHOLMOD 3 (SuiteSparse 5)
/// opens an OpenMP region of 4 threads (a num_threads clause, deaf to OMP_NUM_THREADS) for each
/// of its supernodal factorisation's bookkeeping loops (clearing and filling maps), thousands
/// per factorisation: 4 threads woken and joined each time, on 2 cores 3 of them fighting the
/// others for a core. Its arithmetic is in BLAS (OpenBLAS's own threads, OPENBLAS_NUM_THREADS),
/// which this leaves alone. Results are the same bits (the loops are element-wise).
class SerialOpenMp {
 public:
#ifdef _OPENMP
  SerialOpenMp() : levels_(omp_get_max_active_levels()) { omp_set_max_active_levels(0); }
  ~SerialOpenMp() { omp_set_max_active_levels(levels_); }
#endif
  SerialOpenMp(const SerialOpenMp&) = delete;
  SerialOpenMp& operator=(const SerialOpenMp&) = delete;

 private:
#ifdef _OPENMP
  int levels_;
#endif
};
}  // namespace

struct ImplicitSolver::Impl {
  SpMat K;                    // scaled reduced stiffness (lower and upper)
  Eigen::VectorXd scale;      // D
#ifdef TBC_HAVE_CHOLMOD
  Eigen::CholmodSupernodalLLT<SpMat, Eigen::Lower> llt;
#else
  Eigen::SimplicialLDLT<SpMat, Eigen::Lower> llt;
#endif
};

ImplicitSolver::ImplicitSolver(const Lattice& lattice, DofMap map)
    : lat_(lattice), map_(std::move(map)), impl_(std::make_unique<Impl>()) {
  check_rigid_body_modes(lat_, map_);
  refactorise();
}

ImplicitSolver::~ImplicitSolver() = default;

std::string ImplicitSolver::backend() {
#ifdef TBC_HAVE_CHOLMOD
  return "cholmod-supernodal";
#else
  return "eigen-simplicial-ldlt";
#endif
}

std::size_t ImplicitSolver::nonzeros() const { return std::size_t(impl_->K.nonZeros()); }

void ImplicitSolver::refactorise() { assemble_and_factorise(nullptr); }

void ImplicitSolver::assemble_and_factorise(const std::vector<double>* u) {
  auto t0 = std::chrono::steady_clock::now();
  const auto nr = Eigen::Index(map_.reduced);
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(lat_.bonds.size() * 36);
  for (const BeamBond& b : lat_.bonds) {
    std::array<double, 36> Ke;
    if (!u) {
      Ke = beam_stiffness(b);
    } else {  // co-rotational tangent at the current state (relative coordinates, as the kernel)
      const double* ui = &(*u)[3 * std::size_t(b.i)];
      const GhostEnd g = ghost_end(lat_, b, *u);
      Ke = beam_tangent_corotational(b, 0.0, 0.0, ui[2], (g.x0 - lat_.x0[b.i]) + (g.u[0] - ui[0]),
                                     (g.y0 - lat_.y0[b.i]) + (g.u[1] - ui[1]), g.u[2]);
    }
    const BondDofs T = bond_dofs(lat_, b);  // K += T^T K_e T (mirror bonds map their image end)
    for (int r = 0; r < 6; ++r)
      for (int tr = 0; tr < T.terms[r]; ++tr) {
        const auto ri = map_.index[std::size_t(T.dof[r][tr])];
        if (ri < 0) continue;
        for (int c = 0; c < 6; ++c)
          for (int tc = 0; tc < T.terms[c]; ++tc) {
            const auto ci = map_.index[std::size_t(T.dof[c][tc])];
            const double k = T.coef[r][tr] * Ke[r * 6 + c] * T.coef[c][tc];
            if (ci >= 0 && k != 0.0) trip.emplace_back(int(ri), int(ci), k);
          }
      }
  }
  SpMat K(nr, nr);
  K.setFromTriplets(trip.begin(), trip.end());
  impl_->scale.resize(nr);
  for (Eigen::Index k = 0; k < nr; ++k) {
    const double d = K.coeff(k, k);
    if (!(d > 0)) {
      std::ostringstream os;
      os << "reduced unknown " << k << " has no stiffness (a particle without bonds?)";
      throw NumericalError(os.str());
    }
    impl_->scale(k) = 1.0 / std::sqrt(d);
  }
  impl_->K = impl_->scale.asDiagonal() * K * impl_->scale.asDiagonal();
  timings_.assembly = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  {
    const SerialOpenMp serial;
    impl_->llt.compute(impl_->K);
  }
  timings_.factorisation = seconds_since(t0);
  if (impl_->llt.info() != Eigen::Success)
    throw NumericalError("the stiffness matrix could not be factorised (" + backend() +
                         "): not positive definite; a part of the lattice is not held");
#ifdef TBC_HAVE_CHOLMOD
  factorisation_flops_ = impl_->llt.cholmod().fl;
  solve_flops_ = 4.0 * impl_->llt.cholmod().lnz;
#else
  {  // sum over the columns of L of (nonzeros below the diagonal)^2
    const auto& L = impl_->llt.matrixL().nestedExpression();
    double fl = 0, nnz = 0;
    for (Eigen::Index c = 0; c < L.outerSize(); ++c) {
      const double cc = double(L.outerIndexPtr()[c + 1] - L.outerIndexPtr()[c]);
      fl += cc * cc;
      nnz += cc;
    }
    factorisation_flops_ = fl;
    solve_flops_ = 4.0 * nnz;
  }
#endif
}

std::vector<double> ImplicitSolver::solve_corotational(const std::vector<double>& f_ext, double factor,
                                                       const std::vector<double>& u0, double tolerance,
                                                       int max_iterations, int* iterations) {
  const std::size_t nr = std::size_t(map_.reduced);
  std::vector<double> u_red(nr, 0.0), u, fint, r_full(f_ext.size()), r;
  if (!u0.empty())
    for (std::size_t d = 0; d < map_.index.size(); ++d)
      if (map_.index[d] >= 0) u_red[std::size_t(map_.index[d])] = u0[d];
  expand(map_, u_red, factor, u);
  // Residual norm with rotations in length units of the mean radius (as the explicit solver).
  auto norm = [&](const std::vector<double>& v_full) {
    double s2 = 0;
    for (std::size_t d = 0; d < v_full.size(); ++d) {
      if (map_.index[d] < 0) continue;
      const double w = d % 3 == 2 && d < 3 * lat_.particles() ? 1.0 / lat_.mean_radius : 1.0;
      s2 += (w * v_full[d]) * (w * v_full[d]);
    }
    return std::sqrt(s2);
  };
  double ref = 0, res = 0;
  for (int it = 0; it <= max_iterations; ++it) {
    internal_forces(lat_, u, Kinematics::kCorotational, fint);
    for (std::size_t d = 0; d < f_ext.size(); ++d) r_full[d] = f_ext[d] + fint[d];
    res = norm(r_full);
    if (it == 0) ref = std::max({norm(f_ext), res, 1e-300});
    if (res <= tolerance * ref) {
      if (iterations) *iterations = it;
      return u;
    }
    if (it == max_iterations) break;
    try {
      assemble_and_factorise(&u);
    } catch (const NumericalError&) {
      std::ostringstream os;
      os << "Newton iteration " << it + 1 << ": the co-rotational tangent stiffness is not positive definite "
         << "(a buckling or snap-through load, or a part of the lattice not held)";
      throw NumericalError(os.str());
    }
    restrict_to(map_, r_full, r);
    Eigen::VectorXd b = Eigen::Map<Eigen::VectorXd>(r.data(), Eigen::Index(nr));
    b = impl_->scale.cwiseProduct(b);
    Eigen::VectorXd y = impl_->llt.solve(b);
    y = impl_->scale.cwiseProduct(y);
    double dmax = 0, umax = 0;
    for (std::size_t k = 0; k < nr; ++k) {
      u_red[k] += y(Eigen::Index(k));
      dmax = std::max(dmax, std::abs(y(Eigen::Index(k))));
      umax = std::max(umax, std::abs(u_red[k]));
    }
    expand(map_, u_red, factor, u);
    // At small strain the residual has a round-off floor (L - rest_length from positions of the
    // body's size) above a tight tolerance: an update at round-off level is convergence too.
    if (dmax <= 1e-10 * umax) {
      if (iterations) *iterations = it + 1;
      return u;
    }
  }
  std::ostringstream os;
  os << "Newton iterations of the co-rotational lattice did not converge in " << max_iterations
     << " iterations (residual " << res / ref << " of the load; tolerance " << tolerance
     << "): apply the load in smaller increments (more output times)";
  throw NumericalError(os.str());
}

std::vector<double> ImplicitSolver::solve_reduced(const std::vector<double>& r) const {
  if (r.size() != std::size_t(map_.reduced)) throw std::invalid_argument("solve_reduced: not a reduced vector");
  Eigen::VectorXd b = impl_->scale.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(r.data(), Eigen::Index(r.size())));
  const Eigen::VectorXd y = impl_->scale.cwiseProduct(Eigen::VectorXd(impl_->llt.solve(b)));
  return std::vector<double>(y.data(), y.data() + y.size());
}

std::vector<double> ImplicitSolver::solve(const std::vector<double>& f_ext, double factor) {
  const auto t0 = std::chrono::steady_clock::now();
  // Right-hand side: f_ext + internal force of the prescribed part and of the eigen-elongations,
  // i.e. r = f_ext + f_int(u_p) where u_p has zeros on the unknowns.
  std::vector<double> up;
  expand(map_, std::vector<double>(map_.reduced, 0.0), factor, up);
  std::vector<double> fint, rhs_full(f_ext.size()), rhs;
  internal_forces(lat_, up, Kinematics::kLinear, fint);
  for (std::size_t d = 0; d < f_ext.size(); ++d) rhs_full[d] = f_ext[d] + fint[d];
  restrict_to(map_, rhs_full, rhs);
  Eigen::VectorXd b = Eigen::Map<Eigen::VectorXd>(rhs.data(), Eigen::Index(rhs.size()));
  b = impl_->scale.cwiseProduct(b);
  Eigen::VectorXd y = impl_->llt.solve(b);
  y = impl_->scale.cwiseProduct(y);
  std::vector<double> u_red(y.data(), y.data() + y.size()), u;
  for (std::size_t k = 0; k < u_red.size(); ++k)
    if (!std::isfinite(u_red[k])) {
      std::size_t d = 0;  // the first full DOF of this unknown (a coupled set shares one)
      while (d < map_.index.size() && map_.index[d] != std::int64_t(k)) ++d;
      static const char* comp[] = {"ux", "uy", "theta"};
      const std::size_t n = lat_.particles();
      throw NumericalError("non-finite displacement: field '" + std::string(d < 3 * n ? comp[d % 3] : "mirror line") + "' of " +
                           (d < 3 * n ? "particle " + std::to_string(d / 3) : "extra DOF " + std::to_string(d - 3 * n)) +
                           " (reduced unknown " + std::to_string(k) + "; a NaN or Inf in the loads or the bonds' eigen-elongations)");
    }
  expand(map_, u_red, factor, u);
  timings_.solve = seconds_since(t0);
  return u;
}

}  // namespace tbc
