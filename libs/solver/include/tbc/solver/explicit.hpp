// Explicit solver: velocity-Verlet (leapfrog form) on the reduced DOFs with lumped masses (disc
// mass m = rho pi r^2 t, rotational inertia m r^2 / 2; coupled DOFs sum their masses).
// Critical step: dt_c = 2 / omega_max with omega_max^2 bounded by the largest Gershgorin row sum of
// M^-1 K over all bonds (stiffest bond on the lightest particle); dt = safety * dt_c.
// Dynamic relaxation (relax) uses fictitious masses m_k = Gershgorin row sum of K (Underwood's
// mass scaling: every DOF then has omega_max <= 1 at unit step, so rotations no longer set the step)
// and mass-proportional viscous damping c = 2 omega_0 with omega_0 the current
// Rayleigh estimate of the lowest active frequency (Underwood's adaptive DR), until the relative
// residual |f_int + f_ext| / |f_ref| (moments divided by the mean radius) is below a tolerance.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "tbc/lattice/lattice.hpp"
#include "tbc/solver/boundary.hpp"

namespace tbc {

struct ExplicitOptions {
  Kinematics kinematics = Kinematics::kCorotational;
  double safety = 0.8;          ///< dt = safety * dt_critical
  double tolerance = 1e-8;      ///< relative residual of a relaxed increment
  std::int64_t max_steps = 10'000'000;
  bool damping = true;          ///< false: plain dynamics (energy conserved up to O(dt^2))
  /// > 0: the force scale [N] of relax()'s relative residual; else the external forces and the
  /// prescribed DOFs' reactions at the start (a thermal load with mirror conditions has neither).
  double reference_force = 0;
};

struct RelaxResult {
  std::int64_t steps = 0;
  double residual = 0;          ///< relative residual at the end
  bool converged = false;
};

class ExplicitSolver {
 public:
  ExplicitSolver(const Lattice& lattice, DofMap map, ExplicitOptions options = {});

  double time_step() const { return dt_; }
  double critical_time_step() const { return dt_ / opt_.safety; }
  /// Full displacements and velocities (reduced velocities expanded, prescribed DOFs at rest).
  const std::vector<double>& displacement() const { return u_; }
  void set_displacement(const std::vector<double>& u_full);

  /// Relaxes to static equilibrium under f_ext (full) with prescribed DOFs at `factor`.
  /// progress(step, residual) is called every few thousand steps when given.
  RelaxResult relax(const std::vector<double>& f_ext, double factor = 1.0,
                    const std::function<void(std::int64_t, double)>& progress = {});
  /// Plain (undamped unless options.damping) dynamics: n steps. Successive calls continue one
  /// trajectory; the lattice must not change over the solver's life (its masses and stiffness
  /// bounds are taken at construction).
  void step(const std::vector<double>& f_ext, double factor, std::int64_t n);
  /// Kinetic + elastic energy minus the work potential of constant f_ext (conserved when undamped).
  double total_energy(const std::vector<double>& f_ext) const;

 private:
  void add_mirror_bond_rows(const BeamBond& b, std::vector<double>& row) const;
  const Lattice& lat_;
  DofMap map_;
  ExplicitOptions opt_;
  std::vector<double> mass_, inv_mass_;  // reduced, physical
  std::vector<double> row_;              // reduced Gershgorin row sums of |K|
  std::vector<double> rot_weight_;       // 1 for translations, 1 / r_mean for rotations (reduced)
  std::vector<double> u_, u_red_, v_red_;
  double dt_ = 0;
  // The full DOFs of each reduced unknown, ascending (CSR): the fused loops restrict and expand
  // with them, adding in the order of restrict_to (the same bits for any thread count).
  std::vector<std::uint32_t> red_start_, red_dofs_;
  bool one_dof_each_ = false;    // red_start_[k] == k: each unknown is one full DOF
  bool forces_current_ = false;  // fint_ is the internal force of u_ (at forces_factor_)
  double forces_factor_ = 0;
  std::vector<double> fint_, r_red_, du_;  // scratch of step / relax, kept between calls
  void expand_prescribed(double factor);
  void restrict_kick_drift(const std::vector<double>& f_ext, bool kick, bool drift);
};

}  // namespace tbc
