// pack: random close packing of discs over a domain, bonded along a CGAL Delaunay network.
//
// Description:
//   Fills a rectangle, an analytic layered cell or a label mask with a random close packing of
//   discs (packing fraction 0.85, mean coordination 4.6, radius spread 0.3 by default), gives each
//   disc the layer label under its centre (none in pores), tags the discs on the four edges
//   (left, right, bottom, top) and writes the packing as HDF5 (docs/formats.md).
//
// Usage:
//   pack (--width W --height H [--label L] | --reference-cell | --interface Y0:A:WL[:PH]... --layers L,L,..
//         --width W --height H | --mask labels.png [--pixel-size P] | --mask-meta labels.json)
//        (--particles N | --mean-radius R) [--seed S] [--grading RATIO[,WIDTH]] -o packing.h5 [--vtp view.vtp]
//        [--summary s.json]
//
// Sample runs:
//   pack --width 1e-5 --height 6.67e-6 --particles 1000 --seed 1 -o tensile.h5
//   pack --reference-cell --particles 45000 --seed 1 -o cell.h5 --vtp cell.vtp --summary cell.json
//   pack --mask labels.png --pixel-size 5e-8 --particles 20000 -o sem.h5
//   pack --reference-cell --particles 45000 --grading 3,1e-6 -o graded.h5 --summary graded.json
//   pack --mask-meta labels.json --particles 20000 --grading 2,1e-6 -o sem_graded.h5
#include <CLI/CLI.hpp>
#include <cmath>
#include <optional>
#include <sstream>

#include "tbc/core/atomic_file.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/core/log.hpp"
#include "tbc/core/output_guard.hpp"
#include "tbc/core/summary.hpp"
#include "tbc/core/version.hpp"
#include "tbc/image/label_mask.hpp"
#include "tbc/io/packing_io.hpp"
#include "tbc/packing/pack.hpp"

