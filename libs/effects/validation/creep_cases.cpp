// Validation cases of norton_creep and thermal_expansion against closed-form solutions.
// BC data at 1100 degC from data/materials/tbc_paper.toml (E 109 GPa held beyond 800 degC,
// nu 0.3, B 1.11e-7 s^-1 MPa^-1); the lattice's E_mu is set from one tensile test so that its
// interior modulus is E(1100 degC). Geometry: case 1 L = 1e-5, b = 6.67e-6 m (docs/conventions.md).
#include "validation/creep_cases.hpp"
#include "validation/setup.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "norton_creep/norton_creep.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/core/log.hpp"
#include "tbc/effects/registry.hpp"
#include "tbc/lattice/stress.hpp"
#include "tbc/materials/material_file.hpp"
#include "tbc/packing/bond_network.hpp"
#include "tbc/packing/pack.hpp"
#include "tbc/solver/calibration.hpp"
#include "tbc/solver/boundary.hpp"
#include "tbc/solver/implicit.hpp"

namespace tbc::validation {
namespace {

constexpr double kHours10 = 36000.0, kT = 1100.0, kStrain10h = 0.02;


const MaterialTable& paper_bc() {
  static const MaterialSet set = read_material_set(std::string(TBC_SOURCE_DIR) + "/" + kDefaultMaterialsFile);
  return set.by_name("BC");
}

std::vector<std::int32_t> gauge(const Lattice& lat, double margin, bool full_height) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (std::size_t p = 0; p < lat.particles(); ++p) {
    x0 = std::min(x0, lat.x0[p]); x1 = std::max(x1, lat.x0[p]);
    y0 = std::min(y0, lat.y0[p]); y1 = std::max(y1, lat.y0[p]);
  }
  std::vector<std::int32_t> ids;
  for (std::size_t p = 0; p < lat.particles(); ++p) {
    const bool in_x = lat.x0[p] > x0 + margin && lat.x0[p] < x1 - margin;
    const bool in_y = full_height || (lat.y0[p] > y0 + margin && lat.y0[p] < y1 - margin);
    if (in_x && in_y) ids.push_back(std::int32_t(p));
  }
  return ids;
}

double mean_of(const Lattice& lat, const std::vector<double>& u, const std::vector<std::int32_t>& ids, int c) {
  double s = 0;
  for (auto p : ids) s += u[3 * std::size_t(p) + std::size_t(c)];
  return s / double(ids.size());
  (void)lat;
}

/// B int_0^t sigma(s) |sigma(s)|^(n-1) ds by composite Simpson (2000 panels per output interval).
std::vector<double> norton_integral(const std::function<double(double)>& sigma, double B, double n,
                                    const std::vector<double>& times) {
  std::vector<double> out;
  double acc = 0, t_prev = 0;
  auto f = [&](double t) { const double s = sigma(t); return s * std::pow(std::abs(s), n - 1.0); };
  for (double t : times) {
    const int m = 2000;
    const double h = (t - t_prev) / m;
    double sum = f(t_prev) + f(t);
    for (int k = 1; k < m; ++k) sum += (k % 2 ? 4.0 : 2.0) * f(t_prev + k * h);
    acc += B * sum * h / 3.0;
    out.push_back(acc);
    t_prev = t;
  }
  return out;
}

/// Plane-strain creep of a material point under sigma_xx(t), sigma_yy = sigma_xy = 0, eps_zz = 0:
/// sigma_zz = nu sigma_xx - E eps_zz^c, eps_dot^c = (3/2) B sigma_e^(n-1) dev(sigma) (the von Mises
/// form). RK4 in steps of at most 1 s (the transient of sigma_zz has the time 1 / (E B) at n = 1,
/// 83 s for the paper's BC). Returns the creep strains (xx, yy, zz) at `times`.
std::vector<std::array<double, 3>> plane_strain_point(const std::function<double(double)>& sigma, double B, double n,
                                                      double E, double nu, const std::vector<double>& times) {
  auto rate = [&](double t, const std::array<double, 3>& e) {
    const double sx = sigma(t), sz = nu * sx - E * e[2];
    const double mean = (sx + sz) / 3.0;
    const double se = std::sqrt(0.5 * ((sx - sz) * (sx - sz) + sx * sx + sz * sz));
    const double c = se > 0 ? 1.5 * B * std::pow(se, n - 1.0) : 0.0;
    return std::array<double, 3>{c * (sx - mean), c * (0.0 - mean), c * (sz - mean)};
  };
  std::vector<std::array<double, 3>> out;
  std::array<double, 3> e{0, 0, 0};
  double t = 0;
  for (double t_end : times) {
    const int steps = std::max(1, int(std::ceil((t_end - t) / 1.0)));
    const double h = (t_end - t) / steps;
    for (int k = 0; k < steps; ++k, t += h) {
      auto add = [](const std::array<double, 3>& a, const std::array<double, 3>& b, double w) {
        return std::array<double, 3>{a[0] + w * b[0], a[1] + w * b[1], a[2] + w * b[2]};
      };
      const auto k1 = rate(t, e), k2 = rate(t + h / 2, add(e, k1, h / 2)), k3 = rate(t + h / 2, add(e, k2, h / 2)),
                 k4 = rate(t + h, add(e, k3, h));
      for (int c = 0; c < 3; ++c) e[std::size_t(c)] += h / 6 * (k1[std::size_t(c)] + 2 * k2[std::size_t(c)] + 2 * k3[std::size_t(c)] + k4[std::size_t(c)]);
    }
    t = t_end;
    out.push_back(e);
  }
  return out;
}

/// Max relative error: point-wise (monotonic histories) or normalised by the largest |theory|.
double max_error(const std::vector<double>& sim, const std::vector<double>& th, bool by_peak) {
  double peak = 0, e = 0;
  for (double v : th) peak = std::max(peak, std::abs(v));
  for (std::size_t k = 0; k < th.size(); ++k) {
    const double ref = by_peak ? peak : std::abs(th[k]);
    if (ref > 0) e = std::max(e, std::abs(sim[k] - th[k]) / ref);
  }
  return e;
}

void record_stress(const Lattice& lat, const ParticleStress& st, const std::vector<std::int32_t>& ids,
                   CreepCaseResult& res) {
  const AverageStress a = average_stress(lat, st, ids);
  double m = 0, m2 = 0;
  for (auto p : ids) {
    const double v = von_mises(st.xx[p], st.yy[p], st.xy[p]);
    m += v;
    m2 += v * v;
  }
  m /= double(ids.size());
  m2 /= double(ids.size());
  res.stress_xx.push_back(a.xx);
  res.stress_yy.push_back(a.yy);
  res.stress_xy.push_back(a.xy);
  res.stress_cov.push_back(std::sqrt(std::max(0.0, m2 - m * m)) / m);
  const AverageStress all = average_stress(lat, st, {});
  res.body_sxx.push_back(all.xx);
  res.body_syy.push_back(all.yy);
}

struct Setup {
  Lattice lat;
  MaterialSet mats;
  std::map<std::uint8_t, MicroMaterial> micro;
};

Setup make_setup(const Packing& pk, const MaterialTable& layer, double thickness, ParticleVolume volume,
                 bool plane_strain = false) {
  Setup s;
  const double ratio = micro_ratio(pk, 0.5, nullptr, volume);
  // plane strain: the lattice carries the in-plane modulus E / (1 - nu^2)
  const double nu = layer.nu(kT), E = plane_strain ? layer.E(kT) / (1 - nu * nu) : layer.E(kT);
  s.micro = {{kBondCoat, {E * ratio, 0.5, 1.0}}};
  s.lat = build_lattice(pk, s.micro, thickness);
  s.mats.add(layer);
  return s;
}

/// The support of an end held in x: ux prescribed on its particles (symmetry: 0) or, with
/// opt.mirror_ends, mirror images across the box edge (bonds to them added to lat), the line fixed
/// (ux = 0) or moved by ux. Equal ux on particles whose centres scatter by a third of a radius
/// about the edge is not a plane: a uniform creep strain no longer fits it, and the end zone
/// creeps slower (docs/effects.md); the mirror line is the exact plane.
BoundaryCondition end_support(Lattice& lat, const Packing& pk, const Setup& s, const CreepCaseOptions& opt,
                              const std::string& side, double ux) {
  if (!opt.mirror_ends) {
    if (ux == 0) return {BcKind::kSymmetry, side, {}, {}, {}, {}};
    return {BcKind::kPrescribed, side, {}, ux, {}, {}};
  }
  const double edge = side == "left" ? lat.x_min : lat.x_max;
  const auto pairs = mirror_bond_pairs(pk.x, pk.y, pk.radius, 0, edge, pk.generator.gap_tolerance);
  const bool moving = ux != 0;
  add_mirror_bonds(lat, s.micro, side, moving, pairs);
  if (!moving) return {BcKind::kMirror, side, {}, {}, {}, {}};
  return {BcKind::kMirrorCoupled, side, {}, ux, {}, {}};
}

/// The sides whose cells end at the particles' centres: the loaded and supported ones, less the
/// mirror sides (their mirror bonds complete their particles).
std::vector<std::string> centre_side_names(const CreepCaseOptions& opt, const std::vector<std::string>& names,
                                           const std::vector<std::string>& supported_ends) {
  std::vector<std::string> out;
  for (const auto& n : names)
    if (!opt.mirror_ends || std::find(supported_ends.begin(), supported_ends.end(), n) == supported_ends.end())
      out.push_back(n);
  return out;
}

/// Edge forces: the total (Fx, Fy) on each named set, shared in proportion to the particles'
/// diameters (uniform traction) or equally.
std::vector<double> edge_forces(const Lattice& lat, std::vector<Load> loads, const CreepCaseOptions& opt) {
  if (opt.centred_loads) {
    for (Load& l : loads) l.centred = true;
    return external_forces(lat, loads);
  }
  if (!opt.load_by_diameter) return external_forces(lat, loads);
  std::vector<double> f(lat.dofs(), 0.0);
  for (const Load& l : loads) {
    const auto ids = resolve_set(lat, l.set);
    double sum = 0;
    for (auto p : ids) sum += lat.radius[std::size_t(p)];
    for (auto p : ids) {
      const double w = lat.radius[std::size_t(p)] / sum;
      f[3 * std::size_t(p)] += w * l.fx;
      f[3 * std::size_t(p) + 1] += w * l.fy;
    }
  }
  return f;
}

std::vector<std::unique_ptr<Effect>> creep_effects(const CreepCaseOptions& opt) {
  std::ostringstream os;  // %.17g: std::to_string would print a safety of 1e-7 as 0.000000
  os << std::setprecision(17) << "safety = " << opt.safety
     << "\nboundary_stress = \"" << opt.boundary_stress << "\"\nstress_smoothing = \"" << opt.stress_smoothing
     << "\"\nhalo_radius = " << opt.halo_radius << "\nstress_calibration = \"" << opt.stress_calibration << "\"\neigen_rotation = \""
     << opt.eigen_rotation << "\"";
  std::vector<std::unique_ptr<Effect>> fx;
  fx.push_back(make_effect("norton_creep", os.str()));
  return fx;
}

/// The named sides with their outward normals.
std::vector<CentreSide> sides_of(const Lattice& lat, const std::vector<std::string>& names) {
  std::vector<CentreSide> out;
  for (const auto& s : names) out.push_back(*box_side(lat, s));  // the cases name box sides only
  return out;
}

std::vector<double> output_times(double t_end, int n) {
  std::vector<double> t;
  for (int k = 1; k <= n; ++k) t.push_back(t_end * k / n);
  return t;
}

/// Omega_i with the cells of `sides` ending at the particles' centres when the case asks for it
/// (opt.cells_end_at_load_centres), else empty (the time loop's own areas).
std::vector<double> load_centre_areas(const Lattice& lat, const CreepCaseOptions& opt,
                                      const std::vector<CentreSide>& sides) {
  if (!opt.cells_end_at_load_centres) return {};
  return particle_volumes(lat, opt.particle_volume, sides);
}

/// The time loop's options of a case: output times over t_end, the step tolerance, the
/// equilibrium route and integrator, and the particle areas (load_centre_areas).
TimeLoopOptions loop_options(const CreepCaseOptions& opt, double t_end, double tolerance, std::vector<double> areas) {
  TimeLoopOptions to;
  to.output_times = output_times(t_end, opt.outputs);
  to.tolerance = tolerance;
  to.equilibrium = opt.equilibrium;
  to.relaxation_tolerance = opt.relaxation_tolerance;
  to.integrator = opt.integrator;
  to.particle_volume = opt.particle_volume;
  to.particle_areas = std::move(areas);
  return to;
}

/// Mean reference x [m] of the particles `ids` (a clamped or loaded end's line of centres).
double mean_x0(const Lattice& lat, const std::vector<std::int32_t>& ids) {
  double x = 0;
  for (auto p : ids) x += lat.x0[std::size_t(p)];
  return x / double(ids.size());
}

/// Gauge sigma_xx [Pa] of the relaxation bar at its imposed end displacement (map), first as
/// built, then with a uniform uniaxial creep strain (eps_c, -eps_c / 2, 0) on every bond: one
/// factorisation (the eigen-elongations enter the right-hand side only). Relaxation's
/// diagnostics: how much a creep strain that stays uniform relieves the gauge (docs/effects.md).
std::array<double, 2> gauge_stress_without_and_with_uniform_creep(const Lattice& lat, const DofMap& map,
                                                                   const std::vector<double>& omega,
                                                                   const std::vector<std::int32_t>& gauge_ids,
                                                                   double eps_c) {
  Lattice el = lat;
  ImplicitSolver solver(el, map);
  auto gauge_sxx = [&] {
    const std::vector<double> u = solver.solve(std::vector<double>(el.dofs(), 0.0), 1.0);
    std::vector<double> f;
    std::vector<BondForces> bf;
    internal_forces(el, u, Kinematics::kLinear, f, &bf);
    return average_stress(el, zhou_stress(el, u, bf, omega), gauge_ids).xx;
  };
  const double as_built = gauge_sxx();
  EffectContext ctx;
  ctx.lattice = &el;
  const std::vector<std::array<double, 3>> creep(el.particles(), {eps_c, -0.5 * eps_c, 0.0});
  ctx.eigenstrain_sources.push_back(&creep);
  set_bond_eigenstrains(ctx);
  return {as_built, gauge_sxx()};
}

}  // namespace

