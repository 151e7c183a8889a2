// effects_validation: runs the validation cases of issue 4 and writes their JSON.
// Usage:
//   effects_validation creep   OUT.json   # tensile_constant/linear/cyclic, shear, tensile_n3/n5, relaxation
//                                         # (+ bending, bending_n3) with the patch-test configuration;
//                                         # calibrated_4000, paper_model(_other_stress_volume),
//                                         # halo_cells_1000/4000: the errors of the other configurations
//   effects_validation study CASE [preset=default|halo_cells|calibrated|default_model|scene_default] [key=value ...]
//                                         # default: the paper's law; scene_default: a bare [effects.norton_creep]
//   effects_validation thermal OUT.json   # free_expansion_rel_error, clamped_stress_rel_error, bimetal_rel_error
//   effects_validation fracture OUT.json  # dcb_mode_I: the peak load of a cohesive DCB against beam theory
//   effects_validation fracture-modes OUT.json  # dcb_mode_II_seed11/12, dcb_mixed_seed11/12/13: the same DCB loaded
//                                               # in mode II and mixed mode
//   effects_validation fracture-sent OUT.json   # sent_4000_seed31/32/33, sent_16000_seed31/32: the SENT strip against
//                                               # LEFM, and size_objectivity (the mean at 16000 against 4000 discs)
//   effects_validation fracture-study dcb|sent [key=value ...]  # one case (particles, seed, mode, json=FILE, ...)
// Called by pipelines/validation/effects.mk until `simulate` runs the same scenes.
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>
#include <utility>

#include <nlohmann/json.hpp>

#include "tbc/core/errors.hpp"
#include "tbc/core/log.hpp"
#include "validation/creep_cases.hpp"
#include "validation/fracture_cases.hpp"

