// The quasi-static run loop; results through tbc::ResultsWriter (docs/formats.md, "Results file").
// Progress goes to stderr through log_info (time, increment, residual, ETA; the effects route's ETA from
// tbc/scene/progress_eta.hpp).
#include "tbc/scene/run.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "tbc/core/archive.hpp"
#include "tbc/core/atomic_file.hpp"
#include "tbc/core/output_guard.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/core/format.hpp"
#include "tbc/core/resources.hpp"
#include "tbc/core/stop_signal.hpp"
#include "tbc/core/log.hpp"
#include "tbc/core/version.hpp"
#include "tbc/effects/registry.hpp"
#include "tbc/effects/time_loop.hpp"
#include "tbc/io/checkpoint_io.hpp"
#include "tbc/io/results_io.hpp"
#include "tbc/scene/mirror_conditions.hpp"
#include "tbc/scene/progress_eta.hpp"
#include "tbc/materials/material_file.hpp"
#include "tbc/io/packing_io.hpp"
#include "tbc/lattice/stress.hpp"
#include "tbc/lattice/stress_recovery.hpp"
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

/// Probe series, written after the last frame. A probe's stress components are the values
/// recovered at its point (tbc/lattice/stress_recovery.hpp: a quadratic least-squares fit over the
/// particles of its layer within fit_radius (probe_fit_radius()), symmetry lines mirrored,
/// particles bonded across an interface left out), with their standard errors se_<c>; von_mises is
/// that of the recovered stress. Beside them the disc mean of the particles of the probe's layer
/// within its radius (mean_<c>, count, and scatter_<c> their standard deviation over count), as
/// earlier files hold it under <c>. The layer follows each output's labels (TGO growth relabels TC
/// particles): the candidates are found once, the fit is rebuilt when the labels change.
/// An empty set writes count 0 and zeros (docs/formats.md: a reader checks count; no NaN).
class ProbeRecorder {
 public:
  ProbeRecorder(const Scene& scene, const Lattice& lat, std::vector<std::int32_t> ids, bool with_temperature)
      : scene_(scene), lat_(lat), lines_(symmetry_lines(lat)), ids_(std::move(ids)), series_(ids_.size()),
        with_temperature_(with_temperature) {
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
    update_fits(layer);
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
      const bool zz = fields.count("szz") > 0;  // plane strain: sigma_zz too, and 3D von Mises
      for (const char* name : {"sxx", "syy", "sxy", "szz"}) {
        if (!fields.count(name)) continue;
        const auto [mean, sd] = mean_std(fields.at(name));
        out[std::string("mean_") + name].push_back(mean);
        out[std::string("scatter_") + name].push_back(sd);
      }
      out["scatter_von_mises"].push_back(mean_std(fields.at("von_mises")).second);
      const PointRecovery& fit = *fits_[q];
      out["fit_count"].push_back(double(fit.particles()));
      double c[4] = {0, 0, 0, 0};
      int i = 0;
      for (const char* name : {"sxx", "syy", "sxy", "szz"}) {
        if (i == 3 && !zz) break;
        const RecoveredValue v = fit.evaluate(fields.at(name), i == 2);  // sigma_xy: odd across a symmetry line
        out[name].push_back(v.value);
        out[std::string("se_") + name].push_back(v.standard_error);
        c[i++] = v.value;
      }
      out["von_mises"].push_back(fit.particles() == 0 ? 0.0 : zz ? von_mises_3d(c[0], c[1], c[3], c[2]) : von_mises(c[0], c[1], c[2]));
    }
  }
  /// The recoveries of all probes over the particles of their layers in `layer`, rebuilt only
  /// when the labels change (TGO growth): one comparison per output, not one per probe.
  void update_fits(const std::vector<std::uint8_t>& layer) {
    if (!fits_.empty() && fit_labels_ == layer) return;
    const std::vector<char> interface = interface_particles(lat_, layer);
    fits_.clear();
    for (std::size_t q = 0; q < ids_.size(); ++q) {
      const Probe& pr = scene_.probes[q];
      fits_.push_back(std::make_unique<PointRecovery>(pr.x, pr.y, probe_fit_radius(pr, lat_.mean_radius), pr.fit, layers_[q],
                                                      lat_.x0, lat_.y0, lat_.radius, layer, lines_, lat_.mean_radius,
                                                      pr.fit_interface ? std::vector<char>{} : interface));
    }
    fit_labels_ = layer;
  }
  /// Checkpoint: the series so far, under "probe/<name>/<series>".
  void save(Archive& a) const {
    for (std::size_t q = 0; q < ids_.size(); ++q)
      for (const auto& [name, v] : series_[q]) a.put("probe/" + scene_.probes[q].name + "/" + name, v);
  }
  void restore(const Archive& a, std::size_t frames) {
    for (std::size_t q = 0; q < ids_.size(); ++q) {
      const std::string prefix = "probe/" + scene_.probes[q].name + "/";
      for (auto it = a.all_reals().lower_bound(prefix); it != a.all_reals().end() && it->first.rfind(prefix, 0) == 0; ++it) {
        if (it->second.size() != frames) throw IoError(a.source + ": " + it->first + ": expected one value per frame written (" + std::to_string(frames) + ")");
        series_[q][it->first.substr(prefix.size())] = it->second;
      }
      if (frames && !series_[q].count("time")) throw IoError(a.source + ": no series of probe \"" + scene_.probes[q].name + "\" (" + prefix + "time)");
    }
  }
  void write(ResultsWriter& out) {
    for (std::size_t q = 0; q < ids_.size(); ++q) {
      const Probe& pr = scene_.probes[q];
      ProbeSeries ps{pr.name, std::int64_t(ids_[q]), pr.x, pr.y, std::move(series_[q])};
      ps.radius = pr.radius;
      ps.fit_radius = probe_fit_radius(pr, lat_.mean_radius);
      ps.fit = recovery_fit_name(q < fits_.size() ? fits_[q]->degree() : pr.fit);
      ps.layer = layers_[q];
      out.write_probe(ps);
    }
  }

 private:
  const Scene& scene_;
  const Lattice& lat_;
  std::vector<SymmetryLine> lines_;
  std::vector<std::int32_t> ids_;
  std::vector<std::map<std::string, std::vector<double>>> series_;
  std::vector<std::unique_ptr<PointRecovery>> fits_;
  std::vector<std::uint8_t> fit_labels_;  ///< the labels fits_ were built on
  std::vector<std::uint8_t> layers_;
  std::vector<std::vector<std::size_t>> candidates_;
  bool with_temperature_ = false;
};