CreepCaseOptions halo_cells_options(int particles) {
  CreepCaseOptions o;
  o.particles = particles;
  o.stress_smoothing = "halo";
  o.halo_radius = 4;
  o.particle_volume = ParticleVolume::kLaguerreCell;
  o.cells_end_at_load_centres = true;
  return o;
}

CreepCaseOptions calibrated_options(int particles) {
  CreepCaseOptions o = halo_cells_options(particles);
  o.stress_calibration = "uniform_states";
  o.centred_loads = true;
  o.mirror_ends = true;
  o.relaxation_modulus = "specimen";
  return o;
}

CreepCaseOptions scene_default_options(int particles) {
  CreepCaseOptions o;
  o.particles = particles;
  o.stress_smoothing = "halo";
  o.halo_radius = 4;
  o.eigen_rotation = "compatible";
  o.centred_loads = true;
  o.mirror_ends = true;
  return o;
}

CreepCaseOptions default_model_options(int particles) {
  CreepCaseOptions o = halo_cells_options(particles);
  o.eigen_rotation = "compatible";
  o.centred_loads = true;
  o.mirror_ends = true;
  return o;
}

CreepCaseResult tensile_creep(const std::string& load_kind, double n, const CreepCaseOptions& opt) {
  Stopwatch clock;
  const double L = 1e-5, b = 6.67e-6;
  const MaterialTable& bc = paper_bc();
  const double sigma_c = n == 1.0 ? kStrain10h / (bc.norton_B(kT) * kHours10) : 5.005e6;  // 2 % at 10 h
  const double B = n == 1.0 ? bc.norton_B(kT) : kStrain10h / (kHours10 * std::pow(sigma_c, n));
  const MaterialTable layer = constant_layer("BC", 1, bc.E(kT), bc.nu(kT), 0, B, n, 700);
  const double F_c = 1.8e-2, thickness = F_c / (sigma_c * b);
  const Packing pk = rectangle_packing(L, b, opt.particles, opt.seed, -1, opt.edges);
  Setup s = make_setup(pk, layer, thickness, opt.particle_volume, opt.plane_strain);
  Lattice& lat = s.lat;
  std::function<double(double)> force;  // total force on the right edge [N]
  if (load_kind == "constant") force = [=](double) { return F_c; };
  else if (load_kind == "linear") force = [](double t) { return 3.5e-2 * t / kHours10; };
  else if (load_kind == "cyclic") force = [](double t) { return 1.6e-1 * std::sin(2 * std::numbers::pi * t / kHours10); };
  else throw InputError("tensile_creep: load must be constant, linear or cyclic");
  const DofMap map = make_dof_map(lat, {end_support(lat, pk, s, opt, "left", 0.0),
                                        {BcKind::kPrescribed, "nearest:0," + std::to_string(0.5 * b), {}, {}, 0.0, {}}});
  MechanicalLoad load;
  load.f_unit = edge_forces(lat, {{"right", 1.0, 0.0, false}}, opt);
  load.factor = force;
  // Elastic reference: the same lattice without creep, at unit load (linear: scale by F(t)).
  std::vector<double> u_el1;
  {
    Lattice el = lat;
    ImplicitSolver solver(el, map);
    u_el1 = solver.solve(load.f_unit, 1.0);
  }
  const auto gauge_ids = gauge(lat, 3 * lat.mean_radius, true);
  const auto right = resolve_set(lat, "right");
  const auto left = resolve_set(lat, "left");
  const std::vector<CentreSide> centre_sides = sides_of(lat, centre_side_names(opt, {"left", "right"}, {"left"}));
  const double Lc = mean_x0(lat, right) - mean_x0(lat, left);
  // Probes DE1..DE6 (docs/conventions.md, case 1): the particles nearest to these points.
  const double P[6][2] = {{0, 0.5}, {0.5, 0.5}, {1, 0.5}, {0.4, 0.2}, {0.6, 0.8}, {0.2, 0.7}};
  std::size_t probes[6];
  for (int k = 0; k < 6; ++k) {
    double best = 1e300;
    for (std::size_t p = 0; p < lat.particles(); ++p) {
      const double d = std::hypot(lat.x0[p] - P[k][0] * L, lat.y0[p] - P[k][1] * b);
      if (d < best) {
        best = d;
        probes[k] = p;
      }
    }
  }
  CreepCaseResult res;
  res.sigma_nominal = (load_kind == "constant" ? F_c : load_kind == "linear" ? 3.5e-2 : 1.6e-1) / (thickness * b);
  res.name = "tensile_" + load_kind + (n == 1.0 ? "" : "_n" + std::to_string(int(n))) + (opt.plane_strain ? "_plane_strain" : "");
  res.particles = lat.particles();
  TimeLoopOptions to = loop_options(opt, kHours10, opt.tolerance, load_centre_areas(lat, opt, centre_sides));
  to.plane_strain = opt.plane_strain;
  to.on_output = [&](const TimeLoopFrame& f) {
    const double a = force(f.time);
    std::vector<double> uc(f.u->size());
    for (std::size_t d = 0; d < uc.size(); ++d) uc[d] = (*f.u)[d] - a * u_el1[d];
    const AverageStrain g = average_strain(lat, uc, gauge_ids);
    res.time.push_back(f.time);
    res.disp_x.push_back(g.xx);
    res.disp_y.push_back(g.yy);
    const auto* creep = dynamic_cast<const NortonCreep*>((*f.effects)[0].get());
    const auto m = creep->mean_strain(f.stress->omega, gauge_ids);
    res.sim_x.push_back(m[0]);
    res.sim_y.push_back(m[1]);
    res.edge_x.push_back((mean_of(lat, uc, right, 0) - mean_of(lat, uc, left, 0)) / Lc);
    record_stress(lat, *f.stress, gauge_ids, res);
    std::array<double, 6> vm{};
    for (int k = 0; k < 6; ++k)
      vm[std::size_t(k)] = von_mises(f.stress->xx[probes[k]], f.stress->yy[probes[k]], f.stress->xy[probes[k]]);
    res.probe_vm.push_back(vm);
    double vm_sum = 0;
    for (std::size_t p = 0; p < lat.particles(); ++p) vm_sum += von_mises(f.stress->xx[p], f.stress->yy[p], f.stress->xy[p]);
    res.mean_vm.push_back(vm_sum / double(lat.particles()));
    res.theory_vm.push_back(std::abs(force(f.time)) / (thickness * b));
  };
  auto fx = creep_effects(opt);
  res.report = run_time_loop(lat, map, s.mats, s.micro, load, TemperatureHistory::constant(kT), fx, to);
  const auto sigma = [&](double t) { return force(t) / (thickness * b); };
  // What the displacement measures see: the in-plane eigenstrain, which in plane strain is the
  // creep strain plus nu eps_zz^c (the out-of-plane constraint).
  std::vector<double> disp_theory_x, disp_theory_y;
  if (!opt.plane_strain) {
    res.theory_x = norton_integral(sigma, B, n, res.time);
    for (double v : res.theory_x) res.theory_y.push_back(-0.5 * v);
    disp_theory_x = res.theory_x, disp_theory_y = res.theory_y;
  } else {
    for (const auto& e : plane_strain_point(sigma, B, n, layer.E(kT), layer.nu(kT), res.time)) {
      res.theory_x.push_back(e[0]);
      res.theory_y.push_back(e[1]);
      disp_theory_x.push_back(e[0] + layer.nu(kT) * e[2]);
      disp_theory_y.push_back(e[1] + layer.nu(kT) * e[2]);
    }
  }
  const bool by_peak = load_kind == "cyclic";
  res.mean_vm_max_rel_error = max_error(res.mean_vm, res.theory_vm, by_peak);
  for (int k = 0; k < 6; ++k) {
    std::vector<double> v;
    for (const auto& a : res.probe_vm) v.push_back(a[std::size_t(k)]);
    res.probe_vm_max_rel_error = std::max(res.probe_vm_max_rel_error, max_error(v, res.theory_vm, by_peak));
  }
  res.error_measure = by_peak ? "max |sim - theory| / max |theory| over the history (theory returns to 0 at 10 h)"
                              : "max over output times of |sim - theory| / |theory|";
  res.max_rel_error_x = max_error(res.sim_x, res.theory_x, by_peak);
  res.max_rel_error_y = max_error(res.sim_y, res.theory_y, by_peak);
  res.max_rel_error = std::max(res.max_rel_error_x, res.max_rel_error_y);
  res.disp_rel_error_x = max_error(res.disp_x, disp_theory_x, by_peak);
  res.disp_rel_error_y = max_error(res.disp_y, disp_theory_y, by_peak);
  res.edge_rel_error = max_error(res.edge_x, disp_theory_x, by_peak);
  res.wall_seconds = clock.seconds();
  return res;
}