namespace {

struct Args {
  double width = 0, height = 0;
  int label = tbc::kBondCoat;
  bool reference_cell = false;
  std::vector<std::string> interfaces;
  std::vector<int> layers;
  std::string mask, mask_meta;
  std::optional<double> pixel_size;
  double particles = 0;  // read as a number (1e6 allowed), checked to be whole
  double mean_radius = 0;
  std::uint64_t seed = 1;
  double packing_fraction = 0.85, coordination = 4.6, radius_spread = 0.3;
  std::string edges = "cut", grading;
  std::string output, vtp, summary;
  bool quiet = false, progress = false;
};

/// Builds the domain the flags describe; refuses missing or contradictory combinations.
std::unique_ptr<tbc::Domain> make_domain(const Args& a, const CLI::App& app) {
  const bool rect = app.count("--width") || app.count("--height");
  const bool layered = !a.interfaces.empty() || !a.layers.empty();
  const bool mask = !a.mask.empty() || !a.mask_meta.empty();
  const int kinds = int(a.reference_cell) + int(mask) + int(rect && !layered) + int(layered);
  if (kinds == 0) throw tbc::InputError("no domain given; use --width/--height, --reference-cell, --interface/--layers, or --mask");
  if (kinds > 1 || (a.reference_cell && rect) || (mask && rect))
    throw tbc::InputError("inconsistent flags: give exactly one domain (--width/--height, --reference-cell, --interface/--layers with --width/--height, or --mask/--mask-meta)");
  if (a.pixel_size && !mask) throw tbc::InputError("--pixel-size applies only to --mask");
  if (a.reference_cell) return tbc::make_reference_cell_domain();
  if (!a.mask.empty() && !a.mask_meta.empty()) throw tbc::InputError("inconsistent flags: give --mask or --mask-meta, not both");
  if (!a.mask_meta.empty()) return tbc::make_mask_domain(tbc::read_label_mask_from_metadata(a.mask_meta));
  if (!a.mask.empty()) {
    if (a.pixel_size && !(*a.pixel_size > 0))
      throw tbc::InputError("--pixel-size " + std::to_string(*a.pixel_size) + ": expected a positive length in metres");
    return tbc::make_mask_domain(tbc::read_label_mask(a.mask, a.pixel_size));
  }
  if (!app.count("--width") || !app.count("--height")) throw tbc::InputError("a rectangle needs both --width and --height (m)");
  if (layered) {
    std::vector<tbc::InterfaceCurve> curves;
    for (const auto& s : a.interfaces) curves.push_back(tbc::parse_interface_curve(s, "--interface"));
    std::vector<std::uint8_t> labels;
    for (int l : a.layers) {
      if (l < 0 || l > tbc::kMaxLabel) throw tbc::InputError("--layers: unknown label " + std::to_string(l) + "; expected 1 (BC), 2 (TGO) or 3 (TC)");
      labels.push_back(std::uint8_t(l));
    }
    return tbc::make_layered_domain(a.width, a.height, std::move(curves), std::move(labels));
  }
  if (a.label < 1 || a.label > tbc::kMaxLabel) throw tbc::InputError("--label " + std::to_string(a.label) + ": expected 1 (BC), 2 (TGO) or 3 (TC)");
  return tbc::make_rectangle_domain(a.width, a.height, std::uint8_t(a.label));
}

nlohmann::json grading_summary(const tbc::Grading& g, const tbc::GradingReport& r) {
  nlohmann::json zones = nlohmann::json::object();
  for (const auto& z : r.zones)
    zones[z.name] = {{"distance_min", z.d_min},
                     {"distance_max", std::isfinite(z.d_max) ? nlohmann::json(z.d_max) : nlohmann::json(nullptr)},
                     {"particles", z.particles},
                     {"mean_radius", z.mean_radius},
                     {"target_mean_radius", z.target_mean_radius},
                     {"packing_fraction", z.packing_fraction},
                     {"coordination", z.coordination}};
  return {{"ratio", g.ratio}, {"width", g.width}, {"far_radius", r.far_radius}, {"interface_radius", r.far_radius / g.ratio},
          {"zones", zones}};
}

nlohmann::json summary_of(const tbc::Packing& p, double seconds, double tgo_thickness) {
  const auto& q = p.quality;
  nlohmann::json layers = nlohmann::json::object();
  for (std::uint8_t l = 1; l <= tbc::kMaxLabel; ++l) {
    const auto c = std::count(p.layer.begin(), p.layer.end(), l);
    if (c) layers[tbc::layer_name(l)] = c;
  }
  nlohmann::json sets = nlohmann::json::object();
  for (const auto& [name, ids] : p.boundary) sets[name] = ids.size();
  return {{"particles", p.particles()},
          {"bonds", p.bonds()},
          {"packing_fraction", q.packing_fraction},
          {"coordination", q.coordination},
          {"fabric_anisotropy", q.fabric_anisotropy},
          {"max_overlap_ratio", q.max_overlap_ratio},
          {"mean_overlap_ratio", q.mean_overlap_ratio},
          {"isolated_particles", q.isolated_particles},
          {"components", q.components},
          {"min_bonds", q.min_bonds},
          {"bulk_packing_fraction", q.bulk_packing_fraction},
          {"interface_packing_fraction", q.interface_packing_fraction},
          {"bulk_coordination", q.bulk_coordination},
          {"interface_coordination", q.interface_coordination},
          {"interface_particles", q.interface_particles},
          {"interface_bonds", std::count(p.bond_interface.begin(), p.bond_interface.end(), 1)},
          {"removed_particles", q.removed_particles},
          {"gap_tolerance", p.generator.gap_tolerance},
          {"mean_radius", p.generator.mean_radius},
          {"seed", p.generator.seed},
          {"domain", p.domain.description},
          {"layers", layers},
          {"boundary_sets", sets},
          {"tgo_thickness_mean", tgo_thickness},
          {"tgo_thickness_in_diameters", tgo_thickness / (2 * p.generator.mean_radius)},
          {"seconds", seconds},
          {"peak_rss_mb", tbc::peak_rss_mb()},
          {"version", tbc::version()}};
}

int pack_main(int argc, char** argv) {
  CLI::App app{"pack: random close packing of bonded discs over a domain (SI units: metres)"};
  Args a;
  app.add_option("--width", a.width, "domain width [m]");
  app.add_option("--height", a.height, "domain height [m]");
  app.add_option("--label", a.label, "layer label of a rectangle: 1 BC, 2 TGO, 3 TC")->capture_default_str();
  app.add_flag("--reference-cell", a.reference_cell, "the reference TBC cell (12 x 36 um, sinusoidal BC/TGO/TC)");
  app.add_option("--interface", a.interfaces, "interface curve Y0:AMPLITUDE:WAVELENGTH[:PHASE] [m, rad], bottom to top");
  app.add_option("--layers", a.layers, "layer labels bottom to top (one more than interfaces)")->delimiter(',');
  app.add_option("--mask", a.mask, "label mask PNG (0 pore, 1 BC, 2 TGO, 3 TC)");
  app.add_option("--mask-meta", a.mask_meta, "sem2mesh metadata JSON (pixel_size, mask)");
  app.add_option("--pixel-size", a.pixel_size, "mask pixel size [m]");
  auto* np = app.add_option("--particles", a.particles, "number of discs on material");
  auto* mr = app.add_option("--mean-radius", a.mean_radius, "mean disc radius [m]");
  np->excludes(mr);
  app.add_option("--seed", a.seed, "random seed")->capture_default_str();
  app.add_option("--packing-fraction", a.packing_fraction, "target packing fraction")->capture_default_str();
  app.add_option("--coordination", a.coordination, "target mean coordination")->capture_default_str();
  app.add_option("--radius-spread", a.radius_spread, "radii uniform in [(1-s) r, (1+s) r]")->capture_default_str();
  app.add_option("--edges", a.edges, "cut: periodic packing cut by the edges (bulk density); walls: flush edges")
      ->check(CLI::IsMember({"cut", "walls"}))
      ->capture_default_str();
  app.add_option("--grading", a.grading,
                 "RATIO[,WIDTH]: discs RATIO times finer at the interfaces than far from them, blending over WIDTH m "
                 "(default 1e-6) of distance; same count (--particles); interfaces between two materials (--reference-cell, "
                 "--interface, or a mask's BC/TGO, TGO/TC, BC/TC pixel edges; pores are not interfaces)");
  app.add_option("-o,--output", a.output, "packing file (HDF5)")->required();
  app.add_option("--vtp", a.vtp, "ParaView view of particles and bonds (.vtp)");
  app.add_option("--summary", a.summary, "summary JSON for scripts");
  app.add_flag("--progress", a.progress, "report relaxation rounds on stderr");
  app.add_flag("-q,--quiet", a.quiet, "no progress messages");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : tbc::kExitInput;
  }
  tbc::set_log_prefix("pack");
  tbc::set_quiet(a.quiet);
  if (app.count("--particles") == 0 && app.count("--mean-radius") == 0)
    throw tbc::InputError("give --particles N or --mean-radius R");
  if (app.count("--particles") && !(a.particles >= 1 && a.particles == std::floor(a.particles) && a.particles < 1e12)) {
    std::ostringstream m;
    m << "--particles " << a.particles << ": expected a whole number of discs from 1 to 1e12";
    throw tbc::InputError(m.str());
  }
  if (app.count("--mean-radius") && !(a.mean_radius > 0)) throw tbc::InputError("--mean-radius: expected a positive length in metres");

