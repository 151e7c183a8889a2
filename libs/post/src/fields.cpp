// Named per-particle quantities: stored fields pass through, derived ones are computed here.
#include "tbc/post/fields.hpp"

#include <cmath>

#include "tbc/core/errors.hpp"

namespace tbc::post {

std::vector<std::string> known_fields() {
  std::vector<std::string> names;
  for (const auto& f : core_field_specs())
    if (f.site == FieldSpec::Site::kParticle) names.push_back(f.name);
  for (const char* d : {"s1", "s2", "umag"}) names.push_back(d);
  return names;
}

bool is_stress(const std::string& n) {
  if (n == "s1" || n == "s2" || n.rfind("halo_", 0) == 0) return true;
  for (const auto& f : core_field_specs())
    if (f.name == n && f.site == FieldSpec::Site::kParticle) return f.unit == "Pa";
  return false;
}

void principal(double sxx, double syy, double sxy, double& s1, double& s2) {
  const double c = 0.5 * (sxx + syy), r = std::hypot(0.5 * (sxx - syy), sxy);
  s1 = c + r;
  s2 = c - r;
}

namespace {
/// The unit pictures use for SI unit `unit`: Pa in MPa, m in um, the rest as stored.
void set_display(FieldValues& f) {
  f.display_unit = f.unit.empty() ? "-" : f.unit, f.display_scale = 1;
  if (f.unit == "Pa") f.display_unit = "MPa", f.display_scale = 1e-6;
  else if (f.unit == "m") f.display_unit = "um", f.display_scale = 1e6;
}
}  // namespace

FieldValues field(const ResultsFile& res, std::size_t k, const std::string& name) {
  FieldValues f;
  f.name = name;
  // Derived quantities take the unit of what they are made of; stored ones their own, from the
  // file (ResultsFile::field_spec: the dataset's attributes, for older files the core table).
  const bool principal_stress = name == "s1" || name == "s2";
  const std::string source = principal_stress ? "sxx" : name == "umag" ? "ux" : name;
  if (name == "szz" && !res.has_field(k, "szz")) {
    f.unit = res.field_spec(k, "sxx").unit;  // plane stress: sigma_zz = 0
    f.signed_quantity = true;
  } else {
    const FieldSpec spec = res.field_spec(k, source);  // IoError naming file, frame and field if absent
    f.unit = spec.unit;
    f.signed_quantity = !(name == "umag" || (source == name && spec.non_negative));
  }
  set_display(f);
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