CreepCaseResult bending_creep(double n, const CreepCaseOptions& opt) {
  Stopwatch clock;
  const double L = 1e-5, b = 6.67e-6, c = 0.5 * b;
  const MaterialTable& bc = paper_bc();
  const double sigma_c = 5.005e6;  // outer-fibre stress of the elastic state
  // n = 1: the paper's B; n > 1: B such that the steady outer fibre creeps 2 % in 10 h
  const double m_n = 2.0 + 1.0 / n;  // M = 2 t (kappa_dot / B)^(1/n) c^(2 + 1/n) / (2 + 1/n)
  const double thickness = 1e-3, M = sigma_c * thickness * b * b / 6.0;
  const double sigma_steady = M * m_n / (2.0 * thickness * c * c);  // outer fibre, steady state
  const double B = n == 1.0 ? bc.norton_B(kT) : kStrain10h / (kHours10 * std::pow(sigma_steady, n));
  const MaterialTable layer = constant_layer("BC", 1, bc.E(kT), bc.nu(kT), 0, B, n, 700);
  const double kappa_dot = B * std::pow(M * m_n / (2.0 * thickness * std::pow(c, m_n)), n);
  const Packing pk = rectangle_packing(L, b, opt.particles, opt.seed, -1, opt.edges);
  Setup s = make_setup(pk, layer, thickness, opt.particle_volume);
  Lattice& lat = s.lat;
  const DofMap map = make_dof_map(lat, {end_support(lat, pk, s, opt, "left", 0.0),
                                        {BcKind::kPrescribed, "nearest:0," + std::to_string(0.5 * b), {}, {}, 0.0, {}}});
  // The moment M on the right end: x-forces linear in y about the side particles' mean, no resultant.
  MechanicalLoad load;
  load.f_unit.assign(lat.dofs(), 0.0);
  {
    const auto right = resolve_set(lat, "right");
    double ybar = 0, s2 = 0;
    for (auto p : right) ybar += lat.y0[std::size_t(p)];
    ybar /= double(right.size());
    for (auto p : right) s2 += std::pow(lat.y0[std::size_t(p)] - ybar, 2);
    for (auto p : right) load.f_unit[3 * std::size_t(p)] = M * (lat.y0[std::size_t(p)] - ybar) / s2;
  }
  load.factor = [](double) { return 1.0; };
  const std::vector<CentreSide> centre_sides = sides_of(lat, centre_side_names(opt, {"left", "right"}, {"left"}));
  std::vector<std::int32_t> gauge_ids;  // the middle half of the bar, away from the ends
  for (std::size_t p = 0; p < lat.particles(); ++p)
    if (lat.x0[p] > lat.x_min + 0.25 * L && lat.x0[p] < lat.x_max - 0.25 * L) gauge_ids.push_back(std::int32_t(p));
  CreepCaseResult res;
  res.name = n == 1.0 ? "bending" : "bending_n" + std::to_string(int(n));
  res.particles = lat.particles();
  res.sigma_nominal = sigma_c;
  TimeLoopOptions to = loop_options(opt, kHours10, opt.tolerance, load_centre_areas(lat, opt, centre_sides));
  to.on_output = [&](const TimeLoopFrame& f) {
    // Creep curvature: the Omega-weighted least-squares slope of eps_xx^c against y over the gauge.
    const auto* creep = dynamic_cast<const NortonCreep*>((*f.effects)[0].get());
    double w = 0, wy = 0, we = 0, wyy = 0, wye = 0;
    for (auto p : gauge_ids) {
      const double o = f.stress->omega[std::size_t(p)], y = lat.y0[std::size_t(p)], e = creep->strain(std::size_t(p))[0];
      w += o, wy += o * y, we += o * e, wyy += o * y * y, wye += o * y * e;
    }
    res.time.push_back(f.time);
    res.sim_x.push_back((wye - wy * we / w) / (wyy - wy * wy / w));
    record_stress(lat, *f.stress, gauge_ids, res);
  };
  auto fx = creep_effects(opt);
  res.report = run_time_loop(lat, map, s.mats, s.micro, load, TemperatureHistory::constant(kT), fx, to);
  // n = 1: kappa = kappa_dot t from the start. n > 1: the steady rate, after the elastic state's
  // redistribution (a few relaxation times, well under the first output): compare the increments
  // from the first output on.
  for (double t : res.time) res.theory_x.push_back(kappa_dot * t);
  if (n != 1.0) {
    const double s0 = res.sim_x.front(), t0 = res.theory_x.front();
    for (std::size_t k = 0; k < res.time.size(); ++k) res.sim_x[k] -= s0, res.theory_x[k] -= t0;
    res.sim_x.erase(res.sim_x.begin()), res.theory_x.erase(res.theory_x.begin()), res.time.erase(res.time.begin());
  }
  res.error_measure = n == 1.0 ? "max over output times of |kappa_c - B M t / I| / (B M t / I)"
                               : "max over output times after the first of the steady increment's relative error";
  res.max_rel_error_x = max_error(res.sim_x, res.theory_x, false);
  res.max_rel_error = res.max_rel_error_x;
  res.wall_seconds = clock.seconds();
  return res;
}

