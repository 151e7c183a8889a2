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
#include "tbc/scene/mirror_conditions.hpp"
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
    // Plane strain: the 2D lattice carries the in-plane response E' = E / (1 - nu^2), nu' = nu / (1 - nu).
    const double E2 = scene.plane_strain ? *m.E / (1 - *m.nu * *m.nu) : *m.E;
    const double nu2 = scene.plane_strain ? *m.nu / (1 - *m.nu) : *m.nu;
    try {
      micro[layer] = micro_from_macro(*cal, E2, nu2, m.density);
    } catch (const InputError& e) {
      throw InputError(scene.file.string() + ": [materials." + layer_name(layer) + "]: " + e.what() +
                       (scene.plane_strain ? " (plane strain: the lattice needs nu' = nu / (1 - nu))" : ""));
    }
    std::ostringstream os;
    os << "material " << layer_name(layer) << ": E = " << *m.E << " Pa, nu = " << *m.nu
       << (scene.plane_strain ? " (plane strain: lattice E' = " + std::to_string(E2) + ", nu' = " + std::to_string(nu2) + ")" : "")
       << " -> E_mu = " << micro[layer].E_mu << " Pa, r_mu = " << micro[layer].r_mu;
    log_info(os.str());
  }
  if (micro_out) *micro_out = micro;
  Lattice lat;
  try {
    lat = build_lattice(packing, micro, scene.thickness);
  } catch (const InputError& e) {  // name the scene and what it lacks
    throw InputError(scene.file.string() + ": [materials]: " + e.what() + " (packing " + scene.packing.string() +
                     "; give a [materials.<layer>] table for each layer it holds)");
  }
  add_mirror_conditions(lat, packing, scene.bcs, micro);
  return lat;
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

/// Probe series, written after the last frame. Each probe averages the particles of its layer
/// (scene key `layer`, default the layer of the particle nearest to the point) whose reference
/// centres lie within its radius: the candidates within the radius are found once, and at each
/// output those carrying the layer in the current labels (TGO growth relabels TC particles) are
/// averaged. Series: the means of ux, uy, sxx, syy, sxy (and szz in plane strain); von_mises of
/// the mean stress; count; scatter_<f> = standard deviation (over count) of those stresses and of
/// the particles' von Mises.
/// An empty set writes count 0 and zeros (docs/formats.md: a reader checks count; no NaN).
class ProbeRecorder {
 public:
  ProbeRecorder(const Scene& scene, const Lattice& lat, std::vector<std::int32_t> ids, bool with_temperature)
      : scene_(scene), ids_(std::move(ids)), series_(ids_.size()), with_temperature_(with_temperature) {
    for (std::size_t q = 0; q < ids_.size(); ++q) {
      const Probe& pr = scene.probes[q];
      layers_.push_back(pr.layer ? pr.layer : lat.layer[std::size_t(ids_[q])]);
      std::vector<std::size_t> near;
      for (std::size_t p = 0; p < lat.particles(); ++p) {
        const double dx = lat.x0[p] - pr.x, dy = lat.y0[p] - pr.y;
        if (dx * dx + dy * dy <= pr.radius * pr.radius) near.push_back(p);
      }
      candidates_.push_back(std::move(near));
    }
  }
  void record(double time, const std::map<std::string, std::vector<double>>& fields, const std::vector<std::uint8_t>& layer,
              double temperature = 0) {
    for (std::size_t q = 0; q < ids_.size(); ++q) {
      auto& out = series_[q];
      out["time"].push_back(time);
      if (with_temperature_) out["temperature"].push_back(temperature);
      std::vector<std::size_t> set;
      for (auto p : candidates_[q])
        if (layer[p] == layers_[q]) set.push_back(p);
      out["count"].push_back(double(set.size()));
      const double n = double(set.size());
      auto mean_std = [&](const std::vector<double>& v) {
        if (set.empty()) return std::pair<double, double>{0.0, 0.0};
        double m = 0;
        for (auto p : set) m += v[p];
        m /= n;
        double s2 = 0;
        for (auto p : set) s2 += (v[p] - m) * (v[p] - m);
        return std::pair<double, double>{m, std::sqrt(s2 / n)};
      };
      for (const char* name : {"ux", "uy"}) out[name].push_back(mean_std(fields.at(name)).first);
      double m[4] = {0, 0, 0, 0};
      int i = 0;
      const bool zz = fields.count("szz") > 0;  // plane strain: sigma_zz too, and 3D von Mises
      for (const char* name : {"sxx", "syy", "sxy", "szz"}) {
        if (i == 3 && !zz) break;
        const auto [mean, sd] = mean_std(fields.at(name));
        out[name].push_back(mean);
        out[std::string("scatter_") + name].push_back(sd);
        m[i++] = mean;
      }
      out["von_mises"].push_back(set.empty() ? 0.0 : zz ? von_mises_3d(m[0], m[1], m[3], m[2]) : von_mises(m[0], m[1], m[2]));
      out["scatter_von_mises"].push_back(mean_std(fields.at("von_mises")).second);
    }
  }
  void write(ResultsWriter& out) {
    for (std::size_t q = 0; q < ids_.size(); ++q) {
      const Probe& pr = scene_.probes[q];
      ProbeSeries ps{pr.name, std::int64_t(ids_[q]), pr.x, pr.y, std::move(series_[q])};
      ps.radius = pr.radius;
      ps.layer = layers_[q];
      out.write_probe(ps);
    }
  }

