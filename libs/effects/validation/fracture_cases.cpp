// The DCB of fracture_cases.hpp. Theory (corrected beam theory, Williams 1989; Blackman et al.
// 2003): per arm of height H and width b, G = 12 P^2 (a + chi H)^2 / (E b^2 H^3), so the critical
// load P_c = b sqrt(E G_c H^3 / 12) / (a + chi H), with the root-rotation correction for an
// isotropic arm chi = sqrt(E / (11 mu) (3 - 2 (Gamma / (1 + Gamma))^2)), Gamma = 1.18 E / mu, mu =
// E / (2 (1 + nu)). A cohesive interface reaches the LEFM load when its process zone is short
// against the arm (here E G_Ic / s^2 = 1.1 um against H = 4 um).
#include "validation/fracture_cases.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "bond_failure/bond_failure.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/effects/registry.hpp"
#include "tbc/effects/time_loop.hpp"
#include "tbc/solver/boundary.hpp"
#include "tbc/solver/calibration.hpp"
#include "tbc/solver/implicit.hpp"
#include "validation/setup.hpp"

namespace tbc::validation {

Packing triangular_packing(double w, double h, int ny, int rows_bc) {
  const double r = h / (2 + std::sqrt(3.0) * (ny - 1));
  const int nx = int(std::floor((w - r) / (2 * r)));
  Packing pk;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      pk.x.push_back(r + 2 * r * i + (j % 2 ? r : 0.0));
      pk.y.push_back(r + std::sqrt(3.0) * r * j);
      pk.radius.push_back(r);
      pk.layer.push_back(j < rows_bc ? kBondCoat : kTopCoat);
    }
  const std::size_t n = pk.x.size();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t c = a + 1; c < n; ++c)
      if (std::hypot(pk.x[c] - pk.x[a], pk.y[c] - pk.y[a]) < 2 * r * (1 + 1e-6)) {
        pk.bond_i.push_back(std::int32_t(a)), pk.bond_j.push_back(std::int32_t(c));
        pk.bond_interface.push_back(pk.layer[a] != pk.layer[c]);
      }
  const double x1 = r + 2 * r * (nx - 1) + r;  // the even rows' right edge
  for (std::size_t a = 0; a < n; ++a) {
    if (pk.x[a] < 2.5 * r) pk.boundary["left"].push_back(std::int32_t(a));
    if (pk.x[a] > x1 - 1.5 * r) pk.boundary["right"].push_back(std::int32_t(a));
    if (pk.y[a] < 1.5 * r) pk.boundary["bottom"].push_back(std::int32_t(a));
    if (pk.y[a] > h - 1.5 * r) pk.boundary["top"].push_back(std::int32_t(a));
  }
  pk.domain.x_min = 0, pk.domain.x_max = x1 + r, pk.domain.y_min = 0, pk.domain.y_max = h;
  pk.domain.kind = "rectangle", pk.domain.material_area = (x1 + r) * h;
  return pk;
}

