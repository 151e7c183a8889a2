// The DCB of fracture_cases.hpp. Theory (corrected beam theory, Williams 1989; Blackman et al.
// 2003): per arm of height H and width b, G = 12 P^2 (a + chi H)^2 / (E b^2 H^3), so the critical
// load P_c = b sqrt(E G_c H^3 / 12) / (a + chi H), with the root-rotation correction for an
// isotropic arm chi = sqrt(E / (11 mu) (3 - 2 (Gamma / (1 + Gamma))^2)), Gamma = 1.18 E / mu, mu =
// E / (2 (1 + nu)). A cohesive interface reaches the LEFM load when its process zone is short
// against the arm (here E G_Ic / s^2 = 1.1 um against H = 4 um).
#include "validation/fracture_cases.hpp"

#include <algorithm>
#include <cmath>

#include "bond_failure/bond_failure.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/effects/registry.hpp"
#include "tbc/effects/time_loop.hpp"
#include "tbc/solver/boundary.hpp"
#include "tbc/solver/calibration.hpp"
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
  const double mu = r.E / (2 * (1 + r.nu)), Gamma = 1.18 * r.E / mu;
  r.chi = std::sqrt(r.E / (11 * mu) * (3 - 2 * std::pow(Gamma / (1 + Gamma), 2)));
  const double a_eff = a0 + r.chi * H;
  r.P_theory = b * std::sqrt(r.E * o.G_Ic * H * H * H / 12) / a_eff;
  double h_sum = 0;
  for (const auto& bond : lat.bonds)
    if (lat.layer[std::size_t(bond.i)] != lat.layer[std::size_t(bond.j)]) h_sum += bond.section.A / b, ++r.interface_bonds;
  r.section_per_length = h_sum / (L - a0);
  r.P_theory_effective = r.P_theory * std::sqrt(r.section_per_length);
  r.theory_compliance = 8 * a_eff * a_eff * a_eff / (r.E * b * H * H * H);
  // Opening ramp up to 3 x the theory's opening at P_c (each arm delta = P C / 2).
  const double delta_max = 3 * 0.5 * r.P_theory * r.theory_compliance;
  const DofMap map = make_dof_map(lat, {{BcKind::kPrescribed, "load_top", {}, {}, delta_max, {}},
                                        {BcKind::kPrescribed, "load_bottom", {}, {}, -delta_max, {}},
                                        {BcKind::kSymmetry, "right", {}, {}, {}, {}}});
  MechanicalLoad load;
  load.f_unit.assign(lat.dofs(), 0.0);
  load.factor = [](double t) { return t; };
  const std::string s = std::to_string(o.strength);
  auto fx = parse_effects("[effects.bond_failure]\nlayers = \"\"\ninterfaces = \"BC_TC\"\nbc_tc_tensile_strength = " + s +
                              "\nbc_tc_shear_strength = " + s + "\nbc_tc_g_ic = " + std::to_string(o.G_Ic) +
                              "\nbc_tc_g_iic = " + std::to_string(o.G_IIc) + "\nmax_breaks_per_increment = 5\n",
                          "dcb.toml");
  TimeLoopOptions opt;
  for (int k = 0; k <= o.increments; ++k) opt.output_times.push_back(double(k) / o.increments);
  std::vector<std::uint8_t> top(lat.particles(), 0);
  for (auto p : lat.sets.at("load_top")) top[std::size_t(p)] = 1;
  opt.on_output = [&](const TimeLoopFrame& f) {
    double reaction = 0;  // on the top arm's loaded end, from the bonds' end forces
    for (std::size_t k = 0; k < lat.bonds.size(); ++k) {
      if (top[std::size_t(lat.bonds[k].i)]) reaction -= (*f.bond_forces)[k][1];
      if (lat.bonds[k].mirror < 0 && top[std::size_t(lat.bonds[k].j)]) reaction -= (*f.bond_forces)[k][4];
    }
    const double opening = 2 * delta_max * f.time;
    r.opening.push_back(opening), r.load.push_back(reaction);
    if (reaction > r.P_peak) r.P_peak = reaction, r.opening_at_peak = opening;
    if (r.opening.size() == 2 && reaction > 0) r.initial_compliance = opening / reaction;
    const double a_eff = reaction > 0 ? std::cbrt(opening / reaction * r.E * b * H * H * H / 8) : 0.0;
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

}  // namespace tbc::validation
