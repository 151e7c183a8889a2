// Velocity-Verlet in leapfrog form with optional adaptive viscous damping. With damping c:
//   v_{n+1/2} = ((2 - c dt) v_{n-1/2} + 2 dt M^-1 r_n) / (2 + c dt),  u_{n+1} = u_n + dt v_{n+1/2}.
// omega_0^2 = (du . dr) / (du . M du) with du the last step's displacement increment and dr the
// change of the stiffness force -f_int it caused (Underwood 1983).
#include "tbc/solver/explicit.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "tbc/core/errors.hpp"

namespace tbc {

ExplicitSolver::ExplicitSolver(const Lattice& lattice, DofMap map, ExplicitOptions options)
    : lat_(lattice), map_(std::move(map)), opt_(options) {
  if (!(opt_.safety > 0 && opt_.safety < 1)) {
    std::ostringstream os;
    os << "explicit solver: safety = " << opt_.safety
       << ": the time step must be a fraction in (0, 1) of the critical step (velocity Verlet is unstable beyond it)";
    throw InputError(os.str());
  }
  check_rigid_body_modes(lat_, map_);
  const std::size_t nr = std::size_t(map_.reduced);
  mass_.assign(nr, 0.0);
  rot_weight_ = rotation_weights(lat_, map_);
  row_.assign(nr, 0.0);
  std::vector<double>& row = row_;
  const std::size_t particle_dofs = 3 * lat_.particles();
  for (std::size_t d = 0; d < particle_dofs; ++d) {
    const auto k = map_.index[d];
    if (k < 0) continue;
    const std::size_t p = d / 3;
    mass_[k] += d % 3 == 2 ? lat_.inertia[p] : lat_.mass[p];
  }
  for (const MirrorLine& m : lat_.mirrors) {
    // A moving mirror line has no mass of its own; it moves with the edge it mirrors, so it gets
    // that edge's mass (only the dynamic mode uses masses; relaxation uses stiffness masses).
    if (m.line_dof < 0 || map_.index[std::size_t(m.line_dof)] < 0) continue;
    const auto k = map_.index[std::size_t(m.line_dof)];
    for (auto p : lat_.sets.at(m.set)) mass_[k] += lat_.mass[std::size_t(p)];
  }
  for (const BeamBond& b : lat_.bonds) {
    if (b.mirror >= 0) {
      add_mirror_bond_rows(b, row);
      continue;
    }
    const auto s = beam_row_abs_sums(b);
    const std::size_t dof[6] = {3u * b.i, 3u * b.i + 1, 3u * b.i + 2, 3u * b.j, 3u * b.j + 1, 3u * b.j + 2};
    for (int r = 0; r < 6; ++r)
      if (map_.index[dof[r]] >= 0) row[map_.index[dof[r]]] += s[r];
  }
  double w2 = 0;
  inv_mass_.resize(nr);
  for (std::size_t k = 0; k < nr; ++k) {
    if (!(mass_[k] > 0)) throw InputError("reduced unknown " + std::to_string(k) + " has no mass");
    inv_mass_[k] = 1.0 / mass_[k];
    w2 = std::max(w2, row[k] * inv_mass_[k]);
  }
  if (!(w2 > 0)) throw InputError("the lattice has no stiffness");
  dt_ = opt_.safety * 2.0 / std::sqrt(w2);
  u_red_.assign(nr, 0.0);
  v_red_.assign(nr, 0.0);
  expand(map_, u_red_, 0.0, u_);
  if (map_.index.size() >= (std::size_t(1) << 32)) throw InputError("explicit solver: more than 2^32 DOFs");
  red_start_.assign(nr + 1, 0);
  for (std::size_t d = 0; d < map_.index.size(); ++d)
    if (map_.index[d] >= 0) ++red_start_[std::size_t(map_.index[d]) + 1];
  for (std::size_t k = 0; k < nr; ++k) red_start_[k + 1] += red_start_[k];
  red_dofs_.resize(std::size_t(red_start_[nr]));
  std::vector<std::uint32_t> next(red_start_.begin(), red_start_.end() - 1);
  for (std::size_t d = 0; d < map_.index.size(); ++d)
    if (map_.index[d] >= 0) red_dofs_[next[std::size_t(map_.index[d])]++] = std::uint32_t(d);
  one_dof_each_ = red_start_[nr] == nr;  // no coupled set: unknown k is full DOF red_dofs_[k]
}

namespace {
/// Loops over the reduced unknowns go parallel from this size on; sums are taken over fixed
/// blocks of kBlock unknowns and the block sums added in block order, whatever the threads.
constexpr std::size_t kParallelDofs = 32768;
constexpr std::size_t kBlock = 2048;
}  // namespace

void ExplicitSolver::expand_prescribed(double factor) {
  u_.resize(map_.index.size());
  for (std::size_t d = 0; d < map_.index.size(); ++d)
    if (map_.index[d] < 0) u_[d] = factor * map_.prescribed[d];
}

// One pass over the reduced unknowns: r = T^T (f_int + f_ext) (restrict_to's additions, in its
// order); if kick, the closing half kick v += dt/2 r / m of the last step; if drift, the next
// step's opening half kick, the drift u += dt v and the expansion to the full DOFs: each unknown
// sees the operations of the separate loops, in their order.
void ExplicitSolver::restrict_kick_drift(const std::vector<double>& f_ext, bool kick, bool drift) {
  const std::size_t nr = u_red_.size();
  const std::uint32_t* start = red_start_.data();
  const std::uint32_t* dofs = red_dofs_.data();
  const double* fi = fint_.data();
  const double* fe = f_ext.data();
  const double* im = inv_mass_.data();
  double* v = v_red_.data();
  double* ur = u_red_.data();
  double* uf = u_.data();
  const double dt = dt_, half_dt = 0.5 * dt_;
  // The same operations in both branches; the first skips the group offsets when every unknown
  // is one DOF (no coupled set), which the loop is bound by.
  auto update = [&](std::size_t k, double s) {
    if (kick) v[k] += half_dt * s * im[k];
    if (drift) v[k] += half_dt * s * im[k], ur[k] += dt * v[k];
  };
  if (one_dof_each_) {
#pragma omp parallel for schedule(static) if (nr >= kParallelDofs)
    for (std::size_t k = 0; k < nr; ++k) {
      const std::uint32_t d = dofs[k];
      update(k, 0.0 + (fi[d] + fe[d]));
      if (drift) uf[d] = ur[k];
    }
    return;
  }
#pragma omp parallel for schedule(static) if (nr >= kParallelDofs)
  for (std::size_t k = 0; k < nr; ++k) {
    double s = 0.0;
    for (std::uint32_t q = start[k]; q < start[k + 1]; ++q) s += fi[dofs[q]] + fe[dofs[q]];
    update(k, s);
    if (drift)
      for (std::uint32_t q = start[k]; q < start[k + 1]; ++q) uf[dofs[q]] = ur[k];
  }
}

void ExplicitSolver::add_mirror_bond_rows(const BeamBond& b, std::vector<double>& row) const {
  // Row sums of |T^T K_e T| itself, not of |K_e|: a disc bonded to its own image has both ends on
  // its own DOFs, where the beam's shear terms (12 EI / L^3, large for the short bond of a disc
  // near the line) cancel; bounding with |K_e| would make those DOFs needlessly heavy and slow.
  const auto Ke = beam_stiffness(b);
  const BondDofs T = bond_dofs(lat_, b);
  std::int64_t dofs[12];
  int m = 0;
  auto slot = [&](std::int64_t d) {
    for (int q = 0; q < m; ++q)
      if (dofs[q] == d) return q;
    dofs[m] = d;
    return m++;
  };
  double K[12][12] = {};
  for (int r = 0; r < 6; ++r)
    for (int tr = 0; tr < T.terms[r]; ++tr) {
      const int R = slot(T.dof[r][tr]);
      for (int c = 0; c < 6; ++c)
        for (int tc = 0; tc < T.terms[c]; ++tc)
          K[R][slot(T.dof[c][tc])] += T.coef[r][tr] * Ke[r * 6 + c] * T.coef[c][tc];
    }
  for (int R = 0; R < m; ++R) {
    const auto k = map_.index[std::size_t(dofs[R])];
    if (k < 0) continue;
    for (int C = 0; C < m; ++C) row[std::size_t(k)] += std::abs(K[R][C]);
  }
}

void ExplicitSolver::set_displacement(const std::vector<double>& u_full) {
  std::fill(u_red_.begin(), u_red_.end(), 0.0);
  for (std::size_t d = 0; d < map_.index.size(); ++d)
    if (map_.index[d] >= 0) u_red_[map_.index[d]] = u_full[d];
  std::fill(v_red_.begin(), v_red_.end(), 0.0);
  u_ = u_full;
  forces_current_ = false;
}

RelaxResult ExplicitSolver::relax(const std::vector<double>& f_ext, double factor,
                                  const std::function<void(std::int64_t, double)>& progress) {
  const std::size_t nr = u_red_.size();
  forces_current_ = false;
  // Reference force: the external forces plus the reactions that prescribed DOFs need (the
  // internal force at the first evaluation on the prescribed DOFs), so that pure displacement
  // loading has a scale too.
  expand(map_, u_red_, factor, u_);
  internal_forces(lat_, u_, opt_.kinematics, fint_);
  double react = 0, fext = 0;
  for (std::size_t d = 0; d < f_ext.size(); ++d) {
    const double w = d % 3 == 2 && d < 3 * lat_.particles() ? 1.0 / lat_.mean_radius : 1.0;
    if (map_.index[d] < 0) react += (w * fint_[d]) * (w * fint_[d]);
    else fext += (w * f_ext[d]) * (w * f_ext[d]);
  }
  const double ref = std::max({std::sqrt(fext), std::sqrt(react), 1e-300});
  RelaxResult res;
  double c = 0;
  // fictitious DR masses and unit step (the trajectory is not physical, the equilibrium is)
  const double dt = 2.0 * opt_.safety;
  r_red_.resize(nr);
  du_.assign(nr, 0.0);
  const std::uint32_t* start = red_start_.data();
  const std::uint32_t* dofs = red_dofs_.data();
  const double* fe = f_ext.data();
  const double* m_dr = row_.data();
  std::vector<double> inv_m_dr_v(nr);
  for (std::size_t k = 0; k < nr; ++k) inv_m_dr_v[k] = 1.0 / row_[k];
  const double* inv_m_dr = inv_m_dr_v.data();
  const double* w = rot_weight_.data();
  double* r = r_red_.data();
  double* v = v_red_.data();
  double* ur = u_red_.data();
  double* du = du_.data();
  double* uf = u_.data();
  const std::size_t blocks = (nr + kBlock - 1) / kBlock;
  std::vector<double> part(3 * blocks);  // per block: du.(r_prev - r), du.M du, |w r|^2
  const bool par = nr >= kParallelDofs;
  (void)par;
  // r_red = T^T (f_int + f_ext); with the Rayleigh sums of the last increment (r[k] still holds
  // the previous residual when the new one is formed) and the residual norm, by blocks.
  auto restrict_sums = [&](bool rayleigh) {
    const double* fi = fint_.data();
#pragma omp parallel for schedule(static) if (par)
    for (std::size_t bl = 0; bl < blocks; ++bl) {
      double num = 0, den = 0, rr = 0;
      const std::size_t k1 = std::min(nr, (bl + 1) * kBlock);
      for (std::size_t k = bl * kBlock; k < k1; ++k) {
        double s = 0.0;
        if (one_dof_each_) s += fi[dofs[k]] + fe[dofs[k]];
        else
          for (std::uint32_t q = start[k]; q < start[k + 1]; ++q) s += fi[dofs[q]] + fe[dofs[q]];
        if (rayleigh) {
          num += -du[k] * (s - r[k]);
          den += du[k] * m_dr[k] * du[k];
        }
        r[k] = s;
        rr += (w[k] * s) * (w[k] * s);
      }
      part[3 * bl] = num, part[3 * bl + 1] = den, part[3 * bl + 2] = rr;
    }
    double num = 0, den = 0, rr = 0;
    for (std::size_t bl = 0; bl < blocks; ++bl) num += part[3 * bl], den += part[3 * bl + 1], rr += part[3 * bl + 2];
    return std::array<double, 3>{num, den, std::sqrt(rr) / ref};
  };
  res.residual = restrict_sums(false)[2];
  std::fill(v_red_.begin(), v_red_.end(), 0.0);
  for (std::int64_t n = 0; n < opt_.max_steps; ++n) {
    if (res.residual < opt_.tolerance) {
      res.converged = true;
      break;
    }
    const double a = opt_.damping ? (2.0 - c * dt) / (2.0 + c * dt) : 1.0;
    const double b = opt_.damping ? 2.0 * dt / (2.0 + c * dt) : dt;
#pragma omp parallel for schedule(static) if (par)
    for (std::size_t k = 0; k < nr; ++k) {
      v[k] = a * v[k] + b * r[k] * inv_m_dr[k];
      du[k] = dt * v[k];
      ur[k] += du[k];
      if (one_dof_each_) uf[dofs[k]] = ur[k];  // expand
      else
        for (std::uint32_t q = start[k]; q < start[k + 1]; ++q) uf[dofs[q]] = ur[k];
    }
    internal_forces(lat_, u_, opt_.kinematics, fint_);
    // omega_0^2 = du.(K du) / du.M du, K du = -(r_new - r_prev)
    const auto [num, den, residual] = restrict_sums(true);
    if (den > 0 && num > 0) c = std::min(2.0 * std::sqrt(num / den), 1.9 / dt);
    res.residual = residual;
    res.steps = n + 1;
    if (!std::isfinite(res.residual)) {
      std::ostringstream os;
      os << "dynamic relaxation diverged at step " << n + 1;
      throw NumericalError(os.str());
    }
    if (progress && (n + 1) % 5000 == 0) progress(n + 1, res.residual);
  }
  return res;
}

void ExplicitSolver::step(const std::vector<double>& f_ext, double factor, std::int64_t nsteps) {
  const std::size_t nr = u_red_.size();
  r_red_.resize(nr);
  const std::uint32_t* start = red_start_.data();
  const std::uint32_t* dofs = red_dofs_.data();
  const double* ur = u_red_.data();
  // The forces of the last call's final state serve this call's first kick when nothing has
  // moved since (same load factor, no set_displacement or relax): a run of step() calls is then
  // one velocity-Verlet trajectory with one force pass a step.
  if (!(forces_current_ && factor == forces_factor_)) {
    expand_prescribed(factor);
    double* uf = u_.data();
#pragma omp parallel for schedule(static) if (nr >= kParallelDofs)
    for (std::size_t k = 0; k < nr; ++k)
      for (std::uint32_t q = start[k]; q < start[k + 1]; ++q) uf[dofs[q]] = ur[k];
    internal_forces(lat_, u_, opt_.kinematics, fint_);
  }
  // kick-drift-kick velocity Verlet; a step's closing kick and the next one's opening kick and
  // drift in one pass
  for (std::int64_t n = 0; n < nsteps; ++n) {
    restrict_kick_drift(f_ext, n > 0, true);
    internal_forces(lat_, u_, opt_.kinematics, fint_);
  }
  restrict_kick_drift(f_ext, nsteps > 0, false);
  forces_current_ = true, forces_factor_ = factor;
}

double ExplicitSolver::total_energy(const std::vector<double>& f_ext) const {
  double ek = 0;
  for (std::size_t k = 0; k < v_red_.size(); ++k) ek += 0.5 * mass_[k] * v_red_[k] * v_red_[k];
  double w = 0;
  for (std::size_t d = 0; d < f_ext.size(); ++d) w += f_ext[d] * u_[d];
  return ek + elastic_energy(lat_, u_, opt_.kinematics) - w;
}

}  // namespace tbc