DcbResult dcb_mode_I(const DcbOptions& o) {
  const double H = o.arm, L = o.length, a0 = o.crack, b = 1.0;
  Packing pk;
  if (o.regular) {
    // rows: the particle count over the area of a row of the packing, even, half in each arm
    const double r_guess = std::sqrt(L * 2 * H / (2 * std::sqrt(3.0) * o.particles));
    const int ny = std::max(4, 2 * int(std::lround(2 * H / (std::sqrt(3.0) * r_guess) / 2)));
    pk = triangular_packing(L, 2 * H, ny, ny / 2);
  } else {
    pk = rectangle_packing(L, 2 * H, o.particles, o.seed, H);
  }
  DcbResult r;
  r.particles = pk.particles();
  {  // the arms' modulus: a tensile test of the packing (both layers the same beams), the applied
     // traction over the interior strain (independent of the particle volume of Zhou's stress)
    const Lattice probe = build_lattice(pk, {{kBondCoat, {o.E_mu, o.r_mu, 1.0}}, {kTopCoat, {o.E_mu, o.r_mu, 1.0}}});
    const TensileResult t = tensile_test(probe, 1e6);
    r.E = t.traction / t.eps_xx, r.nu = t.nu;
  }
  // The pre-crack: no interface bonds whose midpoint lies within a0 of the left end.
  double x_min = 1e300;
  for (std::size_t i = 0; i < pk.particles(); ++i) x_min = std::min(x_min, pk.x[i] - pk.radius[i]);
  {
    Packing q = pk;
    q.bond_i.clear(), q.bond_j.clear(), q.bond_interface.clear();
    for (std::size_t k = 0; k < pk.bonds(); ++k) {
      const auto i = std::size_t(pk.bond_i[k]), j = std::size_t(pk.bond_j[k]);
      const bool across = pk.layer[i] != pk.layer[j];
      if (across && 0.5 * (pk.x[i] + pk.x[j]) - x_min < a0) continue;
      q.bond_i.push_back(pk.bond_i[k]), q.bond_j.push_back(pk.bond_j[k]), q.bond_interface.push_back(across);
    }
    pk = std::move(q);
  }
  // The loaded ends: the left set split by arm.
  if (!pk.boundary.count("left") || !pk.boundary.count("right")) throw NumericalError("DCB: the packing has no left or right set");
  for (auto p : pk.boundary.at("left")) pk.boundary[pk.layer[std::size_t(p)] == kTopCoat ? "load_top" : "load_bottom"].push_back(p);
  const std::map<std::uint8_t, MicroMaterial> micro = {{kBondCoat, {o.E_mu, o.r_mu, 1.0}}, {kTopCoat, {o.E_mu, o.r_mu, 1.0}}};
  Lattice lat = build_lattice(pk, micro, b);
  MaterialSet mats;
  mats.add(constant_layer("BC", kBondCoat, r.E, r.nu, 0.0));
  mats.add(constant_layer("TC", kTopCoat, r.E, r.nu, 0.0));
  mats.source = "DCB materials";
  // Theory.
  const bool mode_I = o.mode == "I";
  if (!mode_I && o.mode != "II" && o.mode != "mixed")
    throw InputError("dcb: mode must be I, II or mixed, got '" + o.mode + "'");
  const double mu = r.E / (2 * (1 + r.nu)), Gamma = 1.18 * r.E / mu;
  r.chi = std::sqrt(r.E / (11 * mu) * (3 - 2 * std::pow(Gamma / (1 + Gamma), 2)));
  const double a_eff = a0 + r.chi * H, a_eff_II = a0 + 0.42 * r.chi * H;
  const double beam = r.E * b * b * H * H * H;  // E b^2 H^3
  const double eta = 2.0;                       // bk_exponent: the effect's default
  // G_I and G_II of the arms' upward end loads P_t, P_b (the mode partition of equal arms).
  auto release = [&](double P_t, double P_b, double& G_I, double& G_II) {
    const double P_I = 0.5 * (P_t - P_b), P_II = 0.5 * (P_t + P_b);
    G_I = 12 * P_I * P_I * a_eff * a_eff / beam, G_II = 9 * P_II * P_II * a_eff_II * a_eff_II / beam;
  };
  if (mode_I) {
    r.P_theory = b * std::sqrt(r.E * o.G_Ic * H * H * H / 12) / a_eff;
  } else {  // the critical total load P = P_t + P_b: G(P) = G_BK(mode mix), the mix fixed by the loading
    const double p_t = o.mode == "II" ? 0.5 : 1.0, p_b = o.mode == "II" ? 0.5 : 0.0;  // shares of P
    double gI = 0, gII = 0;
    release(p_t, p_b, gI, gII);  // per unit P^2
    const double B = gII / (gI + gII);
    r.mode_mix = B;
    r.G_c_mix = o.G_Ic + (o.G_IIc - o.G_Ic) * std::pow(B, eta);
    r.P_theory = std::sqrt(r.G_c_mix / (gI + gII));
  }
  double h_sum = 0;
  for (const auto& bond : lat.bonds)
    if (lat.layer[std::size_t(bond.i)] != lat.layer[std::size_t(bond.j)]) h_sum += bond.section.A / b, ++r.interface_bonds;
  r.section_per_length = h_sum / (L - a0);
  r.P_theory_effective = r.P_theory * std::sqrt(r.section_per_length);
  r.theory_compliance = 8 * a_eff * a_eff * a_eff / (r.E * b * H * H * H);
  std::vector<std::uint8_t> top(lat.particles(), 0), bottom(lat.particles(), 0);
  for (auto p : lat.sets.at("load_top")) top[std::size_t(p)] = 1;
  for (auto p : lat.sets.at("load_bottom")) bottom[std::size_t(p)] = 1;
  // The upward loads the supports put on the arms' ends, from the bonds' end forces.
  auto end_load = [&](const std::vector<BondForces>& bf, const std::vector<std::uint8_t>& set) {
    double reaction = 0;
    for (std::size_t k = 0; k < lat.bonds.size(); ++k) {
      if (set[std::size_t(lat.bonds[k].i)]) reaction -= bf[k][1];
      if (lat.bonds[k].mirror < 0 && set[std::size_t(lat.bonds[k].j)]) reaction -= bf[k][4];
    }
    return reaction;
  };
  auto conditions = [&](double delta) {
    if (mode_I)
      return std::vector<BoundaryCondition>{{BcKind::kPrescribed, "load_top", {}, {}, delta, {}},
                                            {BcKind::kPrescribed, "load_bottom", {}, {}, -delta, {}},
                                            {BcKind::kSymmetry, "right", {}, {}, {}, {}}};
    std::vector<BoundaryCondition> c{{BcKind::kPrescribed, "load_top", {}, {}, delta, {}}, {BcKind::kFixed, "right", {}, {}, {}, {}}};
    if (o.mode == "II") c.push_back({BcKind::kPrescribed, "load_bottom", {}, {}, delta, {}});
    return c;
  };
  MechanicalLoad load;
  load.f_unit.assign(lat.dofs(), 0.0);
  load.factor = [](double t) { return t; };
  // The ramp: up to 3 x the theory's opening at P_c (mode I: each arm delta = P C / 2); modes II
  // and mixed: 2.5 x the elastic end displacement at P_theory (one elastic solve).
  double delta_max = 3 * 0.5 * r.P_theory * r.theory_compliance;
  if (!mode_I) {
    Lattice el = lat;
    std::vector<std::unique_ptr<Effect>> none;
    TimeLoopOptions eo;
    eo.output_times = {1.0};
    double P1 = 0;
    eo.on_output = [&](const TimeLoopFrame& f) { P1 = end_load(*f.bond_forces, top) + end_load(*f.bond_forces, bottom); };
    run_time_loop(el, make_dof_map(el, conditions(1e-9)), mats, micro, load, TemperatureHistory::constant(25), none, eo);
    if (!(P1 > 0)) throw NumericalError("DCB: the elastic end load is not positive");
    delta_max = 2.5 * r.P_theory / P1 * 1e-9;
    r.theory_compliance = 0;  // the beam-theory compliance above is mode I's
  }
  const DofMap map = make_dof_map(lat, conditions(delta_max));
  const std::string s = std::to_string(o.strength);
  auto fx = parse_effects("[effects.bond_failure]\nlayers = \"\"\ninterfaces = \"BC_TC\"\nbc_tc_tensile_strength = " + s +
                              "\nbc_tc_shear_strength = " + s + "\nbc_tc_g_ic = " + std::to_string(o.G_Ic) +
                              "\nbc_tc_g_iic = " + std::to_string(o.G_IIc) + "\nmax_breaks_per_increment = 5\n",
                          "dcb.toml");
  TimeLoopOptions opt;
  for (int k = 0; k <= o.increments; ++k) opt.output_times.push_back(double(k) / o.increments);
  opt.on_output = [&](const TimeLoopFrame& f) {
    const double P_t = end_load(*f.bond_forces, top), P_b = end_load(*f.bond_forces, bottom);
    const double reaction = mode_I ? P_t : P_t + P_b;
    const double opening = (mode_I ? 2 : 1) * delta_max * f.time;  // mode I: 2 delta; else the top end's delta
    r.opening.push_back(opening), r.load.push_back(reaction), r.load_bottom.push_back(P_b);
    if (reaction > r.P_peak) {
      r.P_peak = reaction, r.opening_at_peak = opening, r.P_top_at_peak = P_t, r.P_bottom_at_peak = P_b;
      release(P_t, P_b, r.G_I_at_peak, r.G_II_at_peak);
    }
    if (r.opening.size() == 2 && reaction > 0) r.initial_compliance = opening / reaction;
    const double a_eff = mode_I && reaction > 0 ? std::cbrt(opening / reaction * r.E * b * H * H * H / 8) : 0.0;
    r.crack_length.push_back(a_eff);
    r.release_rate.push_back(12 * reaction * reaction * a_eff * a_eff / (r.E * b * b * H * H * H));
  };
  const TimeLoopReport rep = run_time_loop(lat, map, mats, micro, load, TemperatureHistory::constant(25), fx, opt);
  r.increments = rep.steps;
  const auto& bf = static_cast<const BondFailure&>(*fx[0]);
  for (std::size_t k = 0; k < lat.bonds.size(); ++k) r.broken += bf.damage(k) >= 1.0;
  r.rel_error = r.P_peak / r.P_theory - 1;
  r.rel_error_effective = r.P_peak / r.P_theory_effective - 1;
  return r;
}

