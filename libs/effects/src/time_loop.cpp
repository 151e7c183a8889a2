// The quasi-static time loop: hook lists built once, equilibrium by the implicit solver, Heun's
// method with an embedded Euler error estimate for the rate states (creep), automatic splitting
// of every output interval under the effects' stable-step bounds, the error tolerance and a
// largest temperature change per step.
// Section changes below the refactorisation threshold (moduli with temperature) reuse the old
// factor as the preconditioner of conjugate gradients, until that costs more than refactorising.
#include "tbc/effects/time_loop.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "tbc/core/errors.hpp"
#include "tbc/core/format.hpp"
#include "tbc/core/log.hpp"
#include "tbc/core/stop_signal.hpp"
#include "tbc/solver/explicit.hpp"
#include "tbc/solver/implicit.hpp"

namespace tbc {
namespace {

/// Adds the wall time of its scope to a phase, and one call unless `count` is false.
class PhaseScope {
 public:
  explicit PhaseScope(PhaseTime& p, bool count = true) : p_(p) { p_.count += count; }
  ~PhaseScope() { p_.seconds += clock_.seconds(); }
  PhaseScope(const PhaseScope&) = delete;
  PhaseScope& operator=(const PhaseScope&) = delete;

 private:
  PhaseTime& p_;
  Stopwatch clock_;
};

/// Equilibrium solves with factor reuse and counters.
class Equilibrium {
 public:
  /// Factorises the lattice's current sections, or `factored` (a resumed run: the sections the
  /// interrupted run's factor was built from, so that every later solve repeats exactly).
  Equilibrium(Lattice& lat, const DofMap& map, const MechanicalLoad& load, EffectContext& ctx,
              const TimeLoopOptions& opt, TimeLoopReport& rep, std::vector<BeamSection>* factored = nullptr)
      : lat_(lat), map_(map), load_(load), ctx_(ctx), opt_(opt), rep_(rep) {
    if (opt.equilibrium == EquilibriumRoute::kDynamicRelaxation) {
      remember_moduli();  // unused by this route; kept so that checkpoints have one layout
      return;
    }
    if (factored) {
      TBC_VERIFY(factored->size() == lat.bonds.size(), "factored sections of another lattice");
      for (std::size_t k = 0; k < lat.bonds.size(); ++k) std::swap(lat.bonds[k].section, (*factored)[k]);
      {
        PhaseScope timer(rep_.timings.factorisation);
        solver_ = std::make_unique<ImplicitSolver>(lat, map);
      }
      remember_moduli();
      for (std::size_t k = 0; k < lat.bonds.size(); ++k) std::swap(lat.bonds[k].section, (*factored)[k]);
      return;
    }
    {
      PhaseScope timer(rep_.timings.factorisation);
      solver_ = std::make_unique<ImplicitSolver>(lat, map);
    }
    remember_moduli();
    ++rep_.factorisations;
    std::ostringstream os;
    os << "first factorisation: " << solver_->factorisation_flops() << " flop in " << solver_->timings().factorisation
       << " s; a solve " << solver_->solve_flops() << " flop";
    rep_.notes.push_back(os.str());
  }
  /// A solve's wall time, for the note on the cost model (called after the first solve).
  double solve_seconds() const { return solver_ ? solver_->timings().solve : 0.0; }

  /// Checkpoint: the last equilibrium, the sections of the factor and the reuse flags.
  void save(Archive& a) const {
    a.put("equilibrium/u", u_);
    std::vector<double> E(factored_.size()), A(factored_.size()), I(factored_.size());
    for (std::size_t k = 0; k < factored_.size(); ++k) E[k] = factored_[k].E, A[k] = factored_[k].A, I[k] = factored_[k].I;
    a.put("equilibrium/factored_E", std::move(E));
    a.put("equilibrium/factored_A", std::move(A));
    a.put("equilibrium/factored_I", std::move(I));
    a.put_ints("equilibrium/flags", {stale_, refactor_next_});
  }
  /// Sections of the factor from a checkpoint (for the constructor).
  static std::vector<BeamSection> factored_sections(const Archive& a, std::size_t bonds) {
    const auto &E = a.reals("equilibrium/factored_E", bonds), &A = a.reals("equilibrium/factored_A", bonds),
               &I = a.reals("equilibrium/factored_I", bonds);
    std::vector<BeamSection> s(bonds);
    for (std::size_t k = 0; k < bonds; ++k) s[k] = {E[k], A[k], I[k]};
    return s;
  }
  /// The equilibrium state of a checkpoint: u as saved, forces and stress derived from it.
  void restore(const Archive& a) {
    u_ = a.reals("equilibrium/u", lat_.dofs());
    const auto& f = a.ints("equilibrium/flags");
    TBC_VERIFY(f.size() == 2, "equilibrium/flags");
    stale_ = f[0] != 0, refactor_next_ = f[1] != 0;
    derive_from_u();
  }

  /// Solves at time t; fills u, bond forces and stress.
  void solve(double t) {
    if (opt_.equilibrium == EquilibriumRoute::kDynamicRelaxation) return relax(t);
    if (ctx_.sections_changed) {
      ctx_.sections_changed = false;
      double change = 0;
      std::size_t changed = 0;
      for (std::size_t k = 0; k < lat_.bonds.size(); ++k) {
        const double c = std::abs(lat_.bonds[k].section.E - factored_[k].E) / factored_[k].E;
        change = std::max(change, c);
        changed += c > 0;
      }
      // The old factor serves as the preconditioner of conjugate gradients while the change is
      // small (temperature-dependent moduli: a few iterations); a large change (oxide growth
      // turns TC into TGO, E x 25 on its bonds) refactorises: CG would need tens of iterations per
      // solve, dearer than a factorisation (docs/decisions.md, "Refactorisation").
      if (change > ctx_.refactor_threshold) refactorise();
      else stale_ = changed > 0 || stale_;
    }
    if (stale_ && refactor_next_) refactorise();
    const double a = load_.factor(t);
    std::vector<double> f(load_.f_unit.size());
    for (std::size_t d = 0; d < f.size(); ++d) f[d] = a * load_.f_unit[d];
    direct_solve(f, a);
    if (stale_ && !conjugate_gradients(f)) {
      refactorise();
      direct_solve(f, a);
    }
    PhaseScope timer(rep_.timings.solve, false);
    derive_from_u();
  }

  const std::vector<double>& u() const { return u_; }
  const ParticleStress& stress() const { return stress_; }
  const std::vector<BondForces>& bond_forces() const { return bond_forces_; }

