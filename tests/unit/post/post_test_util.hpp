// Small results files built in memory for the post tests (through ResultsWriter, so the schema
// is the library's), and a scratch directory per test program.
#pragma once
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>

#include "../test_support.hpp"
#include "tbc/io/results_io.hpp"

namespace tbc::post::test {

inline std::filesystem::path scratch(const std::string& name) { return tbc::test::scratch("tbc_post_test", name); }
using tbc::test::message_of;

/// A grid of nx x ny discs (spacing 1 um, radius 0.5 um, origin at 0.5 um) in three layers by
/// row thirds (BC, TGO, TC); frames at the given times, with temperature 25 + t / 300 * 1075
/// (capped at 1100), fields smooth functions of position and time; probes P1 (particle 0) and
/// P2 (the last particle); `bonds` > 0 adds per-bond bond_axial_force = 1e-3 b (1 + t) N and
/// bond_shear_force = 2e-4 sin(b + t) N and bond_moment = -1e-9 b N m.
inline ResultsParticles grid_particles(int nx, int ny) {
  ResultsParticles p;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      p.x.push_back((i + 0.5) * 1e-6);
      p.y.push_back((j + 0.5) * 1e-6);
      p.radius.push_back(0.5e-6);
      p.layer.push_back(std::uint8_t(1 + (3 * j) / ny));
    }
  return p;
}

inline double field_value(const std::string& f, double x, double y, double t, std::size_t i) {
  const double s = 1.0 + t / 300.0;
  if (f == "ux") return 1e-9 * s * x / 1e-6;
  if (f == "uy") return -2e-9 * s * y / 1e-6;
  if (f == "theta") return 1e-4 * double(i % 7);
  if (f == "sxx") return s * (1e6 * (x / 1e-6) - 3e6 + 1e5 * double(i % 3));
  if (f == "syy") return s * 2e6 * std::sin(y / 1e-6);
  if (f == "sxy") return s * 0.5e6 * double(int(i % 5) - 2);
  return 0;
}

inline void write_grid_results(const std::filesystem::path& path, int nx, int ny, const std::vector<double>& times,
                               bool creep = false, std::size_t bonds = 0) {
  const ResultsParticles p = grid_particles(nx, ny);
  ResultsWriter w(path, p, 1e-6, {{"solver", "implicit"}});
  if (creep) w.declare_fields({{"creep_eq", "1", "equivalent (von Mises) creep strain", FieldSpec::Site::kParticle, {}, false, true}});
  ProbeSeries p1{"P1", 0, p.x[0], p.y[0], {}}, p2{"P2", std::int64_t(p.size() - 1), p.x.back(), p.y.back(), {}};
  for (double t : times) {
    std::map<std::string, std::vector<double>> f;
    for (const char* name : {"ux", "uy", "theta", "sxx", "syy", "sxy"})
      for (std::size_t i = 0; i < p.size(); ++i) f[name].push_back(field_value(name, p.x[i], p.y[i], t, i));
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double a = f["sxx"][i], b = f["syy"][i], c = f["sxy"][i];
      f["von_mises"].push_back(std::sqrt(a * a - a * b + b * b + 3 * c * c));
      if (creep) f["creep_eq"].push_back(1e-6 * t);
    }
    std::map<std::string, std::vector<double>> bf;
    for (std::size_t b = 0; b < bonds; ++b)
      bf["bond_axial_force"].push_back(1e-3 * double(b) * (1 + t)), bf["bond_shear_force"].push_back(2e-4 * std::sin(double(b) + t)),
          bf["bond_moment"].push_back(-1e-9 * double(b));
    w.write_frame({t, t / 300.0, std::min(1100.0, 25.0 + t / 300.0 * 1075.0)}, f, {}, bf);
    for (auto* pr : {&p1, &p2}) {
      pr->series["time"].push_back(t);
      for (const char* name : {"ux", "uy", "sxx", "syy", "sxy", "von_mises"})
        pr->series[name].push_back(f[name][std::size_t(pr->particle)]);
    }
  }
  w.write_probe(p1);
  w.write_probe(p2);
  w.commit();
}

}  // namespace tbc::post::test