TemperatureHistory scene_temperature(const Scene& scene) {
  const auto& t = scene.temperature;
  if (t.kind == "preset") return TemperatureHistory::preset(t.preset, t.cycles);
  if (t.kind == "table") return TemperatureHistory::repeat(TemperatureHistory::table(t.times, t.values), t.cycles);
  return TemperatureHistory::constant(t.kind == "constant" ? t.constant : 25.0);
}

/// FNV-1a over the packing's particle arrays: a resumed run must continue on the same packing.
std::int64_t packing_fingerprint(const Lattice& lat) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 1099511628211ull;
  };
  mix(lat.x0.data(), lat.x0.size() * sizeof(double));
  mix(lat.y0.data(), lat.y0.size() * sizeof(double));
  mix(lat.radius.data(), lat.radius.size() * sizeof(double));
  for (const BeamBond& b : lat.bonds) mix(&b.i, sizeof b.i), mix(&b.j, sizeof b.j);
  return std::int64_t(h >> 1);
}

/// Removes the files at the two checkpoint paths that are checkpoints; anything else stays.
void remove_checkpoints(const std::filesystem::path& latest, const std::filesystem::path& previous) {
  std::error_code ec;
  for (const auto& f : {latest, previous})
    if (is_checkpoint_file(f)) std::filesystem::remove(f, ec);
}