 private:
  /// Dynamic relaxation from the last equilibrium. The solver is set up for each solve (Gershgorin
  /// masses of the current sections, O(bonds), small against the relaxation itself) with the
  /// increment's force scale: the external forces plus the eigen-forces f_int(0) of the effects.
  void relax(double t) {
    PhaseScope timer(rep_.timings.solve);
    ctx_.sections_changed = false;
    const double a = load_.factor(t);
    std::vector<double> f(load_.f_unit.size()), zero(lat_.dofs(), 0.0), f_eig, r;
    internal_forces(lat_, zero, Kinematics::kLinear, f_eig);
    for (std::size_t d = 0; d < f.size(); ++d) f[d] = a * load_.f_unit[d], f_eig[d] += f[d];
    restrict_to(map_, f_eig, r);
    if (weights_.size() != r.size()) weights_ = rotation_weights(lat_, map_);  // as relax() weighs its residual
    double s = 0;
    for (std::size_t k = 0; k < r.size(); ++k) s += (weights_[k] * r[k]) * (weights_[k] * r[k]);
    ExplicitOptions o;
    o.kinematics = Kinematics::kLinear;
    o.tolerance = opt_.relaxation_tolerance;
    o.max_steps = opt_.relaxation_max_steps;
    o.reference_force = std::max(std::sqrt(s), 1e-300);
    ExplicitSolver dr(lat_, map_, o);
    if (!u_.empty()) dr.set_displacement(u_);
    // Progress on stderr: one relaxation can take minutes on a large lattice.
    const RelaxResult res = dr.relax(f, a, [&](std::int64_t step, double residual) {
      if (step % 100000 != 0) return;
      std::ostringstream os;
      os << "dynamic relaxation at t = " << t << " s: step " << step << ", residual " << residual << " (tolerance "
         << opt_.relaxation_tolerance << ")";
      log_info(os.str());
    });
    rep_.relaxation_steps += std::size_t(res.steps);
    ++rep_.solves;
    if (!res.converged) {
      std::ostringstream os;
      os << "dynamic relaxation did not reach the relative residual " << opt_.relaxation_tolerance << " within "
         << opt_.relaxation_max_steps << " steps (residual " << res.residual << ")";
      throw NumericalError(os.str());
    }
    u_ = dr.displacement();
    derive_from_u();
  }

  /// Bond forces and Zhou's stress of u_, published in the context.
  void derive_from_u() {
    internal_forces(lat_, u_, Kinematics::kLinear, fint_, &bond_forces_);
    // Small strain, as the linear solver: Zhou's branch vectors in the reference configuration
    // (with x0 + u a 2 % creep elongation alone would raise sigma_xx by 2 % at constant load).
    if (zero_.size() != u_.size()) zero_.assign(u_.size(), 0.0);
    // The areas depend on the reference geometry only (oxide growth changes labels, not centres).
    if (omega_.size() != lat_.particles())
      omega_ = opt_.particle_areas.empty() ? particle_volumes(lat_, opt_.particle_volume) : opt_.particle_areas;
    stress_ = zhou_stress(lat_, zero_, bond_forces_, omega_);
    ctx_.u = &u_;
    ctx_.stress = &stress_;
    ctx_.bond_forces = &bond_forces_;
    ++ctx_.equilibrium_count;
  }
  void remember_moduli() {
    factored_.resize(lat_.bonds.size());
    for (std::size_t k = 0; k < lat_.bonds.size(); ++k) factored_[k] = lat_.bonds[k].section;
  }
  void direct_solve(const std::vector<double>& f, double a) {
    PhaseScope timer(rep_.timings.solve);
    u_ = solver_->solve(f, a);
    ++rep_.solves;
  }
  void refactorise() {
    PhaseScope timer(rep_.timings.factorisation);
    solver_->refactorise();
    remember_moduli();
    ++rep_.factorisations;
    stale_ = false;
    refactor_next_ = false;
  }

  /// Conjugate gradients on the reduced system with the current sections, from the solution of
  /// the old factor, preconditioned by the old factor. False if it needs more than kMaxCg
  /// iterations. Products: K p = f_int(0) - f_int(p) (the lattice is affine in u).
  bool conjugate_gradients(const std::vector<double>& f) {
    PhaseScope timer(rep_.timings.cg, false);
    const std::size_t nr = std::size_t(map_.reduced);
    std::vector<double> zero(lat_.dofs(), 0.0), f_eig, full, tmp;
    internal_forces(lat_, zero, Kinematics::kLinear, f_eig);
    auto precondition = [&](const std::vector<double>& r, std::vector<double>& z) {
      z = solver_->solve_reduced(r);  // K_old^-1 r
      ++rep_.solves;
    };
    auto dot = [](const std::vector<double>& a, const std::vector<double>& b) {
      double s = 0;
      for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
      return s;
    };
    // r = restrict(f + f_int(u)) with the new sections
    internal_forces(lat_, u_, Kinematics::kLinear, full);
    for (std::size_t d = 0; d < full.size(); ++d) full[d] += f[d];
    std::vector<double> r, z, p, Ap, x(nr, 0.0);
    restrict_to(map_, full, r);
    precondition(r, z);
    p = z;
    double rz = dot(r, z);
    double umax = 0;
    for (double v : u_) umax = std::max(umax, std::abs(v));
    for (int it = 0; it < kMaxCg; ++it) {
      expand(map_, p, 0.0, full);
      internal_forces(lat_, full, Kinematics::kLinear, tmp);
      for (std::size_t d = 0; d < tmp.size(); ++d) tmp[d] = f_eig[d] - tmp[d];
      restrict_to(map_, tmp, Ap);
      const double pAp = dot(p, Ap);
      if (!(pAp > 0)) break;
      const double alpha = rz / pAp;
      double dmax = 0;
      for (std::size_t k = 0; k < nr; ++k) {
        x[k] += alpha * p[k];
        r[k] -= alpha * Ap[k];
        dmax = std::max(dmax, std::abs(alpha * p[k]));
      }
      ++rep_.refinement_iterations;
      ++rep_.timings.cg.count;
      if (dmax <= opt_.refinement_tolerance * umax || rz == 0) {
        expand(map_, x, 0.0, full);
        for (std::size_t d = 0; d < u_.size(); ++d) u_[d] += full[d];
        // A stale factor serves every later solve until the sections change again (a whole
        // dwell): once CG needs more than a few iterations, or costs more than a factorisation,
        // the next solve refactorises.
        // Costs by operation counts, not timings, so that the decision repeats exactly (a
        // resumed run equals the uninterrupted one); kSolveRate converts substitution flops.
        const double iteration = kSolveRate * solver_->solve_flops() + 200.0 * double(lat_.bonds.size());
        refactor_next_ = it + 1 > kCheapCg || double(it + 1) * iteration > solver_->factorisation_flops();
        return true;
      }
      precondition(r, z);
      const double rz_new = dot(r, z);
      for (std::size_t k = 0; k < nr; ++k) p[k] = z[k] + (rz_new / rz) * p[k];
      rz = rz_new;
    }
    return false;
  }