CreepCaseResult shear_creep(const CreepCaseOptions& opt) {
  Stopwatch clock;
  const double L = 1e-5;
  const MaterialTable& bc = paper_bc();
  const double B = bc.norton_B(kT);
  const double tau = kStrain10h / (3 * B * kHours10);  // 2 % shear strain gamma at 10 h
  const double F = 2.5e-2, thickness = F / (tau * L);
  const MaterialTable layer = constant_layer("BC", 1, bc.E(kT), bc.nu(kT), 0, B, 1, 700);
  const Packing pk = rectangle_packing(L, L, opt.particles, opt.seed + 1, -1, opt.edges);
  Setup s = make_setup(pk, layer, thickness, opt.particle_volume);
  Lattice& lat = s.lat;
  // Rigid-body motion removed by holding the particle nearest to the centre (ux, uy, theta).
  const DofMap map = make_dof_map(lat, {{BcKind::kFixed, "nearest:5e-6,5e-6", {}, {}, {}, {}}});
  MechanicalLoad load;
  load.f_unit = edge_forces(lat, {{"right", 0, F, false}, {"left", 0, -F, false},
                                  {"top", F, 0, false}, {"bottom", -F, 0, false}}, opt);
  const std::vector<CentreSide> centre_sides = sides_of(lat, {"left", "right", "bottom", "top"});
  const std::vector<double> centre_areas = load_centre_areas(lat, opt, centre_sides);
  if (!centre_areas.empty()) {
    // The cells end at the loaded particles' centres, so the body is the square between those
    // centre lines, a mean radius shorter on each side than the box: the same forces are a larger
    // traction on it. Scale them so that the body's mean shear stress (the virial of the applied
    // forces over the cells' area, exact at equilibrium) is tau.
    double moment = 0, total = 0;
    for (std::size_t p = 0; p < lat.particles(); ++p) {
      moment += 0.5 * (lat.x0[p] * load.f_unit[3 * p + 1] + lat.y0[p] * load.f_unit[3 * p]);
      total += centre_areas[p];
    }
    const double scale = tau * thickness * total / moment;
    for (double& f : load.f_unit) f *= scale;
  }
  std::vector<double> u_el;
  {
    Lattice el = lat;
    ImplicitSolver solver(el, map);
    u_el = solver.solve(load.f_unit, 1.0);
  }
  const auto gauge_ids = gauge(lat, 3 * lat.mean_radius, false);
  CreepCaseResult res;
  res.name = "shear";
  res.sigma_nominal = tau;
  res.particles = lat.particles();
  TimeLoopOptions to = loop_options(opt, kHours10, opt.tolerance, centre_areas);
  to.on_output = [&](const TimeLoopFrame& f) {
    std::vector<double> uc(f.u->size());
    for (std::size_t d = 0; d < uc.size(); ++d) uc[d] = (*f.u)[d] - u_el[d];
    const AverageStrain g = average_strain(lat, uc, gauge_ids);
    res.time.push_back(f.time);
    res.disp_x.push_back(2 * g.xy);  // shear strain gamma = 2 exy
    res.disp_y.push_back(g.xx + g.yy);  // no volume change expected
    const auto* creep = dynamic_cast<const NortonCreep*>((*f.effects)[0].get());
    const auto m = creep->mean_strain(f.stress->omega, gauge_ids);
    res.sim_x.push_back(2 * m[2]);
    res.sim_y.push_back(m[0] + m[1]);
    record_stress(lat, *f.stress, gauge_ids, res);
  };
  auto fx = creep_effects(opt);
  res.report = run_time_loop(lat, map, s.mats, s.micro, load, TemperatureHistory::constant(kT), fx, to);
  for (double t : res.time) {
    res.theory_x.push_back(3 * B * tau * t);
    res.theory_y.push_back(0);
  }
  res.error_measure = "max over output times of |gamma_sim - 3 B tau t| / (3 B tau t)";
  res.max_rel_error_x = max_error(res.sim_x, res.theory_x, false);
  res.max_rel_error = res.max_rel_error_x;
  res.disp_rel_error_x = max_error(res.disp_x, res.theory_x, false);
  res.wall_seconds = clock.seconds();
  return res;
}