/// When and where checkpoints are written, and what identifies the run in them.
class Checkpointer {
 public:
  Checkpointer(const Scene& scene, const RunOptions& run, const Lattice& lat, std::string route)
      : scene_(scene), run_(run), latest_(run.checkpoint.empty() ? default_checkpoint_path(run.results) : run.checkpoint),
        previous_(previous_checkpoint_path(latest_)), fingerprint_(packing_fingerprint(lat)), route_(std::move(route)),
        particles_(lat.particles()), bonds_(lat.bonds.size()) {
    check_output_path(latest_, "checkpoint");
    check_checkpoint_paths(latest_);
    if (run.resume) {
      check_identity(*run.resume);
    } else if (std::filesystem::exists(latest_) || std::filesystem::exists(previous_)) {
      log_info("removing the checkpoints of an earlier run: " + latest_.string());  // they would mix with this run's
      remove_files();
    }
  }
  bool due(std::size_t steps) {
    const CheckpointSpec& c = scene_.checkpoint;
    return (c.every_steps > 0 && steps >= last_steps_ + std::size_t(c.every_steps)) ||
           (c.every_minutes > 0 && since_.seconds() >= 60.0 * c.every_minutes);
  }
  /// Adds the run's identity and writes the file (the previous one kept as *.prev.h5).
  void write(Archive& a, std::size_t steps, double t) {
    a.put_text("run/scene_file", scene_.file.string());
    a.put_text("run/scene_text", scene_.text);
    a.put_text("run/results", run_.results.string());
    a.put_text("run/route", route_);
    a.put_text("run/checkpoint", latest_.string());
    a.put_ints("run/identity", {fingerprint_, std::int64_t(particles_), std::int64_t(bonds_)});
    a.put("run/time", t);
    write_checkpoint(latest_, a, previous_);
    last_steps_ = steps;
    since_ = Stopwatch();
    last_time_ = t;
    std::ostringstream os;
    os << "checkpoint at t = " << t << " s (increment " << steps << "): " << latest_.string();
    log_info(os.str());
  }
  /// A note for an error message: where the last good checkpoint is, if any.
  std::string last_good() const {
    if (last_time_ < 0 && !run_.resume) return "; no checkpoint was written (scene table [checkpoint])";
    std::ostringstream os;
    os << "; the last good checkpoint is " << latest_.string();
    if (last_time_ >= 0) os << " (t = " << last_time_ << " s)";
    os << ": simulate --resume " << latest_.string();
    return os.str();
  }
  /// Removes this run's checkpoints (check_checkpoint_paths made sure that they are checkpoints).
  void remove_files() const { remove_checkpoints(latest_, previous_); }
  /// After a complete run the checkpoints are of no further use, once the results are published.
  void remove_files_after_commit() const {
    OutputPlan::after_commit([l = latest_, p = previous_] { remove_checkpoints(l, p); });
  }
  const std::filesystem::path& path() const { return latest_; }

 private:
  void check_identity(const Archive& a) const {
    const std::string& f = a.source;
    if (a.text("run/route") != route_)
      throw InputError(f + ": a checkpoint of the " + a.text("run/route") + " route; this scene runs the " + route_ + " route");
    if (a.text("run/scene_text") != scene_.text)
      throw InputError(f + ": the scene " + scene_.file.string() + " differs from the one the checkpoint was written with (" +
                       a.text("run/scene_file") + "); a resume needs the same scene");
    const auto& id = a.ints("run/identity");
    if (id.size() != 3 || id[1] != std::int64_t(particles_) || id[2] != std::int64_t(bonds_) || id[0] != fingerprint_)
      throw InputError(f + ": the packing " + scene_.packing.string() + " is not the one the checkpoint was written with");
    if (a.text("run/results") != run_.results.string())
      throw InputError(f + ": the checkpoint continues the results file " + a.text("run/results") + ", not " + run_.results.string());
  }
  const Scene& scene_;
  const RunOptions& run_;
  std::filesystem::path latest_, previous_;
  std::int64_t fingerprint_;
  std::string route_;
  std::size_t particles_, bonds_, last_steps_ = 0;
  Stopwatch since_;
  double last_time_ = -1;
};

/// The bond resultants of a frame for the results file (the packing's bonds; none if switched off).
std::map<std::string, std::vector<double>> frame_bond_fields(const Scene& scene, const Lattice& lat,
                                                             const std::vector<BondForces>& bf, std::size_t packing_bonds) {
  if (!scene.bond_fields) return {};
  BondResultants r = bond_resultants(lat, bf, packing_bonds);
  return {{"bond_axial_force", std::move(r.axial)}, {"bond_shear_force", std::move(r.shear)}, {"bond_moment", std::move(r.moment)}};
}