  Lattice& lat_;
  const DofMap& map_;
  const MechanicalLoad& load_;
  EffectContext& ctx_;
  const TimeLoopOptions& opt_;
  TimeLoopReport& rep_;
  std::unique_ptr<ImplicitSolver> solver_;
  static constexpr int kMaxCg = 60;
  static constexpr int kCheapCg = 15;
  /// Time of a substitution flop over that of a factorisation flop (dense kernels run faster):
  /// 1.3 on the 45k reference cell (factorisation 1.86 Gflop in 1.09 s, solve 32.5 Mflop in
  /// 0.025 s, one OpenBLAS thread), rounded up.
  static constexpr double kSolveRate = 1.5;
  std::vector<BeamSection> factored_;  ///< the sections the factor was built from
  std::vector<double> weights_;  ///< dynamic relaxation: residual weights per reduced unknown
  bool stale_ = false, refactor_next_ = false;
  std::vector<double> u_, fint_, zero_;
  std::vector<double> omega_;  ///< Omega_i of Zhou's stress (opt_.particle_volume)
  std::vector<BondForces> bond_forces_;
  ParticleStress stress_;
};

}  // namespace

namespace {

/// The lattice state effects change: per bond rest length, eigen-elongations and section; labels.
void save_lattice(const Lattice& lat, Archive& a) {
  const std::size_t m = lat.bonds.size();
  std::vector<double> rest(m), ax(m), tr(m), rot(m), E(m), A(m), I(m);
  for (std::size_t k = 0; k < m; ++k) {
    const BeamBond& b = lat.bonds[k];
    rest[k] = b.rest_length, ax[k] = b.eigen_axial, tr[k] = b.eigen_transverse, rot[k] = b.eigen_rotation;
    E[k] = b.section.E, A[k] = b.section.A, I[k] = b.section.I;
  }
  a.put("lattice/rest_length", std::move(rest));
  a.put("lattice/eigen_axial", std::move(ax));
  a.put("lattice/eigen_transverse", std::move(tr));
  a.put("lattice/eigen_rotation", std::move(rot));
  a.put("lattice/section_E", std::move(E));
  a.put("lattice/section_A", std::move(A));
  a.put("lattice/section_I", std::move(I));
  a.put_ints("lattice/layer", std::vector<std::int64_t>(lat.layer.begin(), lat.layer.end()));
}

void restore_lattice(Lattice& lat, const Archive& a) {
  const std::size_t m = lat.bonds.size();
  const auto &rest = a.reals("lattice/rest_length", m), &ax = a.reals("lattice/eigen_axial", m),
             &tr = a.reals("lattice/eigen_transverse", m), &E = a.reals("lattice/section_E", m),
             &A = a.reals("lattice/section_A", m), &I = a.reals("lattice/section_I", m);
  for (std::size_t k = 0; k < m; ++k) {
    BeamBond& b = lat.bonds[k];
    b.rest_length = rest[k], b.eigen_axial = ax[k], b.eigen_transverse = tr[k];
    b.section = {E[k], A[k], I[k]};
  }
  if (a.has("lattice/eigen_rotation")) {  // absent from checkpoints of lattices without it: zero
    const auto& rot = a.reals("lattice/eigen_rotation", m);
    for (std::size_t k = 0; k < m; ++k) lat.bonds[k].eigen_rotation = rot[k];
  }
  const auto& layer = a.ints("lattice/layer");
  if (layer.size() != lat.particles()) throw IoError(a.source + ": lattice/layer: " + std::to_string(layer.size()) + " labels for " + std::to_string(lat.particles()) + " particles");
  for (std::size_t p = 0; p < layer.size(); ++p) lat.layer[p] = std::uint8_t(layer[p]);
}

/// The context's own state: the shared half-beam references, clock and flags (each save_* below
/// is followed by its restore_*, entry for entry). What an effect keeps, it saves itself
/// (Effect::save under effect/<k>_<name>/).
void save_context(const EffectContext& ctx, const Lattice& lat, Archive& a) {
  if (!ctx.half_reference.empty()) {
    std::vector<double> h(2 * lat.bonds.size());
    for (std::size_t k = 0; k < lat.bonds.size(); ++k) h[2 * k] = ctx.half_reference[k][0], h[2 * k + 1] = ctx.half_reference[k][1];
    a.put("context/half_reference", std::move(h));
  }
  a.put("context/clock", {ctx.time, ctx.temperature});
  a.put_ints("context/flags", {ctx.sections_changed, ctx.geometry_changed});
}

void restore_context(EffectContext& ctx, const Lattice& lat, const Archive& a) {
  if (!ctx.half_reference.empty()) {
    const auto& h = a.reals("context/half_reference", 2 * lat.bonds.size());
    for (std::size_t k = 0; k < lat.bonds.size(); ++k) ctx.half_reference[k] = {h[2 * k], h[2 * k + 1]};
  }
  const auto& c = a.reals("context/clock", 2);
  ctx.time = c[0], ctx.temperature = c[1];
  const auto& fl = a.ints("context/flags");
  if (fl.size() != 2) throw IoError(a.source + ": context/flags: expected 2 values");
  ctx.sections_changed = fl[0] != 0, ctx.geometry_changed = fl[1] != 0;
}

/// The report so far: counts, the step history, the extremes and the notes.
void save_report(const TimeLoopReport& rep, Archive& a) {
  a.put_ints("report/counts", {std::int64_t(rep.steps), std::int64_t(rep.rejected), std::int64_t(rep.solves),
                               std::int64_t(rep.factorisations), std::int64_t(rep.refinement_iterations), std::int64_t(rep.stages),
                               std::int64_t(rep.relaxation_steps)});
  a.put("report/step_end", rep.step_end);
  a.put("report/step_size", rep.step_size);
  a.put_ints("report/interval_steps", std::vector<std::int64_t>(rep.interval_steps.begin(), rep.interval_steps.end()));
  a.put("report/extremes", {rep.smallest_step, rep.largest_step});
  std::string notes;
  for (const auto& n : rep.notes) notes += n + "\n";
  a.put_text("report/notes", notes);
}

void restore_report(TimeLoopReport& rep, const Archive& a) {
  const auto& ri = a.ints("report/counts");
  if (ri.size() != 7) throw IoError(a.source + ": report/counts: expected 7 values");
  rep.steps = std::size_t(ri[0]), rep.rejected = std::size_t(ri[1]), rep.solves = std::size_t(ri[2]);
  rep.factorisations = std::size_t(ri[3]), rep.refinement_iterations = std::size_t(ri[4]), rep.stages = std::size_t(ri[5]);
  rep.relaxation_steps = std::size_t(ri[6]);
  rep.step_end = a.reals("report/step_end");
  rep.step_size = a.reals("report/step_size");
  for (auto v : a.ints("report/interval_steps")) rep.interval_steps.push_back(std::size_t(v));
  const auto& ex = a.reals("report/extremes", 2);
  rep.smallest_step = ex[0], rep.largest_step = ex[1];
  std::istringstream notes(a.text("report/notes"));
  for (std::string line; std::getline(notes, line);) rep.notes.push_back(line);
}

/// First non-finite entry of v, or v.size().
std::size_t first_non_finite(const std::vector<double>& v) {
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k])) return k;
  return v.size();
}

