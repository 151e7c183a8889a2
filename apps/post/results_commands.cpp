// post's results subcommands: how a user looks at a run (docs/formats.md, "post outputs").
//
// Usage:
//   post vtk    results.h5 [--packing packing.h5] [--frames all|last|K,K,...] [--halo R] [--no-bonds] -o out/run.pvd
//   post map    results.h5 [--field sxx] [--frame last|first|K|time=T] [--zoom x0,y0,x1,y1 (um)]
//                          [--range lo,hi (MPa)] [--halo R] [--cracks --packing packing.h5] -o map.png
//   post plot   results.h5 [--probes P1,P2] [--field sxx] [--cycle reference|none|A=300,...] -o hist.png
//   post plot   results.h5 --temperature -o temperature.png
//   post table  results.h5 (--probes-csv | --layers [--frames ...] | --region x0,y0,x1,y1[:LAYER]) -o t.csv|t.json
//   post values results.h5 [--times reference|A=300,B=18300,...] -o values.json
//   post halo   results.h5 --radius R [--frame last] -o halo.json
//   post report results.h5 [--stage NAME=summary.json ...] [--fem fem_probes.json] [--run run.json]
//                          [--times reference|A=300,...] [--probes P1,...] [--title T] [--packing packing.h5]
//                          -o report.json [--markdown report.md]
// Lengths in metres except --zoom (um); times in seconds; --range in the map's display unit.
//
// Sample runs:
//   post vtk results.h5 --packing packing.h5 -o out/run.pvd      # then open out/run.pvd in ParaView
//   post map results.h5 --field sxx --frame time=300 -o sxx_A.png
//   post plot results.h5 --probes P1,P2 --field sxx -o sxx_probes.png
//   post table results.h5 --layers -o layers.csv
//   post values results.h5 --times A=300,B=18300,C=36300,D=36600 -o values.json
//   post halo results.h5 --radius 0.5e-6 -o halo.json
//   post report results.h5 --stage pack=pack.json --stage simulate=simulate.json -o report.json   # + report.md
#include "results_commands.hpp"

#include <array>
#include <functional>
#include <initializer_list>
#include <cmath>
#include <fstream>
#include <sstream>

#include "tbc/core/atomic_file.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/core/log.hpp"
#include "tbc/core/output_guard.hpp"
#include "tbc/core/summary.hpp"
#include "tbc/io/packing_io.hpp"
#include "tbc/io/results_io.hpp"
#include "tbc/post/field_map.hpp"
#include "tbc/post/fields.hpp"
#include "tbc/post/halo.hpp"
#include "tbc/post/plots.hpp"
#include "tbc/post/report.hpp"
#include "tbc/post/tables.hpp"
#include "tbc/post/vtk_frames.hpp"