CreepCaseResult stress_relaxation(const CreepCaseOptions& opt) {
  Stopwatch clock;
  const double L = 1e-5, b = 6.67e-6;
  const MaterialTable& bc = paper_bc();
  const double B = bc.norton_B(kT), E = bc.E(kT);
  const MaterialTable layer = constant_layer("BC", 1, E, bc.nu(kT), 0, B, 1, 700);
  const Packing pk = rectangle_packing(L, b, opt.particles, opt.seed + 2, -1, opt.edges);
  Setup s = make_setup(pk, layer, 1e-3, opt.particle_volume);
  Lattice& lat = s.lat;
  const double eps0 = 5e6 / E;
  const DofMap map = make_dof_map(lat, {end_support(lat, pk, s, opt, "left", 0.0),
                                        end_support(lat, pk, s, opt, "right", eps0 * L),
                                        {BcKind::kPrescribed, "nearest:0," + std::to_string(0.5 * b), {}, {}, 0.0, {}}});
  MechanicalLoad load;
  load.f_unit.assign(lat.dofs(), 0.0);
  const auto gauge_ids = gauge(lat, 3 * lat.mean_radius, true);
  const double t_end = opt.relaxation_times / (E * B);  // 3 relaxation times: sigma down to 5 %
  const std::vector<CentreSide> centre_sides = sides_of(lat, centre_side_names(opt, {"left", "right"}, {"left", "right"}));
  CreepCaseResult res;
  res.name = "relaxation";
  res.particles = lat.particles();
  double sigma0 = 0;
  TimeLoopOptions to = loop_options(opt, t_end, opt.relaxation_case_tolerance, load_centre_areas(lat, opt, centre_sides));
  to.output_times.insert(to.output_times.begin(), 0.0);
  to.on_output = [&](const TimeLoopFrame& f) {
    const AverageStress a = average_stress(lat, *f.stress, gauge_ids);
    if (f.time == 0) {
      sigma0 = a.xx;
      res.sigma_nominal = E * eps0;
      return;
    }
    record_stress(lat, *f.stress, gauge_ids, res);
    res.time.push_back(f.time);
    res.sim_x.push_back(a.xx / sigma0);
    res.theory_x.push_back(std::exp(-E * B * f.time));
  };
  // The lattice's elastic share of the error (creep_cases.hpp), before the run changes the bonds:
  // a uniform creep strain shortens the bar between the clamped end centres, L_c < L, and relieves
  // sigma0 by eps_c L_c / (eps0 L); a bar whose creep stayed uniform at the rate B sigma_gauge
  // relaxes as exp(-m E B t), m the modulus between the clamp centres over E.
  const std::vector<double> omega =
      to.particle_areas.empty() ? particle_volumes(lat, opt.particle_volume) : to.particle_areas;
  const auto [s_el, s_crept] = gauge_stress_without_and_with_uniform_creep(lat, map, omega, gauge_ids, eps0);
  res.uniform_creep_relief_ratio = (s_el - s_crept) / s_el;
  res.specimen_modulus_ratio = s_el / (E * eps0) * res.uniform_creep_relief_ratio;
  res.uniform_creep_rel_error = std::exp(opt.relaxation_times * (1.0 - res.specimen_modulus_ratio)) - 1.0;
  res.clamp_length_ratio = opt.mirror_ends ? (lat.x_max - lat.x_min) / L  // the mirror lines
                                           : (mean_x0(lat, resolve_set(lat, "right")) - mean_x0(lat, resolve_set(lat, "left"))) / L;
  if (opt.relaxation_modulus == "specimen") {
    // E_mu rescaled so that the bar between the clamp centres has the modulus E (the lattice is
    // linear in E_mu); the diagnostics above stay those of the interior calibration.
    s.micro[kBondCoat].E_mu /= res.specimen_modulus_ratio;
    for (BeamBond& bond : lat.bonds) bond.section.E /= res.specimen_modulus_ratio;
  } else if (opt.relaxation_modulus != "interior") {
    throw InputError("stress_relaxation: relaxation_modulus must be interior or specimen, got '" +
                     opt.relaxation_modulus + "'");
  }
  CreepCaseOptions law = opt;
  law.tolerance = opt.relaxation_case_tolerance;
  auto fx = creep_effects(law);
  res.report = run_time_loop(lat, map, s.mats, s.micro, load, TemperatureHistory::constant(kT), fx, to);
  res.error_measure = "max over output times (to 3 relaxation times) of |sigma/sigma0 - exp(-E B t)| / exp(-E B t)";
  res.max_rel_error_x = max_error(res.sim_x, res.theory_x, false);
  res.max_rel_error = res.max_rel_error_x;
  res.max_error_of_initial = 0;
  for (std::size_t k = 0; k < res.sim_x.size(); ++k)
    res.max_error_of_initial = std::max(res.max_error_of_initial, std::abs(res.sim_x[k] - res.theory_x[k]));
  res.wall_seconds = clock.seconds();
  return res;
}

}  // namespace tbc::validation

