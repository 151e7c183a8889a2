// post: results after a run (ParaView files, PNG maps and plots, tables) and the finite-element reference of the TBC cell.
//
// Description:
//   Subcommands (more join as issue 6 lands):
//     fem-deck         writes the CalculiX deck of the reference cell (docs/conventions.md case 3):
//                      mapped structured mesh, temperature-dependent materials from a TOML table,
//                      the thermal cycle, Norton creep above 700 degC (or none), no TGO growth.
//     fem-probes       reads CalculiX's .dat and writes the stress histories at the probes P1..P6
//                      and their values at the cycle points A..D (docs/formats.md, fem probe JSON).
//     fem-convergence  compares fem_probes files of a mesh refinement (relative changes).
//     fem-table        gathers the `post report --fem` reports of several configurations into one table
//                      of the differences against the FEM (docs/formats.md, FEM table).
//     vtk, map, plot, table, values, halo, report: a run's results (ParaView files, PNG maps and plots,
//                      tables, the thermal-cycle report); usage and sample runs in results_commands.cpp.
//
// Usage:
//   post fem-deck --reference-cell --materials M.toml --element-size H [--no-creep] [--plane stress|strain]
//                 [--element quad8r|quad8|quad4] [--probes reference|NAME:X:Y,...] -o cell.inp
//   post fem-probes cell.dat [--deck cell.inp] [--probes reference|NAME:X:Y,...] -o fem_probes.json
//   post fem-convergence a.json b.json c.json... [--by element_size|cetol] -o convergence.json
//   post fem-table NAME=report.json... -o fem_table.json [--markdown fem_table.md]
//   post pareto runs.csv [--title T] [--front CASE] [--size 1100x750] -o pareto.png   # accuracy study plot (issue 8)
//
// Sample runs:
//   post fem-deck --reference-cell --materials data/materials/tbc_paper.toml --element-size 0.5e-6 -o cell.inp
//   ccx cell        # CalculiX 2.20 writes cell.dat
//   post fem-probes cell.dat -o fem_probes.json
#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tbc/core/atomic_file.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/core/log.hpp"
#include "tbc/core/output_guard.hpp"
#include "tbc/core/summary.hpp"
#include "tbc/core/version.hpp"
#include "tbc/fem/deck_writer.hpp"
#include "tbc/materials/material_file.hpp"
#include "results_commands.hpp"
#include "tbc/post/fem_table.hpp"
#include "tbc/post/pareto.hpp"

