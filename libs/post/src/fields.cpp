// Named per-particle quantities: stored fields pass through, derived ones are computed here.
#include "tbc/post/fields.hpp"

#include <cmath>

#include "tbc/core/errors.hpp"

namespace tbc::post {

std::vector<std::string> known_fields() {
  return {"sxx", "syy", "sxy", "szz", "von_mises", "s1", "s2", "ux", "uy", "umag", "theta",
          "creep_exx", "creep_eyy", "creep_exy", "creep_ezz", "creep_eq"};
}

bool is_stress(const std::string& n) {
  return n == "sxx" || n == "syy" || n == "sxy" || n == "szz" || n == "von_mises" || n == "s1" || n == "s2" ||
         n.rfind("halo_", 0) == 0;
}

void principal(double sxx, double syy, double sxy, double& s1, double& s2) {
  const double c = 0.5 * (sxx + syy), r = std::hypot(0.5 * (sxx - syy), sxy);
  s1 = c + r;
  s2 = c - r;
}

FieldValues field(const ResultsFile& res, std::size_t k, const std::string& name) {
  FieldValues f;
  f.name = name;
  if (is_stress(name)) {
    f.unit = "Pa", f.display_unit = "MPa", f.display_scale = 1e-6;
  } else if (name == "ux" || name == "uy" || name == "umag") {
    f.unit = "m", f.display_unit = "um", f.display_scale = 1e6;
  } else if (name == "theta") {
    f.unit = f.display_unit = "rad";
  } else {
    f.unit = f.display_unit = "1";
  }
  f.signed_quantity = !(name == "von_mises" || name == "umag" || name == "creep_eq");
  if (name == "s1" || name == "s2") {
    const auto xx = res.read_field(k, "sxx"), yy = res.read_field(k, "syy"), xy = res.read_field(k, "sxy");
    f.values.resize(xx.size());
    for (std::size_t i = 0; i < xx.size(); ++i) {
      double a, b;
      principal(xx[i], yy[i], xy[i], a, b);
      f.values[i] = name == "s1" ? a : b;
    }
  } else if (name == "umag") {
    const auto x = res.read_field(k, "ux"), y = res.read_field(k, "uy");
    f.values.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) f.values[i] = std::hypot(x[i], y[i]);
  } else if (name == "szz" && !res.has_field(k, "szz")) {
    f.values.assign(res.particles().size(), 0.0);  // plane stress
  } else {
    f.values = res.read_field(k, name);  // IoError naming file, frame and field if absent
  }
  return f;
}

}  // namespace tbc::post