// The SENT strip of fracture_cases.hpp. Theory: K_I = F(a/W) sigma sqrt(pi a), F(x) = 1.12 - 0.231 x
// + 10.55 x^2 - 21.72 x^3 + 30.39 x^4 (Gross, Srawley and Brown, NASA TN D-2395, 1964; Tada's
// handbook; uniform traction, ends free to rotate, long strip, a/W <= 0.6), failure at K_I = K_Ic =
// sqrt(E' G_c), E' of the 2D lattice: its uniaxial modulus, measured on the unnotched strip.
SentResult sent_tension(const SentOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const double W = o.width, Ht = o.height, b = 1.0, yc = 0.5 * Ht;
  Packing pk = rectangle_packing(W, Ht, o.particles, o.seed);
  // The grips: BC within `grip` of the ends (their bonds, and those to the TC, unbreakable).
  for (std::size_t i = 0; i < pk.particles(); ++i)
    pk.layer[i] = pk.y[i] < o.grip || pk.y[i] > Ht - o.grip ? kBondCoat : kTopCoat;
  for (std::size_t k = 0; k < pk.bonds(); ++k)
    pk.bond_interface[k] = pk.layer[std::size_t(pk.bond_i[k])] != pk.layer[std::size_t(pk.bond_j[k])];
  SentResult r;
  r.particles = pk.particles();
  r.a = o.notch * W;
  const std::map<std::uint8_t, MicroMaterial> micro = {{kBondCoat, {o.E_mu, o.r_mu, 1.0}}, {kTopCoat, {o.E_mu, o.r_mu, 1.0}}};
  // Loads: uniform traction (centred shares) on the ends; the rigid-body motion held at two discs.
  auto conditions = [&](const Lattice& lat) {
    const std::string xm = std::to_string(0.5 * W);
    return make_dof_map(lat, {{BcKind::kPrescribed, "nearest:" + xm + ",0", {}, 0.0, 0.0, {}},
                              {BcKind::kPrescribed, "nearest:" + xm + "," + std::to_string(Ht), {}, 0.0, {}, {}}});
  };
  auto unit_load = [&](const Lattice& lat) {
    return external_forces(lat, {Load{"top", 0, 1.0, true, true}, Load{"bottom", 0, -1.0, true, true}});
  };
  // The gauge strain: mean uy of the discs within a mean radius of y = yc + W/2 minus that of
  // y = yc - W/2, over W.
  std::vector<std::int32_t> upper, lower;
  double r_sum = 0;
  for (std::size_t i = 0; i < pk.particles(); ++i) r_sum += pk.radius[i];
  r.mean_radius = r_sum / double(pk.particles());
  for (std::size_t i = 0; i < pk.particles(); ++i) {
    if (std::abs(pk.y[i] - (yc + 0.5 * W)) < r.mean_radius) upper.push_back(std::int32_t(i));
    if (std::abs(pk.y[i] - (yc - 0.5 * W)) < r.mean_radius) lower.push_back(std::int32_t(i));
  }
  auto strain = [&](const std::vector<double>& u) {
    double su = 0, sl = 0;
    for (auto p : upper) su += u[3 * std::size_t(p) + 1];
    for (auto p : lower) sl += u[3 * std::size_t(p) + 1];
    return (su / double(upper.size()) - sl / double(lower.size())) / W;
  };
  double work_unnotched = 0;
  {  // E': the unnotched strip's traction over its gauge strain (one elastic solve)
    Lattice el = build_lattice(pk, micro, b);
    const DofMap map = conditions(el);
    ImplicitSolver solver(el, map);
    std::vector<double> f = unit_load(el);
    for (double& v : f) v *= 1e6;
    const std::vector<double> u = solver.solve(f);
    r.E = 1e6 / strain(u);
    for (std::size_t d = 0; d < u.size(); ++d) work_unnotched += 0.5 * f[d] * u[d];
  }
  MaterialSet mats;
  mats.add(constant_layer("BC", kBondCoat, r.E, 0.25, 0.0));
  mats.add(constant_layer("TC", kTopCoat, r.E, 0.25, 0.0));
  mats.source = "SENT materials";
  // The notch: the bonds that cross the line y = yc at x < a.
  {
    Packing q = pk;
    q.bond_i.clear(), q.bond_j.clear(), q.bond_interface.clear();
    for (std::size_t k = 0; k < pk.bonds(); ++k) {
      const auto i = std::size_t(pk.bond_i[k]), j = std::size_t(pk.bond_j[k]);
      const double yi = pk.y[i] - yc, yj = pk.y[j] - yc;
      if (yi * yj < 0) {
        const double x = pk.x[i] + (pk.x[j] - pk.x[i]) * yi / (yi - yj);
        if (x < r.a) {
          ++r.notch_bonds;
          continue;
        }
      }
      q.bond_i.push_back(pk.bond_i[k]), q.bond_j.push_back(pk.bond_j[k]), q.bond_interface.push_back(pk.bond_interface[k]);
    }
    pk = std::move(q);
  }
  Lattice lat = build_lattice(pk, micro, b);
  r.bonds = lat.bonds.size();
  auto geometry_factor = [](double x) { return 1.12 - 0.231 * x + 10.55 * x * x - 21.72 * x * x * x + 30.39 * x * x * x * x; };
  r.F = geometry_factor(o.notch);
  r.K_Ic = std::sqrt(r.E * o.G_c);
  r.sigma_theory = r.K_Ic / (r.F * std::sqrt(std::numbers::pi * r.a));
  {  // The energy the notch releases (elastic), at sigma = 1 MPa, against LEFM.
    const DofMap map = conditions(lat);
    ImplicitSolver solver(lat, map);
    std::vector<double> f = unit_load(lat);
    for (double& v : f) v *= 1e6;
    const std::vector<double> u = solver.solve(f);
    double work = 0;
    for (std::size_t d = 0; d < u.size(); ++d) work += 0.5 * f[d] * u[d];
    r.release = (work - work_unnotched) / 1e12;
    const int n = 2000;  // midpoint rule of int_0^a a' F(a'/W)^2 da'
    double integral = 0, y_a = 0;
    for (int k = 0; k < n; ++k) {
      const double ak = (k + 0.5) * r.a / n;
      integral += ak * std::pow(geometry_factor(ak / W), 2) * r.a / n;
    }
    y_a = r.a * r.a * std::pow(r.F, 2) / integral;  // d ln W / d ln a
    r.release_theory = std::numbers::pi * b / r.E * integral;
    r.release_rel_error = r.release / r.release_theory - 1;
    r.release_tolerance = y_a * r.mean_radius / r.a;
  }
  if (!o.fracture) {
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }
  const double sigma_max = o.load_max * r.sigma_theory;
  MechanicalLoad load;
  load.f_unit = unit_load(lat);
  load.factor = [=](double t) { return sigma_max * t; };
  const std::string s = std::to_string(o.strength), g = std::to_string(o.G_c);
  auto fx = parse_effects("[effects.bond_failure]\nlayers = \"TC\"\ninterfaces = \"\"\ntc_tensile_strength = " + s +
                              "\ntc_shear_strength = " + s + "\ntc_g_ic = " + g + "\ntc_g_iic = " + g +
                              "\nmax_breaks_per_increment = 5\n",
                          "sent.toml");
  TimeLoopOptions opt;
  for (int k = 0; k <= o.increments; ++k) opt.output_times.push_back(double(k) / o.increments);
  const auto* bf = static_cast<const BondFailure*>(fx[0].get());
  double strain0 = 0;  // the notched strip's initial compliance: a cut strip shows as a strain far beyond it
  opt.on_output = [&](const TimeLoopFrame& f) {
    const double sigma = sigma_max * f.time, e = strain(*f.u);
    std::size_t broken = 0;
    for (std::size_t k = 0; k < lat.bonds.size(); ++k) broken += bf->damage(k) >= 1.0;
    r.traction.push_back(sigma), r.strain.push_back(e), r.broken_history.push_back(double(broken));
    if (r.traction.size() == 2) strain0 = e / sigma;
    if (strain0 > 0 && std::isfinite(e) && e < 10 * strain0 * sigma) r.sigma_peak = std::max(r.sigma_peak, sigma);
    else if (r.traction.size() <= 2) r.sigma_peak = std::max(r.sigma_peak, sigma);
  };
  try {
    const TimeLoopReport rep = run_time_loop(lat, conditions(lat), mats, micro, load, TemperatureHistory::constant(25), fx, opt);
    r.increments = rep.steps;
    r.end = "the ramp ran to its end";
  } catch (const NumericalError& e) {
    r.end = e.what();
  }
  for (std::size_t k = 0; k < lat.bonds.size(); ++k) r.broken += bf->damage(k) >= 1.0, r.damaged += bf->damage(k) > 0;
  r.snapped = bf->snapped();
  r.rel_error = r.sigma_peak / r.sigma_theory - 1;
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace tbc::validation