namespace {

struct DeckArgs {
  bool reference_cell = false;
  std::string materials = tbc::kDefaultMaterialsFile;
  double element_size = 0.5e-6;
  bool no_creep = false;
  std::string plane = "stress", element = "quad8r", probes = "reference", output;
  double cetol = 1e-4, ramp_increment = 10.0, dwell_increment = 1800.0, dwell = 36000.0, grading = 0.75;
};

struct ProbeArgs {
  std::string dat, deck, probes = "reference", output, seconds_file, materials;
};

struct ConvergenceArgs {
  std::vector<std::string> inputs;
  std::string output, by = "element_size";
};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw tbc::IoError(path + ": cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int run_fem_deck(const DeckArgs& a) {
  if (!a.reference_cell) throw tbc::InputError("fem-deck: give --reference-cell (the only geometry so far)");
  if (!(a.element_size > 0)) throw tbc::InputError("--element-size: expected a positive length in metres");
  if (!(a.dwell >= 0)) throw tbc::InputError("--dwell: expected a time >= 0 (s)");
  if (!(a.cetol > 0) || !(a.ramp_increment > 0) || !(a.dwell_increment > 0))
    throw tbc::InputError("--cetol, --ramp-increment and --dwell-increment must be > 0");
  tbc::check_output_path(a.output, "-o");
  tbc::OutputPlan plan;
  plan.input(a.materials, "the materials (--materials)");
  plan.output(a.output, "-o");
  plan.check();
  const auto probes = tbc::fem::parse_probes(a.probes, "--probes");  // flags first, then files
  const tbc::MaterialSet materials = tbc::read_material_set(a.materials);
  const tbc::fem::CellGeometry g = tbc::fem::reference_cell_geometry();
  const auto kind = a.element == "quad8" ? tbc::fem::ElementKind::kQuad8
                    : a.element == "quad4" ? tbc::fem::ElementKind::kQuad4
                                           : tbc::fem::ElementKind::kQuad8Reduced;
  const tbc::fem::CellMesh mesh = tbc::fem::build_cell_mesh(g, a.element_size, kind, a.grading);
  tbc::fem::DeckOptions opt;
  opt.plane_strain = a.plane == "strain";
  opt.element = kind;
  opt.creep = !a.no_creep;
  opt.cycle.dwell_time = a.dwell;
  opt.cetol = a.cetol;
  opt.ramp_increment = a.ramp_increment;
  opt.dwell_increment = a.dwell_increment;
  opt.probes = probes;
  opt.element_size = a.element_size;
  opt.description = "reference cell (docs/conventions.md case 3), element size " + std::to_string(a.element_size * 1e6) +
                    " um, written by post " + tbc::version();
  tbc::write_text_atomic(a.output, tbc::fem::write_calculix_deck(g, mesh, materials, opt));
  plan.commit();
  tbc::log_info("deck: " + std::to_string(mesh.elements.size()) + " " + tbc::fem::element_type_name(kind, opt.plane_strain) +
                " elements, " + std::to_string(mesh.nodes.size()) + " nodes, " + (opt.creep ? "creep" : "no creep") + " -> " + a.output);
  return tbc::kExitOk;
}

int run_fem_probes(const ProbeArgs& a) {
  tbc::check_output_path(a.output, "-o");
  const auto probes = tbc::fem::parse_probes(a.probes, "--probes");
  std::string deck = a.deck;
  if (deck.empty()) deck = std::filesystem::path(a.dat).replace_extension(".inp").string();
  nlohmann::json model = nullptr;
  tbc::OutputPlan plan;
  plan.input(a.dat, "the CalculiX output (DAT)");
  plan.input(deck, a.deck.empty() ? "the deck beside the .dat" : "the deck (--deck)");
  plan.input(a.seconds_file, "the run time file (--seconds-file)");
  plan.input(a.materials, "the materials (--materials)");
  plan.output(a.output, "-o");
  plan.check();
  if (std::filesystem::exists(deck)) model = tbc::fem::read_deck_model(read_text(deck));
  else if (!a.deck.empty()) throw tbc::InputError("--deck " + a.deck + ": file does not exist");
  tbc::fem::ThermalCycle cycle;
  if (model.is_object() && model.contains("cycle")) {
    const auto& c = model["cycle"];
    cycle = {c["T_ref"], c["T_hot"], c["heat_time"], c["dwell_time"], c["cool_time"]};
  }
  const tbc::fem::CcxDat dat = tbc::fem::read_ccx_dat(a.dat);
  double lu = tbc::fem::kDeckLengthUnit, su = tbc::fem::kDeckStressUnit;
  if (model.is_object() && model.contains("length_unit")) lu = model["length_unit"], su = model["stress_unit"];
  const auto hist = tbc::fem::probe_histories(dat, probes, lu, su);
  nlohmann::json cp = nlohmann::json::object();
  for (const auto& p : cycle.points()) cp[p.name] = p.time;
  nlohmann::json out = {{"format", "tbc-fem-probes"}, {"version", 1}, {"source", a.dat}, {"model", model},
                        {"cycle_points", cp}, {"interpolation", "per element: polynomial through its in-plane integration points (bilinear 2x2, biquadratic 3x3) evaluated at the probe; mean over the probe layer's elements holding the point"},
                        {"probes", tbc::fem::probes_to_json(hist, cycle.points())},
                        {"checks", tbc::fem::stress_checks(hist, cycle.points())}, {"post_version", tbc::version()}};
  if (!a.seconds_file.empty()) {
    std::istringstream in(read_text(a.seconds_file));
    double seconds = 0;
    if (!(in >> seconds)) throw tbc::InputError("--seconds-file " + a.seconds_file + ": expected a number of seconds");
    out["ccx_seconds"] = seconds;
  }
  // The flat-trilayer estimate (mean layer thicknesses) at each cycle point, beside the far probes.
  std::string mat = a.materials;
  if (mat.empty() && model.is_object() && model.contains("materials")) mat = model["materials"].get<std::string>();
  if (!mat.empty() && std::filesystem::exists(mat))
    out["flat_trilayer_estimate"] = tbc::fem::flat_trilayer_json(tbc::fem::reference_cell_geometry(), tbc::read_material_set(mat), cycle,
                                                                 model.is_object() && model.value("plane", "stress") == "strain");
  tbc::write_summary(a.output, out);
  plan.commit();
  tbc::log_info(std::to_string(hist.size()) + " probes, " + std::to_string(hist.empty() ? 0 : hist[0].time.size()) + " output times -> " + a.output);
  return tbc::kExitOk;
}

int run_fem_convergence(const ConvergenceArgs& a) {
  tbc::check_output_path(a.output, "-o");
  tbc::OutputPlan plan;
  for (const auto& f : a.inputs) plan.input(f, "an input of the refinement (INPUTS)");
  plan.output(a.output, "-o");
  plan.check();
  std::vector<nlohmann::json> runs;
  for (const auto& f : a.inputs) {
    auto j = nlohmann::json::parse(read_text(f), nullptr, false);
    if (j.is_discarded()) throw tbc::InputError(f + ": not valid JSON");
    runs.push_back(std::move(j));
  }
  auto out = tbc::fem::convergence_json(runs, a.by);
  out["inputs"] = a.inputs;
  tbc::write_summary(a.output, out);
  plan.commit();
  tbc::log_info("mesh convergence of " + std::to_string(runs.size()) + " runs -> " + a.output);
  return tbc::kExitOk;
}

struct FemTableArgs {
  std::vector<std::string> reports;  ///< NAME=report.json
  std::string output, markdown;
};

// post fem-table elastic-stress=a/report.json creep-stress=b/report.json ... -o report.json: the
// reference cell against the FEM over several configurations (pipelines/tbc fem-compare, issue 18).
int run_fem_table(const FemTableArgs& a) {
  const std::string md = a.markdown.empty() ? std::filesystem::path(a.output).replace_extension(".md").string() : a.markdown;
  tbc::check_output_path(a.output, "-o");
  tbc::check_output_path(md, "--markdown");
  tbc::OutputPlan plan;
  std::vector<std::pair<std::string, nlohmann::json>> reports;
  std::vector<std::string> sources;
  for (const auto& spec : a.reports) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
      throw tbc::InputError("fem-table: '" + spec + "': expected NAME=report.json (a configuration's name and its post report --fem JSON)");
    const std::string name = spec.substr(0, eq), file = spec.substr(eq + 1);
    for (const auto& r : reports)
      if (r.first == name) throw tbc::InputError("fem-table: configuration '" + name + "' given twice");
    plan.input(file, "the report of configuration " + name);
    auto j = nlohmann::json::parse(read_text(file), nullptr, false);
    if (j.is_discarded()) throw tbc::InputError(file + ": not valid JSON (expected a post report JSON)");
    reports.emplace_back(name, std::move(j));
    sources.push_back(file);
  }
  plan.output(a.output, "-o");
  plan.output(md, a.markdown.empty() ? "the Markdown table (derived from -o)" : "--markdown");
  plan.check();
  const nlohmann::json table = tbc::post::fem_table_json(reports, sources);
  tbc::write_text_atomic(md, tbc::post::fem_table_markdown(table));
  tbc::write_summary(a.output, table);
  plan.commit();
  tbc::log_info(std::to_string(reports.size()) + " configurations, worst " + std::to_string(100 * table["worst"]["ratio"].get<double>()) +
                " % of the FEM scale (" + table["worst"]["at"].get<std::string>() + ") -> " + a.output + ", " + md);
  return tbc::kExitOk;
}