/// "effect <name><sep><entry>" for entry q of the concatenated rate state.
std::string rate_state_entry(const std::vector<Effect*>& on_rate, const std::vector<std::size_t>& offset, std::size_t q,
                             const char* sep) {
  std::size_t r = on_rate.size() - 1;
  while (r > 0 && offset[r] > q) --r;
  return "effect " + on_rate[r]->name() + sep + on_rate[r]->state_entry(q - offset[r]);
}

std::string bond_name(const Lattice& lat, std::size_t k) {
  return "bond " + std::to_string(k) + " (particles " + std::to_string(lat.bonds[k].i) + "-" + std::to_string(lat.bonds[k].j) + ")";
}

/// Where the state holds NaN or Inf ("field 'uy' of particle 12"), or "" when all is finite.
std::string non_finite_state(const Lattice& lat, const std::vector<double>& u, const ParticleStress& s,
                             const std::vector<Effect*>& on_rate, const std::vector<double>& y,
                             const std::vector<std::size_t>& offset) {
  if (std::size_t d = first_non_finite(u); d < u.size()) {
    static const char* comp[] = {"ux", "uy", "theta"};
    if (d >= 3 * lat.particles()) return "displacement of mirror line " + std::to_string(d - 3 * lat.particles());
    return "field '" + std::string(comp[d % 3]) + "' of particle " + std::to_string(d / 3);
  }
  for (const auto& [name, v] : {std::pair<const char*, const std::vector<double>*>{"sxx", &s.xx}, {"syy", &s.yy}, {"sxy", &s.xy}})
    if (std::size_t p = first_non_finite(*v); p < v->size()) return "field '" + std::string(name) + "' of particle " + std::to_string(p);
  if (std::size_t q = first_non_finite(y); q < y.size()) return "state of " + rate_state_entry(on_rate, offset, q, ": ");
  for (std::size_t k = 0; k < lat.bonds.size(); ++k) {
    const BeamBond& b = lat.bonds[k];
    if (!std::isfinite(b.rest_length)) return "rest length of " + bond_name(lat, k);
    if (!std::isfinite(b.eigen_axial + b.eigen_transverse + b.eigen_rotation)) return "eigen-elongation of " + bond_name(lat, k);
    if (!std::isfinite(b.section.E * b.section.A * b.section.I)) return "section of " + bond_name(lat, k);
  }
  return "";
}

/// After bonds broke: "" when every group of particles still joined by unbroken bonds holds a
/// prescribed DOF or an unbroken mirror bond, else what came loose (a fragment held by nothing
/// but the broken bonds' residual stiffness: the structure has failed).
std::string loose_fragment(const Lattice& lat, const DofMap& map, const std::vector<double>& factor) {
  const std::size_t n = lat.particles();
  std::vector<std::size_t> parent(n);
  for (std::size_t p = 0; p < n; ++p) parent[p] = p;
  auto root = [&](std::size_t p) {
    while (parent[p] != p) p = parent[p] = parent[parent[p]];
    return p;
  };
  std::vector<std::uint8_t> held(n, 0);
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t c = 0; c < 3; ++c)
      if (map.index[3 * p + c] < 0) held[p] = 1;
  for (std::size_t k = 0; k < lat.bonds.size(); ++k) {
    if (factor[k] <= 1e-2) continue;  // broken (the residual stiffness is at most 1e-2)
    const BeamBond& b = lat.bonds[k];
    if (b.mirror >= 0) {
      held[std::size_t(b.i)] = 1;
      continue;
    }
    parent[root(std::size_t(b.i))] = root(std::size_t(b.j));
  }
  std::vector<std::uint8_t> root_held(n, 0);
  for (std::size_t p = 0; p < n; ++p)
    if (held[p]) root_held[root(p)] = 1;
  std::vector<std::size_t> size(n, 0);
  std::vector<double> sx(n, 0), sy(n, 0);
  std::size_t worst = n;
  for (std::size_t p = 0; p < n; ++p) {
    const std::size_t r = root(p);
    if (root_held[r]) continue;
    ++size[r], sx[r] += lat.x0[p], sy[r] += lat.y0[p];
    if (worst == n || size[r] > size[worst]) worst = r;
  }
  if (worst == n) return "";
  std::size_t loose = 0;
  for (std::size_t p = 0; p < n; ++p) loose += !root_held[root(p)];
  std::ostringstream os;
  os << loose << " particle(s) are held by no support any more; the largest loose fragment has " << size[worst]
     << " particle(s) around (" << sx[worst] / double(size[worst]) << ", " << sy[worst] / double(size[worst]) << ") m";
  return os.str();
}

}  // namespace