  tbc::Grading grading;
  if (app.count("--grading")) {
    grading = tbc::parse_grading(a.grading, "--grading");
    if (app.count("--mean-radius")) throw tbc::InputError("--grading needs --particles N (the count is kept; the far-field radius follows), not --mean-radius");
    if (!a.reference_cell && a.interfaces.empty() && a.mask.empty() && a.mask_meta.empty())
      throw tbc::InputError("--grading: a rectangle has no interface to grade towards; expected --reference-cell, --interface/--layers or --mask/--mask-meta");
  }

  // Every input and output known before the packing starts: collisions and unwritable folders
  // are refused at once, and the three outputs are published together at the end.
  tbc::OutputPlan plan;
  plan.input(a.mask, "the mask (--mask)");
  if (!a.mask.empty() && !a.pixel_size)
    plan.input(std::filesystem::path(a.mask).replace_extension(".json"), "the metadata beside the mask (pixel size of --mask)");
  plan.input(a.mask_meta, "the mask metadata (--mask-meta)");
  tbc::require_regular_file(a.mask_meta, "the mask metadata (--mask-meta)");  // read for the mask's name
  if (!a.mask_meta.empty() && std::filesystem::exists(a.mask_meta))
    plan.input(tbc::label_mask_path_from_metadata(a.mask_meta), "the mask the metadata names (" + a.mask_meta + ": mask)");
  plan.output(a.output, "-o");
  plan.output(a.vtp, "--vtp");
  plan.output(a.summary, "--summary");
  plan.check();
  tbc::Stopwatch clock;
  auto domain = make_domain(a, app);
  tbc::PackOptions opt;
  opt.rcp.particles = std::int64_t(a.particles);
  opt.rcp.mean_radius = a.mean_radius;
  opt.rcp.seed = a.seed;
  opt.rcp.packing_fraction = a.packing_fraction;
  opt.rcp.radius_spread = a.radius_spread;
  opt.rcp.progress = a.progress;
  opt.rcp.edges = a.edges == "walls" ? tbc::PackingEdges::kWalls : tbc::PackingEdges::kPeriodicCut;
  opt.bonds.target_coordination = a.coordination;
  opt.grading = grading;
  tbc::log_info("packing " + domain->info().description);
  tbc::GradingReport graded;
  tbc::Packing p = tbc::make_packing(*domain, opt, &graded);
  const double tgo = tbc::mean_layer_thickness(*domain, tbc::kOxide);
  const double diameter = 2 * p.generator.mean_radius;
  if (tgo > 0 && tgo < 3 * diameter) {
    std::ostringstream w;
    w << "the TGO is " << tgo << " m thick on average, less than three particle diameters (" << 3 * diameter
      << " m): its stresses will rest on too few discs; use more particles (--particles)";
    tbc::log_warning(w.str());
  }
  tbc::write_packing(a.output, p);
  if (!a.vtp.empty()) tbc::write_packing_vtp(a.vtp, p);
  const double seconds = clock.seconds();
  std::ostringstream m;
  m << p.particles() << " discs, " << p.bonds() << " bonds, fraction " << p.quality.packing_fraction
    << ", coordination " << p.quality.coordination << ", anisotropy " << p.quality.fabric_anisotropy
    << ", max overlap " << p.quality.max_overlap_ratio << " (" << seconds << " s) -> " << a.output;
  tbc::log_info(m.str());
  if (grading.enabled()) {
    std::ostringstream z;
    z << "graded " << grading.ratio << " over " << grading.width << " m: far-field radius " << graded.far_radius;
    for (const auto& q : graded.zones)
      z << "; " << q.name << " " << q.particles << " discs, radius " << q.mean_radius << " (target " << q.target_mean_radius
        << "), fraction " << q.packing_fraction << ", coordination " << q.coordination;
    tbc::log_info(z.str());
  }
  if (!a.summary.empty()) {
    nlohmann::json j = summary_of(p, seconds, tgo);
    if (grading.enabled()) j["grading"] = grading_summary(grading, graded);
    tbc::write_summary(a.summary, j);
  }
  plan.commit();
  return tbc::kExitOk;
}

}  // namespace

int main(int argc, char** argv) { return tbc::run_tool("pack", pack_main, argc, argv); }
