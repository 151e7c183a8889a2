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

namespace tbc {

namespace {
using SpMat = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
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

void ImplicitSolver::refactorise() {
  auto t0 = std::chrono::steady_clock::now();
  const auto nr = Eigen::Index(map_.reduced);
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(lat_.bonds.size() * 36);
  for (const BeamBond& b : lat_.bonds) {
    const auto Ke = beam_stiffness(b);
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
  impl_->llt.compute(impl_->K);
  timings_.factorisation = seconds_since(t0);
  if (impl_->llt.info() != Eigen::Success)
    throw NumericalError("the stiffness matrix could not be factorised (" + backend() +
                         "): not positive definite; a part of the lattice is not held");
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
    if (!std::isfinite(u_red[k])) throw NumericalError("non-finite displacement in reduced unknown " + std::to_string(k));
  expand(map_, u_red, factor, u);
  timings_.solve = seconds_since(t0);
  return u;
}

}  // namespace tbc