TimeLoopReport run_time_loop(Lattice& lat, const DofMap& map, const MaterialSet& materials,
                             const std::map<std::uint8_t, MicroMaterial>& micro,
                             const MechanicalLoad& load, const TemperatureHistory& history,
                             std::vector<std::unique_ptr<Effect>>& effects,
                             const TimeLoopOptions& opt) {
  Stopwatch clock;
  TimeLoopReport rep;
  rep.integrator = opt.integrator == CreepIntegrator::kRungeKuttaChebyshev ? "rkc" : "heun";
  if (load.f_unit.size() != lat.dofs()) throw InputError("time loop: the load vector does not match the lattice");
  for (std::size_t k = 0; k < opt.output_times.size(); ++k)
    if (opt.output_times[k] < 0 || (k && !(opt.output_times[k] > opt.output_times[k - 1])))
      throw InputError("time loop: output times must be >= 0 and strictly increasing");

  // Context and the fields the present effects ask for.
  EffectContext ctx;
  ctx.lattice = &lat;
  ctx.materials = &materials;
  ctx.micro = micro;
  ctx.plane_strain = opt.plane_strain;
  std::set<std::string> fields;
  for (const auto& e : effects) {
    ctx.effects.push_back(e.get());
    rep.effects.push_back(e->name());
    for (const auto& f : e->required_fields()) fields.insert(f);
  }
  if (fields.count("bond_half_reference")) {
    ctx.half_reference.resize(lat.bonds.size());
    for (std::size_t k = 0; k < lat.bonds.size(); ++k)
      ctx.half_reference[k] = {0.5 * lat.bonds[k].length0, 0.5 * lat.bonds[k].length0};
  }
  // One list per hook: the loop walks only these.
  std::vector<Effect*> on_T, on_incr, on_rate, on_update, on_damage;
  for (auto& e : effects) {
    const unsigned h = e->hooks();
    if (h & kHookDamage) on_damage.push_back(e.get());
    if (h & kHookTemperature) on_T.push_back(e.get());
    if (h & kHookIncrement) on_incr.push_back(e.get());
    if (h & kHookRate) on_rate.push_back(e.get());
    if (h & kHookUpdate) on_update.push_back(e.get());
  }
  ctx.time = 0;
  ctx.temperature = history(0.0);  // init sees the state at t = 0 (tgo_growth starts its clock there)
  {
    PhaseScope timer(rep.timings.effects, false);
    for (auto& e : effects) e->init(ctx);
  }
  for (auto& e : effects) ctx.refactor_threshold = std::max(ctx.refactor_threshold, e->refactor_threshold());
  auto effect_prefix = [&](std::size_t k) { return "effect/" + std::to_string(k) + "_" + effects[k]->name() + "/"; };

  auto set_temperature = [&](double t) {
    PhaseScope timer(rep.timings.effects);
    ctx.time = t;
    ctx.temperature = history(t);
    for (Effect* e : on_T) e->on_temperature(ctx, ctx.temperature);
  };
  set_temperature(0.0);
  ctx.sections_changed = false;  // the first factorisation sees the sections at t = 0

  // The loop's own state: time, the next output, the step control of the current interval.
  double t = 0;
  std::size_t next_out = 0, steps_here = 0;
  double h_min = std::numeric_limits<double>::infinity(), h_max = 0;
  double dt_try = opt.first_step;
  if (!on_damage.empty() && opt.equilibrium == EquilibriumRoute::kDynamicRelaxation)
    throw InputError("effect " + on_damage[0]->name() + " needs the implicit route ([solver] type = \"implicit\"): "
                     "dynamic relaxation does not settle in reasonable time once broken bonds hold discs by their "
                     "residual stiffness");
  // Damage: the largest increment while bonds break (halved when more than the bound break in
  // one increment, doubled back after an increment within it).
  double dt_damage = std::numeric_limits<double>::infinity();
  std::size_t damage_bound = std::numeric_limits<std::size_t>::max();
  for (Effect* e : on_damage) damage_bound = std::min(damage_bound, e->max_breaks_per_increment());
  double wall_before = 0;  // wall seconds of the interrupted run(s)
  const Archive* rs = opt.resume;
  std::unique_ptr<Equilibrium> eq_ptr;
  if (rs) {
    // Effects first (set_state may touch the bonds), then the lattice and the context as saved.
    for (std::size_t k = 0; k < effects.size(); ++k) effects[k]->restore(ctx, *rs, effect_prefix(k));
    restore_lattice(lat, *rs);
    restore_context(ctx, lat, *rs);
    const auto& st = rs->reals("loop/state", 5);
    t = st[0], dt_try = st[1], h_min = st[2], h_max = st[3], wall_before = st[4];
    if (!on_damage.empty()) dt_damage = rs->reals("loop/damage_step", 1)[0];
    const auto& ls = rs->ints("loop/position");
    if (ls.size() != 2 || ls[0] < 0 || std::size_t(ls[0]) > opt.output_times.size())
      throw IoError(rs->source + ": loop/position: not a position of this run's output times");
    next_out = std::size_t(ls[0]), steps_here = std::size_t(ls[1]);
    restore_report(rep, *rs);
    std::vector<BeamSection> factored = Equilibrium::factored_sections(*rs, lat.bonds.size());
    eq_ptr = std::make_unique<Equilibrium>(lat, map, load, ctx, opt, rep, &factored);
    eq_ptr->restore(*rs);
  } else {
    eq_ptr = std::make_unique<Equilibrium>(lat, map, load, ctx, opt, rep);
  }
  Equilibrium& eq = *eq_ptr;

  // Rate state: the states of all rate effects, concatenated.
  std::vector<std::size_t> offset;
  std::size_t n_state = 0;
  for (Effect* e : on_rate) {
    offset.push_back(n_state);
    n_state += e->state_size();
  }
  std::vector<double> y(n_state), k1(n_state), k2(n_state), y_try(n_state), part;
  auto get_state = [&](std::vector<double>& out) {
    for (std::size_t r = 0; r < on_rate.size(); ++r) {
      on_rate[r]->get_state(part);
      std::copy(part.begin(), part.end(), out.begin() + std::ptrdiff_t(offset[r]));
    }
  };
  auto set_state = [&](const std::vector<double>& in) {
    PhaseScope timer(rep.timings.effects);
    for (std::size_t r = 0; r < on_rate.size(); ++r) {
      part.assign(in.begin() + std::ptrdiff_t(offset[r]), in.begin() + std::ptrdiff_t(offset[r] + on_rate[r]->state_size()));
      on_rate[r]->set_state(ctx, part);
    }
  };
  auto rates = [&](std::vector<double>& out) {
    PhaseScope timer(rep.timings.creep_law);
    for (std::size_t r = 0; r < on_rate.size(); ++r) {
      on_rate[r]->rate(ctx, part);
      std::copy(part.begin(), part.end(), out.begin() + std::ptrdiff_t(offset[r]));
    }
  };
  auto stable_step = [&]() {
    PhaseScope timer(rep.timings.creep_law);
    double dt = opt.max_increment;
    for (Effect* e : on_rate) dt = std::min(dt, e->stable_step(ctx));
    return dt;
  };
  auto scale = [&]() {
    PhaseScope timer(rep.timings.creep_law);
    double s = 0;
    for (Effect* e : on_rate) s = std::max(s, e->state_scale(ctx));
    return s > 0 ? s : 1.0;
  };
  get_state(y);

  // Runge-Kutta-Chebyshev, second order, damping 2/13 (Sommeijer, Shampine, Verwer 1998): s
  // stages are stable for dt rho <= 0.653 (s^2 - 1), so s grows as the square root of the step
  // over the relaxation time and any step is stable; embedded error estimate of the paper.
  const bool rkc = opt.integrator == CreepIntegrator::kRungeKuttaChebyshev;
  constexpr int kMaxStages = 64;
  auto rkc_largest_step = [&](double rho) {
    return rho > 0 ? double(kMaxStages * kMaxStages - 1) / (1.54 * rho) : std::numeric_limits<double>::infinity();
  };
  std::vector<double> Y1(n_state), Y2(n_state), Yj(n_state), F(n_state);
  auto rkc_step = [&](double t0, double h, double rho, const std::vector<double>& y0) {
    const int stages = std::clamp(1 + int(std::sqrt(1.0 + 1.54 * h * rho)), 2, kMaxStages);
    const double w0 = 1.0 + (2.0 / 13.0) / double(stages * stages);
    std::vector<double> T(stages + 1), dT(stages + 1), d2T(stages + 1), b(stages + 1), c(stages + 1);
    T[0] = 1, T[1] = w0, dT[0] = 0, dT[1] = 1, d2T[0] = 0, d2T[1] = 0;
    for (int j = 2; j <= stages; ++j) {
      T[j] = 2 * w0 * T[j - 1] - T[j - 2];
      dT[j] = 2 * T[j - 1] + 2 * w0 * dT[j - 1] - dT[j - 2];
      d2T[j] = 4 * dT[j - 1] + 2 * w0 * d2T[j - 1] - d2T[j - 2];
    }
    const double w1 = dT[stages] / d2T[stages];
    for (int j = 2; j <= stages; ++j) b[j] = d2T[j] / (dT[j] * dT[j]), c[j] = w1 * d2T[j] / dT[j];
    b[0] = b[1] = b[2];
    c[0] = 0, c[1] = c[2] / dT[2];
    const double mu1 = b[1] * w1;
    for (std::size_t q = 0; q < n_state; ++q) Y2[q] = y0[q], Y1[q] = y0[q] + mu1 * h * k1[q];
    for (int j = 2; j <= stages; ++j) {
      const double ts = t0 + c[j - 1] * h;
      set_temperature(ts);
      set_state(Y1);
      eq.solve(ts);
      rates(F);
      const double mu = 2 * b[j] * w0 / b[j - 1], nu = -b[j] / b[j - 2], mut = 2 * b[j] * w1 / b[j - 1];
      const double gamt = -(1.0 - b[j - 1] * T[j - 1]) * mut;
      for (std::size_t q = 0; q < n_state; ++q)
        Yj[q] = (1 - mu - nu) * y0[q] + mu * Y1[q] + nu * Y2[q] + mut * h * F[q] + gamt * h * k1[q];
      std::swap(Y2, Y1);
      std::swap(Y1, Yj);
    }
    y = Y1;  // Y_s
    set_temperature(t0 + h);
    set_state(y);
    eq.solve(t0 + h);
    rates(F);
    double emax = 0;
    for (std::size_t q = 0; q < n_state; ++q)
      emax = std::max(emax, std::abs((12.0 * (y0[q] - y[q]) + 6.0 * h * (k1[q] + F[q])) / 15.0));
    rep.stages += std::size_t(stages);
    return emax / (opt.tolerance * scale());
  };

  // The damage cascade at time `time`: damage from the last equilibrium, re-equilibrate, again,
  // until no bond changes; stops early once more than `bound` bonds broke. Returns the bonds
  // that broke. NumericalError when a fragment comes loose or the cascade does not settle.
  constexpr std::size_t kMaxCascade = 500;
  std::size_t cascade_solves = 0, unstable_notes = 0;
  if (rs && !on_damage.empty()) {
    const auto& dc = rs->ints("loop/damage_counts");
    if (dc.size() != 2) throw IoError(rs->source + ": loop/damage_counts: expected 2 values");
    cascade_solves = std::size_t(dc[0]), unstable_notes = std::size_t(dc[1]);
  }
  auto cascade = [&](double time, std::size_t bound) {
    std::size_t broke = 0;
    for (std::size_t it = 0;; ++it) {
      std::size_t changed = 0, broke_now = 0;
      {
        PhaseScope timer(rep.timings.effects);
        for (Effect* e : on_damage) {
          const DamageUpdate d = e->update_damage(ctx);
          changed += d.changed, broke_now += d.newly_broken;
        }
      }
      broke += broke_now;
      if (!changed) break;
      if (broke_now) {
        const std::string loose = loose_fragment(lat, map, *ctx.bond_stiffness_factor);
        if (!loose.empty())
          throw NumericalError("bond failure: the structure has failed: " + loose + " after " + std::to_string(broke) +
                               " bond(s) broke in this increment; the run stops here");
      }
      if (broke > bound) break;
      if (it >= kMaxCascade)
        throw NumericalError("bond failure: the structure has failed: damage still grows after " + std::to_string(kMaxCascade) +
                             " re-equilibrations at fixed load (no equilibrium: the load exceeds what the damaged "
                             "structure carries; " + std::to_string(broke) + " bond(s) broke in this increment); the run stops here");
      eq.solve(time);
      ++cascade_solves;
    }
    return broke;
  };

  if (!rs) {
    eq.solve(t);
    if (opt.equilibrium == EquilibriumRoute::kImplicit) rep.notes.back() += " in " + format_number(eq.solve_seconds(), 4) + " s";
    if (!on_damage.empty()) cascade(t, std::numeric_limits<std::size_t>::max());
  }
  auto output = [&](double time) {
    if (!opt.on_output) return;
    PhaseScope timer(rep.timings.output);
    TimeLoopFrame fr{time, ctx.temperature, &eq.u(), &eq.stress(), &eq.bond_forces(), &effects, &ctx};
    opt.on_output(fr);
  };
  auto where = [&]() {
    std::ostringstream os;
    os << "t = " << format_number(ctx.time, 4) << " s, T = " << format_number(ctx.temperature, 4) << " degC, increment " << rep.steps + 1;
    return os.str();
  };
  auto checkpoint = [&]() {
    PhaseScope timer(rep.timings.checkpoint);
    Archive a;
    for (std::size_t k = 0; k < effects.size(); ++k) effects[k]->save(a, effect_prefix(k));
    save_lattice(lat, a);
    save_context(ctx, lat, a);
    eq.save(a);
    a.put("loop/state", {t, dt_try, h_min, h_max, wall_before + clock.seconds()});
    if (!on_damage.empty()) {
      a.put("loop/damage_step", dt_damage);
      a.put_ints("loop/damage_counts", {std::int64_t(cascade_solves), std::int64_t(unstable_notes)});
    }
    a.put_ints("loop/position", {std::int64_t(next_out), std::int64_t(steps_here)});
    save_report(rep, a);
    opt.on_checkpoint(a);
  };

  const auto& breaks = history.times();
  std::string last_rejection;  // where the last rejected step went non-finite, for the min_step message
  while (next_out < opt.output_times.size()) {
    const double t_out = opt.output_times[next_out];
    if (t_out <= t) {  // an output at the current time (t = 0), or one already passed
      if (t_out == t) output(t);
      ++next_out;
      continue;
    }
    try {
     // With damage, the state before the increment, to take it again shorter when too many bonds
     // break in it (the lattice, the context, the effects, the equilibrium, the rate state).
     Archive before;
     std::vector<double> y_before;
     double dt_try_before = dt_try;
     if (!on_damage.empty()) {
       for (std::size_t k = 0; k < effects.size(); ++k) effects[k]->save(before, effect_prefix(k));
       save_lattice(lat, before);
       save_context(ctx, lat, before);
       eq.save(before);
       y_before = y;
     }
     for (;;) {
      // End the increment at the next output time or temperature table point.
      double t_end = t_out;
      auto b = std::upper_bound(breaks.begin(), breaks.end(), t * (1 + 1e-14) + 1e-12);
      if (b != breaks.end()) t_end = std::min(t_end, *b);
      double dt = std::min({t_end - t, opt.max_increment, dt_damage});
      if (!on_damage.empty()) {  // damage is path-dependent: resolve the temperature history as creep does
        const double dT = std::abs(history(t + dt) - history(t));  // T is linear up to t_end
        if (dT > opt.max_temperature_step) dt *= opt.max_temperature_step / dT;
      }
      double err = 0;
      // Rate states that cannot change over this increment (T linear in it: both ends) are skipped.
      bool rate_now = false;
      for (Effect* e : on_rate)
        rate_now = rate_now || e->rate_active(ctx, history(t)) || e->rate_active(ctx, history(t + dt));
      if (rate_now) {
        const double dt_stable = rkc ? std::numeric_limits<double>::infinity() : stable_step();
        if (!(dt_try > 0)) dt_try = std::isfinite(dt_stable) ? dt_stable : dt;
        dt = std::min({dt, dt_try, dt_stable});
        const double dT = std::abs(history(t + dt) - history(t));  // T is linear over the increment
        if (dT > opt.max_temperature_step) dt *= opt.max_temperature_step / dT;
        if (t + dt > t_end - 1e-9 * dt) dt = t_end - t;  // no sliver before a break point
        rates(k1);
        const std::vector<double> y0 = y;
        double rho = 0;  // RKC: spectral radius bound at y0, with a margin of 2 for the bound itself
        if (rkc) {
          PhaseScope timer(rep.timings.creep_law);
          for (Effect* e : on_rate) rho = std::max(rho, 2.0 * e->spectral_radius(ctx));
          dt = std::min(dt, rkc_largest_step(rho));
          if (t + dt > t_end - 1e-9 * dt) dt = t_end - t;
        }
        auto note_rejection = [&](double e) {
          ++rep.rejected;
          if (std::isfinite(e)) return;
          if (const std::size_t q = first_non_finite(y); q < y.size())
            last_rejection = "; the last rejected step went non-finite in " + rate_state_entry(on_rate, offset, q, ", ");
        };
        for (;;) {
          if (dt < opt.min_step)
            throw NumericalError("time loop: step " + format_number(dt, 4) + " s at t = " + format_number(t, 4) +
                                 " s is below min_step (error control cannot meet the tolerance)" + last_rejection);
          if (rkc) {
            err = rkc_step(t, dt, rho, y0);
            if (std::isfinite(err) && err <= 1.0) break;
            note_rejection(err);
            dt *= std::isfinite(err) ? std::max(0.1, 0.8 / std::cbrt(err)) : 0.1;
            set_temperature(t);
            set_state(y0);
            eq.solve(t);
            continue;
          }
          // Heun with the embedded Euler step as the error estimate.
          const double t1 = t + dt;
          set_temperature(t1);
          for (std::size_t q = 0; q < n_state; ++q) y_try[q] = y0[q] + dt * k1[q];
          set_state(y_try);
          eq.solve(t1);
          rates(k2);
          double emax = 0;
          for (std::size_t q = 0; q < n_state; ++q) {
            y[q] = y0[q] + 0.5 * dt * (k1[q] + k2[q]);
            emax = std::max(emax, std::abs(0.5 * dt * (k2[q] - k1[q])));
          }
          err = emax / (opt.tolerance * scale());
          if (std::isfinite(err) && err <= 1.0) break;
          note_rejection(err);
          dt *= std::max(0.2, 0.9 / std::sqrt(err));
          if (!std::isfinite(err)) dt *= 0.2;
          set_temperature(t);
          set_state(y0);
          eq.solve(t);  // stress at t again (k1 stays valid)
        }
        if (rkc) {
          dt_try = dt * std::min(5.0, 0.8 / std::cbrt(std::max(err, 1e-6)));
        } else {
          set_state(y);
          dt_try = dt * std::min(2.0, 0.9 / std::sqrt(std::max(err, 1e-4)));
        }
      } else {
        set_temperature(t + dt);
      }
      const double t0 = t;
      t = (t_end - (t + dt) < 1e-12 * std::max(1.0, t_end)) ? t_end : t + dt;
      ctx.time = t;
      if (!(rkc && rate_now)) eq.solve(t);  // an RKC step ends at its equilibrium already
      if (!on_incr.empty()) {
        ctx.geometry_changed = false;
        {
          PhaseScope timer(rep.timings.effects);
          for (Effect* e : on_incr) e->end_increment(ctx, t0, t);
        }
        if (ctx.sections_changed || ctx.geometry_changed) eq.solve(t);  // re-equilibrate after discrete changes
        if (!on_rate.empty()) get_state(y);
      }
      if (!on_damage.empty()) {
        std::size_t broke = cascade(t, damage_bound);
        const double h = t - t0, h_floor = std::max(opt.min_step, 1e-6 * t_out);
        if (broke > damage_bound && h <= h_floor * (1 + 1e-9)) {
          // Even the shortest increment breaks more than the bound: the crack grows at fixed
          // load (unstable growth); the cascade runs to its end at this time.
          eq.solve(t);
          ++cascade_solves;
          broke += cascade(t, std::numeric_limits<std::size_t>::max());
          if (unstable_notes++ < 10)
            rep.notes.push_back("bond failure: " + std::to_string(broke) + " bonds broke at fixed load at t = " + format_number(t, 4) +
                                " s (unstable crack growth: more than max_breaks_per_increment = " +
                                std::to_string(damage_bound) + " even in an increment of " + format_number(h, 4) + " s)");
        } else if (broke > damage_bound) {
          // Take the increment again, half as long, from the state before it.
          for (std::size_t k = 0; k < effects.size(); ++k) effects[k]->restore(ctx, before, effect_prefix(k));
          restore_lattice(lat, before);
          restore_context(ctx, lat, before);
          eq.restore(before);
          ctx.sections_changed = true;  // the factor is that of the damaged bonds
          y = y_before, dt_try = dt_try_before;
          t = t0;
          dt_damage = std::max(0.5 * h, h_floor);
          ++rep.rejected;
          continue;
        }
        if (broke <= damage_bound / 2 && std::isfinite(dt_damage)) dt_damage *= 2;
      }
      if (!on_update.empty()) {
        PhaseScope timer(rep.timings.effects);
        for (Effect* e : on_update) e->update_state(ctx);
      }
      // NaN / Inf anywhere stops the run here, before a checkpoint could keep the bad state.
      const std::string bad = non_finite_state(lat, eq.u(), eq.stress(), on_rate, y, offset);
      if (!bad.empty()) throw NumericalError("non-finite " + bad);
      ++rep.steps;
      if (rep.steps > opt.max_steps) throw NumericalError("time loop: more than max_steps increments");
      ++steps_here;
      rep.step_end.push_back(t);
      rep.step_size.push_back(t - t0);
      h_min = std::min(h_min, t - t0);
      h_max = std::max(h_max, t - t0);
      break;
     }
    } catch (const NumericalError& e) {
      throw NumericalError(std::string(e.what()) + " (time loop at " + where() + ")");
    }
    if (t >= t_out) {  // the output interval is complete
      rep.interval_steps.push_back(steps_here);
      rep.smallest_step = std::min(rep.smallest_step, h_min);
      rep.largest_step = std::max(rep.largest_step, h_max);
      if (steps_here > 1)
        rep.notes.push_back("output interval to " + format_number(t_out, 4) + " s split into " + std::to_string(steps_here) +
                            " steps (" + format_number(h_min, 4) + " .. " + format_number(h_max, 4) + " s)");
      output(t);
      ++next_out;
      steps_here = 0;
      h_min = std::numeric_limits<double>::infinity(), h_max = 0;
    }
    // A consistent state between increments: checkpoint when due, stop when asked to.
    const int sig = opt.stop_requested ? opt.stop_requested() : 0;
    if (opt.on_checkpoint && (sig || (opt.checkpoint_due && opt.checkpoint_due(rep.steps)))) checkpoint();
    if (sig)
      throw Interrupted(sig, std::string("stopped by ") + signal_name(sig) + " after increment " + std::to_string(rep.steps) +
                                 " at t = " + format_number(t, 4) + " s" + (opt.on_checkpoint ? " (checkpoint written)" : " (no checkpoint)"));
  }
  if (!on_damage.empty())
    rep.notes.push_back("bond failure: " + std::to_string(cascade_solves) + " re-equilibration(s) after damage" +
                        (rep.rejected ? ", " + std::to_string(rep.rejected) + " increment(s) taken again shorter or rejected" : std::string()));
  rep.wall_seconds = wall_before + clock.seconds();
  TimeLoopTimings& tm = rep.timings;
  tm.other.seconds = clock.seconds();
  for (const PhaseTime* p : {&tm.factorisation, &tm.solve, &tm.cg, &tm.creep_law, &tm.effects, &tm.output, &tm.checkpoint})
    tm.other.seconds -= p->seconds;
  tm.other.seconds = std::max(tm.other.seconds, 0.0);
  return rep;
}