 private:
  const Scene& scene_;
  std::vector<std::int32_t> ids_;
  std::vector<std::map<std::string, std::vector<double>>> series_;
  std::vector<std::uint8_t> layers_;
  std::vector<std::vector<std::size_t>> candidates_;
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
  ProbeRecorder probes(scene, lat, probe_ids, true);
  std::size_t k = 0;
  TimeLoopOptions opt;
  opt.output_times = scene.output_times;
  opt.tolerance = scene.step_tolerance;
  opt.plane_strain = scene.plane_strain;
  opt.integrator = scene.creep_integrator == "heun" ? CreepIntegrator::kHeun : CreepIntegrator::kRungeKuttaChebyshev;
  opt.on_output = [&](const TimeLoopFrame& fr) {
    auto fields = frame_fields(*fr.u, *fr.stress);
    add_effect_fields(fr, fields);  // creep strain; szz and von Mises with it in plane strain
    probes.record(fr.time, fields, lat.layer, fr.temperature);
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
    const double tol = lat.mean_radius;  // a probe on an edge line is inside
    if (p.x < lat.x_min - tol || p.x > lat.x_max + tol || p.y < lat.y_min - tol || p.y > lat.y_max + tol) {
      std::ostringstream m;
      m << scene.file.string() << ": [[probe]] \"" << p.name << "\": (" << p.x << ", " << p.y
        << ") m lies outside the domain [" << lat.x_min << ", " << lat.x_max << "] x [" << lat.y_min << ", "
        << lat.y_max << "] m of the packing";
      throw InputError(m.str());
    }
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
  ProbeRecorder probes(scene, lat, probe_ids, false);
  std::int64_t steps = 0;  // explicit: time steps; implicit co-rotational: Newton iterations
  double last_residual = 0;
  std::vector<double> u_prev;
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
    if (imp && scene.kinematics == Kinematics::kCorotational) {
      int it = 0;  // Newton from the previous output's state: the output times are the load increments
      u = imp->solve_corotational(f, a, u_prev, scene.tolerance, 50, &it);
      steps += it;
      u_prev = u;
    } else if (imp) {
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
    internal_forces(lat, u, scene.kinematics, fint, &bf);
    auto fields = frame_fields(u, zhou_stress(lat, u, bf));
    probes.record(t, fields, lat.layer);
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
  j["steps"] = imp && scene.kinematics == Kinematics::kLinear ? std::int64_t(nt) : steps;  // solves, Newton iterations or time steps
  j["frames"] = nt;
  if (exp) {
    j["time_step"] = exp->time_step();
    j["final_residual"] = last_residual;
  }
  j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return j;
}

}  // namespace tbc
