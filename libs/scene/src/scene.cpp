// Parsing the TOML scene with toml++: every table lists its valid keys; an unknown key names the
// closest valid one. Errors carry file:line, the key path, the bad value and what was expected.
#include "tbc/scene/scene.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <cmath>
#include <sstream>
#include <toml++/toml.h>

#include "tbc/core/errors.hpp"
#include "tbc/core/log.hpp"
#include "tbc/core/suggest.hpp"
#include "tbc/materials/material_table.hpp"

namespace tbc {

namespace {
/// '; did you mean "X"?' (the scene's messages quote as TOML does) when tbc::closest_match finds X.
std::string suggestion(const std::string& word, const std::vector<std::string>& valid) {
  const std::string near = closest_match(word, valid);
  return near.empty() ? std::string() : "; did you mean \"" + near + "\"?";
}
}  // namespace

double TimeFunction::operator()(double t, double end_time) const {
  if (kind == "constant") return 1.0;
  if (kind == "ramp") return end_time > 0 ? t / end_time : 1.0;
  if (kind == "sine") return std::sin(2.0 * 3.14159265358979323846 * t / period);
  // table
  if (t <= times.front()) return values.front();
  if (t >= times.back()) return values.back();
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const std::size_t k = std::size_t(it - times.begin());
  const double a = (t - times[k - 1]) / (times[k] - times[k - 1]);
  return values[k - 1] + a * (values[k] - values[k - 1]);
}

namespace {

struct Ctx {
  std::string file;
  std::string where(const toml::node& n) const {
    return file + ":" + std::to_string(n.source().begin.line);
  }
  [[noreturn]] void fail(const toml::node& n, const std::string& path, const std::string& msg) const {
    throw InputError(where(n) + ": " + path + ": " + msg);
  }
  // Every key a table may hold and the kind of TOML node it must be: one check of node type for
  // every key of every table of the scene, before any value is read, so that a key of the wrong
  // kind ([load] for [[load]], effects = "name", temperature = 500) is an error naming the key
  // and the expected form, never a key silently skipped.
  enum class Kind { kNumber, kString, kBool, kNumbers, kTable, kTableOfTables, kArrayOfTables };
  struct Key {
    const char* name;
    Kind kind;
  };
  static std::string header(const std::string& path, const std::string& key) {
    // "[materials.BC] " + "E" -> "materials.BC.E"; "" + "load" -> "load"
    std::string p = path;
    while (!p.empty() && (p.back() == ' ' || p.back() == ']')) p.pop_back();
    while (!p.empty() && p.front() == '[') p.erase(p.begin());
    return p.empty() ? key : p + "." + key;
  }
  static std::string expected_form(Kind kind, const std::string& path, const std::string& key) {
    const std::string h = header(path, key);
    switch (kind) {
      case Kind::kNumber: return "a number (" + key + " = 1.5)";
      case Kind::kString: return "a string (" + key + " = \"...\")";
      case Kind::kBool: return "true or false";
      case Kind::kNumbers: return "an array of numbers (" + key + " = [0.5, 1.0])";
      case Kind::kTable: return "a table: a [" + h + "] header with its keys on the lines below";
      case Kind::kTableOfTables: return "a table of tables: one [" + h + ".NAME] header per entry";
      case Kind::kArrayOfTables: return "an array of tables: one [[" + h + "]] header per entry";
    }
    return "";
  }
  static std::string found(const toml::node& n) {
    if (n.is_table()) return "a table ([...] header)";
    if (n.is_array()) {
      const toml::array& a = *n.as_array();
      if (!a.empty() && a.is_array_of_tables()) return "an array of tables";
      return "an array";
    }
    if (n.is_string()) return "a string";
    if (n.is_integer() || n.is_floating_point()) return "a number";
    if (n.is_boolean()) return "a boolean";
    return "a date or time";
  }
  static bool is_kind(const toml::node& n, Kind kind) {
    switch (kind) {
      case Kind::kNumber: return n.is_integer() || n.is_floating_point();
      case Kind::kString: return n.is_string();
      case Kind::kBool: return n.is_boolean();
      case Kind::kNumbers: {
        const toml::array* a = n.as_array();
        if (!a) return false;
        for (const auto& e : *a)
          if (!e.is_integer() && !e.is_floating_point()) return false;
        return true;
      }
      case Kind::kTable: return n.is_table();
      case Kind::kTableOfTables: {
        const toml::table* t = n.as_table();
        if (!t) return false;
        for (const auto& [k, v] : *t)
          if (!v.is_table()) return false;
        return true;
      }
      case Kind::kArrayOfTables: {
        const toml::array* a = n.as_array();
        return a && (a->empty() || a->is_array_of_tables());
      }
    }
    return false;
  }
  void check_keys(const toml::table& t, const std::string& path, const std::vector<Key>& schema) const {
    std::vector<std::string> valid;
    for (const Key& k : schema) valid.push_back(k.name);
    for (const auto& [k, v] : t) {
      const std::string key(k.str());
      const auto it = std::find_if(schema.begin(), schema.end(), [&](const Key& s) { return key == s.name; });
      if (it != schema.end()) {
        if (!is_kind(v, it->kind)) {
          std::string what = found(v);
          if (it->kind == Kind::kTableOfTables && v.is_table()) {
            for (const auto& [k2, v2] : *v.as_table())
              if (!v2.is_table()) {
                what = "a table whose " + std::string(k2.str()) + " is " + found(v2);
                break;
              }
          }
          if (it->kind == Kind::kNumbers && v.is_array()) what = "an array that holds other than numbers";
          fail(v, path + key, "expected " + expected_form(it->kind, path, key) + ", found " + what);
        }
        continue;
      }
      std::string msg = "unknown key";
      msg += suggestion(key, valid);
      std::string list;
      for (const auto& s : valid) list += (list.empty() ? "" : ", ") + s;
      throw InputError(where(v) + ": " + path + key + ": " + msg + " (valid: " + list + ")");
    }
  }
  double number(const toml::table& t, const std::string& path, const char* key, bool positive) const {
    const toml::node* n = t.get(key);
    auto v = n->value<double>();
    if (!v) fail(*n, path + key, "expected a number");
    if (!std::isfinite(*v) || (positive && !(*v > 0))) {
      std::ostringstream os;
      os << "= " << *v << ": must be " << (positive ? "> 0" : "finite");
      fail(*n, path + key, os.str());
    }
    return *v;
  }
  std::optional<double> opt_number(const toml::table& t, const std::string& path, const char* key, bool positive) const {
    if (!t.contains(key)) return std::nullopt;
    return number(t, path, key, positive);
  }
  std::string string(const toml::table& t, const std::string& path, const char* key,
                     const std::vector<std::string>& allowed = {}) const {
    const toml::node* n = t.get(key);
    auto v = n->value<std::string>();
    if (!v) fail(*n, path + key, "expected a string");
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), *v) == allowed.end()) {
      std::string list;
      for (const auto& s : allowed) list += (list.empty() ? "" : ", ") + s;
      std::string msg = "\"" + *v + "\" is not one of " + list;
      msg += suggestion(*v, allowed);
      fail(*n, path + key, msg);
    }
    return *v;
  }
  // A count: a whole number from 1 to 1e15 (an int64 holds it exactly; no wrap-around).
  std::int64_t whole(const toml::table& t, const std::string& path, const char* key, const char* unit) const {
    const toml::node* n = t.get(key);
    auto v = n->value<double>();
    if (!v) fail(*n, path + key, "expected a number");
    if (!(*v >= 1) || *v != std::floor(*v) || *v > 1e15) {
      std::ostringstream os;
      os << "expected a whole number >= 1 of " << unit << " (at most 1e15), found " << *v;
      fail(*n, path + key, os.str());
    }
    return std::int64_t(*v);
  }
  // A file the scene names, relative to the scene's folder: a non-empty string.
  std::filesystem::path file_path(const toml::table& t, const char* key, const std::filesystem::path& dir, const char* what) const {
    const std::string v = string(t, "", key);
    if (v.empty()) fail(*t.get(key), key, std::string("empty; expected the path of ") + what + " (relative to the scene's folder)");
    return dir / v;
  }
  bool boolean(const toml::table& t, const std::string& path, const char* key) const {
    const toml::node* n = t.get(key);
    auto v = n->value<bool>();
    if (!v) fail(*n, path + key, "expected true or false");
    return *v;
  }
  std::vector<double> numbers(const toml::table& t, const std::string& path, const char* key) const {
    const toml::node* n = t.get(key);
    const toml::array* a = n->as_array();
    if (!a) fail(*n, path + key, "expected an array of numbers");
    std::vector<double> out;
    for (const auto& e : *a) {
      auto v = e.value<double>();
      if (!v || !std::isfinite(*v)) fail(e, path + key, "expected an array of numbers");
      out.push_back(*v);
    }
    return out;
  }
};