std::vector<FieldSpec> effect_output_fields(const std::vector<std::unique_ptr<Effect>>& effects) {
  std::vector<FieldSpec> out;
  std::map<std::string, std::string> owner;  // dataset (site-qualified) -> effect
  for (const auto& e : effects)
    for (const FieldSpec& f : e->output_fields()) {
      for (const auto& d : f.datasets()) {
        const std::string key = (f.site == FieldSpec::Site::kBond ? "bonds/" : "") + d;
        if (auto [it, fresh] = owner.emplace(key, e->name()); !fresh)
          throw InputError("effects " + it->second + " and " + e->name() + " both write the output field '" + key + "'");
      }
      out.push_back(f);
    }
  return out;
}

namespace {
/// Each effect fills exactly the datasets of its declarations of `site` (a programming error otherwise).
void fill_declared(const Effect& e, const EffectContext& ctx, FieldSpec::Site site,
                   std::map<std::string, std::vector<double>>& fields) {
  std::map<std::string, std::vector<double>> own;
  if (site == FieldSpec::Site::kBond) e.bond_frame_fields(ctx, own);
  else e.frame_fields(ctx, own);
  std::set<std::string> declared;
  for (const FieldSpec& f : e.output_fields())
    if (f.site == site)
      for (const auto& d : f.datasets()) declared.insert(d);
  for (auto& [name, v] : own) {
    TBC_VERIFY(declared.erase(name) == 1, "effect " + e.name() + " fills the output field '" + name + "', which it does not declare (output_fields)");
    fields[name] = std::move(v);
  }
  TBC_VERIFY(declared.empty(), "effect " + e.name() + " declares the output field '" + (declared.empty() ? "" : *declared.begin()) +
                                   "' and does not fill it");
}
}  // namespace

