// The quasi-static run loop; results through tbc::ResultsWriter (docs/formats.md, "Results file").
// Progress goes to stderr through log_info (time, increment, residual, ETA).
#include "tbc/scene/run.hpp"

#include <chrono>
#include <memory>
#include <cmath>
#include <limits>
#include <sstream>

#include "tbc/core/errors.hpp"
#include "tbc/core/log.hpp"
#include "tbc/core/version.hpp"
#include "tbc/effects/registry.hpp"
#include "tbc/effects/time_loop.hpp"
#include "tbc/io/results_io.hpp"
#include "tbc/materials/material_file.hpp"
#include "tbc/io/packing_io.hpp"
#include "tbc/lattice/stress.hpp"
#include "tbc/solver/calibration.hpp"
#include "tbc/solver/explicit.hpp"
#include "tbc/solver/implicit.hpp"

namespace tbc {

Lattice scene_lattice(const Scene& scene, const Packing& packing, std::map<std::uint8_t, MicroMaterial>* micro_out) {
  std::map<std::uint8_t, MicroMaterial> micro;
  std::optional<Calibration> cal;
  for (const auto& [layer, m] : scene.materials) {
    if (m.E_mu) {
      micro[layer] = {*m.E_mu, *m.r_mu, m.density};
      continue;
    }
    if (!cal) cal = read_calibration(scene.calibration);
    try {
      micro[layer] = micro_from_macro(*cal, *m.E, *m.nu, m.density);
    } catch (const InputError& e) {
      throw InputError(scene.file.string() + ": [materials." + layer_name(layer) + "]: " + e.what());
    }
    std::ostringstream os;
    os << "material " << layer_name(layer) << ": E = " << *m.E << " Pa, nu = " << *m.nu << " -> E_mu = "
       << micro[layer].E_mu << " Pa, r_mu = " << micro[layer].r_mu;
    log_info(os.str());
  }
  if (micro_out) *micro_out = micro;
  return build_lattice(packing, micro, scene.thickness);
}

namespace {

/// The per-particle fields of one frame (docs/formats.md, "Results file").
std::map<std::string, std::vector<double>> frame_fields(const std::vector<double>& u, const ParticleStress& s) {
  const std::size_t n = s.xx.size();
  std::vector<double> ux(n), uy(n), th(n), vm(n);
  for (std::size_t p = 0; p < n; ++p) {
    ux[p] = u[3 * p];
    uy[p] = u[3 * p + 1];
    th[p] = u[3 * p + 2];
    vm[p] = von_mises(s.xx[p], s.yy[p], s.xy[p]);
  }
  return {{"ux", std::move(ux)}, {"uy", std::move(uy)}, {"theta", std::move(th)}, {"sxx", s.xx},
          {"syy", s.yy},         {"sxy", s.xy},         {"von_mises", std::move(vm)}};
}

/// Probe series (the nearest particle's values at each output), written after the last frame.
class ProbeRecorder {
 public:
  ProbeRecorder(const Scene& scene, std::vector<std::int32_t> ids, bool with_temperature)
      : scene_(scene), ids_(std::move(ids)), series_(ids_.size()) {
    names_ = {"ux", "uy", "sxx", "syy", "sxy", "von_mises"};
    with_temperature_ = with_temperature;
  }
  void record(double time, const std::map<std::string, std::vector<double>>& fields, double temperature = 0) {
    for (std::size_t q = 0; q < ids_.size(); ++q) {
      const auto p = std::size_t(ids_[q]);
      series_[q]["time"].push_back(time);
      for (const auto& name : names_) series_[q][name].push_back(fields.at(name)[p]);
      if (with_temperature_) series_[q]["temperature"].push_back(temperature);
    }
  }
  void write(ResultsWriter& out) {
    for (std::size_t q = 0; q < ids_.size(); ++q)
      out.write_probe({scene_.probes[q].name, std::int64_t(ids_[q]), scene_.probes[q].x, scene_.probes[q].y,
                       std::move(series_[q])});
  }