// --- thermal_expansion cases (the same set-ups as tests/unit/effects/test_thermal_expansion.cpp)
namespace tbc::validation {
namespace {

using ThermalState = ThermalRun;

}  // namespace

ThermalResult thermal_cases(int particles) {
  ThermalResult out;
  const double E = 100e9, alpha = 12e-6, T1 = 1100, r_mu = 0.5, eth = alpha * (T1 - 25);
  {  // free body: expansion alpha dT, no stress
    const Packing pk = rectangle_packing(1e-5, 1e-5, particles, 7);
    const std::map<std::uint8_t, MicroMaterial> micro = {{kBondCoat, {E * micro_ratio(pk, r_mu), r_mu, 1.0}}};
    Lattice lat = build_lattice(pk, micro);
    MaterialSet mats;
    mats.add(constant_layer("BC", 1, E, 0.3, alpha));
    const ThermalState s = heat(lat, {{BcKind::kFixed, "nearest:5e-6,5e-6", {}, {}, {}, {}}}, mats, micro, T1);
    const AverageStrain e = average_strain(lat, s.u);
    out.free_expansion_rel_error = std::max(std::abs(e.xx - eth), std::abs(e.yy - eth)) / eth;
    double smax = 0;
    for (std::size_t p = 0; p < lat.particles(); ++p)
      smax = std::max({smax, std::abs(s.stress.xx[p]), std::abs(s.stress.yy[p]), std::abs(s.stress.xy[p])});
    out.free_max_stress_ratio = smax / (E * eth);
  }
  {  // bar clamped in x, free in y: sigma_xx = -E alpha dT (interior)
    const Packing pk = rectangle_packing(1e-5, 1e-5, particles, 7, -1, PackingEdges::kPeriodicCut);
    const std::map<std::uint8_t, MicroMaterial> micro = {{kBondCoat, {E * micro_ratio(pk, r_mu), r_mu, 1.0}}};
    Lattice lat = build_lattice(pk, micro);
    MaterialSet mats;
    mats.add(constant_layer("BC", 1, E, 0.3, alpha));
    const ThermalState s = heat(lat, {{BcKind::kSymmetry, "left", {}, {}, {}, {}}, {BcKind::kSymmetry, "right", {}, {}, {}, {}},
                                      {BcKind::kPrescribed, "nearest:0,5e-6", {}, {}, 0.0, {}}}, mats, micro, T1);
    const AverageStress a = average_stress(lat, s.stress, interior_particles(lat, 3 * lat.mean_radius));
    out.clamped_stress_rel_error = std::abs(a.xx + E * eth) / (E * eth);
  }
  {  // bilayer strip: Timoshenko's bimetal curvature
    const double w = 4e-5, h = 4e-6, h1 = 2e-6, a1 = 10e-6, a2 = 20e-6, T = 125;
    const Packing pk = rectangle_packing(w, h, int(1.5 * particles), 11, h1);
    const double ratio = micro_ratio(rectangle_packing(1e-5, 1e-5, particles, 7), r_mu);
    const std::map<std::uint8_t, MicroMaterial> micro = {{kBondCoat, {E * ratio, r_mu, 1.0}}, {kTopCoat, {E * ratio, r_mu, 1.0}}};
    Lattice lat = build_lattice(pk, micro);
    MaterialSet mats;
    mats.add(constant_layer("BC", 1, E, 0.3, a1));
    mats.add(constant_layer("TC", 3, E, 0.3, a2));
    const ThermalState s = heat(lat, {{BcKind::kFixed, "nearest:2e-5,2e-6", {}, {}, {}, {}}}, mats, micro, T);
    std::vector<std::size_t> ids;
    for (std::size_t p = 0; p < lat.particles(); ++p)
      if (std::abs(lat.x0[p] - 0.5 * w) < 0.25 * w) ids.push_back(p);
    Eigen::MatrixXd A(Eigen::Index(ids.size()), 6);
    Eigen::VectorXd b(Eigen::Index(ids.size()));
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const double x = (lat.x0[ids[k]] - 0.5 * w) / h, y = (lat.y0[ids[k]] - 0.5 * h) / h;
      A.row(Eigen::Index(k)) << 1, x, x * x, y, x * y, y * y;
      b(Eigen::Index(k)) = s.u[3 * ids[k] + 1];
    }
    const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
    const double kappa = -2 * c(2) / (h * h);
    const double m = h1 / (h - h1), n = 1.0, dT = T - 25;
    const double theory = 6 * (a2 - a1) * dT * (1 + m) * (1 + m) /
                          (h * (3 * (1 + m) * (1 + m) + (1 + m * n) * (m * m + 1 / (m * n))));
    out.bimetal_rel_error = std::abs(kappa - theory) / theory;
  }
  return out;
}

}  // namespace tbc::validation