void add_effect_bond_fields(const TimeLoopFrame& frame, std::map<std::string, std::vector<double>>& fields) {
  if (!frame.context) return;
  for (const auto& e : *frame.effects) fill_declared(*e, *frame.context, FieldSpec::Site::kBond, fields);
}

std::string effect_frame_notes(const TimeLoopFrame& frame) {
  std::string s;
  if (!frame.context) return s;
  for (const auto& e : *frame.effects)
    if (std::string n = e->frame_note(*frame.context); !n.empty()) s += (s.empty() ? "" : "; ") + n;
  return s;
}

void add_effect_fields(const TimeLoopFrame& frame, std::map<std::string, std::vector<double>>& fields) {
  if (!frame.context) return;
  for (const auto& e : *frame.effects) fill_declared(*e, *frame.context, FieldSpec::Site::kParticle, fields);
  if (!frame.context->plane_strain) return;
  const ParticleStress& s = *frame.stress;
  std::vector<double> zz = out_of_plane_stress(*frame.context, s), vm(zz.size());
  for (std::size_t p = 0; p < zz.size(); ++p) vm[p] = von_mises_3d(s.xx[p], s.yy[p], zz[p], s.xy[p]);
  fields["szz"] = std::move(zz);
  fields["von_mises"] = std::move(vm);
}