 private:
  const Scene& scene_;
  std::vector<std::int32_t> ids_;
  std::vector<std::map<std::string, std::vector<double>>> series_;
  std::vector<std::string> names_;
  bool with_temperature_ = false;
};

TemperatureHistory scene_temperature(const Scene& scene) {
  const auto& t = scene.temperature;
  if (t.kind == "preset") return TemperatureHistory::preset(t.preset);
  if (t.kind == "table") return TemperatureHistory::table(t.times, t.values);
  return TemperatureHistory::constant(t.kind == "constant" ? t.constant : 25.0);
}

/// The effects route: libs/effects' time loop over the output times; frames carry the temperature.
nlohmann::json run_scene_with_effects(const Scene& scene, Lattice& lat, const DofMap& map,
                                      const std::vector<double>& f1, const std::vector<std::int32_t>& probe_ids,
                                      const std::map<std::uint8_t, MicroMaterial>& micro,
                                      const std::filesystem::path& results) {
  auto effects = parse_effects(scene.text, scene.file.string());
  for (const auto& e : effects) log_info("Selecting " + e->name());
  const MaterialSet materials = read_material_set(scene.material_tables);
  const TemperatureHistory history = scene_temperature(scene);
  MechanicalLoad load{f1, [&scene](double t) { return scene.load_function(t, scene.end_time); }};
  ResultsWriter out(results, {lat.x0, lat.y0, lat.radius, lat.layer}, scene.thickness,
                    {{"version", std::string(version())}, {"solver", scene.solver}, {"kinematics", std::string("linear")}});
  const std::vector<std::uint8_t> initial_layer = lat.layer;
  const std::size_t n = lat.particles(), nt = scene.output_times.size();
  ProbeRecorder probes(scene, probe_ids, true);
  std::size_t k = 0;
  TimeLoopOptions opt;
  opt.output_times = scene.output_times;
  opt.tolerance = scene.step_tolerance;
  opt.on_output = [&](const TimeLoopFrame& fr) {
    auto fields = frame_fields(*fr.u, *fr.stress);
    probes.record(fr.time, fields, fr.temperature);
    out.write_frame({fr.time, load.factor(fr.time), fr.temperature}, std::move(fields),
                    lat.layer != initial_layer ? lat.layer : std::vector<std::uint8_t>{});
    std::ostringstream os;
    os << "t = " << fr.time << " s, T = " << fr.temperature << " degC, output " << k + 1 << "/" << nt;
    log_info(os.str());
    ++k;
  };
  const TimeLoopReport report = run_time_loop(lat, map, materials, micro, load, history, effects, opt);
  for (const auto& note : report.notes) log_info(note);
  probes.write(out);
  out.commit();
  nlohmann::json j = summary_json(report);
  j["particles"] = n;
  j["bonds"] = lat.bonds.size();
  j["solver"] = "implicit/" + ImplicitSolver::backend();
  j["steps"] = report.steps;
  j["frames"] = nt;
  return j;
}

}  // namespace

nlohmann::json run_scene(const Scene& scene, const std::filesystem::path& results) {
  const auto t0 = std::chrono::steady_clock::now();
  const Packing packing = read_packing(scene.packing);
  std::map<std::uint8_t, MicroMaterial> micro;
  Lattice lat = scene_lattice(scene, packing, &micro);
  const DofMap map = make_dof_map(lat, scene.bcs);
  const std::vector<double> f1 = external_forces(lat, scene.loads);
  std::vector<std::int32_t> probe_ids;
  for (const Probe& p : scene.probes) {
    std::ostringstream os;
    os.precision(17);
    os << "nearest:" << p.x << "," << p.y;
    probe_ids.push_back(resolve_set(lat, os.str())[0]);
  }
  if (scene.has_effects) {
    check_rigid_body_modes(lat, map);
    nlohmann::json j = run_scene_with_effects(scene, lat, map, f1, probe_ids, micro, results);
    j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return j;
  }
  std::unique_ptr<ImplicitSolver> imp;
  std::unique_ptr<ExplicitSolver> exp;
  if (scene.solver == "implicit") {
    imp = std::make_unique<ImplicitSolver>(lat, map);
    log_info("implicit solver (" + ImplicitSolver::backend() + "): " + std::to_string(map.reduced) + " unknowns");
  } else {
    ExplicitOptions o;
    o.kinematics = scene.kinematics;
    o.tolerance = scene.tolerance;
    o.safety = scene.safety;
    o.max_steps = scene.max_steps;
    exp = std::make_unique<ExplicitSolver>(lat, map, o);
    std::ostringstream os;
    os << "explicit solver: critical step " << exp->critical_time_step() << " s, step " << exp->time_step() << " s";
    log_info(os.str());
  }
  const std::size_t n = lat.particles(), nt = scene.output_times.size();
  ProbeRecorder probes(scene, probe_ids, false);
  std::int64_t steps = 0;
  double last_residual = 0;
  // The results schema lives in one place, tbc::ResultsWriter (libs/io, docs/formats.md).
  ResultsWriter out(results, {lat.x0, lat.y0, lat.radius, lat.layer}, scene.thickness,
                    {{"version", std::string(version())},
                     {"solver", scene.solver},
                     {"kinematics", std::string(scene.kinematics == Kinematics::kLinear ? "linear" : "corotational")}});
  for (std::size_t k = 0; k < nt; ++k) {
    const double t = scene.output_times[k];
    const double a = scene.load_function(t, scene.end_time);
    std::vector<double> f(f1.size());
    for (std::size_t d = 0; d < f.size(); ++d) f[d] = a * f1[d];
    std::vector<double> u;
    if (imp) {
      u = imp->solve(f, a);
    } else {
      const RelaxResult r = exp->relax(f, a);
      steps += r.steps;
      last_residual = r.residual;
      if (!r.converged) {
        std::ostringstream os;
        os << "dynamic relaxation did not reach the tolerance " << scene.tolerance << " at t = " << t
           << " s within " << scene.max_steps << " steps (residual " << r.residual << ")";
        throw NumericalError(os.str());
      }
      u = exp->displacement();
    }
    std::vector<double> fint;
    std::vector<BondForces> bf;
    internal_forces(lat, u, imp ? Kinematics::kLinear : scene.kinematics, fint, &bf);
    auto fields = frame_fields(u, zhou_stress(lat, u, bf));
    probes.record(t, fields);
    out.write_frame({t, a, std::nullopt}, std::move(fields));
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ostringstream os;
    os << "t = " << t << " s, increment " << k + 1 << "/" << nt << ", load factor " << a;
    if (exp) os << ", residual " << last_residual;
    os << ", ETA " << el / double(k + 1) * double(nt - k - 1) << " s";
    log_info(os.str());
  }
  probes.write(out);
  out.commit();
  nlohmann::json j;
  j["particles"] = n;
  j["bonds"] = lat.bonds.size();
  j["solver"] = scene.solver == "implicit" ? "implicit/" + ImplicitSolver::backend() : std::string("explicit");
  j["steps"] = imp ? std::int64_t(nt) : steps;
  j["frames"] = nt;
  if (exp) {
    j["time_step"] = exp->time_step();
    j["final_residual"] = last_residual;
  }
  j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return j;
}

}  // namespace tbc
