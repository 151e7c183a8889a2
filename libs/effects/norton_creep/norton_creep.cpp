// norton_creep: rates from Zhou's stress, creep displacements on the beams, the stable-step bound.
// Relaxation time of a particle: tau = 1 / (n (2f/3) B sigma_e^(n-1) E'), E' = E / (1 - nu) the
// plane-stress biaxial modulus (larger than the uniaxial E and 2G, so the bound is conservative);
// the time loop keeps every step below safety * min tau and its error below the scene's
// [solver] step_tolerance (the one error control of every rate effect).
// References: paper eq. 6-8; docs/conventions.md ("Norton creep").
#include "norton_creep/norton_creep.hpp"

TBC_EFFECT("norton_creep", NortonCreep)

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "tbc/core/errors.hpp"
#include "tbc/core/log.hpp"
#include "tbc/effects/registry.hpp"

namespace tbc {

NortonCreep::NortonCreep(const EffectParams& p) : params_(p) {
  factor_ = p.string("norton_form") == "paper" ? 2.0 : 1.5;
  safety_ = p.number("safety");
  boundary_forces_ = p.string("boundary_stress") == "love_weber";
  if (p.string("stress_smoothing") == "halo") halo_radius_ = p.number("halo_radius");
  calibrate_ = p.string("stress_calibration") == "uniform_states";
  compatible_rotation_ = p.string("eigen_rotation") == "compatible";
}

std::vector<ParamSpec> NortonCreep::schema() {
  std::vector<ParamSpec> s(8);
  s[0].key = "safety";
  s[0].unit = "-";
  s[0].min = 0;
  s[0].min_exclusive = true;
  s[0].max = 1.5;
  s[0].default_number = 0.5;
  s[0].doc = "step <= safety * smallest relaxation time 1 / (n B sigma_e^(n-1) E')";
  s[1].key = "norton_form";
  s[1].type = ParamType::kString;
  s[1].unit = "-";
  s[1].choices = {"von_mises", "paper"};
  s[1].default_string = "von_mises";
  s[1].doc = "von_mises: (3/2) B sigma_e^(n-1) dev(sigma); paper: eq. 7 literally (factor 2)";
  s[2].key = "plane";
  s[2].type = ParamType::kString;
  s[2].unit = "-";
  s[2].choices = {"scene", "stress", "strain"};
  s[2].default_string = "scene";
  s[2].doc = "the scene's plane (top-level key plane); stating it here must agree with the scene";
  s[3].key = "boundary_stress";
  s[3].type = ParamType::kString;
  s[3].unit = "-";
  s[3].choices = {"zhou", "love_weber"};
  s[3].default_string = "zhou";
  s[3].doc = "stress of the rate law: zhou (bonds only); love_weber adds a loaded or supported particle's "
             "external force at its boundary point r n_out";
  s[4].key = "stress_smoothing";
  s[4].type = ParamType::kString;
  s[4].unit = "-";
  s[4].choices = {"none", "halo"};
  s[4].default_string = "halo";
  s[4].doc = "none: each particle creeps with its own Zhou stress; halo: rate = S g(S sigma), S a symmetric "
             "mean over the same-layer particles within halo_radius";
  s[5].key = "halo_radius";
  s[5].unit = "mean radii";
  s[5].min = 1;
  s[5].max = 20;
  s[5].default_number = 4;
  s[5].doc = "radius of the halo of stress_smoothing = halo, in mean particle radii";
  s[6].key = "stress_calibration";
  s[6].type = ParamType::kString;
  s[6].unit = "-";
  s[6].choices = {"none", "uniform_states"};
  s[6].default_string = "none";
  s[6].doc = "uniform_states: each particle's stress measure corrected by its response to uniform stress states "
             "of a homogeneous copy of the lattice in its own layer's beams (stress_calibration.hpp)";
  s[7].key = "eigen_rotation";
  s[7].type = ParamType::kString;
  s[7].unit = "-";
  s[7].choices = {"none", "compatible"};
  s[7].default_string = "compatible";
  s[7].doc = "none: the creep strain enters the beams as displacements only (paper eq. 8); compatible: the beams' "
             "stress-free end rotations also follow the rotation of the creep strain field, so that a creep "
             "curvature is stress-free";
  return s;
}

std::vector<std::pair<std::string, std::string>> NortonCreep::retired_keys() {
  return {{"tolerance", "the creep steps' error control is the time loop's, one for every rate effect: "
                        "set [solver] step_tolerance (default 1e-3)"}};
}

std::vector<std::string> NortonCreep::describe() const { return describe_params(schema(), params_); }

void NortonCreep::init(EffectContext& ctx) {
  const std::string plane = params_.string("plane");
  if (plane != "scene" && (plane == "strain") != ctx.plane_strain)
    throw InputError(params_.source + ": [effects.norton_creep] plane = '" + plane + "' but the scene is plane " +
                     (ctx.plane_strain ? "strain" : "stress") + " (top-level key plane)");
  nc_ = ctx.plane_strain ? 4 : 3;  // plane strain also tracks eps_zz^c (sigma_zz is not zero)
  strain_.assign(nc_ * ctx.lattice->particles(), 0.0);
  inplane_.assign(ctx.lattice->particles(), {0.0, 0.0, 0.0});
  ctx.eigenstrain_sources.push_back(&inplane_);
  if (compatible_rotation_) ctx.compatible_eigen_rotation = true;
  if (halo_radius_ > 0) halo_ = HaloSmoothing(*ctx.lattice, halo_radius_);
  if (calibrate_) {
    // love_weber's boundary term is a reading of its own, which the reference states do not have.
    if (boundary_forces_)
      throw InputError(params_.source + ": [effects.norton_creep] stress_calibration = \"uniform_states\" needs "
                       "boundary_stress = \"zhou\"");
    calibration_ = UniformStateCalibration();
    calibration_.prepare(*ctx.lattice, ctx.micro);
  }
  for (std::size_t p = 0; p < ctx.lattice->particles(); ++p) {
    const MaterialTable& m = ctx.material_of(p);
    if (m.has_creep() && m.norton_n(ctx.temperature) < 1.0)
      throw InputError("norton_creep: layer " + m.name() + " has norton_n < 1 (must be >= 1)");
  }
}

void NortonCreep::set_state(EffectContext& ctx, const std::vector<double>& s) {
  strain_ = s;
  ++state_count_;
  const Lattice& lat = *ctx.lattice;
  const std::size_t nc = nc_;
  // In-plane eigenstrain the lattice sees: in plane strain the out-of-plane constraint adds
  // nu eps_zz^c to exx and eyy (eps_zz = 0 = (szz - nu (sxx + syy)) / E + eps_th + eps_zz^c).
  inplane_.resize(lat.particles());
  for (std::size_t p = 0; p < lat.particles(); ++p) {
    double add = 0;
    if (ctx.plane_strain) {
      add = ctx.material_of(p).nu(ctx.temperature) * s[nc * p + 3];
    }
    inplane_[p] = {s[nc * p] + add, s[nc * p + 1] + add, s[nc * p + 2]};
  }
  set_bond_eigenstrains(ctx);  // with the other effects' eigenstrains (oxide growth strain)
}

ParticleStress NortonCreep::creep_stress(const EffectContext& ctx) const {
  ParticleStress st = *ctx.stress;
  if (!boundary_forces_ || !ctx.u) return st;
  // Zhou's stress sums f (x) d/2 over a particle's bonds only. A particle that carries an external
  // force or a support reaction F_ext (= minus the net force of its bonds at equilibrium) has one
  // more contact, the boundary: Love-Weber adds F_ext (x) r_i n_out, n_out the outward direction
  // (minus the sum of its reference branch vectors). Without it a loaded edge particle shows about
  // half the stress it transmits and creeps at half the rate (docs/effects.md, creep validation).
  const Lattice& lat = *ctx.lattice;
  std::vector<double> f;
  internal_forces(lat, *ctx.u, Kinematics::kLinear, f);
  std::vector<double> bx(lat.particles(), 0.0), by(lat.particles(), 0.0);
  for (const BeamBond& b : lat.bonds) {
    const auto pj = ghost_position0(lat, b);
    const double dx = pj[0] - lat.x0[b.i], dy = pj[1] - lat.y0[b.i];
    bx[b.i] += dx, by[b.i] += dy;
    if (b.mirror < 0) bx[b.j] -= dx, by[b.j] -= dy;  // a mirror bond's ghost end has no boundary
  }
  double fscale = 0;
  for (double v : f) fscale = std::max(fscale, std::abs(v));
  for (std::size_t p = 0; p < lat.particles(); ++p) {
    const double Fx = -f[3 * p], Fy = -f[3 * p + 1];
    if (std::abs(Fx) + std::abs(Fy) <= 1e-9 * fscale) continue;  // equilibrium residual
    const double nb = std::hypot(bx[p], by[p]);
    if (!(nb > 0)) continue;
    const double ax = -bx[p] / nb * lat.radius[p], ay = -by[p] / nb * lat.radius[p];
    const double c = 1.0 / (st.omega[p] * lat.thickness);  // Zhou's 1 / (2 Omega t) for f (x) d/2 terms
    st.xx[p] += c * Fx * ax;
    st.yy[p] += c * Fy * ay;
    st.xy[p] += c * 0.5 * (Fx * ay + Fy * ax);
  }
  return st;
}

void NortonCreep::add_rotation_conjugate(const EffectContext& ctx, ParticleStress& st) const {
  const Lattice& lat = *ctx.lattice;
  std::vector<BondForces> own;
  if (!ctx.bond_forces) {  // outside the time loop: the bond forces of u
    std::vector<double> f;
    internal_forces(lat, *ctx.u, Kinematics::kLinear, f, &own);
  }
  const auto G = rotation_conjugate(lat, current_stencil(lat, ctx.rotation_stencil), ctx.bond_forces ? *ctx.bond_forces : own);
  for (std::size_t p = 0; p < lat.particles(); ++p) {
    const double c = -1.0 / (st.omega[p] * lat.thickness);
    st.xx[p] += c * G[p][0];
    st.yy[p] += c * G[p][1];
    st.xy[p] += 0.5 * c * G[p][2];
  }
}

ParticleStress NortonCreep::law_stress(const EffectContext& ctx, std::vector<double>& szz) const {
  ParticleStress st = creep_stress(ctx);
  // With the eigen-rotation the creep strain also moves the beams' stress-free end rotations: the
  // law reads the whole stress conjugate to it (Zhou's is the part through eq. 8), so that the
  // creep lowers the lattice's energy (a gradient flow) and stays stable.
  if (compatible_rotation_ && ctx.u) add_rotation_conjugate(ctx, st);
  szz = out_of_plane_stress(ctx, st);  // 0 in plane stress
  if (halo_radius_ > 0) {
    halo_.update(*ctx.lattice, st.omega);
    // the components interleaved, smoothed in one pass (plane stress: szz = 0 stays 0)
    const std::size_t n = st.xx.size(), nc = ctx.plane_strain ? 4 : 3;
    std::vector<double> v(nc * n);
    for (std::size_t p = 0; p < n; ++p) {
      v[nc * p] = st.xx[p], v[nc * p + 1] = st.yy[p], v[nc * p + 2] = st.xy[p];
      if (nc == 4) v[nc * p + 3] = szz[p];
    }
    halo_.apply_interleaved(v, nc);
    for (std::size_t p = 0; p < n; ++p) {
      st.xx[p] = v[nc * p], st.yy[p] = v[nc * p + 1], st.xy[p] = v[nc * p + 2];
      if (nc == 4) szz[p] = v[nc * p + 3];
    }
  }
  if (calibrate_) {
    if (calibration_.update(*ctx.lattice, st.omega, halo_))  // builds, or rebuilds after a layer change
      log_info("norton_creep: stress_calibration on " + std::to_string(calibration_.copies()) +
               " homogeneous cop" + (calibration_.copies() == 1 ? "y" : "ies") + "; " +
               std::to_string(calibration_.uncorrected()) +
               " particles read as they are (a singular or inverted response, or a gain above 10)");
    std::vector<double> trace;
    if (ctx.plane_strain)
      for (std::size_t p = 0; p < st.xx.size(); ++p) trace.push_back(st.xx[p] + st.yy[p]);
    calibration_.apply(st);
    // Plane strain: sigma_zz = nu (sxx + syy) - E (eps_th + eps_zz^c) of the corrected in-plane
    // stress. The halo never crosses a layer, so nu is the particle's and the smoothed eps part stays.
    if (ctx.plane_strain)
      for (std::size_t p = 0; p < st.xx.size(); ++p)
        szz[p] += ctx.material_of(p).nu(ctx.temperature) * (st.xx[p] + st.yy[p] - trace[p]);
  }
  return st;
}

const NortonCreep::LawStress& NortonCreep::law(const EffectContext& ctx) const {
  if (ctx.equilibrium_count == 0 || law_.equilibrium != ctx.equilibrium_count || law_.state != state_count_ ||
      law_.temperature != ctx.temperature || law_.layers != ctx.lattice->layer) {
    law_.st = law_stress(ctx, law_.szz);
    law_.equilibrium = ctx.equilibrium_count, law_.state = state_count_, law_.temperature = ctx.temperature;
    law_.layers = ctx.lattice->layer;
  }
  return law_;
}

void NortonCreep::rate(const EffectContext& ctx, std::vector<double>& r) const {
  const LawStress& ls = law(ctx);
  const ParticleStress& st = ls.st;
  const std::vector<double>& szz = ls.szz;
  const std::size_t n = ctx.lattice->particles(), nc = nc_;
  r.assign(nc * n, 0.0);
  const double T = ctx.temperature;
  // The law's coefficients per layer at T: factor B(T) and n(T) - 1 (0: not creeping at T).
  struct Coefficients {
    bool known = false, active = false;
    double fB = 0, n1 = 0;
  };
  std::array<Coefficients, 256> layer{};
  for (std::size_t p = 0; p < n; ++p) {
    Coefficients& k = layer[ctx.lattice->layer[p]];
    if (!k.known) {
      const MaterialTable& m = ctx.material_of(p);
      k.known = true, k.active = m.creep_active(T);
      if (k.active) k.fB = factor_ * m.norton_B(T), k.n1 = m.norton_n(T) - 1.0;
    }
    if (!k.active) continue;
    const double sxx = st.xx[p], syy = st.yy[p], sxy = st.xy[p], sz = szz[p];
    const double se = von_mises_3d(sxx, syy, sz, sxy);
    if (!(se > 0)) continue;  // zero stress: zero rate (and no 0^(n-1) with n < 1)
    const double c = k.fB * (k.n1 == 0.0 ? 1.0 : std::pow(se, k.n1));
    const double mean = (sxx + syy + sz) / 3.0;
    r[nc * p] = c * (sxx - mean);
    r[nc * p + 1] = c * (syy - mean);
    r[nc * p + 2] = c * sxy;
    if (nc == 4) r[nc * p + 3] = c * (sz - mean);
  }
  if (halo_radius_ <= 0) return;
  // rate = S g(S sigma): the same symmetric S again, so the creep operator stays self-adjoint
  halo_.apply_interleaved(r, nc);
}

double NortonCreep::spectral_radius(const EffectContext& ctx) const {
  // With the halo: S is doubly stochastic and self-adjoint (norm 1), so the smoothed stress's
  // per-particle bound bounds S dg S too.
  const LawStress& ls = law(ctx);
  const ParticleStress& st = ls.st;
  const std::vector<double>& szz = ls.szz;
  const double T = ctx.temperature;
  double rate_max = 0;  // largest 1 / tau
  for (std::size_t p = 0; p < ctx.lattice->particles(); ++p) {
    const MaterialTable& m = ctx.material_of(p);
    if (!m.creep_active(T)) continue;
    const double n = m.norton_n(T);
    const double se = von_mises_3d(st.xx[p], st.yy[p], szz[p], st.xy[p]);
    const double sn1 = n == 1.0 ? 1.0 : std::pow(se, n - 1.0);
    // plane stress: the biaxial modulus; plane strain: the constrained one E / (1 - 2 nu) bounds it
    const double Ep = m.E(T) / (ctx.plane_strain ? 1.0 - 2.0 * m.nu(T) : 1.0 - m.nu(T));
    // The calibrated law on Zhou's own stress reads C_i s_i: its rate moves C_i times as much
    // with the stress. Without the halo, M_i is a single particle's response and C_i reaches
    // |C_i| ~ 10-700 on a few percent of the discs (TBC cell, 16k; those above 10 are left as read,
    // stress_calibration.hpp), and with the bound without it the cell crept at a fraction of the
    // uncalibrated speed (docs/effects.md). With the halo, rate =
    // S g(C S sigma) spreads C_i over the halo's ~13 particles, where C_i is near I (the
    // validation packings ran stable without the factor, and keep their figures).
    const double gain = calibrate_ && halo_radius_ <= 0 && calibration_.built() ? calibration_.gain(p) : 1.0;
    rate_max = std::max(rate_max, n * (2.0 * factor_ / 3.0) * m.norton_B(T) * sn1 * Ep * gain);
  }
  return rate_max;
}

double NortonCreep::stable_step(const EffectContext& ctx) const {
  const double rate_max = spectral_radius(ctx);
  return rate_max > 0 ? safety_ / rate_max : std::numeric_limits<double>::infinity();
}

bool NortonCreep::rate_active(const EffectContext& ctx, double T) const {
  std::uint8_t seen[256] = {};
  for (std::uint8_t l : ctx.lattice->layer) {
    if (seen[l]++) continue;
    if (ctx.materials->by_label(int(l)).creep_active(T)) return true;
  }
  return false;
}

double NortonCreep::state_scale(const EffectContext& ctx) const {
  // The larger of the creep strain reached and the elastic strain of the stress: a step's error
  // is measured against what the creep strain is, or is about to become.
  const ParticleStress st = creep_stress(ctx);
  const std::vector<double> szz = out_of_plane_stress(ctx, st);
  double s = 0;
  for (double e : strain_) s = std::max(s, std::abs(e));
  for (std::size_t p = 0; p < ctx.lattice->particles(); ++p) {
    const MaterialTable& m = ctx.material_of(p);
    if (m.creep_active(ctx.temperature))
      s = std::max(s, von_mises_3d(st.xx[p], st.yy[p], szz[p], st.xy[p]) / m.E(ctx.temperature));
  }
  return s;
}

std::array<double, 3> NortonCreep::mean_strain(const std::vector<double>& omega, const std::vector<std::int32_t>& ids) const {
  std::array<double, 3> m{0, 0, 0};
  double area = 0;
  auto add = [&](std::size_t p) {
    const double w = omega[p];
    for (std::size_t c = 0; c < 3; ++c) m[c] += w * strain_[nc_ * p + c];
    area += w;
  };
  if (ids.empty())
    for (std::size_t p = 0; p < omega.size(); ++p) add(p);
  else
    for (auto p : ids) add(std::size_t(p));
  if (area > 0)
    for (auto& v : m) v /= area;
  return m;
}

void NortonCreep::add_out_of_plane_eigenstrain(const EffectContext&, std::vector<double>& ezz) const {
  if (nc_ != 4) return;  // plane stress: no eps_zz^c kept
  for (std::size_t p = 0; p < ezz.size(); ++p) ezz[p] += strain_[4 * p + 3];
}

void NortonCreep::frame_fields(const EffectContext& ctx, std::map<std::string, std::vector<double>>& out) const {
  const std::size_t n = ctx.lattice->particles();
  std::vector<double> xx(n), yy(n), xy(n), zz(n), eq(n);
  for (std::size_t p = 0; p < n; ++p) {
    xx[p] = strain_[nc_ * p];
    yy[p] = strain_[nc_ * p + 1];
    xy[p] = strain_[nc_ * p + 2];
    zz[p] = nc_ == 4 ? strain_[nc_ * p + 3] : -(xx[p] + yy[p]);  // incompressible creep
    // equivalent (von Mises) strain sqrt(2/3 e:e) of the deviatoric creep strain
    eq[p] = std::sqrt(2.0 / 3.0 * (xx[p] * xx[p] + yy[p] * yy[p] + zz[p] * zz[p] + 2.0 * xy[p] * xy[p]));
  }
  out["creep_exx"] = std::move(xx);
  out["creep_eyy"] = std::move(yy);
  out["creep_exy"] = std::move(xy);
  out["creep_ezz"] = std::move(zz);
  out["creep_eq"] = std::move(eq);
}

}  // namespace tbc