std::uint8_t layer_of(const Ctx& c, const toml::node& n, const std::string& name) {
  if (name == "BC") return kBondCoat;
  if (name == "TGO") return kOxide;
  if (name == "TC") return kTopCoat;
  std::string msg = "unknown layer";
  msg += suggestion(name, {"BC", "TGO", "TC"});
  c.fail(n, "[materials] " + name, msg + " (valid: BC, TGO, TC)");
}

std::uint8_t probe_layer(const Ctx& c, const toml::node& n, const std::string& name) {
  if (name == "BC") return kBondCoat;
  if (name == "TGO") return kOxide;
  if (name == "TC") return kTopCoat;
  std::string msg = "\"" + name + "\": unknown layer";
  msg += suggestion(name, {"BC", "TGO", "TC"});
  c.fail(n, "[[probe]] layer", msg + " (valid: BC, TGO, TC)");
}

}  // namespace

Scene read_scene(const std::filesystem::path& path) {
  using Kind = Ctx::Kind;
  Ctx c{path.string()};
  toml::table root;
  try {
    root = toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    if (!std::filesystem::exists(path)) throw IoError(path.string() + ": cannot open the scene file");
    throw InputError(path.string() + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  Scene s;
  s.file = path;
  const auto dir = path.parent_path();
  c.check_keys(root, "", {{"packing", Kind::kString}, {"calibration", Kind::kString}, {"thickness", Kind::kNumber}, {"plane", Kind::kString}, {"stress_volume", Kind::kString},
                          {"materials", Kind::kTableOfTables}, {"bc", Kind::kArrayOfTables}, {"load", Kind::kArrayOfTables}, {"time", Kind::kTable}, {"solver", Kind::kTable},
                          {"output", Kind::kTable}, {"checkpoint", Kind::kTable}, {"probe", Kind::kArrayOfTables}, {"effects", Kind::kTableOfTables},
                          {"temperature", Kind::kTable}, {"material_tables", Kind::kString}});
  {
    std::ifstream in(path, std::ios::binary);
    s.text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  s.has_effects = root["effects"].is_table();
  if (root.contains("material_tables")) s.material_tables = c.file_path(root, "material_tables", dir, "the material tables (.toml)");
  if (const toml::table* t = root["temperature"].as_table()) {
    const std::string p = "[temperature] ";
    c.check_keys(*t, p, {{"preset", Kind::kString}, {"constant", Kind::kNumber}, {"times", Kind::kNumbers}, {"values", Kind::kNumbers}, {"cycles", Kind::kNumber}});
    if (t->contains("cycles")) {  // the preset or the table repeated (docs/thermal_cycles.md)
      const double v = c.number(*t, p, "cycles", true);
      if (v != std::floor(v) || v > 1e6) c.fail(*t->get("cycles"), p + "cycles", "expected a whole number >= 1 of cycles");
      if (t->contains("constant")) c.fail(*t->get("cycles"), p + "cycles", "cycles repeats a preset or a table (times, values), not a constant");
      s.temperature.cycles = int(v);
    }
    if (t->contains("preset")) {
      s.temperature.kind = "preset";
      s.temperature.preset = c.string(*t, p, "preset", {"reference_cycle"});
    } else if (t->contains("constant")) {
      s.temperature.kind = "constant";
      s.temperature.constant = c.number(*t, p, "constant", false);
    } else if (t->contains("times") || t->contains("values")) {
      s.temperature.kind = "table";
      if (!t->contains("times") || !t->contains("values")) c.fail(*t, p, "a table needs times [s] and values [degC]");
      s.temperature.times = c.numbers(*t, p, "times");
      s.temperature.values = c.numbers(*t, p, "values");
      if (s.temperature.times.size() != s.temperature.values.size() || s.temperature.times.empty())
        c.fail(*t, p, "times and values must be as many, at least one");
      if (s.temperature.cycles > 1 && (s.temperature.values.size() < 2 || s.temperature.values.front() != s.temperature.values.back()))
        c.fail(*t->get("cycles"), p + "cycles",
               "a repeated table needs at least two points and must end at its starting temperature (values[0] = values[last])");
    } else {
      c.fail(*t, p, "give preset = \"reference_cycle\", constant = T [degC], or times and values");
    }
  }
  if (s.has_effects && s.material_tables.empty())
    c.fail(*root["effects"].as_table(), "[effects]", "effects need a top-level material_tables = \"file.toml\" (temperature-dependent tables, e.g. data/materials/tbc_paper.toml)");
  if (!root.contains("packing")) throw InputError(c.file + ": packing: missing (the packing file to simulate)");
  s.packing = c.file_path(root, "packing", dir, "the packing file (.h5) pack wrote");
  if (root.contains("calibration")) s.calibration = c.file_path(root, "calibration", dir, "the calibration (.json) simulate --calibrate wrote");
  if (root.contains("thickness")) s.thickness = c.number(root, "", "thickness", true);
  if (root.contains("plane")) s.plane_strain = c.string(root, "", "plane", {"stress", "strain"}) == "strain";
  if (root.contains("stress_volume")) {
    const std::string v = c.string(root, "", "stress_volume", {"laguerre", "laguerre_load_centres", "packing_fraction"});
    s.cells_end_at_load_centres = v == "laguerre_load_centres";
    s.particle_volume = particle_volume_from_name(s.cells_end_at_load_centres ? "laguerre" : v);
  }
  if (const toml::table* m = root["materials"].as_table()) {
    for (const auto& [k, v] : *m) {
      const std::string name(k.str());
      const std::string p = "[materials." + name + "] ";
      const toml::table* t = v.as_table();
      if (!t) c.fail(v, p, "expected a table");
      c.check_keys(*t, p, {{"E", Kind::kNumber}, {"nu", Kind::kNumber}, {"E_mu", Kind::kNumber}, {"r_mu", Kind::kNumber}, {"density", Kind::kNumber}});
      SceneMaterial mat;
      // E and nu under the one rule of the material tables (property_value_problem).
      for (const auto& [key, prop] : {std::pair{"E", Property::kE}, std::pair{"nu", Property::kNu}}) {
        if (!t->contains(key)) continue;
        const double v = c.number(*t, p, key, false);
        const std::string problem = property_value_problem(prop, v);
        if (!problem.empty()) {
          std::ostringstream os;
          os << "= " << v << ": " << problem;
          c.fail(*t->get(key), p + key, os.str());
        }
        (prop == Property::kE ? mat.E : mat.nu) = v;
      }
      mat.E_mu = c.opt_number(*t, p, "E_mu", true);
      mat.r_mu = c.opt_number(*t, p, "r_mu", true);
      if (t->contains("density")) mat.density = c.number(*t, p, "density", true);
      const bool macro = mat.E && mat.nu, micro = mat.E_mu && mat.r_mu;
      if (macro == micro) c.fail(v, p, "give either E and nu (with a calibration) or E_mu and r_mu");
      if (macro && s.calibration.empty()) c.fail(v, p, "E and nu need a top-level calibration = \"file.json\"");
      s.materials[layer_of(c, v, name)] = mat;
    }
  } else {
    throw InputError(c.file + ": [materials]: missing (one table per layer: BC, TGO, TC)");
  }
  if (const toml::array* bcs = root["bc"].as_array()) {
    for (const auto& e : *bcs) {
      const toml::table* t = e.as_table();
      if (!t) c.fail(e, "[[bc]]", "expected a table");
      const std::string p = "[[bc]] ";
      c.check_keys(*t, p, {{"set", Kind::kString}, {"type", Kind::kString}, {"normal", Kind::kString}, {"ux", Kind::kNumber}, {"uy", Kind::kNumber}, {"theta", Kind::kNumber}});
      if (!t->contains("set") || !t->contains("type")) c.fail(e, p, "needs set and type");
      BoundaryCondition bc;
      bc.set = c.string(*t, p, "set");
      const std::string type = c.string(*t, p, "type", {"fixed", "symmetry", "coupled", "prescribed", "mirror", "mirror_coupled"});
      bc.kind = type == "fixed" ? BcKind::kFixed : type == "symmetry" ? BcKind::kSymmetry
                : type == "coupled" ? BcKind::kCoupled : type == "mirror" ? BcKind::kMirror
                : type == "mirror_coupled" ? BcKind::kMirrorCoupled : BcKind::kPrescribed;
      if (t->contains("normal")) bc.normal = c.string(*t, p, "normal", {"x", "y"})[0];
      bc.ux = c.opt_number(*t, p, "ux", false);
      bc.uy = c.opt_number(*t, p, "uy", false);
      bc.theta = c.opt_number(*t, p, "theta", false);
      if (bc.kind != BcKind::kPrescribed && (bc.ux || bc.uy || bc.theta))
        c.fail(e, p, "ux, uy, theta belong to type = \"prescribed\" only");
      s.bcs.push_back(bc);
    }
  }
  if (const toml::array* loads = root["load"].as_array()) {
    for (const auto& e : *loads) {
      const toml::table* t = e.as_table();
      if (!t) c.fail(e, "[[load]]", "expected a table");
      const std::string p = "[[load]] ";
      c.check_keys(*t, p, {{"set", Kind::kString}, {"fx", Kind::kNumber}, {"fy", Kind::kNumber}, {"tx", Kind::kNumber}, {"ty", Kind::kNumber}});
      if (!t->contains("set")) c.fail(e, p, "needs set");
      Load l;
      l.set = c.string(*t, p, "set");
      const bool force = t->contains("fx") || t->contains("fy"), trac = t->contains("tx") || t->contains("ty");
      if (force == trac) c.fail(e, p, "give a total force (fx, fy in N) or a traction (tx, ty in Pa)");
      l.traction = trac;
      l.fx = c.opt_number(*t, p, trac ? "tx" : "fx", false).value_or(0.0);
      l.fy = c.opt_number(*t, p, trac ? "ty" : "fy", false).value_or(0.0);
      s.loads.push_back(l);
    }
  }
  if (const toml::table* t = root["time"].as_table()) {
    const std::string p = "[time] ";
    c.check_keys(*t, p, {{"end", Kind::kNumber}, {"function", Kind::kString}, {"period", Kind::kNumber}, {"times", Kind::kNumbers}, {"values", Kind::kNumbers}});
    if (t->contains("end")) s.end_time = c.number(*t, p, "end", true);
    if (t->contains("function")) s.load_function.kind = c.string(*t, p, "function", {"constant", "ramp", "sine", "table"});
    if (t->contains("period")) s.load_function.period = c.number(*t, p, "period", true);
    if (s.load_function.kind == "sine" && !t->contains("period"))
      c.fail(*t->get("function"), p + "period",
             "function = \"sine\" needs period = T [s] (the load factor is sin(2 pi t / T)); there is no default period");
    if (s.load_function.kind == "table") {
      if (!t->contains("times") || !t->contains("values")) c.fail(*t, p, "function = \"table\" needs times and values");
      s.load_function.times = c.numbers(*t, p, "times");
      s.load_function.values = c.numbers(*t, p, "values");
      if (s.load_function.times.size() != s.load_function.values.size() || s.load_function.times.empty() ||
          !std::is_sorted(s.load_function.times.begin(), s.load_function.times.end()))
        c.fail(*t, p, "times must be increasing and as many as values");
    }
  }
  if (const toml::table* t = root["solver"].as_table()) {
    const std::string p = "[solver] ";
    c.check_keys(*t, p, {{"type", Kind::kString}, {"kinematics", Kind::kString}, {"tolerance", Kind::kNumber}, {"safety", Kind::kNumber}, {"max_steps", Kind::kNumber},
                         {"step_tolerance", Kind::kNumber}, {"creep_integrator", Kind::kString}});
    if (t->contains("step_tolerance")) s.step_tolerance = c.number(*t, p, "step_tolerance", true);
    if (t->contains("creep_integrator")) s.creep_integrator = c.string(*t, p, "creep_integrator", {"rkc", "heun"});
    if (t->contains("type")) s.solver = c.string(*t, p, "type", {"implicit", "explicit"});
    if (t->contains("kinematics"))
      s.kinematics = c.string(*t, p, "kinematics", {"linear", "corotational"}) == "linear" ? Kinematics::kLinear
                                                                                       : Kinematics::kCorotational;
    if (t->contains("tolerance")) s.tolerance = c.number(*t, p, "tolerance", true);
    if (t->contains("safety")) {
      s.safety = c.number(*t, p, "safety", true);
      if (s.safety >= 1) c.fail(*t->get("safety"), p + "safety", "must be < 1 (fraction of the critical step)");
    }
    if (t->contains("max_steps")) s.max_steps = c.whole(*t, p, "max_steps", "increments");
  }
  if (const toml::table* t = root["output"].as_table()) {
    c.check_keys(*t, "[output] ", {{"times", Kind::kNumbers}, {"bond_fields", Kind::kBool}, {"max_gb", Kind::kNumber}});
    if (t->contains("bond_fields")) s.bond_fields = c.boolean(*t, "[output] ", "bond_fields");
    if (t->contains("max_gb")) s.max_output_gb = c.number(*t, "[output] ", "max_gb", true);
    if (t->contains("times")) {
      s.output_times = c.numbers(*t, "[output] ", "times");
      for (std::size_t k = 0; k < s.output_times.size(); ++k)
        if (s.output_times[k] < 0 || (k > 0 && !(s.output_times[k] > s.output_times[k - 1]))) {
          std::ostringstream m;
          m << "times[" << k << "] = " << s.output_times[k] << ": expected times >= 0 s in strictly increasing order";
          c.fail(*t->get("times"), "[output] times", m.str());
        }
    }
  }
  if (const toml::table* t = root["checkpoint"].as_table()) {
    const std::string p = "[checkpoint] ";
    c.check_keys(*t, p, {{"every_steps", Kind::kNumber}, {"every_minutes", Kind::kNumber}});
    if (t->contains("every_steps")) s.checkpoint.every_steps = c.whole(*t, p, "every_steps", "increments");
    if (t->contains("every_minutes")) s.checkpoint.every_minutes = c.number(*t, p, "every_minutes", true);
    if (!s.checkpoint.every_steps && !s.checkpoint.every_minutes)
      c.fail(*t, "[checkpoint]", "give every_steps (increments) or every_minutes (wall-clock minutes), or both");
  }
  if (s.output_times.empty()) s.output_times = {s.end_time};
  // The load function is defined up to [time] end (a ramp reaches load factor 1 there): an output
  // time past an end the scene states, or past the end a ramp divides by, is refused.
  {
    const toml::table* tt = root["time"].as_table();
    const bool end_given = tt && tt->contains("end");
    if (end_given || s.load_function.kind == "ramp") {
      const toml::table* ot = root["output"].as_table();
      for (std::size_t k = 0; k < s.output_times.size(); ++k)
        if (s.output_times[k] > s.end_time * (1 + 1e-12)) {
          std::ostringstream m;
          m << "times[" << k << "] = " << s.output_times[k] << " s lies past [time] end = " << s.end_time << " s"
            << (end_given ? "" : " (the default)");
          if (s.load_function.kind == "ramp") m << "; the ramp t / end would reach load factor " << s.output_times.back() / s.end_time;
          m << ": give output times <= end, or a later end";
          c.fail(ot ? *ot->get("times") : static_cast<const toml::node&>(root), "[output] times", m.str());
        }
    }
  }
  if (s.has_effects && s.temperature.kind == "none")
    log_warning(c.file + ": [effects] without [temperature]: the run holds 25 degC (the stress-free reference "
                "temperature of the material tables) throughout, so thermal strains stay zero; give [temperature] "
                "constant = T, times and values, or preset = \"reference_cycle\" to heat the body");
  if (s.has_effects && s.kinematics != Kinematics::kLinear)
    c.fail(*root["effects"].as_table(), "[effects]", "effects run with linear kinematics (small strain; [solver] kinematics = \"linear\")");
  if (const toml::array* probes = root["probe"].as_array()) {
    for (const auto& e : *probes) {
      const toml::table* t = e.as_table();
      if (!t) c.fail(e, "[[probe]]", "expected a table");
      const std::string p = "[[probe]] ";
      c.check_keys(*t, p, {{"name", Kind::kString}, {"x", Kind::kNumber}, {"y", Kind::kNumber}, {"radius", Kind::kNumber}, {"layer", Kind::kString},
                         {"fit", Kind::kString}, {"fit_radius", Kind::kNumber}, {"fit_interface", Kind::kBool}});
      if (!t->contains("name") || !t->contains("x") || !t->contains("y")) c.fail(e, "[[probe]]", "needs name, x, y");
      Probe pr{c.string(*t, p, "name"), c.number(*t, p, "x", false), c.number(*t, p, "y", false)};
      if (pr.name.empty() || pr.name.find('/') != std::string::npos)
        c.fail(*t->get("name"), p + "name", "\"" + pr.name + "\": expected a non-empty name without '/'");
      for (const Probe& q : s.probes)
        if (q.name == pr.name) c.fail(*t->get("name"), p + "name", "\"" + pr.name + "\": a probe of this name is already defined");
      if (t->contains("radius")) pr.radius = c.number(*t, p, "radius", true);
      if (t->contains("layer")) pr.layer = probe_layer(c, *t->get("layer"), c.string(*t, p, "layer"));
      if (t->contains("fit")) {
        const std::string f = c.string(*t, p, "fit");
        try {
          pr.fit = recovery_fit_from_name(f);
        } catch (const InputError&) {
          c.fail(*t->get("fit"), p + "fit", "\"" + f + "\" is not one of mean, linear, quadratic");
        }
      }
      if (t->contains("fit_radius")) pr.fit_radius = c.number(*t, p, "fit_radius", true);
      if (t->contains("fit_interface")) pr.fit_interface = c.boolean(*t, p, "fit_interface");
      s.probes.push_back(pr);
    }
  }
  return s;
}

}  // namespace tbc
