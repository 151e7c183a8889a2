// Declaration of an output field of a results frame: its dataset name, SI unit and meaning, and
// whether it holds one value per particle or per bond. The lattice's own fields (displacements,
// Zhou stress, bond forces) are declared in libs/io (core_field_specs); an effect declares its own
// (Effect::output_fields) and fills them per frame. The results writer stores unit and description
// as attributes of each dataset (docs/formats.md, "Results file"), and post reads them from there.
#pragma once
#include <string>
#include <vector>

namespace tbc {

/// One output field, or a family of components sharing a stem, unit and description.
struct FieldSpec {
  enum class Site { kParticle, kBond };
  std::string name;         ///< dataset name ("sxx"), or the stem of the components ("creep_e")
  std::string unit;         ///< SI unit: "Pa", "m", "rad", "N", "N m", "1" (dimensionless)
  std::string description;  ///< in words, one line
  Site site = Site::kParticle;  ///< one value per particle (/frames/<k>/) or per bond (/frames/<k>/bonds/)
  /// Component suffixes: the datasets are name + c for each c ("creep_e" + "xx" = "creep_exx");
  /// empty: one dataset `name`.
  std::vector<std::string> components;
  bool required = false;      ///< every frame holds it (the lattice's core fields)
  bool non_negative = false;  ///< a magnitude (von Mises stress, equivalent strain): maps start at 0

  /// The dataset names this declaration stands for.
  std::vector<std::string> datasets() const {
    if (components.empty()) return {name};
    std::vector<std::string> d;
    for (const auto& c : components) d.push_back(name + c);
    return d;
  }
};

/// One declaration per dataset: components become fields of their own, named name + c, with the
/// description "<description> (<c>)".
inline std::vector<FieldSpec> expand_components(const std::vector<FieldSpec>& specs) {
  std::vector<FieldSpec> out;
  for (const FieldSpec& s : specs) {
    if (s.components.empty()) {
      out.push_back(s);
      continue;
    }
    for (const auto& c : s.components) {
      FieldSpec one = s;
      one.name = s.name + c;
      one.description = s.description + " (" + c + ")";
      one.components.clear();
      out.push_back(std::move(one));
    }
  }
  return out;
}

}  // namespace tbc
