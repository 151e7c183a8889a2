// Writes the CalculiX deck of the cell (deck_writer.hpp). Material cards tabulate each property at
// the union of its breakpoints, so that CalculiX's own linear interpolation (held constant beyond the
// ends, as ours) reproduces the tables exactly. Creep is a step in temperature: A ~ 0 (1e-20 of B;
// CalculiX refuses 0) up to 1e-3 degC below the onset, B from the onset on.
#include "tbc/fem/deck_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "tbc/core/errors.hpp"

namespace tbc::fem {
namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9e", v);
  return buf;
}

/// Breakpoints of several tables together (empty when all are constants).
std::vector<double> union_of(std::initializer_list<const PiecewiseLinear*> tables) {
  std::set<double> t;
  for (const auto* p : tables) t.insert(p->temperatures().begin(), p->temperatures().end());
  return {t.begin(), t.end()};
}

/// Writes ids 16 per line (CalculiX reads at most 16 entries per set line).
void write_ids(std::ostringstream& o, const std::vector<int>& ids) {
  for (std::size_t i = 0; i < ids.size(); ++i) o << ids[i] << (i + 1 == ids.size() || i % 16 == 15 ? "\n" : ", ");
}

void write_material(std::ostringstream& o, const MaterialTable& m, const DeckOptions& opt) {
  o << "*MATERIAL, NAME=" << m.name() << "\n*ELASTIC\n";
  const double S = kDeckStressUnit;
  const auto te = union_of({&m.table(Property::kE), &m.table(Property::kNu)});
  if (te.empty()) o << num(m.E(0) / S) << ", " << num(m.nu(0)) << "\n";
  for (double T : te) o << num(m.E(T) / S) << ", " << num(m.nu(T)) << ", " << num(T) << "\n";
  o << "*EXPANSION, ZERO=" << num(kReferenceTemperature) << "\n";
  const auto ta = union_of({&m.table(Property::kAlpha)});
  if (ta.empty()) o << num(m.alpha(0)) << "\n";
  for (double T : ta) o << num(m.alpha(T)) << ", " << num(T) << "\n";
  if (!opt.creep || !m.has_creep()) return;
  // eps_dot = A sigma_e^n t^m (von Mises form, (3/2) dev(sigma) / sigma_e direction), m = 0;
  // A [s^-1 MPa^-n] = B [s^-1 Pa^-n] * (1e6 Pa/MPa)^n.
  auto A = [&](double T) { return m.norton_B(T) * std::pow(S, m.norton_n(T)); };
  const double onset = m.creep_onset();
  const double below = onset - 1e-3;
  std::vector<double> tc = union_of({&m.table(Property::kNortonB), &m.table(Property::kNortonN)});
  tc.erase(std::remove_if(tc.begin(), tc.end(), [&](double T) { return T <= onset; }), tc.end());
  o << "*CREEP, LAW=NORTON\n";
  const double lowest = std::min(opt.cycle.T_ref, below - 1.0);
  // CalculiX refuses A <= 0: below the onset A is 1e-20 of its onset value (a creep strain below
  // 1e-20 over the whole cycle at 1 GPa), i.e. no creep.
  const double off = A(onset) * 1e-20;
  o << num(off) << ", " << num(m.norton_n(onset)) << ", 0., " << num(lowest) << "\n";
  o << num(off) << ", " << num(m.norton_n(onset)) << ", 0., " << num(below) << "\n";
  o << num(A(onset)) << ", " << num(m.norton_n(onset)) << ", 0., " << num(onset) << "\n";
  for (double T : tc) o << num(A(T)) << ", " << num(m.norton_n(T)) << ", 0., " << num(T) << "\n";
}

}  // namespace

// ---
std::vector<CyclePoint> ThermalCycle::points() const {
  return {{"A", heat_time},
          {"B", heat_time + dwell_time / 2},
          {"C", heat_time + dwell_time},
          {"D", heat_time + dwell_time + cool_time}};
}

