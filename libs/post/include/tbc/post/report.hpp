// The report of a thermal-cycle run (issue 7, `post report`): probe values and per-layer sigma_xx
// extremes at the cycle points A..D (A1..D1, A2.. for several cycles; then also a table per cycle
// with the oxide thickness at its end, docs/thermal_cycles.md), the stage times, the paper's reported values beside ours and,
// optionally, the finite-element probe values (pipelines/fem) with the differences. Two files,
// written atomically: report.json (schema in docs/formats.md, "Report") and report.md.
#pragma once
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tbc/core/packing.hpp"
#include "tbc/io/results_io.hpp"
#include "tbc/post/plots.hpp"

namespace tbc::post {

struct ReportOptions {
  std::vector<NamedTime> points = reference_cycle_points();  ///< cycle points (A..D)
  std::vector<std::string> probes;  ///< probes reported; default P1..P6 where present, else all
  /// Stage name (pack, simulate, post, ...) -> its summary JSON (a `seconds` key at least); the
  /// stages are listed in this order in the report.
  std::vector<std::pair<std::string, std::filesystem::path>> stages;
  std::optional<std::filesystem::path> fem_probes;  ///< a `post fem-probes` JSON
  nlohmann::json run = nlohmann::json::object();   ///< free description of the run (name, effects, ...)
  std::string title = "TBC thermal cycle";
  /// Layer extremes are also given over the "interior": the particles farther than this from the
  /// left, right and bottom edges of the packing's bounding box (the constrained edges, where
  /// symmetry on a cut edge stresses the edge discs). < 0: 6 mean radii.
  double edge_margin = -1;
  /// The per-cycle table's theory column h = K sqrt(t_exp) (tgo_growth's defaults): K [m s^-0.5]
  /// and the onset [degC] above which the frames' temperatures count as exposure.
  double growth_constant = 0.3646e-6 / 60.0;
  double oxidation_onset = 1100.0;
  /// The run's packing (its bonds' ends): with it, a results file that holds bond_broken /
  /// bond_damage (effect bond_failure) gets the crack section (report_cracks). May be null.
  const Packing* packing = nullptr;
};

/// The cracks of a run with bond_failure at frame k (docs/formats.md, "Report", cracks): per
/// region (the layers BC, TGO, TC and the interfaces BC/TGO, TGO/TC, BC/TC, from the frame's
/// labels of the bond's two ends) the broken bonds (bond_broken = 1), the damaged ones (0 <
/// bond_damage < 1), the crack length (sum over the broken bonds of the width h = 2 r_mu r_mean
/// of the bond's beam section, the length of crack a bond stands for; r_mu per layer from the
/// results' root attribute r_mu, the mean of the two ends' as the lattice has it) and, for the
/// interfaces, the delaminated fraction (broken / all crossing bonds, and crack length /
/// interface length). InputError when the bond fields do not match the packing's bonds.
nlohmann::json report_cracks(const ResultsFile& results, const Packing& packing, std::size_t k);

/// A cycle point's name split into its letter and cycle: "A" -> ("A", 1), "C12" -> ("C", 12);
/// cycle 0 when the name is not one of A..D with an optional cycle number >= 1.
std::pair<std::string, int> cycle_point_name(const std::string& name);

/// Length [m] of the TGO's top at frame k (its labels): the polyline through the highest TGO disc
/// top in each column four mean radii wide (the TGO/TC interface where it is single-valued in x).
double oxide_top_length(const ResultsFile& results, std::size_t k);
/// Mean (normal) oxide thickness [m] of frame k from its layer labels: the TGO discs' area divided
/// by the packing's area fraction (disc area over the bounding box) and by `length` (the
/// interface's length, oxide_top_length of the first frame). 0 when length <= 0.
double oxide_mean_thickness(const ResultsFile& results, std::size_t k, double length);

/// Time [s] spent at T >= onset [degC] between the first frame and frame k, from the frames'
/// temperatures (linear between frames: exact where the history's corners are frames). 0 when
/// the run has no temperature.
double exposure_time(const ResultsFile& results, std::size_t k, double onset);

/// The paper's reported values (docs/conventions.md, reference case 3) as JSON (Pa).
nlohmann::json paper_reported_values();

/// Builds report.json's content. IoError / InputError for unreadable inputs, a cycle point
/// outside the run's frames, or a probe that is not in the file.
nlohmann::json report_json(const ResultsFile& results, const ReportOptions& options);

/// report.md from the JSON of report_json (MPa in the tables).
std::string report_markdown(const nlohmann::json& report);

/// Writes both files atomically (the JSON refuses NaN; missing values are null with a note).
void write_report(const std::filesystem::path& json, const std::filesystem::path& markdown, const nlohmann::json& report);

}  // namespace tbc::post
