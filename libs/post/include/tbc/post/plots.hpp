// Time-history plots as PNG (OpenCV, headless): probe values against time with the cycle points
// A, B, C, D marked where the times cover them, and the temperature history.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "tbc/io/results_io.hpp"

namespace tbc::post {

/// A named time [s] such as a cycle point.
struct NamedTime {
  std::string name;
  double time = 0;
};
/// The cycle points of the reference cycle (conventions.md): A 300, B 18300, C 36300, D 36600 s.
std::vector<NamedTime> reference_cycle_points();
/// Parses "A=300,B=18300" (seconds). InputError naming `flag` and the bad item.
std::vector<NamedTime> parse_named_times(const std::string& text, const std::string& flag);

/// One line of a plot.
struct Series {
  std::string label;
  std::vector<double> x, y;
};
/// A line plot; x is time in seconds (shown in hours past 2 h).
struct LinePlot {
  std::string title, y_label;
  std::vector<Series> series;
  std::vector<NamedTime> markers;  ///< vertical dashed lines, drawn where inside the x range
  int width = 1000, height = 600;  ///< [px]
};
/// Draws the plot to `png` atomically.
void write_line_plot(const std::filesystem::path& png, const LinePlot& plot);

/// Probe histories of `field` (sxx, syy, sxy, von_mises, ux, uy, or any series the probes hold)
/// for the probes named (all when empty), stresses in MPa, displacements in um.
LinePlot probe_plot(const ResultsFile& results, const std::vector<std::string>& probes, const std::string& field,
                    const std::vector<NamedTime>& markers);
/// The temperature history from the frames' temperature; InputError if the run has none.
LinePlot temperature_plot(const ResultsFile& results, const std::vector<NamedTime>& markers);

}  // namespace tbc::post