/// What a run will write, said before the first frame and held to [output] max_gb and to the free
/// space of the results' folder (the results file, and the frame spool as large while it runs).
/// Per frame: the per-particle fields (7 elastic, about 16 with effects: creep, temperature, szz)
/// in float64, the labels, and the three bond resultants per bond when bond_fields is on.
void announce_output_size(const Scene& scene, const RunOptions& run, const Lattice& lat, std::size_t bonds) {
  const double n = double(lat.particles()), frames = double(scene.output_times.size());
  const double fields = scene.has_effects ? 16 : 7;
  const double per_frame = n * (8 * fields + 1) + (scene.bond_fields ? 24.0 * double(bonds) : 0.0);
  const double total = per_frame * frames + 8 * n * 4;  // + the particles
  std::ostringstream m;
  m << "will write " << scene.output_times.size() << " frame(s) of about " << format_bytes(per_frame) << ": about "
    << format_bytes(total) << " in " << run.results.string() << " (and as much in its frame spool while the run goes on)";
  log_info(m.str());
  if (total > scene.max_output_gb * 1e9) {
    std::ostringstream e;
    e << scene.file.string() << ": [output] the run would write about " << format_bytes(total) << " ("
      << scene.output_times.size() << " frames of " << format_bytes(per_frame) << "), more than max_gb = "
      << scene.max_output_gb << " GB" << (scene.max_output_gb == kDefaultOutputBudgetGb ? " (the default)" : "")
      << ": give fewer output times, bond_fields = false, or a larger [output] max_gb";
    throw InputError(e.str());
  }
  std::error_code ec;
  const auto folder = run.results.has_parent_path() ? run.results.parent_path() : std::filesystem::path(".");
  const auto space = std::filesystem::space(folder, ec);
  if (!ec && 2 * total > double(space.available)) {
    std::ostringstream e;
    e << "-o " << run.results.string() << ": the run needs about " << format_bytes(2 * total)
      << " of disk (the results and the frame spool), the folder has " << format_bytes(double(space.available)) << " free";
    throw InputError(e.str());
  }
}

/// For each output interval (times k to k + 1): whether the temperature changes over it.
std::vector<char> ramp_intervals(const TemperatureHistory& history, const std::vector<double>& times) {
  std::vector<char> ramp(times.size() > 1 ? times.size() - 1 : 0, 0);
  for (std::size_t k = 0; k < ramp.size(); ++k) {
    const double a = times[k], b = times[k + 1], Ta = history(a);
    bool changes = history(b) != Ta;
    for (double t : history.times())
      if (t > a && t < b && history(t) != Ta) changes = true;
    ramp[k] = changes;
  }
  return ramp;
}

/// Each effect's resolved parameters (Effect::describe, "key = value unit"), logged one effect a
/// line and returned for the results file (/effects).
std::vector<ResultsEffect> resolved_effects(const std::vector<std::unique_ptr<Effect>>& effects) {
  std::vector<ResultsEffect> out;
  for (const auto& e : effects) {
    ResultsEffect r{e->name(), {}};
    std::string line = "effect " + e->name() + ":";
    const std::vector<std::string> params = e->describe();
    for (std::size_t i = 0; i < params.size(); ++i) {
      const std::string& p = params[i];
      const auto eq = p.find(" = ");
      if (eq == std::string::npos) throw std::logic_error("effect " + e->name() + ": describe() gave '" + p + "', not 'key = value'");
      r.parameters.emplace_back(p.substr(0, eq), p.substr(eq + 3));
      line += (i ? ", " : " ") + p;
    }
    if (params.empty()) line += " no parameters";
    log_info(line);
    out.push_back(std::move(r));
  }
  return out;
}