nlohmann::json summary_json(const TimeLoopReport& r) {
  nlohmann::json j;
  j["effects"] = r.effects;
  j["creep_steps"] = r.steps;
  j["rejected_steps"] = r.rejected;
  j["time_steps"] = {{"end", r.step_end}, {"size", r.step_size}};
  j["interval_steps"] = r.interval_steps;
  j["factorisations"] = r.factorisations;
  j["solves"] = r.solves;
  j["refinement_iterations"] = r.refinement_iterations;
  j["relaxation_steps"] = r.relaxation_steps;
  j["integrator"] = r.integrator;
  j["stages"] = r.stages;
  j["notes"] = r.notes;
  j["wall_seconds"] = r.wall_seconds;
  const TimeLoopTimings& tm = r.timings;
  nlohmann::json t = nlohmann::json::object();
  for (const auto& [name, p] : {std::pair<const char*, const PhaseTime*>{"factorisation", &tm.factorisation}, {"solve", &tm.solve},
                                {"cg", &tm.cg}, {"creep_law", &tm.creep_law}, {"effects", &tm.effects}, {"output", &tm.output},
                                {"checkpoint", &tm.checkpoint}, {"other", &tm.other}})
    t[name] = {{"seconds", p->seconds}, {"count", p->count}};
  j["timings"] = std::move(t);
  return j;
}

}  // namespace tbc
