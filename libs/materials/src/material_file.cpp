// Materials TOML reader: schema, unit conversion to SI, validation with file:line messages.
// Each property is a scalar or an inline table { T = [degC...], value = [...] }; a value `nan`
// is a blank of the paper's tables ("no data at this temperature", never zero) and is dropped.
// All problems are collected and reported together.
#include "tbc/materials/material_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include <toml++/toml.h>

#include "tbc/core/errors.hpp"
#include "tbc/core/format.hpp"
#include "tbc/core/suggest.hpp"

namespace tbc {
namespace {

const std::vector<std::string> kTopKeys = {"units", "description", "layers", "interfaces"};
const std::vector<std::string> kLayerKeys = {"label", "description", "E", "nu", "alpha",
                                             "norton_B", "norton_n", "creep_onset", "fracture"};
const std::vector<std::string> kFractureKeys = {"K_Ic", "K_IIc", "G_Ic", "G_IIc", "tensile_strength", "shear_strength", "sources"};
const std::vector<std::string> kInterfaceNames = {"BC_TGO", "TGO_TC"};
const std::vector<std::string> kTableKeys = {"T", "value"};
const std::vector<std::string> kLayerNames = {"BC", "TGO", "TC"};  // labels 1, 2, 3

/// "file:line" (or "file" when the line is unknown); a stream, since GCC 12 warns falsely
/// (-Wrestrict) on `":" + std::to_string(n)`.
std::string location(const std::string& file, std::uint32_t line) {
  std::ostringstream s;
  s << file;
  if (line > 0) s << ':' << line;
  return s.str();
}

/// Collects messages "file:line: text".
struct Problems {
  std::string file;
  std::vector<std::string> lines;
  void add(const toml::node* where, const std::string& text) {
    lines.push_back(location(file, where ? where->source().begin.line : 0) + ": " + text);
  }
  void add_at(const toml::source_region& r, const std::string& text) {
    lines.push_back(location(file, r.begin.line) + ": " + text);
  }
};

/// Unit system of the file and what a property's numbers mean in it.
struct UnitInfo {
  bool paper = false;
  std::string unit(Property p) const {
    switch (p) {
      case Property::kE: return paper ? "GPa" : "Pa";
      case Property::kNu: return "-";
      case Property::kAlpha: return paper ? "1e-6/degC" : "1/K";
      case Property::kNortonB: return paper ? "s^-1 MPa^-n" : "s^-1 Pa^-n";
      case Property::kNortonN: return "-";
    }
    return "";
  }
  /// Factor to SI (for B, the MPa->Pa part depends on n and is applied later).
  double factor(Property p) const {
    if (!paper) return 1.0;
    if (p == Property::kE) return 1e9;
    if (p == Property::kAlpha) return 1e-6;
    return 1.0;
  }
};

/// A number from a node (integer or float); nullopt if it is neither.
std::optional<double> number_of(const toml::node& n) {
  if (auto v = n.as_floating_point()) return v->get();
  if (auto v = n.as_integer()) return double(v->get());
  return std::nullopt;
}

/// Checks a property value in file units; returns the message tail or "" when fine.
std::string check_value(Property p, double v, const UnitInfo& u) {
  const std::string unit = " (" + u.unit(p) + ")";
  if (!std::isfinite(v)) return "must be a finite number" + unit;
  // The rule is property_value_problem's (SI), shared with the scene's [materials]; the bounds
  // are restated in the file's units where they differ.
  const std::string problem = property_value_problem(p, v * u.factor(p));
  if (problem.empty()) return "";
  if (p == Property::kAlpha)
    return u.paper ? "must be in (-1000, 1000)" + unit
                   : "must be in (-1e-3, 1e-3)" + unit + "; for values in 1e-6/degC set units = \"paper\"";
  return problem + unit;
}

/// Reads one property (scalar or { T, value }) into `out` (file units); false on a problem.
bool read_property(const toml::node& node, Property p, const std::string& layer, const UnitInfo& u,
                   Problems& probs, PiecewiseLinear& out) {
  const std::string key = std::string("[layers.") + layer + "] " + property_key(p);
  if (auto x = number_of(node)) {
    const std::string why = check_value(p, *x, u);
    if (!why.empty()) {
      probs.add(&node, key + " = " + format_number(*x, 10) + ": " + why);
      return false;
    }
    out = PiecewiseLinear(*x);
    return true;
  }
  const toml::table* t = node.as_table();
  if (!t) {
    probs.add(&node, key + ": expected a number or a table { T = [degC, ...], value = [...] } (" + u.unit(p) + ")");
    return false;
  }
  bool ok = true;
  for (const auto& [k, v] : *t)
    if (std::find(kTableKeys.begin(), kTableKeys.end(), std::string(k.str())) == kTableKeys.end()) {
      probs.add(&v, key + ": unknown key '" + std::string(k.str()) + "'" + did_you_mean(k.str(), kTableKeys) +
                        "; valid keys: " + join_names(kTableKeys));
      ok = false;
    }
  const toml::array* ts = (*t)["T"].as_array();
  const toml::array* vs = (*t)["value"].as_array();
  if (!ts || !vs) {
    probs.add(&node, key + ": a table needs arrays T (degC) and value (" + u.unit(p) + ")");
    return false;
  }
  if (ts->size() != vs->size()) {
    probs.add(&node, key + ": T has " + std::to_string(ts->size()) + " entries but value has " +
                         std::to_string(vs->size()));
    return false;
  }
  std::vector<double> temps, vals;
  std::string t_text;
  for (std::size_t i = 0; i < ts->size(); ++i) {
    const auto T = number_of(*ts->get(i));
    const auto v = number_of(*vs->get(i));
    std::string idx = "[";
    idx += std::to_string(i) + "]";
    if (!T || !std::isfinite(*T) || *T < -273.15) {
      probs.add(ts->get(i), key + ".T" + idx + ": expected a temperature >= -273.15 (degC)");
      ok = false;
      continue;
    }
    t_text += (t_text.empty() ? "" : ", ") + format_number(*T, 10);
    if (!v) {
      probs.add(vs->get(i), key + ".value" + idx + ": expected a number or nan for \"no data\" (" + u.unit(p) + ")");
      ok = false;
      continue;
    }
    if (std::isnan(*v)) continue;  // a blank of the paper's table: no data here, never zero
    const std::string why = check_value(p, *v, u);
    if (!why.empty()) {
      probs.add(vs->get(i), key + ".value" + idx + " = " + format_number(*v, 10) + ": " + why);
      ok = false;
      continue;
    }
    temps.push_back(*T);
    vals.push_back(*v);
  }
  for (std::size_t i = 1; ok && i < ts->size(); ++i) {
    const auto a = number_of(*ts->get(i - 1)), b = number_of(*ts->get(i));
    if (a && b && !(*b > *a)) {
      probs.add(ts, key + ".T = [" + t_text + "]: temperatures must be strictly increasing (degC)");
      ok = false;
    }
  }
  if (ok && temps.empty()) {
    probs.add(&node, key + ": no data (every value is nan)");
    ok = false;
  }
  if (ok) out = PiecewiseLinear(std::move(temps), std::move(vals));
  return ok;
}

/// Scales a table's values by `f` (file units -> SI).
PiecewiseLinear scaled(const PiecewiseLinear& t, double f) {
  std::vector<double> v = t.values();
  for (double& x : v) x *= f;
  return t.is_constant() ? PiecewiseLinear(v[0]) : PiecewiseLinear(t.temperatures(), std::move(v));
}

/// B in s^-1 MPa^-n -> s^-1 Pa^-n at each of its points, with n(T) at that point:
/// B sigma_MPa^n = B (1e-6 sigma_Pa)^n = (B 1e-6^n) sigma_Pa^n.
PiecewiseLinear norton_B_to_si(const PiecewiseLinear& B, const PiecewiseLinear& n) {
  std::vector<double> v = B.values();
  if (B.is_constant()) {
    if (!n.is_constant())
      // A constant B with a tabulated n: tabulate B on n's temperatures so the conversion is exact there.
      {
        std::vector<double> out;
        for (double T : n.temperatures()) out.push_back(v[0] * std::pow(1e-6, n(T)));
        return PiecewiseLinear(n.temperatures(), std::move(out));
      }
    return PiecewiseLinear(v[0] * std::pow(1e-6, n(0.0)));
  }
  for (std::size_t i = 0; i < v.size(); ++i) v[i] *= std::pow(1e-6, n(B.temperatures()[i]));
  return PiecewiseLinear(B.temperatures(), std::move(v));
}

/// Reads a fracture table ([layers.X.fracture] or [interfaces.Y]): numbers > 0 in file units
/// (strengths MPa and K MPa m^0.5 with units = "paper", Pa and Pa m^0.5 with "si"; G in J/m^2 in
/// both), and a `sources` table with a string for every value given (and only for those).
bool read_fracture(const toml::node& node, const std::string& where, const UnitInfo& u, Problems& probs, FractureData& out) {
  const toml::table* t = node.as_table();
  if (!t) {
    probs.add(&node, where + ": expected a table of fracture data (" + join_names(kFractureKeys) + ")");
    return false;
  }
  bool ok = true;
  for (const auto& [k, v] : *t)
    if (std::find(kFractureKeys.begin(), kFractureKeys.end(), std::string(k.str())) == kFractureKeys.end()) {
      probs.add(&v, where + " unknown key '" + std::string(k.str()) + "'" + did_you_mean(k.str(), kFractureKeys) +
                        "; valid keys: " + join_names(kFractureKeys));
      ok = false;
    }
  const std::string k_unit = u.paper ? "MPa m^0.5" : "Pa m^0.5", s_unit = u.paper ? "MPa" : "Pa";
  const double k_factor = u.paper ? 1e6 : 1.0;
  const struct {
    const char* key;
    double* value;
    double factor;
    std::string unit;
  } fields[] = {{"K_Ic", &out.K_Ic, k_factor, k_unit},
                {"K_IIc", &out.K_IIc, k_factor, k_unit},
                {"G_Ic", &out.G_Ic, 1.0, "J/m^2"},
                {"G_IIc", &out.G_IIc, 1.0, "J/m^2"},
                {"tensile_strength", &out.tensile_strength, k_factor, s_unit},
                {"shear_strength", &out.shear_strength, k_factor, s_unit}};
  const toml::table* src = (*t)["sources"].as_table();
  if (t->contains("sources") && !src) {
    probs.add(t->get("sources"), where + " sources: expected a table key = \"where the value comes from\"");
    ok = false;
  }
  for (const auto& f : fields) {
    const toml::node* n = t->get(f.key);
    if (!n) continue;
    const auto x = number_of(*n);
    if (!x || !std::isfinite(*x) || !(*x > 0)) {
      probs.add(n, where + " " + f.key + ": expected a number > 0 (" + f.unit + ")");
      ok = false;
      continue;
    }
    *f.value = *x * f.factor;
    const auto text = src && src->get(f.key) ? src->get(f.key)->value<std::string>() : std::nullopt;
    if (!text || text->empty()) {
      probs.add(n, where + " " + f.key + ": no source; give sources." + f.key + " = \"where the value comes from\" (or the assumption and its basis)");
      ok = false;
      continue;
    }
    out.sources[f.key] = *text;
  }
  if (src)
    for (const auto& [k, v] : *src)
      if (!t->contains(k.str())) {
        probs.add(&v, where + " sources." + std::string(k.str()) + ": a source for a value that is not given" +
                          did_you_mean(k.str(), kFractureKeys));
        ok = false;
      }
  return ok;
}

}  // namespace

// ---
MaterialSet parse_material_set(std::string_view text, const std::string& source_name) {
  Problems probs{source_name, {}};
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    probs.add_at(e.source(), std::string("not valid TOML: ") + std::string(e.description()));
    throw InputError(probs.lines.front());
  }
  for (const auto& [k, v] : root)
    if (std::find(kTopKeys.begin(), kTopKeys.end(), std::string(k.str())) == kTopKeys.end())
      probs.add(&v, "unknown key '" + std::string(k.str()) + "'" + did_you_mean(k.str(), kTopKeys) +
                        "; valid keys: " + join_names(kTopKeys));
  UnitInfo u;
  if (const auto* un = root.get("units")) {
    const auto s = un->value<std::string>();
    if (s == "paper") u.paper = true;
    else if (s != "si")
      probs.add(un, "units = " + (s ? "\"" + *s + "\"" : std::string("(not a string)")) +
                        ": expected \"si\" (Pa, 1/K, s^-1 Pa^-n) or \"paper\" (GPa, 1e-6/degC, s^-1 MPa^-n)");
  } else {
    probs.add(nullptr, "units: missing; expected units = \"si\" (Pa, 1/K, s^-1 Pa^-n) or \"paper\" (GPa, 1e-6/degC, s^-1 MPa^-n)");
  }
  MaterialSet set;
  set.source = source_name;
  const toml::table* layers = root["layers"].as_table();
  if (!layers || layers->empty()) probs.add(root.get("layers"), "[layers]: missing or empty; expected [layers.BC], [layers.TGO], [layers.TC]");
  if (layers) {
    for (const auto& [name_key, node] : *layers) {
      const std::string name(name_key.str());
      const auto pos = std::find(kLayerNames.begin(), kLayerNames.end(), name);
      if (pos == kLayerNames.end()) {
        probs.add(&node, "unknown layer [layers." + name + "]" + did_you_mean(name, kLayerNames) +
                             "; known layers: " + join_names(kLayerNames));
        continue;
      }
      const int expected_label = int(pos - kLayerNames.begin()) + 1;
      const toml::table* lt = node.as_table();
      if (!lt) {
        probs.add(&node, "[layers." + name + "]: expected a table");
        continue;
      }
      bool ok = true;
      for (const auto& [k, v] : *lt)
        if (std::find(kLayerKeys.begin(), kLayerKeys.end(), std::string(k.str())) == kLayerKeys.end()) {
          probs.add(&v, "[layers." + name + "] unknown key '" + std::string(k.str()) + "'" +
                            did_you_mean(k.str(), kLayerKeys) + "; valid keys: " + join_names(kLayerKeys));
          ok = false;
        }
      int label = expected_label;
      if (const auto* ln = lt->get("label")) {
        const auto l = ln->value<std::int64_t>();
        if (!l || *l != expected_label) {
          probs.add(ln, "[layers." + name + "] label = " + (l ? std::to_string(*l) : std::string("?")) +
                            ": must be " + std::to_string(expected_label) + " for " + name + " (1 BC, 2 TGO, 3 TC)");
          ok = false;
        }
      }
      std::array<PiecewiseLinear, kPropertyCount> raw;
      for (int i = 0; i < kPropertyCount; ++i) {
        const Property p = Property(i);
        const toml::node* pn = lt->get(property_key(p));
        if (!pn) {
          if (i < 3) {
            probs.add(&node, "[layers." + name + "] " + property_key(p) + ": missing (" + u.unit(p) + ")");
            ok = false;
          }
          continue;
        }
        ok = read_property(*pn, p, name, u, probs, raw[i]) && ok;
      }
      const bool has_B = lt->contains("norton_B"), has_n = lt->contains("norton_n");
      if (has_B != has_n) {
        probs.add(&node, "[layers." + name + "] " + (has_B ? "norton_n" : "norton_B") +
                             ": missing; give norton_B and norton_n together, or neither (no creep)");
        ok = false;
      }
      double onset = 0.0;
      if (const auto* on = lt->get("creep_onset")) {
        const auto x = number_of(*on);
        if (!x || !std::isfinite(*x) || *x < -273.15) {
          probs.add(on, "[layers." + name + "] creep_onset: expected a temperature >= -273.15 (degC)");
          ok = false;
        } else {
          onset = *x;
        }
        if (!has_B) {
          probs.add(on, "[layers." + name + "] creep_onset: given without norton_B and norton_n");
          ok = false;
        }
      } else if (has_B) {
        probs.add(&node, "[layers." + name + "] creep_onset: missing (degC); creep data need an onset temperature");
        ok = false;
      }
      if (!ok) continue;
      PiecewiseLinear B, n;
      if (has_B) {
        n = raw[4];
        B = u.paper ? norton_B_to_si(raw[3], n) : raw[3];
      }
      FractureData fracture;
      if (const auto* fn = lt->get("fracture"))
        if (!read_fracture(*fn, "[layers." + name + ".fracture]", u, probs, fracture)) continue;
      MaterialTable table(name, label, scaled(raw[0], u.factor(Property::kE)), raw[1],
                          scaled(raw[2], u.factor(Property::kAlpha)), std::move(B), std::move(n), onset);
      table.set_fracture(std::move(fracture));
      set.add(std::move(table));
    }
  }
  if (const toml::node* in = root.get("interfaces")) {
    if (const toml::table* it = in->as_table()) {
      for (const auto& [name_key, node] : *it) {
        const std::string name(name_key.str());
        if (std::find(kInterfaceNames.begin(), kInterfaceNames.end(), name) == kInterfaceNames.end()) {
          probs.add(&node, "unknown interface [interfaces." + name + "]" + did_you_mean(name, kInterfaceNames) +
                               "; known interfaces: " + join_names(kInterfaceNames));
          continue;
        }
        FractureData f;
        if (read_fracture(node, "[interfaces." + name + "]", u, probs, f)) set.interfaces[name] = std::move(f);
      }
    } else {
      probs.add(in, "interfaces: expected tables [interfaces.BC_TGO], [interfaces.TGO_TC]");
    }
  }
  if (!probs.lines.empty()) throw InputError(join_names(probs.lines, "\n"));
  return set;
}

// ---
MaterialSet read_material_set(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path.string() + ": cannot open the materials file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw IoError(path.string() + ": cannot read the materials file");
  return parse_material_set(ss.str(), path.string());
}

}  // namespace tbc