/// The effects route: libs/effects' time loop over the output times; frames carry the temperature.
nlohmann::json run_scene_with_effects(const Scene& scene, const RunOptions& run, Lattice& lat, const DofMap& map,
                                      const std::vector<double>& f1, const std::vector<std::int32_t>& probe_ids,
                                      const std::map<std::uint8_t, MicroMaterial>& micro, std::size_t packing_bonds) {
  auto effects = parse_effects(scene.text, scene.file.string());
  const std::vector<ResultsEffect> resolved = resolved_effects(effects);
  const MaterialSet materials = read_material_set(scene.material_tables);
  const TemperatureHistory history = scene_temperature(scene);
  MechanicalLoad load{f1, [&scene](double t) { return scene.load_function(t, scene.end_time); }};
  Checkpointer ckpt(scene, run, lat, "effects");
  const std::vector<std::uint8_t> initial_layer = lat.layer;
  const std::size_t n = lat.particles(), nt = scene.output_times.size();
  ProbeRecorder probes(scene, lat, probe_ids, true);
  std::size_t k = 0;  // frames written
  if (run.resume) {
    k = std::size_t(run.resume->integer("run/frames"));
    probes.restore(*run.resume, k);
  }
  const Stopwatch wall_clock;  // for the ETA
  ProgressEta eta(ramp_intervals(history, scene.output_times));
  ResultsSpool spool{true, run.resume != nullptr, k};
  std::string r_mu;  // per layer, for the crack length a broken bond stands for (post report)
  for (const auto& [l, m] : micro)
    r_mu += (r_mu.empty() ? "" : ",") + std::string(l == kBondCoat ? "BC" : l == kOxide ? "TGO" : l == kTopCoat ? "TC" : "layer" + std::to_string(l)) +
            "=" + format_number(m.r_mu, 17);
  ResultsWriter out(run.results, {lat.x0, lat.y0, lat.radius, lat.layer}, scene.thickness,
                    {{"version", std::string(version())}, {"solver", scene.solver}, {"kinematics", std::string("linear")}, {"r_mu", r_mu}},
                    spool, resolved);
  out.declare_fields(effect_output_fields(effects));
  TimeLoopOptions opt;
  opt.output_times = scene.output_times;
  opt.tolerance = scene.step_tolerance;
  opt.plane_strain = scene.plane_strain;
  opt.particle_areas = zhou_areas(scene, lat);  // the scene's stress_volume
  opt.integrator = scene.creep_integrator == "heun" ? CreepIntegrator::kHeun : CreepIntegrator::kRungeKuttaChebyshev;
  opt.resume = run.resume;
  if (scene.solver == "explicit")
    for (const auto& e : effects)
      if (e->hooks() & kHookDamage)
        throw InputError(scene.file.string() + ": [solver] type = \"explicit\": effect " + e->name() +
                         " needs the implicit route (type = \"implicit\"); dynamic relaxation does not settle in "
                         "reasonable time once broken bonds hold discs by their residual stiffness");
  if (scene.solver == "explicit") {  // each increment by dynamic relaxation from the last equilibrium
    opt.equilibrium = EquilibriumRoute::kDynamicRelaxation;
    opt.relaxation_tolerance = scene.tolerance;
    opt.relaxation_max_steps = scene.max_steps;
  }
  nlohmann::json frame_counts = nlohmann::json::array();  // per frame written by this process
  opt.on_output = [&](const TimeLoopFrame& fr) {
    auto fields = frame_fields(*fr.u, *fr.stress);
    add_effect_fields(fr, fields);  // creep strain; szz and von Mises with it in plane strain
    probes.record(fr.time, fields, lat.layer, fr.temperature);
    auto bond_fields = frame_bond_fields(scene, lat, *fr.bond_forces, packing_bonds);
    {  // bond_damage, bond_broken (bond_failure): the packing's bonds, mirror bonds left out
      std::map<std::string, std::vector<double>> damage;
      add_effect_bond_fields(fr, damage);
      for (auto& [name, v] : damage) {
        v.resize(packing_bonds);
        bond_fields[name] = std::move(v);
      }
    }
    out.write_frame({fr.time, load.factor(fr.time), fr.temperature}, std::move(fields),
                    lat.layer != initial_layer ? lat.layer : std::vector<std::uint8_t>{}, bond_fields);
    std::ostringstream os;
    os << "t = " << fr.time << " s, T = " << fr.temperature << " degC, output " << k + 1 << "/" << nt;
    if (const std::string note = effect_frame_notes(fr); !note.empty()) os << ", " << note;
    {  // the effects' counts per frame (broken bonds per layer and interface) for the summary
      std::map<std::string, std::map<std::string, std::size_t>> counts;
      for (const auto& e : *fr.effects) e->frame_counts(*fr.context, counts);
      if (!counts.empty()) {
        nlohmann::json c = counts;
        c["time"] = fr.time;
        frame_counts.push_back(std::move(c));
      }
    }
    eta.frame_written(k, wall_clock.seconds(), process_cpu_seconds());
    if (const auto rest = eta.remaining()) os << ", ETA " << std::lround(*rest) << " s";
    log_info(os.str());
    ++k;
  };
  std::size_t steps_now = 0;
  opt.checkpoint_due = [&](std::size_t steps) {
    steps_now = steps;
    return scene.checkpoint.enabled() && ckpt.due(steps);
  };
  opt.on_checkpoint = [&](Archive& a) {
    out.flush();  // the k frames it counts are in the spool
    probes.save(a);
    a.put_int("run/frames", std::int64_t(k));
    ckpt.write(a, steps_now, a.reals("loop/state")[0]);
  };
  opt.stop_requested = [] { return stop_signal(); };
  TimeLoopReport report;
  try {
    report = run_time_loop(lat, map, materials, micro, load, history, effects, opt);
  } catch (const Interrupted& e) {
    throw Interrupted(e.signal(), std::string(e.what()) + "; " + std::to_string(k) + " frames complete in " +
                                      ResultsWriter::spool_folder(run.results).string() + "; continue with: simulate --resume " +
                                      ckpt.path().string());
  } catch (const NumericalError& e) {
    throw NumericalError(std::string(e.what()) + ckpt.last_good());
  }
  for (const auto& note : report.notes) log_info(note);
  const Stopwatch commit_clock;
  probes.write(out);
  out.commit();
  ckpt.remove_files_after_commit();
  nlohmann::json j = summary_json(report);
  j["timings"]["results"] = {{"seconds", commit_clock.seconds()}, {"count", 1}};
  j["particles"] = n;
  j["bonds"] = lat.bonds.size();
  j["solver"] = scene.solver == "explicit" ? std::string("explicit/dynamic-relaxation") : "implicit/" + ImplicitSolver::backend();
  j["steps"] = report.steps;
  j["frames"] = nt;
  if (run.resume) j["resumed_from"] = run.resume->source;
  if (!frame_counts.empty()) j["frame_counts"] = std::move(frame_counts);
  return j;
}

}  // namespace

