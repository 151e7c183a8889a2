// Benchmarks of post: one 45,000-particle frame to .vtp (target < 1 s; points only, with 90k bond
// lines, and with the lines and their three per-bond fields), the same frame as a PNG field map, and the memory over a long series (200 frames of
// 5,000 particles read and written one at a time: resident memory must not grow with frames).
// Run: build/bin/bench_post (the results files are written to the temporary directory first).
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "tbc/core/packing.hpp"
#include "tbc/io/results_io.hpp"
#include "tbc/post/field_map.hpp"
#include "tbc/post/vtk_frames.hpp"

namespace {
namespace fs = std::filesystem;

fs::path dir() {
  auto d = fs::temp_directory_path() / ("tbc_bench_post_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

/// A jittered nx x ny grid in three layers with smooth fields, `frames` frames.
/// With `bond_fields`, every frame also holds bond_axial_force, bond_shear_force and bond_moment
/// for the bonds of `pk`.
fs::path make_results(int nx, int ny, int frames, tbc::Packing* pk = nullptr, bool bond_fields = false) {
  const fs::path path =
      dir() / ("r_" + std::to_string(nx * ny) + "_" + std::to_string(frames) + (bond_fields ? "_bonds" : "") + ".h5");
  tbc::ResultsParticles p;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      p.x.push_back((i + 0.5 + 0.1 * std::sin(7.0 * j + i)) * 8e-8);
      p.y.push_back((j + 0.5) * 8e-8);
      p.radius.push_back(4e-8);
      p.layer.push_back(std::uint8_t(1 + 3 * j / ny));
    }
  if (pk) {
    pk->x = p.x, pk->y = p.y, pk->radius = p.radius, pk->layer = p.layer;
    const int n = nx * ny;
    for (int i = 0; i < n; ++i) {
      if ((i + 1) % nx) pk->bond_i.push_back(i), pk->bond_j.push_back(i + 1), pk->bond_interface.push_back(0);
      if (i + nx < n) pk->bond_i.push_back(i), pk->bond_j.push_back(i + nx), pk->bond_interface.push_back(p.layer[i] != p.layer[i + nx]);
    }
  }
  if (fs::exists(path)) return path;
  tbc::ResultsWriter w(path, p, 1.0);
  for (int k = 0; k < frames; ++k) {
    std::map<std::string, std::vector<double>> f;
    for (const char* name : {"ux", "uy", "theta", "sxx", "syy", "sxy", "von_mises"}) {
      auto& v = f[name];
      v.resize(p.size());
      for (std::size_t i = 0; i < p.size(); ++i) v[i] = 1e6 * std::sin(1e6 * p.x[i] + 3e5 * p.y[i] + k) * (1 + 0.1 * double(i % 13));
    }
    std::map<std::string, std::vector<double>> bf;
    if (bond_fields && pk)
      for (const char* name : {"bond_axial_force", "bond_shear_force", "bond_moment"}) {
        auto& v = bf[name];
        v.resize(pk->bonds());
        for (std::size_t b = 0; b < v.size(); ++b) v[b] = 1e-3 * std::sin(0.37 * double(b) + k + name[5]);
      }
    w.write_frame({double(k), 1.0, 25.0 + k}, f, {}, bf);
  }
  w.commit();
  return path;
}

double rss_mb() {
  std::ifstream in("/proc/self/statm");
  long pages = 0, resident = 0;
  in >> pages >> resident;
  return double(resident) * double(sysconf(_SC_PAGESIZE)) / 1e6;
}

// Arg 0: points only; 1: bond lines (interface, material, layer_pair); 2: and the bond fields.
void BM_Vtp45k(benchmark::State& st) {
  static tbc::Packing pk, pk2;
  static const fs::path h5 = make_results(150, 300, 1, &pk), h5_bonds = make_results(150, 300, 1, &pk2, true);
  const tbc::ResultsFile res(st.range(0) == 2 ? h5_bonds : h5);
  tbc::post::VtkOptions opt;
  opt.packing = st.range(0) ? &pk : nullptr;
  const fs::path out = dir() / "frame.vtp";
  for (auto _ : st) tbc::post::write_frame_vtp(out, res, 0, opt);
  st.counters["particles"] = double(res.particles().size());
  st.counters["bonds"] = st.range(0) ? double(pk.bonds()) : 0.0;
  st.counters["bond_fields"] = double(res.bond_fields(0).size());
  st.counters["vtp_MB"] = double(fs::file_size(out)) / 1e6;
}
BENCHMARK(BM_Vtp45k)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_Map45k(benchmark::State& st) {
  static const fs::path h5 = make_results(150, 300, 1);
  const tbc::ResultsFile res(h5);
  tbc::post::MapOptions o;
  for (auto _ : st) tbc::post::write_field_map(dir() / "map.png", res, 0, o);
}
BENCHMARK(BM_Map45k)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_SeriesMemory(benchmark::State& st) {  // with the bond lines and their fields in every frame
  static tbc::Packing pk;
  static const fs::path h5 = make_results(50, 100, 200, &pk, true);
  tbc::post::VtkOptions opt;
  opt.packing = &pk;
  double grow = 0, first = 0;
  for (auto _ : st) {
    const tbc::ResultsFile res(h5);
    const fs::path pvd = dir() / "series.pvd";
    // 20 frames, then all 200: resident memory after each.
    tbc::post::write_time_series(pvd, res, opt, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19});
    first = rss_mb();
    tbc::post::write_time_series(pvd, res, opt);
    grow = rss_mb() - first;
  }
  st.counters["rss_after_20_frames_MB"] = first;
  st.counters["rss_growth_20_to_200_frames_MB"] = grow;
}
BENCHMARK(BM_SeriesMemory)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
