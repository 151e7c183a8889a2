// bond_failure: per-bond damage from strength and fracture energy (bond_failure.hpp, README.md).
// The bond's deformation is that of the linear beam kernel (beam_forces_linear): axial du, end
// rotations from the chord t_i, t_j; N = (E A / L) du, M_i = (E I / L)(4 t_i + 2 t_j),
// M_j = (E I / L)(2 t_i + 4 t_j), V = (M_i + M_j) / L, W = N du / 2 + (M_i t_i + M_j t_j) / 2.
#include "bond_failure/bond_failure.hpp"

TBC_EFFECT("bond_failure", BondFailure)

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tbc/core/errors.hpp"
#include "tbc/core/suggest.hpp"
#include "tbc/effects/registry.hpp"

namespace tbc {
namespace {

const char* const kRegions[] = {"bc", "tgo", "tc", "bc_tgo", "tgo_tc", "bc_tc"};
const char* const kKeys[] = {"tensile_strength", "shear_strength", "g_ic", "g_iic"};

std::vector<std::string> split_names(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s + ",") {
    if (c == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (c != ' ') {
      cur += c;
    }
  }
  return out;
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

BondCriterion bond_criterion(const BondStrength& s, const BondLoading& l) {
  BondCriterion c;
  if (s.interface) {  // the tractions of opening and sliding: N / A and V / A
    const double tn = std::max(l.sigma, 0.0);
    c.lambda = std::hypot(tn / s.tensile, l.tau / s.shear);
    const double q = tn * tn + l.tau * l.tau;
    const double B = q > 0 ? l.tau * l.tau / q : 0.0;
    c.G_c = s.G_I + (s.G_II - s.G_I) * std::pow(B, s.bk_eta);
    return c;
  }
  const double lt = std::max(l.sigma + l.bending, 0.0) / s.tensile;  // the fibre in most tension
  // Mohr-Coulomb with the tension cut-off: compression raises the shear strength, tension lowers
  // it down to c - mu s_t (> 0, checked at init) where the tensile criterion takes over.
  const double S = s.shear - s.friction * std::min(l.sigma, s.tensile);
  const double ls = l.tau > 0 ? (S > 0 ? l.tau / S : std::numeric_limits<double>::infinity()) : 0.0;
  c.lambda = std::max(lt, ls);
  c.G_c = lt >= ls ? s.G_I : s.G_II;
  return c;
}

double softening_damage(double kappa, double kappa_f) {
  if (!(kappa > 1)) return 0.0;
  if (!(kappa_f > 1) || kappa >= kappa_f) return 1.0;
  return std::min(1.0, kappa_f * (kappa - 1.0) / (kappa * (kappa_f - 1.0)));
}

BondLoading bond_loading(const Lattice& lat, std::size_t k, const std::vector<double>& u, double E) {
  const BeamBond& b = lat.bonds[k];
  const double* ui = &u[3 * std::size_t(b.i)];
  const GhostEnd g = ghost_end(lat, b, u);
  const double c = std::cos(b.angle0), s = std::sin(b.angle0);
  const double dx = g.u[0] - ui[0], dy = g.u[1] - ui[1];
  const double du = c * dx + s * dy - (b.rest_length + b.eigen_axial - b.length0);
  const double chord = (-s * dx + c * dy - b.eigen_transverse) / b.length0;
  const double t1 = ui[2] - chord + 0.5 * b.eigen_rotation, t2 = g.u[2] - chord - 0.5 * b.eigen_rotation;
  const double A = b.section.A, I = b.section.I, L = b.length0;
  const double N = E * A / L * du, kb = E * I / L;
  const double M1 = kb * (4 * t1 + 2 * t2), M2 = kb * (2 * t1 + 4 * t2);
  const double h = std::sqrt(12.0 * I / A);
  BondLoading l;
  l.sigma = N / A;
  l.bending = std::max(std::abs(M1), std::abs(M2)) * (0.5 * h) / I;
  l.tau = std::abs(M1 + M2) / L / A;
  l.energy = 0.5 * N * std::max(du, 0.0) + 0.5 * (M1 * t1 + M2 * t2);  // axial part in tension only
  return l;
}

BondFailure::BondFailure(const EffectParams& p) : params_(p) {
  layer_names_ = split_names(p.string("layers"));
  interface_names_ = split_names(p.string("interfaces"));
  max_breaks_ = std::size_t(p.number("max_breaks_per_increment"));
  tolerance_ = p.number("damage_tolerance");
  residual_ = p.number("residual_stiffness");
}

std::vector<ParamSpec> BondFailure::schema() {
  std::vector<ParamSpec> s;
  auto str = [&](const char* key, const char* def, const char* doc) {
    ParamSpec q;
    q.key = key, q.type = ParamType::kString, q.unit = "-", q.default_string = def, q.doc = doc;
    s.push_back(q);
  };
  auto num = [&](const std::string& key, const char* unit, double lo, bool excl, double hi, double def, const std::string& doc) {
    ParamSpec q;
    q.key = key, q.unit = unit, q.min = lo, q.min_exclusive = excl, q.max = hi, q.default_number = def, q.doc = doc;
    s.push_back(q);
  };
  str("layers", "TC,TGO", "comma-separated layers whose bonds can break (data: [layers.X.fracture] of the materials file)");
  str("interfaces", "BC_TGO,TGO_TC", "comma-separated interfaces (BC_TGO, TGO_TC, BC_TC) whose bonds can debond (data: [interfaces.X])");
  num("friction_coefficient", "-", 0, false, 10, 0.5, "mu = tan(phi) of the Mohr-Coulomb shear strength c - mu sigma inside a layer (assumed)");
  num("bk_exponent", "-", 0, true, 10, 2.0, "eta of Benzeggagh-Kenane G_c = G_Ic + (G_IIc - G_Ic) B^eta at interfaces (assumed)");
  num("max_breaks_per_increment", "-", 1, false, 1e9, 20, "more bonds breaking in one increment shorten it");
  num("damage_tolerance", "-", 0, true, 0.5, 1e-3, "a relative stiffness change (D - D_old) / (1 - D_old) below it does not re-equilibrate");
  num("residual_stiffness", "-", 0, true, 1e-2, 1e-6, "stiffness fraction a broken bond keeps (the matrix stays regular)");
  for (const char* r : kRegions)
    for (const char* k : kKeys) {
      const std::string key = std::string(r) + "_" + k;
      const bool energy = k[0] == 'g';
      num(key, energy ? "J/m^2" : "Pa", 0, false, std::numeric_limits<double>::infinity(), 0,
          std::string("overrides ") + (energy ? (k[3] == 'i' && k[4] == 'c' ? "G_IIc" : "G_Ic") : k) +
              " of the materials file for " + r + " (0: the file's)");
    }
  return s;
}

std::vector<std::string> BondFailure::describe() const { return describe_params(schema(), params_); }

void BondFailure::init(EffectContext& ctx) {
  const MaterialSet& mats = *ctx.materials;
  const std::string where = params_.source + ": [effects.bond_failure] ";
  auto value = [&](const std::string& region, const char* key, double file_value, const std::string& file_where) {
    const double v = params_.number(lower(region) + "_" + key);
    if (v > 0) return v;
    if (std::isfinite(file_value) && file_value > 0) return file_value;
    throw InputError(where + "needs " + key + " of " + region + ": give " + lower(region) + "_" + key +
                     " here or the value in " + file_where + " of " + mats.source);
  };
  auto fill = [&](BondStrength& b, const FractureData& f, const std::string& region, const std::string& file_where) {
    b.tensile = value(region, "tensile_strength", f.tensile_strength, file_where);
    b.shear = value(region, "shear_strength", f.shear_strength, file_where);
    b.G_I = value(region, "g_ic", f.G_Ic, file_where);
    b.G_II = value(region, "g_iic", f.G_IIc, file_where);
  };
  for (const auto& n : layer_names_) {
    const auto names = mats.names();
    if (std::find(names.begin(), names.end(), n) == names.end())
      throw InputError(where + "layers: unknown layer '" + n + "'; the materials file has " + join_names(names));
    const MaterialTable& m = mats.by_name(n);
    BondStrength b;
    b.friction = params_.number("friction_coefficient");
    fill(b, m.fracture(), n, "[layers." + n + ".fracture]");
    if (!(b.shear - b.friction * b.tensile > 0))
      throw InputError(where + "layer " + n + ": the Mohr-Coulomb shear strength c - mu s_t = " + std::to_string(b.shear) + " - " +
                       std::to_string(b.friction) + " x " + std::to_string(b.tensile) +
                       " Pa must be > 0 at the tensile strength (lower friction_coefficient or raise the shear strength)");
    layer_[std::uint8_t(m.label())] = b;
  }
  for (const auto& n : interface_names_) {
    const auto cut = n.find('_');
    const std::string a = cut == std::string::npos ? n : n.substr(0, cut), c = cut == std::string::npos ? "" : n.substr(cut + 1);
    const auto names = mats.names();
    const bool known = std::find(names.begin(), names.end(), a) != names.end() && std::find(names.begin(), names.end(), c) != names.end();
    if (!known || mats.by_name(a).label() >= mats.by_name(c).label())
      throw InputError(where + "interfaces: '" + n + "' is not an interface LOWER_UPPER of the layers " + join_names(names) +
                       " (BC_TGO, TGO_TC, BC_TC)");
    const auto it = mats.interfaces.find(n);
    BondStrength b;
    b.interface = true;
    b.bk_eta = params_.number("bk_exponent");
    fill(b, it == mats.interfaces.end() ? FractureData{} : it->second, n, "[interfaces." + n + "]");
    iface_[{std::uint8_t(mats.by_name(a).label()), std::uint8_t(mats.by_name(c).label())}] = b;
  }
  const std::size_t m = ctx.lattice->bonds.size();
  kappa_.assign(m, 0.0), kappa_f_.assign(m, 0.0), damage_.assign(m, 0.0), onset_energy_.assign(m, 0.0);
  stiffness_factor_.assign(m, 1.0);
  undamaged_E_.resize(m);
  for (std::size_t k = 0; k < m; ++k) undamaged_E_[k] = ctx.lattice->bonds[k].section.E;
  ctx.bond_stiffness_factor = &stiffness_factor_;  // shared: update_bond_section keeps the damage
  ctx.bond_undamaged_E = &undamaged_E_;
}

const BondStrength* BondFailure::strength(std::uint8_t li, std::uint8_t lj) const {
  if (li == lj) {
    auto it = layer_.find(li);
    return it == layer_.end() ? nullptr : &it->second;
  }
  auto it = iface_.find({std::min(li, lj), std::max(li, lj)});
  return it == iface_.end() ? nullptr : &it->second;
}

DamageUpdate BondFailure::update_damage(EffectContext& ctx) {
  Lattice& lat = *ctx.lattice;
  const std::vector<double>& u = *ctx.u;
  DamageUpdate r;
  for (std::size_t k = 0; k < lat.bonds.size(); ++k) {
    if (damage_[k] >= 1.0) continue;
    BeamBond& b = lat.bonds[k];
    const BondStrength* s = strength(lat.layer[std::size_t(b.i)], lat.layer[std::size_t(b.j)]);
    if (!s) continue;
    const BondLoading l = bond_loading(lat, k, u, undamaged_E_[k]);
    if (kappa_f_[k] == 0) {  // before onset: the strength criterion
      const BondCriterion c = bond_criterion(*s, l);
      if (!(c.lambda > 1)) continue;
      // Onset: W0, the energy at lambda = 1 along the present deformation, and the softening
      // that dissipates G_c A (kappa_f W0 = G_c A, README.md).
      const double W0 = std::isfinite(c.lambda) && l.energy > 0 ? l.energy / (c.lambda * c.lambda) : 0.0;
      const double kf = W0 > 0 ? c.G_c * b.section.A / W0 : 1.0;
      onset_energy_[k] = W0;
      kappa_f_[k] = kf > 1 ? kf : 1.0;
      kappa_[k] = std::isfinite(c.lambda) ? c.lambda : 2.0;
      if (!(kf > 1)) ++snapped_;
    } else {  // after onset: the energy norm sqrt(W / W0), whatever the mode
      const double xi = std::sqrt(l.energy / onset_energy_[k]);
      if (!(xi > kappa_[k])) continue;
      kappa_[k] = xi;
    }
    const double D = softening_damage(kappa_[k], kappa_f_[k]);
    // Re-equilibrate when the stiffness changes by more than the tolerance relative to itself
    // (the force error is then below the tolerance times the force, also deep in the softening).
    if (!(D >= 1.0) && D - damage_[k] < tolerance_ * (1.0 - damage_[k])) continue;
    damage_[k] = D;
    stiffness_factor_[k] = std::max(1.0 - D, residual_);
    b.section.E = undamaged_E_[k] * stiffness_factor_[k];
    ctx.sections_changed = true;
    ++r.changed;
    if (D >= 1.0) ++r.newly_broken;
  }
  return r;
}

std::map<std::string, std::size_t> BondFailure::broken_counts(const EffectContext& ctx, double threshold) const {
  const Lattice& lat = *ctx.lattice;
  std::map<std::string, std::size_t> n;
  for (const auto& x : layer_names_) n[x] = 0;
  for (const auto& x : interface_names_) n[x] = 0;
  for (std::size_t k = 0; k < lat.bonds.size(); ++k) {
    if (threshold >= 1.0 ? damage_[k] < 1.0 : !(damage_[k] > threshold)) continue;
    const std::uint8_t li = lat.layer[std::size_t(lat.bonds[k].i)], lj = lat.layer[std::size_t(lat.bonds[k].j)];
    const std::string name = li == lj ? std::string(layer_name(li))
                                      : std::string(layer_name(std::min(li, lj))) + "_" + layer_name(std::max(li, lj));
    ++n[name];
  }
  return n;
}

void BondFailure::bond_frame_fields(const EffectContext&, std::map<std::string, std::vector<double>>& out) const {
  std::vector<double> broken(damage_.size());
  for (std::size_t k = 0; k < damage_.size(); ++k) broken[k] = damage_[k] >= 1.0 ? 1.0 : 0.0;
  out["bond_damage"] = damage_;
  out["bond_broken"] = std::move(broken);
}

std::string BondFailure::frame_note(const EffectContext& ctx) const {
  std::ostringstream os;
  os << "broken bonds:";
  bool first = true;
  for (const auto& [name, count] : broken_counts(ctx)) os << (first ? " " : ", ") << name << " " << count, first = false;
  return os.str();
}

void BondFailure::save(Archive& a, const std::string& prefix) const {
  a.put(prefix + "kappa", kappa_);
  a.put(prefix + "kappa_final", kappa_f_);
  a.put(prefix + "onset_energy", onset_energy_);
  a.put(prefix + "damage", damage_);
  a.put(prefix + "undamaged_E", undamaged_E_);
  a.put_int(prefix + "snapped", std::int64_t(snapped_));
}

// The context's damage arrays are this effect's: it allocates them (init) and saves the undamaged
// moduli here; the stiffness factors follow from D.

void BondFailure::restore(EffectContext& ctx, const Archive& a, const std::string& prefix) {
  const std::size_t m = ctx.lattice->bonds.size();
  kappa_ = a.reals(prefix + "kappa", m);
  kappa_f_ = a.reals(prefix + "kappa_final", m);
  onset_energy_ = a.reals(prefix + "onset_energy", m);
  damage_ = a.reals(prefix + "damage", m);
  snapped_ = std::size_t(a.ints(prefix + "snapped").at(0));
  // Checkpoints written before the effects kept their own arrays hold the undamaged moduli as
  // context/bond_undamaged_E: read there, so that they still resume.
  undamaged_E_ = a.reals(a.has(prefix + "undamaged_E") ? prefix + "undamaged_E" : "context/bond_undamaged_E", m);
  for (std::size_t k = 0; k < m; ++k) stiffness_factor_[k] = std::max(1.0 - damage_[k], residual_);
}

}  // namespace tbc