struct ParetoArgs {
  std::string csv, output, title = "error against wall time", front_case;
  int width = 1100, height = 750;
};

// post pareto runs.csv -o pareto.png: the accuracy study's plot (pipelines/studies/accuracy, issue 8).
int run_pareto(const ParetoArgs& a) {
  if (a.width < 300 || a.height < 250 || a.width > 8000 || a.height > 8000)
    throw tbc::InputError("--size " + std::to_string(a.width) + "x" + std::to_string(a.height) + ": expected 300..8000 x 250..8000 px");
  tbc::check_output_path(a.output, "-o");
  tbc::OutputPlan plan;
  plan.input(a.csv, "the runs table (CSV)");
  plan.output(a.output, "-o");
  plan.check();
  const auto data = tbc::post::read_pareto_csv(a.csv);
  for (const auto& l : data.left_out) tbc::log_info("left out (not plottable on log axes): " + l);
  tbc::post::ParetoPlot pl;
  pl.title = a.title;
  pl.front_case = a.front_case;
  pl.width = a.width, pl.height = a.height;
  tbc::post::write_pareto_plot(a.output, data.points, pl);
  plan.commit();
  tbc::log_info(std::to_string(data.points.size()) + " runs -> " + a.output);
  return tbc::kExitOk;
}