// ---
std::vector<double> output_times(const ThermalCycle& c, bool creep) {
  std::vector<double> t;
  for (int i = 1; i <= 10; ++i) t.push_back(c.heat_time * i / 10.0);
  const double t1 = c.heat_time;
  if (c.dwell_time > 0) {
    for (double d : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 5000.0, 10000.0})
      if (creep && d < c.dwell_time / 2) t.push_back(t1 + d);
    t.push_back(t1 + c.dwell_time / 2);
    if (creep)
      for (double f : {0.6, 0.7, 0.8, 0.9}) t.push_back(t1 + f * c.dwell_time);
    t.push_back(t1 + c.dwell_time);
  }
  const double t2 = t1 + c.dwell_time;
  for (int i = 1; i <= 10; ++i) t.push_back(t2 + c.cool_time * i / 10.0);
  return t;
}

// ---
nlohmann::json flat_trilayer_json(const CellGeometry& g, const MaterialSet& materials, const ThermalCycle& cycle,
                                  bool plane_strain) {
  std::vector<const MaterialTable*> layers;
  std::vector<double> t;
  nlohmann::json out = {{"model", "flat layers of the mean thicknesses, uniform strain, elastic (no creep)"}};
  for (std::size_t k = 0; k < g.labels.size(); ++k) {
    layers.push_back(&materials.by_label(g.labels[k]));
    double mean = 0;  // trapezoidal rule on 200 intervals
    for (int i = 0; i <= 200; ++i) {
      const double x = g.width * i / 200.0;
      mean += (i == 0 || i == 200 ? 0.5 : 1.0) * (g.y_hi(k, x) - g.y_lo(k, x));
    }
    t.push_back(mean / 200.0);
    out["thickness"][layers.back()->name()] = t.back();
  }
  const double t1 = cycle.heat_time, t2 = t1 + cycle.dwell_time;
  for (const auto& cp : cycle.points()) {
    const double T = cp.time <= t1 ? cycle.T_ref + (cycle.T_hot - cycle.T_ref) * cp.time / t1
                     : cp.time <= t2 ? cycle.T_hot
                                     : cycle.T_hot + (cycle.T_ref - cycle.T_hot) * (cp.time - t2) / cycle.cool_time;
    const auto s = flat_multilayer_stress(layers, t, T, plane_strain);
    out[cp.name]["T"] = T;
    for (std::size_t k = 0; k < layers.size(); ++k) out[cp.name]["sigma_xx"][layers[k]->name()] = s[k];
  }
  return out;
}

// ---
std::string element_type_name(ElementKind kind, bool plane_strain) {
  const std::string p = plane_strain ? "CPE" : "CPS";
  switch (kind) {
    case ElementKind::kQuad8Reduced: return p + "8R";
    case ElementKind::kQuad8: return p + "8";
    case ElementKind::kQuad4: return p + "4";
  }
  return p + "8R";
}

// ---
nlohmann::json deck_model_json(const CellMesh& mesh, const MaterialSet& materials, const DeckOptions& opt) {
  return {{"element_size", opt.element_size},
          {"grading", mesh.grading},
          {"length_unit", kDeckLengthUnit},
          {"stress_unit", kDeckStressUnit},
          {"thickness", opt.thickness > 0 ? opt.thickness : opt.element_size / 1000},
          {"element", element_type_name(mesh.kind, opt.plane_strain)},
          {"plane", opt.plane_strain ? "strain" : "stress"},
          {"creep", opt.creep},
          {"tgo_growth", false},
          {"elements", mesh.elements.size()},
          {"nodes", mesh.nodes.size()},
          {"materials", materials.source},
          {"cetol", opt.cetol},
          {"ramp_increment", opt.ramp_increment},
          {"dwell_increment", opt.dwell_increment},
          {"cycle", {{"T_ref", opt.cycle.T_ref}, {"T_hot", opt.cycle.T_hot}, {"heat_time", opt.cycle.heat_time},
                     {"dwell_time", opt.cycle.dwell_time}, {"cool_time", opt.cycle.cool_time}}}};
}

