// Per-particle quantities a user can ask for by name, from the stored fields of a results frame:
// the stored ones (the lattice's core fields and whatever the run's effects wrote: creep_*, ...)
// and derived ones (s1, s2 principal stresses, szz = 0 in plane stress, umag = |u|). Units come
// from the file (each dataset's `unit`); Pa are shown in MPa, m in um.
#pragma once
#include <string>
#include <vector>

#include "tbc/io/results_io.hpp"

namespace tbc::post {

/// A named per-particle quantity of one frame, with its SI unit and the unit pictures use.
struct FieldValues {
  std::string name;
  std::vector<double> values;  ///< SI (Pa, m, rad, 1)
  std::string unit;            ///< SI unit of `values`
  std::string display_unit;    ///< "MPa", "um", "rad", "1"
  double display_scale = 1;    ///< display value = value * display_scale
  bool signed_quantity = true; ///< false for von Mises, |u|: colour maps start at 0
};

/// The core names field() accepts (the lattice's fields and the derived ones), for messages;
/// a file's effect fields come on top.
std::vector<std::string> known_fields();
/// True when `name` is a stress component or stress measure (Pa).
bool is_stress(const std::string& name);

/// Evaluates `name` at frame k: a stored field or a derived one. IoError naming the file, frame
/// and field (and the fields the frame holds) when it cannot be had.
FieldValues field(const ResultsFile& results, std::size_t k, const std::string& name);

/// Principal stresses of the in-plane tensor (s1 >= s2) [Pa].
void principal(double sxx, double syy, double sxy, double& s1, double& s2);

}  // namespace tbc::post