int post_main(int argc, char** argv) {
  CLI::App app{"post: results after a run (ParaView files, maps, plots, tables) and the finite-element reference of the TBC cell"};
  app.require_subcommand(1);
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "no progress messages");

  DeckArgs d;
  auto* deck = app.add_subcommand("fem-deck", "write the CalculiX deck of the reference cell");
  deck->add_flag("--reference-cell", d.reference_cell, "the analytic reference cell (12 x 36 um, docs/conventions.md case 3)");
  deck->add_option("--materials", d.materials, "materials TOML (docs/formats.md)")->check(CLI::ExistingFile)->capture_default_str();
  deck->add_option("--element-size", d.element_size, "element size [m]")->capture_default_str();
  deck->add_flag("--no-creep", d.no_creep, "elastic + thermal expansion only (*STATIC steps)");
  deck->add_option("--plane", d.plane, "2D model")->check(CLI::IsMember({"stress", "strain"}))->capture_default_str();
  deck->add_option("--element", d.element, "quad8r (CPS8R/CPE8R), quad8, quad4")->check(CLI::IsMember({"quad8r", "quad8", "quad4"}))->capture_default_str();
  deck->add_option("--grading", d.grading, "row grading towards the interfaces, [0, 1): 0 uniform")->capture_default_str();
  deck->add_option("--probes", d.probes, "reference (P1..P6) or NAME:X:Y,... [m]")->capture_default_str();
  deck->add_option("--cetol", d.cetol, "creep strain tolerance per increment (*VISCO CETOL)")->capture_default_str();
  deck->add_option("--ramp-increment", d.ramp_increment, "largest increment while heating/cooling [s]")->capture_default_str();
  deck->add_option("--dwell-increment", d.dwell_increment, "largest increment in the dwell [s]")->capture_default_str();
  deck->add_option("--dwell", d.dwell, "dwell time [s]")->capture_default_str();
  deck->add_option("-o,--output", d.output, "deck (.inp)")->required();

  ProbeArgs p;
  auto* probes = app.add_subcommand("fem-probes", "probe histories from CalculiX's .dat");
  probes->add_option("dat", p.dat, "CalculiX .dat")->required()->check(CLI::ExistingFile);
  probes->add_option("--deck", p.deck, "the deck (default: the .dat's name with .inp), for the model description");
  probes->add_option("--probes", p.probes, "reference (P1..P6) or NAME:X:Y,... [m]")->capture_default_str();
  probes->add_option("--seconds-file", p.seconds_file, "file holding the ccx run time [s], copied into the JSON");
  probes->add_option("--materials", p.materials, "materials TOML for the flat-trilayer estimate (default: the deck's)");
  probes->add_option("-o,--output", p.output, "probe JSON")->required();

  ConvergenceArgs c;
  auto* conv = app.add_subcommand("fem-convergence", "relative changes of probe values over a mesh refinement");
  conv->add_option("inputs", c.inputs, "fem_probes JSON files (any order)")->required()->check(CLI::ExistingFile);
  conv->add_option("--by", c.by, "the refined model parameter")->check(CLI::IsMember({"element_size", "cetol"}))->capture_default_str();
  conv->add_option("-o,--output", c.output, "convergence JSON")->required();

  FemTableArgs ft;
  auto* table = app.add_subcommand("fem-table", "one table of several configurations' differences against the FEM (their post report --fem JSONs)");
  table->add_option("reports", ft.reports, "NAME=report.json, one per configuration, in table order")->required();
  table->add_option("-o,--output", ft.output, "table JSON")->required();
  table->add_option("--markdown", ft.markdown, "table Markdown (default: the JSON's name with .md)");

  ParetoArgs pa;
  std::string size;
  auto* pareto = app.add_subcommand("pareto", "PNG of an accuracy study: error against wall time, log-log, a marker per route (CSV with route, seconds, error)");
  pareto->add_option("csv", pa.csv, "runs CSV (header with route, seconds, error; case and name used where present)")->required()->check(CLI::ExistingFile);
  pareto->add_option("--title", pa.title, "plot title")->capture_default_str();
  pareto->add_option("--front", pa.front_case, "case whose Pareto front is drawn (default: the first row's case)");
  pareto->add_option("--size", size, "WIDTHxHEIGHT [px] (default 1100x750)");
  pareto->add_option("-o,--output", pa.output, "PNG")->required();

  tbc::ResultsCommands results(app);  // vtk, map, plot, table, values, halo, report
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : tbc::kExitInput;
  }
  tbc::set_log_prefix("post");
  tbc::set_quiet(quiet);
  if (results.selected()) return results.run();
  if (*pareto) {
    if (!size.empty()) {
      const auto x = size.find('x');
      std::size_t u1 = 0, u2 = 0;
      try {
        if (x == std::string::npos) throw std::invalid_argument("no x");
        pa.width = std::stoi(size.substr(0, x), &u1);
        pa.height = std::stoi(size.substr(x + 1), &u2);
      } catch (const std::exception&) {
        u1 = 0;
      }
      if (u1 == 0 || u1 != x || u2 != size.size() - x - 1) throw tbc::InputError("--size '" + size + "': expected WIDTHxHEIGHT, e.g. 1100x750");
    }
    return run_pareto(pa);
  }
  if (*table) return run_fem_table(ft);
  if (*deck) return run_fem_deck(d);
  if (*probes) return run_fem_probes(p);
  return run_fem_convergence(c);
}

}  // namespace

int main(int argc, char** argv) { return tbc::run_tool("post", post_main, argc, argv); }