void check_checkpoint_paths(const std::filesystem::path& checkpoint) {
  for (const auto& f : {checkpoint, previous_checkpoint_path(checkpoint)}) {
    std::error_code ec;
    if (std::filesystem::exists(std::filesystem::symlink_status(f, ec)) && !is_checkpoint_file(f))
      throw InputError("checkpoint " + f.string() + ": the file there is not a checkpoint of simulate (root attribute format = \"" +
                       std::string(kCheckpointFormat) + "\"); simulate replaces and removes only its own checkpoints: "
                       "move the file away or give --checkpoint another path");
  }
}

void plan_run_paths(OutputPlan& plan, const Scene& scene, const RunOptions& run) {
  const std::string f = scene.file.string();
  plan.input(scene.file, "the scene");
  plan.input(scene.packing, "the packing the scene reads (" + f + ": packing)");
  plan.input(scene.calibration, "the calibration the scene reads (" + f + ": calibration)");
  plan.input(scene.material_tables, "the material tables the scene reads (" + f + ": material_tables)");
  const std::filesystem::path ckpt = run.checkpoint.empty() ? default_checkpoint_path(run.results) : run.checkpoint;
  const std::filesystem::path prev = previous_checkpoint_path(ckpt);
  // The checkpoint a run resumes from is read, then replaced by the run's own next one.
  if (run.resume && !same_file(run.resume->source, ckpt) && !same_file(run.resume->source, prev))
    plan.input(run.resume->source, "the checkpoint resumed from (--resume)");
  plan.output(run.results, "-o");
  plan.output_folder(ResultsWriter::spool_folder(run.results), "the frame spool folder (derived from -o)");
  plan.side_output(ckpt, run.checkpoint.empty() ? "the checkpoint (derived from -o)" : "--checkpoint");
  plan.side_output(prev, "the previous checkpoint (derived from the checkpoint path)");
}