// ---
nlohmann::json read_deck_model(const std::string& deck_text) {
  const std::string key = "** tbc-fem-model: ";
  const auto pos = deck_text.find(key);
  if (pos == std::string::npos) return nullptr;
  const auto end = deck_text.find('\n', pos);
  return nlohmann::json::parse(deck_text.substr(pos + key.size(), end - pos - key.size()), nullptr, false);
}

// ---
std::string write_calculix_deck(const CellGeometry& g, const CellMesh& mesh, const MaterialSet& materials,
                                const DeckOptions& opt) {
  const ThermalCycle& c = opt.cycle;
  if (!(c.heat_time > 0 && c.cool_time > 0 && c.dwell_time >= 0))
    throw InputError("thermal cycle: heating and cooling times must be > 0 and the dwell >= 0 (s)");
  const double thickness = opt.thickness > 0 ? opt.thickness : opt.element_size / 1000;
  if (!(thickness > 0)) throw InputError("deck: give a thickness or an element size > 0 (m)");
  const double L = kDeckLengthUnit;
  std::vector<const MaterialTable*> layer_mat;
  for (int label : g.labels) layer_mat.push_back(&materials.by_label(label));
  std::ostringstream o;
  o << "** CalculiX deck of the layered TBC cell, written by tbc::fem::write_calculix_deck (docs/fem_reference.md).\n"
    << "** " << (opt.description.empty() ? "reference cell" : opt.description) << "\n"
    << "** Units: um, uN, MPa, s (consistent; see kDeckLengthUnit); alpha in 1/K; temperatures in degC. Materials: " << materials.source << "\n"
    << "** Model: " << (opt.plane_strain ? "plane strain" : "plane stress") << ", " << element_type_name(mesh.kind, opt.plane_strain)
    << ", " << mesh.elements.size() << " elements, " << (opt.creep ? "thermal expansion + Norton creep" : "elastic + thermal expansion, no creep")
    << "; no TGO growth (the finite-element reference is the no-growth variant).\n"
    << "** Cycle: " << c.T_ref << " -> " << c.T_hot << " degC in " << c.heat_time << " s, dwell " << c.dwell_time
    << " s, back in " << c.cool_time << " s.\n"
    << "** tbc-fem-model: " << deck_model_json(mesh, materials, opt).dump() << "\n*HEADING\nTBC cell, tbc::fem\n*NODE, NSET=NALL\n";
  for (const auto& n : mesh.nodes) o << n.id << ", " << num(n.x / L) << ", " << num(n.y / L) << "\n";
  const std::string type = element_type_name(mesh.kind, opt.plane_strain);
  for (std::size_t k = 0; k < g.labels.size(); ++k) {
    o << "*ELEMENT, TYPE=" << type << ", ELSET=" << layer_mat[k]->name() << "\n";
    for (const auto& e : mesh.elements) {
      if (e.layer != int(k)) continue;
      o << e.id;
      for (int n : e.nodes) o << ", " << n;
      o << "\n";
    }
  }
  o << "*NSET, NSET=BOTTOM\n";
  write_ids(o, mesh.bottom);
  o << "*NSET, NSET=LEFT\n";
  write_ids(o, mesh.left);
  o << "*NSET, NSET=RIGHT\n";
  write_ids(o, mesh.right);
  o << "*NSET, NSET=TOP\n";
  write_ids(o, mesh.top);
  o << "*NSET, NSET=MONITOR\n";
  write_ids(o, {mesh.corner_bottom_right, mesh.corner_top_left, mesh.corner_top_right});
  for (const auto& p : opt.probes) {
    const std::size_t k = g.layer_at(p.x, p.y);
    const auto ids = mesh.elements_at(g, k, p.x, p.y);
    if (ids.empty()) throw InputError("probe " + p.name + ": no element holds it");
    o << "*ELSET, ELSET=PROBE_" << p.name << "\n";
    write_ids(o, ids);
  }
  for (std::size_t k = 0; k < g.labels.size(); ++k) {
    bool seen = false;
    for (std::size_t j = 0; j < k; ++j) seen = seen || layer_mat[j] == layer_mat[k];
    if (!seen) write_material(o, *layer_mat[k], opt);
    o << "*SOLID SECTION, ELSET=" << layer_mat[k]->name() << ", MATERIAL=" << layer_mat[k]->name() << "\n"
      << num(thickness / L) << "\n";
  }
  o << "*BOUNDARY\nBOTTOM, 2, 2\nLEFT, 1, 1\n";
  // The right edge stays straight: every right node's ux equals the bottom-right node's.
  for (int n : mesh.right) {
    if (n == mesh.corner_bottom_right) continue;
    o << "*EQUATION\n2\n" << n << ", 1, 1., " << mesh.corner_bottom_right << ", 1, -1.\n";
  }
  o << "*INITIAL CONDITIONS, TYPE=TEMPERATURE\nNALL, " << num(c.T_ref) << "\n";
  const double t1 = c.heat_time, t2 = t1 + c.dwell_time, t3 = t2 + c.cool_time;
  o << "*AMPLITUDE, NAME=CYCLE, TIME=TOTAL TIME\n"
    << "0., " << num(c.T_ref) << ", " << num(t1) << ", " << num(c.T_hot) << ", " << num(t2) << ", " << num(c.T_hot)
    << ", " << num(t3) << ", " << num(c.T_ref) << "\n";
  const auto times = output_times(c, opt.creep);
  if (opt.creep) {
    o << "*TIME POINTS, NAME=OUTPUT, TIME=TOTAL TIME\n";
    for (std::size_t i = 0; i < times.size(); ++i) o << num(times[i]) << (i + 1 == times.size() || i % 4 == 3 ? "\n" : ", ");
  }
  struct Step {
    std::string name;
    double length, max_inc;
  };
  std::vector<Step> steps;
  if (opt.creep) {
    steps.push_back({"heating", c.heat_time, opt.ramp_increment});
    if (c.dwell_time > 0) steps.push_back({"dwell", c.dwell_time, opt.dwell_increment});
    steps.push_back({"cooling", c.cool_time, opt.ramp_increment});
  } else {
    // CalculiX solves a linear *STATIC step once, at its end: one step per output interval gives
    // the history (exact for elastic + thermal, which has no path dependence).
    double prev = 0;
    for (double t : times) {
      steps.push_back({"to t = " + num(t) + " s", t - prev, t - prev});
      prev = t;
    }
  }
  for (const auto& s : steps) {
    o << "** Step: " << s.name << "\n*STEP, INC=1000000\n";
    if (opt.creep) {
      // Heating starts below the creep onset (elastic): a long first increment; the dwell and the
      // cooling start with fast relaxation: 1 s.
      const double first = std::min(s.name == "heating" ? s.max_inc : 1.0, s.max_inc);
      o << "*VISCO, CETOL=" << num(opt.cetol) << "\n"
        << num(first) << ", " << num(s.length) << ", " << num(first * 1e-4) << ", " << num(s.max_inc) << "\n";
    } else {
      o << "*STATIC\n" << num(s.length) << ", " << num(s.length) << "\n";
    }
    o << "*TEMPERATURE, AMPLITUDE=CYCLE\nNALL, 1.\n";
    const std::string tp = opt.creep ? ", TIME POINTS=OUTPUT" : "";
    for (const auto& p : opt.probes) o << "*EL PRINT, ELSET=PROBE_" << p.name << tp << "\nS, COORD\n";
    o << "*NODE PRINT, NSET=MONITOR" << tp << "\nU\n*END STEP\n";
  }
  return o.str();
}

}  // namespace tbc::fem