namespace tbc {
namespace {

std::vector<std::string> split(const std::string& s, char sep = ',') {
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string item;
  while (std::getline(in, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

template <std::size_t N> std::array<double, N> numbers(const std::string& s, const std::string& flag, const std::string& what) {
  const auto parts = split(s);
  std::array<double, N> v{};
  bool ok = parts.size() == N;
  for (std::size_t i = 0; ok && i < N; ++i) {
    std::size_t used = 0;
    try {
      v[i] = std::stod(parts[i], &used);
    } catch (const std::exception&) {
      ok = false;
    }
    ok = ok && used == parts[i].size();
  }
  if (!ok) throw InputError(flag + " '" + s + "': expected " + what);
  return v;
}

std::vector<std::size_t> frame_list(const ResultsFile& r, const std::string& spec) {
  std::vector<std::size_t> ks;
  if (spec == "all") {
    for (std::size_t k = 0; k < r.frames(); ++k) ks.push_back(k);
    return ks;
  }
  for (const auto& s : split(spec)) ks.push_back(r.select_frame(s));
  return ks;
}

std::vector<post::NamedTime> cycle_points(const std::string& spec, const std::string& flag) {
  if (spec == "reference") return post::reference_cycle_points();
  if (spec.rfind("reference:", 0) == 0) {  // reference:N, the reference cycle N times
    const std::string n = spec.substr(10);
    std::size_t used = 0;
    int cycles = 0;
    try {
      cycles = std::stoi(n, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (n.empty() || used != n.size() || cycles < 1)
      throw InputError(flag + " '" + spec + "': expected reference:N with N >= 1 cycles (A1..D1, A2..D2, ...)");
    return post::reference_cycle_points(cycles);
  }
  if (spec == "none") return {};
  return post::parse_named_times(spec, flag);
}

std::string suffix_of(const post::NamedTime* t) { return t ? "(" + t->name + ")" : ""; }

}  // namespace

struct ResultsCommands::Args {
  CLI::App *vtk = nullptr, *map = nullptr, *plot = nullptr, *table = nullptr, *values = nullptr, *halo = nullptr,
           *report = nullptr;
  std::vector<std::string> stages;
  std::string fem, run_file, markdown, title = "TBC thermal cycle";
  double edge_margin = -1;
  std::string results, output, packing, frames = "all", frame = "last", field = "sxx", zoom, range, probes,
      cycle = "reference", times = "reference", region;
  double halo_radius = 0;
  bool no_bonds = false, temperature = false, layers = false, probes_csv = false, cracks = false;
};

namespace {
// The options several subcommands share, each defined once: which frame(s), which times, which probes.
enum class Shared { kFrame, kFrames, kTimes, kProbes };

/// A subcommand with the results positional, the shared options listed (in that order) and -o:
/// the one place where `results`, --frame, --frames, --times, --probes and -o are defined.
CLI::App* results_subcommand(CLI::App& app, ResultsCommands::Args& a, const char* name, const char* help,
                             std::initializer_list<Shared> shared, const char* output_help,
                             const std::function<void(CLI::App*)>& own = {}) {
  CLI::App* c = app.add_subcommand(name, help);
  c->add_option("results", a.results, "results file of simulate (.h5)")->required()->check(CLI::ExistingFile);
  for (Shared s : shared) switch (s) {
      case Shared::kFrame: c->add_option("--frame", a.frame, "last, first, K or time=T [s]")->capture_default_str(); break;
      case Shared::kFrames: c->add_option("--frames", a.frames, "all, or a list of last|first|K|time=T")->capture_default_str(); break;
      case Shared::kTimes:
        c->add_option("--times", a.times, "reference (A=300,B=18300,C=36300,D=36600), reference:N (A1..D1, ..., AN..DN) or NAME=T,...")->capture_default_str();
        break;
      case Shared::kProbes: c->add_option("--probes", a.probes, "probe names, comma-separated (default: all)"); break;
    }
  if (own) own(c);
  c->add_option("-o,--output", a.output, output_help)->required();
  return c;
}
}  // namespace

ResultsCommands::ResultsCommands(CLI::App& app) : a_(std::make_unique<Args>()) {
  Args& a = *a_;
  a.vtk = results_subcommand(app, a, "vtk", "ParaView files: one .vtp per frame and a .pvd time series", {Shared::kFrames},
                             ".pvd; the .vtp files go beside it as <stem>_<frame>.vtp", [&](CLI::App* c) {
    c->add_option("--packing", a.packing, "the run's packing (.h5): adds the bond lines (with the run's bond forces and moments) and boundary flags")
        ->check(CLI::ExistingFile);
    c->add_option("--halo", a.halo_radius, "also write halo_sxx, halo_syy, halo_sxy over this radius [m]");
    c->add_flag("--no-bonds", a.no_bonds, "points only, even with --packing");
  });
  a.map = results_subcommand(app, a, "map", "PNG field map of one frame", {Shared::kFrame}, "PNG", [&](CLI::App* c) {
    c->add_option("--field", a.field, "sxx, syy, sxy, von_mises, s1, s2, ux, uy, umag, theta, creep_*")->capture_default_str();
    c->add_option("--zoom", a.zoom, "x0,y0,x1,y1 [um]");
    c->add_option("--range", a.range, "lo,hi colour range in the display unit (MPa for stresses)");
    c->add_option("--halo", a.halo_radius, "colour by the halo-smoothed stress over this radius [m]");
    c->add_flag("--cracks", a.cracks, "draw the frame's broken bonds (bond_failure) as crack segments over the field; needs --packing");
    c->add_option("--packing", a.packing, "the run's packing (.h5), for --cracks")->check(CLI::ExistingFile);
  });
  a.plot = results_subcommand(app, a, "plot", "PNG time histories of probe values, or of the temperature", {Shared::kProbes}, "PNG",
                              [&](CLI::App* c) {
    c->add_option("--field", a.field, "sxx, syy, sxy, von_mises, ux, uy, ...")->capture_default_str();
    c->add_flag("--temperature", a.temperature, "plot the temperature history instead");
    c->add_option("--cycle", a.cycle, "markers: reference (A..D of docs/conventions.md), none, or A=300,B=...")->capture_default_str();
  });
  a.table = results_subcommand(app, a, "table", "CSV/JSON tables: probe series, per-layer statistics, region averages",
                               {Shared::kProbes, Shared::kFrames}, "CSV or JSON", [&](CLI::App* c) {
    c->add_flag("--probes-csv", a.probes_csv, "probe time series (CSV; --probes: which)");
    c->add_flag("--layers", a.layers, "per-layer min/max/mean of each stress component at --frames (CSV, or JSON if -o ends in .json)");
    c->add_option("--region", a.region, "x0,y0,x1,y1[:LAYER] [m]: area-weighted means over the box at each frame (CSV)");
  });
  a.values = results_subcommand(app, a, "values", "probe values and layer statistics at named times (JSON)", {Shared::kTimes}, "JSON");
  a.halo = results_subcommand(app, a, "halo", "mesoscale halo stress: coefficient of variation raw vs smoothed (JSON)", {Shared::kFrame},
                              "JSON", [&](CLI::App* c) { c->add_option("--radius", a.halo_radius, "halo radius [m]")->required(); });
  a.report = results_subcommand(app, a, "report",
                                "report of a thermal-cycle run: probes and layer extremes at A..D, stage times, paper and FEM beside (JSON + Markdown)",
                                {Shared::kTimes, Shared::kProbes}, "report JSON", [&](CLI::App* c) {
    c->add_option("--stage", a.stages, "NAME=summary.json (a 'seconds' key), repeatable, in stage order");
    c->add_option("--fem", a.fem, "FEM probe JSON of post fem-probes, put beside ours")->check(CLI::ExistingFile);
    c->add_option("--packing", a.packing, "the run's packing (.h5): with bond damage in the results (bond_failure), the crack section")
        ->check(CLI::ExistingFile);
    c->add_option("--run", a.run_file, "JSON object describing the run (name, effects, ...), copied into the report")->check(CLI::ExistingFile);
    c->add_option("--title", a.title, "title of report.md")->capture_default_str();
    c->add_option("--edge-margin", a.edge_margin, "interior layer extremes: farther than this from the left, right, bottom edges [m]; default 6 mean radii");
    c->add_option("--markdown", a.markdown, "report Markdown (default: the JSON's name with .md)");
  });
}

ResultsCommands::~ResultsCommands() = default;

bool ResultsCommands::selected() const {
  for (const CLI::App* c : {a_->vtk, a_->map, a_->plot, a_->table, a_->values, a_->halo, a_->report})
    if (c->parsed()) return true;
  return false;
}

int ResultsCommands::run() const {
  const Args& a = *a_;
  check_output_path(a.output, "-o");  // before any work
  require_regular_file(a.results, "the results file (RESULTS)");
  const ResultsFile res(a.results);
  // What the subcommand reads and writes, checked before anything is written; the outputs
  // (several for vtk and report) are published together at the end.
  OutputPlan plan;
  plan.input(a.results, "the results file (RESULTS)");
  if (a.vtk->parsed() || a.map->parsed()) plan.input(a.packing, "the packing (--packing)");
  if (a.report->parsed()) {
    plan.input(a.fem, "the FEM probes (--fem)");
    plan.input(a.packing, "the packing (--packing)");
    plan.input(a.run_file, "the run description (--run)");
    for (const auto& st : a.stages)
      if (const auto eq = st.find('='); eq != std::string::npos) plan.input(st.substr(eq + 1), "the stage summary (--stage " + st + ")");
  }
  plan.output(a.output, "-o");
  const std::string md = a.markdown.empty() ? std::filesystem::path(a.output).replace_extension(".md").string() : a.markdown;
  if (a.report->parsed()) plan.output(md, a.markdown.empty() ? "the Markdown report (derived from -o)" : "--markdown");
  if (a.vtk->parsed())
    for (auto k : frame_list(res, a.frames)) plan.output(post::frame_vtp_path(a.output, k), "a frame file of the series (derived from -o)");
  plan.check();
  if (a.vtk->parsed()) {
    std::optional<Packing> pk;
    if (!a.packing.empty()) pk = read_packing(a.packing);
    post::VtkOptions o;
    o.packing = pk ? &*pk : nullptr;
    o.bonds = !a.no_bonds;
    o.halo_radius = a.halo_radius;
    const auto ks = frame_list(res, a.frames);
    // Which of these frames carry per-bond fields (bond_axial_force, bond_shear_force, bond_moment).
    std::size_t with_fields = 0;
    std::string names;
    for (auto k : ks) {
      const auto f = res.bond_fields(k);
      if (f.empty()) continue;
      ++with_fields;
      if (names.empty())
        for (const auto& n : f) names += (names.empty() ? "" : ", ") + n;
    }
    const auto files = post::write_time_series(a.output, res, o, ks);
    std::string bonds = ", no bonds";
    if (pk && o.bonds) {
      bonds = ", " + std::to_string(pk->bonds()) + " bond lines";
      if (with_fields == 0)
        log_info(a.results + ": no per-bond fields in the frames (a run without [output] bond_fields): the bond lines carry "
                 "interface, material and layer_pair only, no forces or moments");
      else if (with_fields < ks.size())
        log_info(a.results + ": per-bond fields in " + std::to_string(with_fields) + " of " + std::to_string(ks.size()) +
                 " frames; the others' bond lines carry interface, material and layer_pair only");
      if (with_fields) bonds += " with " + names;
    } else if (with_fields) {
      log_info(a.results + ": the frames carry per-bond fields (" + names + "), but " +
               (pk ? std::string("--no-bonds was given") : std::string("no --packing: give the run's packing")) +
               " to write them as bond lines");
    }
    log_info(std::to_string(files.size()) + " frames (.vtp" + bonds + ") -> " + a.output);
  } else if (a.map->parsed()) {
    post::MapOptions o;
    o.field = a.field;
    if (!a.zoom.empty()) {
      auto z = numbers<4>(a.zoom, "--zoom", "x0,y0,x1,y1 in um");
      for (auto& v : z) v *= 1e-6;
      o.zoom = z;
    }
    if (!a.range.empty()) o.range = numbers<2>(a.range, "--range", "lo,hi");
    o.halo_radius = a.halo_radius;
    if (a.cracks && a.packing.empty()) throw InputError("map --cracks: give the run's packing (--packing packing.h5): the bonds' ends are there");
    std::optional<Packing> pk;
    if (a.cracks) pk = read_packing(a.packing);
    o.cracks = pk ? &*pk : nullptr;
    const std::size_t k = res.select_frame(a.frame);
    const double t = res.frame_info(k).time;
    for (const auto& p : post::reference_cycle_points(std::max(1, int(std::ceil(t / 36600.0 - 1e-9)))))
      if (std::abs(p.time - t) <= 1e-6 * std::max(1.0, t)) o.title_suffix = suffix_of(&p);
    const auto info = post::write_field_map(a.output, res, k, o);
    std::ostringstream os;
    os << a.field << " at frame " << k << ": " << info.discs << " discs, range " << info.vmin << " .. " << info.vmax << " "
       << info.unit;
    if (o.cracks) os << ", " << info.cracks << " broken bonds";
    os << " -> " << a.output;
    log_info(os.str());
  } else if (a.plot->parsed()) {
    const auto marks = cycle_points(a.cycle, "--cycle");
    const auto plot = a.temperature ? post::temperature_plot(res, marks) : post::probe_plot(res, split(a.probes), a.field, marks);
    post::write_line_plot(a.output, plot);
    log_info(plot.title + " -> " + a.output);
  } else if (a.table->parsed()) {
    const int modes = int(a.probes_csv) + int(a.layers) + int(!a.region.empty());
    if (modes != 1) throw InputError("table: give exactly one of --probes-csv, --layers, --region");
    if (a.probes_csv) {
      post::write_probe_csv(a.output, res, split(a.probes));
    } else if (a.layers) {
      std::vector<post::LayerStats> st;
      for (auto k : frame_list(res, a.frames)) st.push_back(post::layer_stats(res, k));
      if (std::filesystem::path(a.output).extension() == ".json") write_summary(a.output, post::layer_json(st));
      else post::write_layer_csv(a.output, st);
    } else {
      const auto colon = a.region.find(':');
      const auto b = numbers<4>(a.region.substr(0, colon), "--region", "x0,y0,x1,y1[:LAYER] in m");
      post::Region reg{b[0], b[1], b[2], b[3], 0};
      if (colon != std::string::npos) {
        const std::string l = a.region.substr(colon + 1);
        reg.layer = l == "BC" || l == "1" ? 1 : l == "TGO" || l == "2" ? 2 : l == "TC" || l == "3" ? 3 : 0;
        if (!reg.layer) throw InputError("--region: unknown layer '" + l + "'; known layers: BC, TGO, TC");
      }
      post::write_region_csv(a.output, res, reg);
    }
    log_info("table -> " + a.output);
  } else if (a.report->parsed()) {
    post::ReportOptions o;
    o.points = cycle_points(a.times, "--times");
    o.probes = split(a.probes);
    o.title = a.title;
    o.edge_margin = a.edge_margin;
    for (const auto& st : a.stages) {
      const auto eq = st.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == st.size())
        throw InputError("--stage '" + st + "': expected NAME=summary.json");
      if (!std::filesystem::exists(st.substr(eq + 1))) throw InputError("--stage " + st + ": file does not exist");
      o.stages.emplace_back(st.substr(0, eq), st.substr(eq + 1));
    }
    if (!a.fem.empty()) o.fem_probes = a.fem;
    std::optional<Packing> pk;
    if (!a.packing.empty()) pk = read_packing(a.packing);
    o.packing = pk ? &*pk : nullptr;
    if (!a.run_file.empty()) {
      std::ifstream in(a.run_file, std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      o.run = nlohmann::json::parse(text.str(), nullptr, false);
      if (o.run.is_discarded() || !o.run.is_object()) throw InputError("--run " + a.run_file + ": not a JSON object");
    }
    check_output_path(md, "--markdown");
    post::write_report(a.output, md, post::report_json(res, o));
    log_info("report -> " + a.output + ", " + md);
  } else if (a.values->parsed()) {
    write_summary(a.output, post::values_at_times(res, cycle_points(a.times, "--times")));
    log_info("values -> " + a.output);
  } else {
    const std::size_t k = res.select_frame(a.frame);
    const auto& p = res.particles();
    const auto layer = res.layer(k);
    const auto sxx = res.read_field(k, "sxx"), syy = res.read_field(k, "syy"), sxy = res.read_field(k, "sxy");
    post::HaloOptions ho;
    ho.radius = a.halo_radius;
    const auto h = post::halo_stress(p.x, p.y, p.radius, layer, sxx, syy, sxy, ho);
    // Interior: farther than R from the packing's bounding box, where halos are whole.
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (std::size_t i = 0; i < p.size(); ++i) x0 = std::min(x0, p.x[i]), x1 = std::max(x1, p.x[i]), y0 = std::min(y0, p.y[i]), y1 = std::max(y1, p.y[i]);
    std::vector<char> in(p.size());
    std::size_t n_in = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      n_in += in[i] = p.x[i] - x0 > ho.radius && x1 - p.x[i] > ho.radius && p.y[i] - y0 > ho.radius && y1 - p.y[i] > ho.radius;
    double mean_count = 0;
    for (auto c : h.count) mean_count += double(c) / double(p.size());
    nlohmann::json cov = nlohmann::json::object();
    const std::vector<std::pair<const char*, std::pair<const std::vector<double>*, const std::vector<double>*>>> comps = {
        {"sxx", {&sxx, &h.xx}}, {"syy", {&syy, &h.yy}}, {"sxy", {&sxy, &h.xy}}};
    for (const auto& [name, v] : comps) {
      const double raw = post::coefficient_of_variation(*v.first, in), sm = post::coefficient_of_variation(*v.second, in);
      cov[name] = {{"raw", std::isfinite(raw) ? nlohmann::json(raw) : nlohmann::json(nullptr)},
                   {"smoothed", std::isfinite(sm) ? nlohmann::json(sm) : nlohmann::json(nullptr)}};
    }
    write_summary(a.output, {{"format", "tbc-post-halo"}, {"version", 1}, {"source", a.results}, {"frame", k},
                             {"time", res.frame_info(k).time}, {"radius", ho.radius}, {"same_layer", ho.same_layer},
                             {"mean_particles_per_halo", mean_count}, {"interior_particles", n_in},
                             {"coefficient_of_variation", cov},
                             {"definition", "CoV = std / |mean| over particles farther than the radius from the packing's edges; halo = mean over the particles of the same layer within the radius, weighted by pi r^2"}});
    std::ostringstream os;
    os << "halo R = " << ho.radius << " m, CoV(sxx) raw " << cov["sxx"]["raw"] << ", smoothed " << cov["sxx"]["smoothed"] << " -> " << a.output;
    log_info(os.str());
  }
  plan.commit();
  return kExitOk;
}

}  // namespace tbc
