// Pareto plot of an accuracy study (issue 8): error against wall time, log-log, one marker shape per
// route and one colour per case, the accuracy classes (10 %, 2 %, 0.5 %) as dashed lines and the
// Pareto front of the main case as a step line. Reads the study's runs.csv
// (pipelines/studies/accuracy/gather.sh). OpenCV drawing, headless.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace tbc::post {

/// One run of the study.
struct ParetoPoint {
  std::string case_name;  ///< the CSV's `case` (empty when the CSV has no such column)
  std::string route;      ///< the CSV's `route`
  std::string name;       ///< the CSV's `name`, else "row K"
  double seconds = 0;     ///< wall time [s] (> 0)
  double error = 0;       ///< relative error (> 0)
  std::string label;      ///< short label drawn beside front points: "<particles>, <tolerance>" where the CSV has them
};

/// The plottable rows of a CSV and what was left out.
struct ParetoData {
  std::vector<ParetoPoint> points;
  std::vector<std::string> left_out;  ///< one line per row left out (error or seconds empty, 0, or not finite)
};

/// Reads a CSV with a header holding at least `route`, `seconds` and `error` (`case`, `name`,
/// `particles` and `tolerance` (the label: "4k, 1e-2") used where present; other columns ignored; no quoted fields). Rows whose error or seconds is empty,
/// zero or negative (the reference run: error 0) are left out and listed. InputError naming the file
/// and line for a missing column, a row with the wrong number of fields, a non-number, or no
/// plottable row.
ParetoData read_pareto_csv(const std::filesystem::path& csv);

/// Indices of the non-dominated points (no other point at most as slow and at most as wrong, one of
/// them strictly), in increasing seconds.
std::vector<std::size_t> pareto_front(const std::vector<ParetoPoint>& points);

/// Decade ticks 10^k covering [lo, hi] (lo, hi > 0): the exponents k, at least two.
std::vector<int> decade_ticks(double lo, double hi);

struct ParetoPlot {
  std::string title = "error against wall time";
  std::string x_label = "wall time [s]";
  std::string y_label = "error";
  std::vector<double> classes = {0.10, 0.02, 0.005};  ///< horizontal dashed lines, labelled in percent
  std::string front_case;  ///< case whose Pareto front is drawn; empty: the first point's case
  int width = 1100, height = 750;  ///< [px]
};

/// Draws the plot to `png` atomically (PNG). InputError when `points` is empty.
void write_pareto_plot(const std::filesystem::path& png, const std::vector<ParetoPoint>& points, const ParetoPlot& plot);

}  // namespace tbc::post