namespace {
using nlohmann::json;

json to_json(const tbc::validation::CreepCaseResult& r) {
  json j;
  j["max_rel_error"] = r.max_rel_error;
  j["max_rel_error_x"] = r.max_rel_error_x;
  j["max_rel_error_y"] = r.max_rel_error_y;
  j["error_measure"] = r.error_measure;
  if (r.max_error_of_initial >= 0) j["max_error_of_initial_stress"] = r.max_error_of_initial;
  if (r.specimen_modulus_ratio >= 0) {
    j["specimen_modulus_ratio"] = r.specimen_modulus_ratio;
    j["uniform_creep_relief_ratio"] = r.uniform_creep_relief_ratio;
    j["uniform_creep_rel_error"] = r.uniform_creep_rel_error;
    j["clamp_length_ratio"] = r.clamp_length_ratio;
  }
  j["measured"] = "Omega-mean of the particles' creep strains over the gauge section (creep_cases.hpp)";
  j["displacement_rel_error_x"] = r.disp_rel_error_x;
  j["displacement_rel_error_y"] = r.disp_rel_error_y;
  j["edge_displacement_rel_error"] = r.edge_rel_error;
  j["particles"] = r.particles;
  j["time"] = r.time;
  j["sim_x"] = r.sim_x;
  j["sim_y"] = r.sim_y;
  j["theory_x"] = r.theory_x;
  j["theory_y"] = r.theory_y;
  j["displacement_x"] = r.disp_x;
  j["displacement_y"] = r.disp_y;
  j["edge_x"] = r.edge_x;
  j["probe_von_mises_DE1_DE6"] = r.probe_vm;
  j["mean_von_mises"] = r.mean_vm;
  j["theory_von_mises"] = r.theory_vm;
  j["probe_von_mises_max_rel_error"] = r.probe_vm_max_rel_error;
  j["mean_von_mises_max_rel_error"] = r.mean_vm_max_rel_error;
  j["gauge_stress_xx"] = r.stress_xx;
  j["gauge_stress_yy"] = r.stress_yy;
  j["stress_cov"] = r.stress_cov;
  j["creep_steps"] = r.report.steps;
  j["rejected_steps"] = r.report.rejected;
  j["solves"] = r.report.solves;
  j["relaxation_steps"] = r.report.relaxation_steps;
  j["smallest_step"] = r.report.smallest_step;
  j["largest_step"] = r.report.largest_step;
  j["interval_steps"] = r.report.interval_steps;
  j["step_end"] = r.report.step_end;
  j["step_size"] = r.report.step_size;
  j["wall_seconds"] = r.wall_seconds;
  return j;
}

/// effects_validation study CASE [particles=N] [seed=S] [edges=walls|cut] [tolerance=T] [outputs=K]
///                            [load=equal|diameter] [boundary_stress=zhou|love_weber]
///                            [route=implicit|explicit] [relaxation_tolerance=R] [integrator=rkc|heun]
///                            [stress_volume=laguerre|packing_fraction] [centre_sides=0|1] [json=OUT.json]
/// CASE: constant|linear|cyclic|n3|n5|shear|relaxation. One line of figures on stdout (the
/// convergence and seed studies of docs/effects.md); json= also writes the case's JSON as in
/// `creep` (the accuracy study, pipelines/studies/accuracy). route=explicit relaxes each increment
/// by dynamic relaxation (tbc::EquilibriumRoute::kDynamicRelaxation) to relaxation_tolerance.
int study(int argc, char** argv) {
  using namespace tbc::validation;
  if (argc < 3) throw tbc::InputError("usage: effects_validation study CASE [key=value ...]");
  std::string c = argv[2];
  if (c.rfind("tensile_", 0) == 0) c = c.substr(8);  // the creep JSON's names serve too
  CreepCaseOptions o;
  std::string json_out;
  for (int k = 3; k < argc; ++k) {
    const std::string a = argv[k];
    const auto eq = a.find('=');
    if (eq == std::string::npos) throw tbc::InputError("study: expected key=value, got '" + a + "'");
    const std::string key = a.substr(0, eq), v = a.substr(eq + 1);
    if (key == "preset") {  // first: the other keys change the preset
      if (k != 3) throw tbc::InputError("study: preset=" + v + " must be the first key (it sets all the others)");
      if (v == "calibrated") o = calibrated_options(o.particles);
      else if (v == "scene_default") o = scene_default_options(o.particles);
      else if (v == "halo_cells") o = halo_cells_options(o.particles);
      else if (v == "default_model") o = default_model_options(o.particles);
      else if (v != "default") throw tbc::InputError("study: preset must be default (the paper's law), halo_cells, calibrated, default_model or scene_default, got '" + v + "'");
    } else if (key == "particles") o.particles = std::stoi(v);
    else if (key == "seed") o.seed = std::stoull(v);
    else if (key == "edges") o.edges = v == "cut" ? tbc::PackingEdges::kPeriodicCut : tbc::PackingEdges::kWalls;
    else if (key == "tolerance") o.tolerance = o.relaxation_case_tolerance = std::stod(v);
    else if (key == "outputs") o.outputs = std::stoi(v);
    else if (key == "load" && (v == "diameter" || v == "equal" || v == "centred"))
      o.load_by_diameter = v == "diameter", o.centred_loads = v == "centred";
    else if (key == "boundary_stress") o.boundary_stress = v;
    else if (key == "stress_smoothing") o.stress_smoothing = v;
    else if (key == "halo_radius") o.halo_radius = std::stod(v);
    else if (key == "stress_calibration") o.stress_calibration = v;
    else if (key == "eigen_rotation") o.eigen_rotation = v;
    else if (key == "relaxation_modulus") o.relaxation_modulus = v;
    else if (key == "ends" && (v == "mirror" || v == "particles")) o.mirror_ends = v == "mirror";
    else if (key == "relaxation_times") o.relaxation_times = std::stod(v);
    else if (key == "route" && (v == "implicit" || v == "explicit"))
      o.equilibrium = v == "explicit" ? tbc::EquilibriumRoute::kDynamicRelaxation : tbc::EquilibriumRoute::kImplicit;
    else if (key == "relaxation_tolerance") o.relaxation_tolerance = std::stod(v);
    else if (key == "integrator" && (v == "rkc" || v == "heun"))
      o.integrator = v == "heun" ? tbc::CreepIntegrator::kHeun : tbc::CreepIntegrator::kRungeKuttaChebyshev;
    else if (key == "stress_volume") o.particle_volume = tbc::particle_volume_from_name(v);
    else if (key == "centre_sides") o.cells_end_at_load_centres = v == "1";
    else if (key == "plane" && (v == "stress" || v == "strain")) o.plane_strain = v == "strain";
    else if (key == "json") json_out = v;
    else throw tbc::InputError("study: unknown key '" + key + "'");
  }
  CreepCaseResult r;
  if (c == "constant" || c == "linear" || c == "cyclic") r = tensile_creep(c, 1, o);
  else if (c == "n3") r = tensile_creep("constant", 3, o);
  else if (c == "n5") r = tensile_creep("constant", 5, o);
  else if (c == "shear") r = shear_creep(o);
  else if (c == "bending") r = bending_creep(1, o);
  else if (c == "bending_n3") r = bending_creep(3, o);
  else if (c == "relaxation") r = stress_relaxation(o);
  else throw tbc::InputError("study: unknown case '" + c + "'");
  if (!json_out.empty()) {
    json j = to_json(r);
    j["case"] = c;
    j["seed"] = o.seed;
    j["tolerance"] = o.tolerance;
    j["route"] = o.equilibrium == tbc::EquilibriumRoute::kDynamicRelaxation ? "explicit" : "implicit";
    j["relaxation_tolerance"] = o.relaxation_tolerance;
    j["stress_volume"] = o.cells_end_at_load_centres ? "laguerre_load_centres" : tbc::particle_volume_name(o.particle_volume);
    j["stress_smoothing"] = o.stress_smoothing;
    j["halo_radius"] = o.halo_radius;
    j["integrator"] = o.integrator == tbc::CreepIntegrator::kHeun ? "heun" : "rkc";
    std::ofstream f(json_out);
    if (!(f << j.dump(2) << "\n")) throw tbc::IoError("study: cannot write " + json_out);
  }
  const std::size_t e = r.stress_xx.empty() ? 0 : r.stress_xx.size() - 1;
  std::printf("%s N=%zu seed=%llu x %.4f y %.4f disp_x %.4f disp_y %.4f edge %.4f | gauge sxx/sigma %.5f syy/sigma %.5f sxy/sigma %.5f "
              "cov %.4f body sxx/sigma %.5f syy/sigma %.5f | steps %zu %.1f s\n",
              c.c_str(), r.particles, (unsigned long long)o.seed, r.max_rel_error_x, r.max_rel_error_y, r.disp_rel_error_x,
              r.disp_rel_error_y, r.edge_rel_error, r.stress_xx.empty() ? 0 : r.stress_xx[e] / r.sigma_nominal,
              r.stress_yy.empty() ? 0 : r.stress_yy[e] / r.sigma_nominal,
              r.stress_xy.empty() ? 0 : r.stress_xy[e] / r.sigma_nominal, r.stress_cov.empty() ? 0 : r.stress_cov[e],
              r.body_sxx.empty() ? 0 : r.body_sxx.back() / r.sigma_nominal,
              r.body_syy.empty() ? 0 : r.body_syy.back() / r.sigma_nominal, r.report.steps, r.wall_seconds);
  if (r.specimen_modulus_ratio >= 0)
    std::printf("  lattice: modulus between the clamps / E %.5f, uniform-creep relief %.5f (clamp distance / L %.5f), "
                "uniform-creep error %.4f\n",
                r.specimen_modulus_ratio, r.uniform_creep_relief_ratio, r.clamp_length_ratio, r.uniform_creep_rel_error);
  for (std::size_t k = 0; k < r.time.size(); ++k)
    std::printf("  t %8.1f sim %.6g %.6g theory %.6g %.6g\n", r.time[k], r.sim_x[k], r.sim_y.empty() ? 0.0 : r.sim_y[k],
                r.theory_x[k], r.theory_y.empty() ? 0.0 : r.theory_y[k]);
  return 0;
}

/// The seven creep cases of `creep` with the options o.
json creep_cases(const tbc::validation::CreepCaseOptions& o) {
  using namespace tbc::validation;
  json out;
  out["tensile_constant"] = to_json(tensile_creep("constant", 1, o));
  out["tensile_linear"] = to_json(tensile_creep("linear", 1, o));
  out["tensile_cyclic"] = to_json(tensile_creep("cyclic", 1, o));
  out["shear"] = to_json(shear_creep(o));
  out["tensile_n3"] = to_json(tensile_creep("constant", 3, o));
  out["tensile_n5"] = to_json(tensile_creep("constant", 5, o));
  out["relaxation"] = to_json(stress_relaxation(o));
  // Not issue 4's: a stress field that is not uniform (docs/effects.md, "Bending").
  out["bending"] = to_json(bending_creep(1, o));
  out["bending_n3"] = to_json(bending_creep(3, o));
  for (auto& [k, v] : out.items()) v["stress_volume"] = tbc::particle_volume_name(o.particle_volume);
  return out;
}

/// The options as JSON (the configuration a block of creep.json ran).
json describe(const tbc::validation::CreepCaseOptions& o) {
  return {{"particles", o.particles},
          {"seed", o.seed},
          {"stress_volume", o.cells_end_at_load_centres ? "laguerre_load_centres" : tbc::particle_volume_name(o.particle_volume)},
          {"stress_smoothing", o.stress_smoothing},
          {"halo_radius_mean_radii", o.halo_radius},
          {"stress_calibration", o.stress_calibration},
          {"eigen_rotation", o.eigen_rotation},
          {"end_loads", o.centred_loads ? "centred" : o.load_by_diameter ? "by diameter" : "equal shares"},
          {"held_ends", o.mirror_ends ? "mirror lines" : "particles (ux prescribed)"},
          {"relaxation_modulus", o.relaxation_modulus},
          {"tolerance", o.tolerance},
          {"relaxation_case_tolerance", o.relaxation_case_tolerance}};
}

/// The errors of a block of cases, without the histories.
json error_summary(const json& cases) {
  json summary;
  for (auto& [k, v] : cases.items())
    summary[k] = {{"max_rel_error", v["max_rel_error"]}, {"max_rel_error_x", v["max_rel_error_x"]},
                  {"max_rel_error_y", v["max_rel_error_y"]},
                  {"displacement_rel_error_x", v["displacement_rel_error_x"]},
                  {"displacement_rel_error_y", v["displacement_rel_error_y"]},
                  {"edge_displacement_rel_error", v["edge_displacement_rel_error"]},
                  {"creep_steps", v["creep_steps"]}, {"wall_seconds", v["wall_seconds"]}};
  return summary;
}

json dcb_json(const tbc::validation::DcbOptions& o);

/// The DCB loaded in mode II or mixed mode (DcbOptions::mode): the peak total end load against the
/// corrected beam theory with the mode partition of equal arms and Benzeggagh-Kenane (tolerance 10 %).
json dcb_modes_json(const tbc::validation::DcbOptions& o) {
  const auto r = tbc::validation::dcb_mode_I(o);
  json d = {{"packing", o.regular ? "regular triangular" : "random (rectangle_packing)"},
            {"mode", o.mode},
            {"loading", o.mode == "II" ? "both arms' left ends moved up by the same delta (uy prescribed), the right end clamped"
                                       : "the top arm's left end moved up by delta (uy prescribed), the bottom arm's end free, the right end clamped"},
            {"theory", "corrected beam theory, equal arms: P_I = (P_t - P_b) / 2, P_II = (P_t + P_b) / 2 (upward end loads), "
                       "G_I = 12 P_I^2 (a0 + chi H)^2 / (E b^2 H^3), G_II = 9 P_II^2 (a0 + 0.42 chi H)^2 / (E b^2 H^3) "
                       "(Wang and Williams 1992); critical when G_I + G_II = G_Ic + (G_IIc - G_Ic) (G_II / G)^2 "
                       "(Benzeggagh-Kenane, eta = 2); P_theory the critical P_t + P_b"},
            {"tolerance", 0.10}, {"criterion", "|P_peak / P_theory - 1| <= tolerance"},
            {"particles", r.particles}, {"seed", o.seed}, {"length", o.length}, {"arm_height", o.arm}, {"pre_crack", o.crack},
            {"width", 1.0}, {"E_mu", o.E_mu}, {"r_mu", o.r_mu}, {"strength", o.strength}, {"G_Ic", o.G_Ic}, {"G_IIc", o.G_IIc},
            {"E", r.E}, {"nu", r.nu}, {"chi", r.chi}, {"mode_mix_theory", r.mode_mix}, {"G_c_theory", r.G_c_mix},
            {"P_theory", r.P_theory}, {"P_peak", r.P_peak}, {"rel_error", r.rel_error}, {"pass", std::abs(r.rel_error) <= 0.10},
            {"P_top_at_peak", r.P_top_at_peak}, {"P_bottom_at_peak", r.P_bottom_at_peak},
            {"G_I_at_peak", r.G_I_at_peak}, {"G_II_at_peak", r.G_II_at_peak},
            {"mode_mix_at_peak", r.G_I_at_peak + r.G_II_at_peak > 0 ? r.G_II_at_peak / (r.G_I_at_peak + r.G_II_at_peak) : 0.0},
            {"crossing_width_per_length", r.section_per_length}, {"P_theory_effective", r.P_theory_effective},
            {"rel_error_effective", r.rel_error_effective}, {"opening_at_peak", r.opening_at_peak},
            {"interface_bonds", r.interface_bonds}, {"broken", r.broken}, {"increments", r.increments},
            {"top_end_displacement", r.opening}, {"load", r.load}, {"load_bottom", r.load_bottom}};
  char line[400];
  std::snprintf(line, sizeof line,
                "DCB mode %s (%zu discs, seed %llu): P_peak %.4g N, theory %.4g N (%+.2f %%; mix G_II/G %.3f theory, %.3f at the "
                "peak); with G_eff %+.2f %%; %zu of %zu interface bonds broken",
                o.mode.c_str(), r.particles, (unsigned long long)o.seed, r.P_peak, r.P_theory, 100 * r.rel_error, r.mode_mix,
                r.G_I_at_peak + r.G_II_at_peak > 0 ? r.G_II_at_peak / (r.G_I_at_peak + r.G_II_at_peak) : 0.0,
                100 * r.rel_error_effective, r.broken, r.interface_bonds);
  tbc::log_info(line);
  return d;
}

/// The SENT strip of fracture_cases.hpp as JSON: its failure stress against LEFM (tolerance 10 %).
json sent_json(const tbc::validation::SentOptions& o) {
  const auto r = tbc::validation::sent_tension(o);
  json d = {{"theory", "LEFM: sigma_f = K_Ic / (F(a/W) sqrt(pi a)), K_Ic = sqrt(E' G_c), F(x) = 1.12 - 0.231 x + 10.55 x^2 - "
                       "21.72 x^3 + 30.39 x^4 (Gross, Srawley and Brown 1964, Tada: uniform traction, ends free to rotate); E' "
                       "the unnotched strip's traction over its gauge strain"},
            {"boundary_conditions", "uniform traction (centred shares) on both ends, free rotation; rigid-body motion held by "
                                    "the bottom-centre disc (ux, uy) and the top-centre disc (ux); load control, the peak the "
                                    "last traction with an equilibrium"},
            {"tolerance", 0.10}, {"criterion", "|sigma_peak / sigma_theory - 1| <= tolerance"},
            {"particles", r.particles}, {"seed", o.seed}, {"mean_radius", r.mean_radius}, {"width", o.width},
            {"height", o.height}, {"grip", o.grip}, {"a_over_W", o.notch}, {"a", r.a}, {"E_mu", o.E_mu}, {"r_mu", o.r_mu},
            {"strength", o.strength}, {"G_c", o.G_c}, {"E_prime", r.E}, {"F", r.F}, {"K_Ic", r.K_Ic},
            {"sigma_theory", r.sigma_theory}, {"sigma_peak", r.sigma_peak}, {"rel_error", r.rel_error},
            {"pass", std::abs(r.rel_error) <= 0.10}, {"bonds", r.bonds}, {"notch_bonds", r.notch_bonds},
            {"broken", r.broken}, {"damaged", r.damaged}, {"snapped", r.snapped}, {"increments", r.increments},
            {"end", r.end}, {"wall_seconds", r.wall_seconds},
            {"notch_release_energy", r.release}, {"notch_release_energy_theory", r.release_theory},
            {"notch_release_rel_error", r.release_rel_error}, {"notch_release_tolerance", r.release_tolerance},
            {"notch_release_note", "elastic: W_notched - W_unnotched at sigma = 1 Pa (W = f.u / 2) against (pi sigma^2 t / E') "
                                   "int_0^a a' F(a'/W)^2 da'; tolerance d ln W / d ln a x mean radius / a (the notch tip to "
                                   "within a disc)"}, {"traction", r.traction}, {"gauge_strain", r.strain},
            {"broken_bonds", r.broken_history}};
  char line[400];
  std::snprintf(line, sizeof line,
                "SENT (%zu discs, seed %llu, a/W %.2f): sigma_peak %.4g Pa, LEFM %.4g Pa (%+.2f %%); E' %.4g Pa; %zu broken, "
                "%zu damaged, %zu snapped; notch release energy %+.2f %% of LEFM (tolerance %.1f %%); %.0f s",
                r.particles, (unsigned long long)o.seed, o.notch, r.sigma_peak, r.sigma_theory, 100 * r.rel_error, r.E,
                r.broken, r.damaged, r.snapped, 100 * r.release_rel_error, 100 * r.release_tolerance, r.wall_seconds);
  tbc::log_info(line);
  return d;
}

/// One fracture case with options: `fracture-study dcb|sent key=value ...`.
int fracture_study(int argc, char** argv) {
  if (argc < 3) throw tbc::InputError("usage: effects_validation fracture-study dcb|sent [key=value ...]");
  const std::string c = argv[2];
  tbc::validation::DcbOptions d;
  tbc::validation::SentOptions s;
  std::string json_out;
  for (int k = 3; k < argc; ++k) {
    const std::string a = argv[k];
    const auto eq = a.find('=');
    if (eq == std::string::npos) throw tbc::InputError("fracture-study: expected key=value, got '" + a + "'");
    const std::string key = a.substr(0, eq), v = a.substr(eq + 1);
    if (key == "json") json_out = v;
    else if (key == "particles") d.particles = s.particles = std::stoi(v);
    else if (key == "seed") d.seed = s.seed = std::stoull(v);
    else if (key == "increments") d.increments = s.increments = std::stoi(v);
    else if (key == "strength") d.strength = s.strength = std::stod(v);
    else if (key == "mode" && c == "dcb") d.mode = v;
    else if (key == "G_Ic" && c == "dcb") d.G_Ic = std::stod(v);
    else if (key == "G_IIc" && c == "dcb") d.G_IIc = std::stod(v);
    else if (key == "G_c" && c == "sent") s.G_c = std::stod(v);
    else if (key == "notch" && c == "sent") s.notch = std::stod(v);
    else if (key == "width" && c == "sent") s.width = std::stod(v);
    else if (key == "height" && c == "sent") s.height = std::stod(v);
    else if (key == "grip" && c == "sent") s.grip = std::stod(v);
    else if (key == "load_max" && c == "sent") s.load_max = std::stod(v);
    else if (key == "fracture" && c == "sent") s.fracture = v != "0";
    else throw tbc::InputError("fracture-study: unknown key '" + key + "' for case " + c);
  }
  json j;
  if (c == "dcb") j = dcb_json(d);
  else if (c == "sent") j = sent_json(s);
  else throw tbc::InputError("fracture-study: unknown case '" + c + "' (dcb, sent)");
  if (!json_out.empty()) {
    std::ofstream f(json_out);
    if (!(f << j.dump(2) << "\n")) throw tbc::IoError("fracture-study: cannot write " + json_out);
  }
  return 0;
}

/// The DCB of fracture_cases.hpp as JSON: the peak load against the corrected beam theory
/// (tolerance 10 %) and, along the curve, the energy release rate from the secant compliance
/// where the crack grows (its mean, min and max over G_Ic).
json dcb_json(const tbc::validation::DcbOptions& o) {
  if (o.mode != "I") return dcb_modes_json(o);
  const auto r = tbc::validation::dcb_mode_I(o);
  double g_sum = 0, g_min = 1e300, g_max = 0;
  std::size_t g_n = 0;
  for (std::size_t k = 1; k < r.crack_length.size(); ++k)
    if (r.crack_length[k - 1] > 0 && r.crack_length[k] > r.crack_length[k - 1] * (1 + 1e-3) && r.load[k] > 0) {
      const double g = r.release_rate[k] / o.G_Ic;
      g_sum += g, g_min = std::min(g_min, g), g_max = std::max(g_max, g), ++g_n;
    }
  json d = {{"packing", o.regular ? "regular triangular (rows of equal discs, the interface between two rows)" : "random (rectangle_packing)"},
            {"theory", "corrected beam theory (Williams 1989): P_c = b sqrt(E G_Ic H^3 / 12) / (a0 + chi H), chi = "
                       "sqrt(E / (11 mu) (3 - 2 (Gamma / (1 + Gamma))^2)), Gamma = 1.18 E / mu, E and nu of the arms from a "
                       "tensile test of the packing"},
            {"tolerance", 0.10}, {"criterion", "|P_peak / P_theory - 1| <= tolerance"},
            {"particles", r.particles}, {"length", o.length}, {"arm_height", o.arm}, {"pre_crack", o.crack}, {"width", 1.0},
            {"E_mu", o.E_mu}, {"r_mu", o.r_mu}, {"strength", o.strength}, {"G_Ic", o.G_Ic}, {"G_IIc", o.G_IIc},
            {"E", r.E}, {"nu", r.nu}, {"chi", r.chi}, {"P_theory", r.P_theory}, {"P_peak", r.P_peak},
            {"opening_at_peak", r.opening_at_peak}, {"rel_error", r.rel_error}, {"pass", std::abs(r.rel_error) <= 0.10},
            {"crossing_width_per_length", r.section_per_length},
            {"P_theory_effective", r.P_theory_effective}, {"rel_error_effective", r.rel_error_effective},
            {"effective_note", "G_eff = G_Ic x (sum of the crossing bonds' widths h over the ligament) / its length: the "
                               "toughness the discrete interface has when each bond dissipates G_Ic h b"},
            {"initial_compliance", r.initial_compliance}, {"theory_compliance", r.theory_compliance},
            {"compliance_rel_error", r.initial_compliance / r.theory_compliance - 1},
            {"propagation_frames", g_n},
            {"propagation_G_over_G_Ic_mean", g_n ? json(g_sum / double(g_n)) : json(nullptr)},
            {"propagation_G_over_G_Ic_min", g_n ? json(g_min) : json(nullptr)},
            {"propagation_G_over_G_Ic_max", g_n ? json(g_max) : json(nullptr)},
            {"propagation_note", "G = 12 P^2 a_eff^2 / (E b^2 H^3) with a_eff = (C E b H^3 / 8)^(1/3) from the secant "
                                 "compliance C = opening / P, over the frames where a_eff grows"},
            {"interface_bonds", r.interface_bonds}, {"broken", r.broken}, {"increments", r.increments},
            {"opening", r.opening}, {"load", r.load}, {"crack_length_effective", r.crack_length}};
  char line[400];
  std::snprintf(line, sizeof line,
                "DCB mode I (%s, %zu discs): P_peak %.4g N, theory %.4g N (%+.2f %%); with G_eff %+.2f %%; compliance %+.2f %%; "
                "G/G_Ic while the crack grows %.3g (%.3g .. %.3g, %zu frames); %zu of %zu interface bonds broken",
                o.regular ? "regular" : "random", r.particles, r.P_peak, r.P_theory, 100 * r.rel_error, 100 * r.rel_error_effective,
                100 * (r.initial_compliance / r.theory_compliance - 1), g_n ? g_sum / double(g_n) : 0.0, g_n ? g_min : 0.0, g_max, g_n,
                r.broken, r.interface_bonds);
  tbc::log_info(line);
  return d;
}

int body(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "study") return study(argc, argv);
  if (argc >= 2 && std::string(argv[1]) == "fracture-study") return fracture_study(argc, argv);
  if (argc != 3) throw tbc::InputError("usage: effects_validation creep|thermal|fracture OUT.json");
  const std::string what = argv[1];
  json out;
  if (what == "creep") {
    using namespace tbc::validation;
    // Top level: what a bare [effects.norton_creep] gets (the halo law with the compatible
    // eigen-rotation) at 4000 discs, with its histories; the other configurations below it.
    const CreepCaseOptions def = scene_default_options(4000);
    out = creep_cases(def);
    out["configuration"] = describe(def);
    out["configuration"]["name"] = "scene default (a bare [effects.norton_creep])";
    for (auto& [k, v] : out.items())
      if (v.contains("max_rel_error"))
        tbc::log_info(k + ": max_rel_error " + std::to_string(v["max_rel_error"].get<double>()) + ", " +
                      std::to_string(v["creep_steps"].get<std::size_t>()) + " steps");
    const CreepCaseOptions main_job = default_model_options(4000);
    out["main_job_4000"] = {{"configuration", describe(main_job)}, {"cases", error_summary(creep_cases(main_job))}};
    // The patch-test configuration (docs/effects.md, "Patch test of the creep law").
    for (int particles : {1000, 4000}) {
      const CreepCaseOptions cal = calibrated_options(particles);
      out["calibrated_" + std::to_string(particles)] = {{"configuration", describe(cal)}, {"cases", error_summary(creep_cases(cal))}};
    }
    // The paper's model (each particle creeps with its own Zhou stress), with both
    // particle areas of Zhou's stress (tbc/lattice/stress.hpp).
    CreepCaseOptions o;
    const json paper = creep_cases(o);
    out["paper_model"] = {{"configuration", describe(o)}, {"cases", error_summary(paper)}};
    o.particle_volume = o.particle_volume == tbc::ParticleVolume::kLaguerreCell ? tbc::ParticleVolume::kPackingFraction
                                                                                 : tbc::ParticleVolume::kLaguerreCell;
    out["paper_model_other_stress_volume"] = {{"configuration", describe(o)}, {"cases", error_summary(creep_cases(o))}};
    // The halo cells without the calibration (docs/effects.md, "Creep accuracy").
    for (int particles : {1000, 4000}) {
      const CreepCaseOptions h = halo_cells_options(particles);
      out["halo_cells_" + std::to_string(particles)] = {{"configuration", describe(h)},
                                                         {"cases", error_summary(creep_cases(h))}};
    }
  } else if (what == "thermal") {
    const auto r = tbc::validation::thermal_cases();
    out["free_expansion_rel_error"] = r.free_expansion_rel_error;
    out["free_expansion_max_stress_over_E_alpha_dT"] = r.free_max_stress_ratio;
    out["clamped_stress_rel_error"] = r.clamped_stress_rel_error;
    out["clamped_case"] = "uniaxial: x clamped (left/right symmetry), y free, plane stress: sigma_xx = -E alpha dT";
    out["bimetal_rel_error"] = r.bimetal_rel_error;
  } else if (what == "fracture") {
    out["dcb_mode_I"] = dcb_json(tbc::validation::DcbOptions{});  // 2000 discs, random packing
  } else if (what == "fracture-modes") {
    // Mode II on packings 11 and 12, mixed on 11, 12, 13 (2000 discs each).
    tbc::validation::DcbOptions o;
    for (auto [mode, seed] : {std::pair{"II", 11}, std::pair{"II", 12}, std::pair{"mixed", 11}, std::pair{"mixed", 12},
                              std::pair{"mixed", 13}}) {
      o.mode = mode;
      o.seed = std::uint64_t(seed);
      out[std::string(mode == std::string("II") ? "dcb_mode_II" : "dcb_mixed") + "_seed" + std::to_string(seed)] = dcb_json(o);
    }
  } else if (what == "fracture-sent") {
    // Seeds 31, 32, 33 at 4000 discs, 31 and 32 at 16000 (the same strip, discs half the size;
    // seed 32 at 16000 in 140 increments, 1 % steps, as measured): the failure stress against
    // LEFM, and the mean at 16000 against the mean at 4000 (size objectivity).
    tbc::validation::SentOptions o;
    std::map<int, std::vector<double>> peaks;
    struct Run {
      int particles, seed, increments;
    };
    for (const Run run : {Run{4000, 31, 280}, Run{4000, 32, 280}, Run{4000, 33, 280}, Run{16000, 31, 280}, Run{16000, 32, 140}}) {
      const int particles = run.particles, seed = run.seed;
      o.particles = particles;
      o.increments = run.increments;
      o.seed = std::uint64_t(seed);
      const std::string key = "sent_" + std::to_string(particles) + "_seed" + std::to_string(seed);
      out[key] = sent_json(o);
      peaks[particles].push_back(out[key]["sigma_peak"].get<double>() / out[key]["sigma_theory"].get<double>());
    }
    auto mean = [](const std::vector<double>& v) {
      double m = 0;
      for (double x : v) m += x / double(v.size());
      return m;
    };
    const double m4 = mean(peaks[4000]), m16 = mean(peaks[16000]);
    out["size_objectivity"] = {{"criterion", "|mean sigma_peak / sigma_theory at 16000 over that at 4000 - 1| <= tolerance (the same strip)"},
                               {"tolerance", 0.10}, {"mean_4000", m4}, {"mean_16000", m16}, {"ratio", m16 / m4},
                               {"rel_error", m16 / m4 - 1}, {"pass", std::abs(m16 / m4 - 1) <= 0.10},
                               {"seeds_4000", peaks[4000]}, {"seeds_16000", peaks[16000]}};
    tbc::log_info("SENT size objectivity: mean sigma_peak / LEFM " + std::to_string(m16) + " at 16000 discs, " +
                  std::to_string(m4) + " at 4000");
  } else {
    throw tbc::InputError("effects_validation: unknown case set '" + what + "'; known: creep, thermal, fracture, fracture-modes, fracture-sent");
  }
  std::ofstream f(argv[2]);
  if (!f) throw tbc::IoError(std::string("cannot write ") + argv[2]);
  f << out.dump(2) << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return tbc::run_tool("effects_validation", body, argc, argv); }