// --- set-ups shared with tests/unit/effects (setup.hpp)
namespace tbc::validation {

Packing rectangle_packing(double w, double h, int particles, std::uint64_t seed, double y_split, PackingEdges edges) {
  PackOptions opt;
  opt.rcp.particles = particles;
  opt.rcp.seed = seed;
  opt.rcp.edges = edges;
  if (y_split > 0)
    return make_packing(*make_layered_domain(w, h, {InterfaceCurve{y_split, 0, 1, 0}}, {kBondCoat, kTopCoat}), opt);
  return make_packing(*make_rectangle_domain(w, h), opt);
}

MaterialTable constant_layer(const std::string& name, int label, double E, double nu, double alpha, double B, double n,
                             double onset) {
  return MaterialTable(name, label, PiecewiseLinear(E), PiecewiseLinear(nu), PiecewiseLinear(alpha),
                       B > 0 ? PiecewiseLinear(B) : PiecewiseLinear(), B > 0 ? PiecewiseLinear(n) : PiecewiseLinear(),
                       onset);
}

double micro_ratio(const Packing& pk, double r_mu, double* nu, ParticleVolume volume) {
  const Lattice probe = build_lattice(pk, {{kBondCoat, {1e9, r_mu, 1.0}}, {kOxide, {1e9, r_mu, 1.0}}, {kTopCoat, {1e9, r_mu, 1.0}}});
  const TensileResult t = tensile_test(probe, 1e6, volume);
  if (nu) *nu = t.nu;
  return 1e9 / t.E;
}

ThermalRun heat(Lattice& lat, const std::vector<BoundaryCondition>& bcs, const MaterialSet& mats,
                const std::map<std::uint8_t, MicroMaterial>& micro, double T1) {
  const DofMap map = make_dof_map(lat, bcs);
  MechanicalLoad load;
  load.f_unit.assign(lat.dofs(), 0.0);
  std::vector<std::unique_ptr<Effect>> fx;
  fx.push_back(make_effect("thermal_expansion", ""));
  TimeLoopOptions opt;
  opt.output_times = {100.0};
  ThermalRun run;
  opt.on_output = [&](const TimeLoopFrame& f) {
    run.u = *f.u;
    run.stress = *f.stress;
  };
  run_time_loop(lat, map, mats, micro, load, TemperatureHistory::table({0, 100}, {25, T1}), fx, opt);
  return run;
}

}  // namespace tbc::validation
