// Elastic checks: tension and shear by the implicit solver, strain from the interior least-squares
// gradient, stress from the interior Zhou average; explicit relaxation of the tension problem.
// Pure shear: tractions tau on all four edges, rigid motion removed by pinning the particle nearest
// the centre (ux = uy = 0) and the one nearest the right-edge midpoint (uy = 0).
#include "tbc/solver/verification.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "tbc/lattice/stress.hpp"
#include "tbc/solver/explicit.hpp"
#include "tbc/solver/implicit.hpp"

namespace tbc {

namespace {
std::string nearest(double x, double y) {
  std::ostringstream os;
  os.precision(17);
  os << "nearest:" << x << "," << y;
  return os.str();
}
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

nlohmann::json elastic_check(const Packing& packing, const Calibration& cal, const ElasticCheckOptions& opt) {
  nlohmann::json j;
  const MicroMaterial m = micro_from_macro(cal, opt.E, opt.nu, 5000.0);
  const std::uint8_t layer = packing.layer.empty() ? std::uint8_t(kBondCoat) : packing.layer[0];
  const Lattice lat = build_lattice(packing, {{layer, m}});
  j["particles"] = lat.particles();
  j["bonds"] = lat.bonds.size();
  j["E_target"] = opt.E;
  j["nu_target"] = opt.nu;
  j["E_mu"] = m.E_mu;
  j["r_mu"] = m.r_mu;
  auto t0 = std::chrono::steady_clock::now();
  const TensileResult t = tensile_test(lat, 1e6);
  j["tension_seconds"] = seconds_since(t0);
  j["E"] = t.E;
  j["nu"] = t.nu;
  j["E_rel_error"] = std::abs(t.E / opt.E - 1.0);
  j["nu_abs_error"] = std::abs(t.nu - opt.nu);
  j["tension_strip_stress_rel_error"] = std::abs(t.strip_sxx / t.traction - 1.0);
  // pure shear
  const double xm = 0.5 * (lat.x_min + lat.x_max), ym = 0.5 * (lat.y_min + lat.y_max), tau = 1e6;
  const std::vector<BoundaryCondition> sbc = {{BcKind::kPrescribed, nearest(xm, ym), {}, 0.0, 0.0, {}},
                                              {BcKind::kPrescribed, nearest(lat.x_max, ym), {}, {}, 0.0, {}}};
  ImplicitSolver shear(lat, make_dof_map(lat, sbc));
  const auto fs = external_forces(lat, {{"right", 0.0, tau, true}, {"left", 0.0, -tau, true},
                                        {"top", tau, 0.0, true}, {"bottom", -tau, 0.0, true}});
  const auto us = shear.solve(fs);
  const auto ids = interior_particles(lat, 3.0 * lat.mean_radius);
  const AverageStrain es = average_strain(lat, us, ids);
  std::vector<double> fint;
  std::vector<BondForces> bf;
  internal_forces(lat, us, Kinematics::kLinear, fint, &bf);
  const AverageStress ss = average_stress(lat, zhou_stress(lat, us, bf), ids);
  const double G = ss.xy / (2.0 * es.xy), G_theory = opt.E / (2.0 * (1.0 + opt.nu));
  j["G"] = G;
  j["G_theory"] = G_theory;
  j["shear_modulus_rel_error"] = std::abs(G / G_theory - 1.0);
  j["implicit_backend"] = ImplicitSolver::backend();
  j["implicit_factorisation_seconds"] = shear.timings().factorisation;
  j["implicit_solve_seconds"] = shear.timings().solve;
  if (opt.run_explicit) {
    const double ymid = 0.5 * (lat.y_min + lat.y_max);
    const std::vector<BoundaryCondition> bcs = {{BcKind::kSymmetry, "left", 'x', {}, {}, {}},
                                                {BcKind::kPrescribed, nearest(lat.x_min, ymid), {}, {}, 0.0, {}}};
    const auto f = external_forces(lat, {Load{"right", 1e6, 0.0, true}});
    ImplicitSolver imp(lat, make_dof_map(lat, bcs));
    const auto ui = imp.solve(f);
    ExplicitOptions eo;
    eo.kinematics = Kinematics::kLinear;
    eo.tolerance = opt.explicit_tolerance;
    ExplicitSolver ex(lat, make_dof_map(lat, bcs), eo);
    t0 = std::chrono::steady_clock::now();
    const RelaxResult r = ex.relax(f);
    j["explicit_seconds"] = seconds_since(t0);
    j["explicit_steps"] = r.steps;
    j["explicit_residual"] = r.residual;
    j["explicit_converged"] = r.converged;
    double num = 0, den = 0;
    for (std::size_t p = 0; p < lat.particles(); ++p)
      for (int c = 0; c < 2; ++c) {
        const double a = ex.displacement()[3 * p + c], b = ui[3 * p + c];
        num += (a - b) * (a - b);
        den += b * b;
      }
    j["explicit_implicit_rel_diff"] = std::sqrt(num / den);
  }
  return j;
}

}  // namespace tbc