void check_run_outputs(const RunOptions& run) {
  check_checkpoint_paths(run.checkpoint.empty() ? default_checkpoint_path(run.results) : run.checkpoint);
  ResultsWriter::check_spool(run.results);
}

std::filesystem::path default_checkpoint_path(const std::filesystem::path& results) {
  std::filesystem::path p = results;
  p.replace_extension(".checkpoint.h5");
  return p;
}

std::filesystem::path previous_checkpoint_path(const std::filesystem::path& checkpoint) {
  std::filesystem::path p = checkpoint;
  p.replace_extension(".prev.h5");
  return p;
}

nlohmann::json run_scene(const Scene& scene, const std::filesystem::path& results) {
  RunOptions run;
  run.results = results;
  return run_scene(scene, run);
}

nlohmann::json run_scene(const Scene& scene, const RunOptions& run) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::filesystem::path& results = run.results;
  const Packing packing = read_packing(scene.packing);
  std::map<std::uint8_t, MicroMaterial> micro;
  Lattice lat = scene_lattice(scene, packing, &micro);
  // The sets of [[bc]] and [[load]] resolved on the packing: an unknown set or a point outside the
  // domain (the rule a probe follows) names the scene.
  auto in_scene = [&](const char* table, auto&& f) {
    try {
      return f();
    } catch (const InputError& e) {
      throw InputError(scene.file.string() + ": " + table + " " + e.what());
    }
  };
  const DofMap map = in_scene("[[bc]]", [&] { return make_dof_map(lat, scene.bcs); });
  const std::vector<double> f1 = in_scene("[[load]]", [&] { return external_forces(lat, scene.loads); });
  std::vector<std::int32_t> probe_ids;
  for (const Probe& p : scene.probes) {
    if (const std::string out = point_outside_domain(lat, p.x, p.y); !out.empty())
      throw InputError(scene.file.string() + ": [[probe]] \"" + p.name + "\": " + out);
    std::ostringstream os;
    os.precision(17);
    os << "nearest:" << p.x << "," << p.y;
    probe_ids.push_back(resolve_set(lat, os.str())[0]);
  }
  announce_output_size(scene, run, lat, packing.bonds());
  if (scene.has_effects) {
    check_rigid_body_modes(lat, map);
    nlohmann::json j = run_scene_with_effects(scene, run, lat, map, f1, probe_ids, micro, packing.bonds());
    j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // setup: reading the scene's files, building the lattice, the effects' set-up (the rest)
    double phases = 0;
    for (const auto& [name, p] : j["timings"].items()) phases += p["seconds"].get<double>();
    j["timings"]["setup"] = {{"seconds", std::max(0.0, j["seconds"].get<double>() - phases)}, {"count", 1}};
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
    os << "explicit solver: critical step " << exp->critical_time_step() << " s, step " << exp->time_step()
       << " s; each output time relaxes to a relative residual of " << scene.tolerance << " within [solver] max_steps = "
       << scene.max_steps << " steps (else the run stops with an error)";
    log_info(os.str());
  }
  const std::size_t n = lat.particles(), nt = scene.output_times.size();
  const std::vector<double> omega = zhou_areas(scene, lat);  // Zhou's Omega_i
  ProbeRecorder probes(scene, lat, probe_ids, false);
  Checkpointer ckpt(scene, run, lat, "elastic");
  std::int64_t steps = 0;  // explicit: time steps; implicit co-rotational: Newton iterations
  double last_residual = 0;
  std::vector<double> u_prev;
  std::size_t k0 = 0;  // the first output to solve: each output time is one increment
  if (run.resume) {
    const Archive& a = *run.resume;
    k0 = std::size_t(a.integer("run/frames"));
    if (k0 > nt) throw IoError(a.source + ": run/frames = " + std::to_string(k0) + " exceeds the scene's " + std::to_string(nt) + " output times");
    probes.restore(a, k0);
    steps = a.integer("elastic/steps");
    last_residual = a.real("elastic/residual");
    u_prev = a.reals("elastic/u");
    if (!u_prev.empty() && u_prev.size() != lat.dofs()) throw IoError(a.source + ": elastic/u does not match the lattice");
    if (exp && !u_prev.empty()) exp->set_displacement(u_prev);
  }
  // The results schema lives in one place, tbc::ResultsWriter (libs/io, docs/formats.md).
  ResultsWriter out(results, {lat.x0, lat.y0, lat.radius, lat.layer}, scene.thickness,
                    {{"version", std::string(version())},
                     {"solver", scene.solver},
                     {"kinematics", std::string(scene.kinematics == Kinematics::kLinear ? "linear" : "corotational")}},
                    ResultsSpool{true, run.resume != nullptr, k0});
  auto checkpoint = [&](std::size_t frames, double t) {
    out.flush();  // the frames it counts are in the spool
    Archive a;
    probes.save(a);
    a.put_int("run/frames", std::int64_t(frames));
    a.put_int("elastic/steps", steps);
    a.put("elastic/residual", last_residual);
    a.put("elastic/u", u_prev);
    ckpt.write(a, frames, t);
  };
  for (std::size_t k = k0; k < nt; ++k) {
    const double t = scene.output_times[k];
    const double a = scene.load_function(t, scene.end_time);
    std::vector<double> f(f1.size());
    for (std::size_t d = 0; d < f.size(); ++d) f[d] = a * f1[d];
    std::vector<double> u;
    try {
      if (imp && scene.kinematics == Kinematics::kCorotational) {
        int it = 0;  // Newton from the previous output's state: the output times are the load increments
        u = imp->solve_corotational(f, a, u_prev, scene.tolerance, 50, &it);
        steps += it;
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
    } catch (const NumericalError& e) {
      std::ostringstream os;
      os << e.what() << " (increment " << k + 1 << ", t = " << t << " s)" << ckpt.last_good();
      throw NumericalError(os.str());
    }
    u_prev = u;
    std::vector<double> fint;
    std::vector<BondForces> bf;
    internal_forces(lat, u, scene.kinematics, fint, &bf);
    auto fields = frame_fields(u, zhou_stress(lat, u, bf, omega));
    probes.record(t, fields, lat.layer);
    out.write_frame({t, a, std::nullopt}, std::move(fields), {}, frame_bond_fields(scene, lat, bf, packing.bonds()));
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ostringstream os;
    os << "t = " << t << " s, increment " << k + 1 << "/" << nt << ", load factor " << a;
    if (exp) os << ", residual " << last_residual;
    os << ", ETA " << el / double(k + 1 - k0) * double(nt - k - 1) << " s";
    log_info(os.str());
    const int sig = stop_signal();
    if (sig || (scene.checkpoint.enabled() && ckpt.due(k + 1))) checkpoint(k + 1, t);
    if (sig) {
      std::ostringstream m;
      m << "stopped by " << signal_name(sig) << " after output " << k + 1 << "/" << nt << " (t = " << t << " s); "
        << k + 1 << " frames complete in " << ResultsWriter::spool_folder(results).string()
        << "; continue with: simulate --resume " << ckpt.path().string();
      throw Interrupted(sig, m.str());
    }
  }
  probes.write(out);
  out.commit();
  ckpt.remove_files_after_commit();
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
  if (run.resume) j["resumed_from"] = run.resume->source;
  j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return j;
}

std::vector<double> zhou_areas(const Scene& scene, const Lattice& lat) {
  if (!scene.cells_end_at_load_centres) return particle_volumes(lat, scene.particle_volume);
  // The bond virial of a particle that carries an external force or a reaction at its centre
  // represents the body up to that centre (tbc/lattice/stress.hpp, CentreSide).
  std::vector<CentreSide> sides;
  auto add = [&](const std::string& set) {
    auto side = box_side(lat, set);
    if (!side) return;  // not a box side: its particles keep their cells
    for (const CentreSide& c : sides)
      if (c.nx == side->nx && c.ny == side->ny) return;
    sides.push_back(std::move(*side));
  };
  for (const BoundaryCondition& bc : scene.bcs)
    if (bc.kind != BcKind::kMirror && bc.kind != BcKind::kMirrorCoupled) add(bc.set);
  for (const Load& l : scene.loads) add(l.set);
  return particle_volumes(lat, ParticleVolume::kLaguerreCell, sides);
}

}  // namespace tbc
