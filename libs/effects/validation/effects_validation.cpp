// effects_validation: runs the validation cases of issue 4 and writes their JSON.
// Usage:
//   effects_validation creep   OUT.json   # tensile_constant/linear/cyclic, shear, tensile_n3/n5, relaxation
//   effects_validation thermal OUT.json   # free_expansion_rel_error, clamped_stress_rel_error, bimetal_rel_error
// Called by pipelines/validation/effects.mk until `simulate` runs the same scenes.
#include <cstdio>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tbc/core/errors.hpp"
#include "tbc/core/log.hpp"
#include "validation/creep_cases.hpp"

namespace {
using nlohmann::json;

json to_json(const tbc::validation::CreepCaseResult& r) {
  json j;
  j["max_rel_error"] = r.max_rel_error;
  j["max_rel_error_x"] = r.max_rel_error_x;
  j["max_rel_error_y"] = r.max_rel_error_y;
  j["error_measure"] = r.error_measure;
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
  j["smallest_step"] = r.report.smallest_step;
  j["largest_step"] = r.report.largest_step;
  j["interval_steps"] = r.report.interval_steps;
  j["step_end"] = r.report.step_end;
  j["step_size"] = r.report.step_size;
  j["wall_seconds"] = r.wall_seconds;
  return j;
}

int body(int argc, char** argv) {
  if (argc != 3) throw tbc::InputError("usage: effects_validation creep|thermal OUT.json");
  const std::string what = argv[1];
  json out;
  if (what == "creep") {
    using namespace tbc::validation;
    const CreepCaseOptions o;
    out["tensile_constant"] = to_json(tensile_creep("constant", 1, o));
    out["tensile_linear"] = to_json(tensile_creep("linear", 1, o));
    out["tensile_cyclic"] = to_json(tensile_creep("cyclic", 1, o));
    out["shear"] = to_json(shear_creep(o));
    out["tensile_n3"] = to_json(tensile_creep("constant", 3, o));
    out["tensile_n5"] = to_json(tensile_creep("constant", 5, o));
    out["relaxation"] = to_json(stress_relaxation(o));
    for (auto& [k, v] : out.items())
      tbc::log_info(k + ": max_rel_error " + std::to_string(v["max_rel_error"].get<double>()) + ", " +
                    std::to_string(v["creep_steps"].get<std::size_t>()) + " steps");
  } else if (what == "thermal") {
    const auto r = tbc::validation::thermal_cases();
    out["free_expansion_rel_error"] = r.free_expansion_rel_error;
    out["free_expansion_max_stress_over_E_alpha_dT"] = r.free_max_stress_ratio;
    out["clamped_stress_rel_error"] = r.clamped_stress_rel_error;
    out["clamped_case"] = "uniaxial: x clamped (left/right symmetry), y free, plane stress: sigma_xx = -E alpha dT";
    out["bimetal_rel_error"] = r.bimetal_rel_error;
  } else {
    throw tbc::InputError("effects_validation: unknown case set '" + what + "'; known: creep, thermal");
  }
  std::ofstream f(argv[2]);
  if (!f) throw tbc::IoError(std::string("cannot write ") + argv[2]);
  f << out.dump(2) << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return tbc::run_tool("effects_validation", body, argc, argv); }
