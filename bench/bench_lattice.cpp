// Benchmarks of the lattice and solvers at TBC-cell sizes: co-rotational and linear bond-force
// passes (bond updates per second), the explicit velocity-Verlet step (bond forces + integration),
// and the implicit assembly + factorisation + one solve at 10k, 45k, 200k and 1M discs.
// Run: build/bin/bench_lattice (the packings are made in memory; 45k discs take ~25 s to pack,
// 200k and 1M far longer: set TBC_BENCH_PACKINGS=DIR to read DIR/p<N>.h5 instead, as written by
//   build/bin/pack --width W --height W --particles N --seed 1 -o DIR/pN.h5,  W = 1e-5 sqrt(N / 1000) m).
// Threads: OMP_NUM_THREADS=1 or 2 (the kernels give the same bits for any count); the rates are per
// wall-clock second. peak_rss_mb is the process's peak resident set (VmHWM) after the benchmark.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "tbc/io/packing_io.hpp"
#include "tbc/lattice/lattice.hpp"
#include "tbc/packing/pack.hpp"
#include "tbc/solver/explicit.hpp"
#include "tbc/solver/implicit.hpp"

namespace {

const tbc::Lattice& lattice(int n) {
  static std::map<int, std::unique_ptr<tbc::Lattice>> cache;
  auto& l = cache[n];
  if (!l) {
    tbc::Packing pk;
    const char* dir = std::getenv("TBC_BENCH_PACKINGS");
    const std::filesystem::path file =
        dir ? std::filesystem::path(dir) / ("p" + std::to_string(n) + ".h5") : std::filesystem::path();
    if (dir && std::filesystem::exists(file)) {
      pk = tbc::read_packing(file);
    } else {
      tbc::PackOptions opt;
      opt.rcp.particles = n;
      opt.rcp.seed = 1;
      const double side = 1e-5 * std::sqrt(n / 1000.0);
      pk = tbc::make_packing(*tbc::make_rectangle_domain(side, side), opt);
    }
    l = std::make_unique<tbc::Lattice>(tbc::build_lattice(pk, {{tbc::kBondCoat, {3.9e11, 0.55, 7800}}}));
  }
  return *l;
}

double peak_rss_mb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}

const std::vector<tbc::BoundaryCondition>& symmetry_bcs() {
  static const std::vector<tbc::BoundaryCondition> bcs = {{tbc::BcKind::kSymmetry, "left", {}, {}, {}, {}},
                                                          {tbc::BcKind::kSymmetry, "bottom", {}, {}, {}, {}}};
  return bcs;
}

void BM_BondForces(benchmark::State& st, tbc::Kinematics kin) {
  const tbc::Lattice& lat = lattice(int(st.range(0)));
  std::vector<double> u(lat.dofs()), f;
  for (std::size_t d = 0; d < u.size(); ++d) u[d] = 1e-10 * double(d % 7);
  for (auto _ : st) {
    tbc::internal_forces(lat, u, kin, f);
    benchmark::DoNotOptimize(f.data());
  }
  st.counters["bond_updates_per_s"] =
      benchmark::Counter(double(lat.bonds.size()) * double(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_BondForces, corotational, tbc::Kinematics::kCorotational)
    ->Arg(10000)->Arg(45000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_BondForces, linear, tbc::Kinematics::kLinear)
    ->Arg(10000)->Arg(45000)->Unit(benchmark::kMillisecond)->UseRealTime();

// The explicit kernel as the solver runs it: velocity-Verlet steps of the co-rotational lattice
// (expand, bond forces, restriction, kick-drift-kick) under a traction, 10 steps an iteration.
void BM_ExplicitStep(benchmark::State& st) {
  const tbc::Lattice& lat = lattice(int(st.range(0)));
  tbc::ExplicitOptions o;
  o.damping = false;
  tbc::ExplicitSolver s(lat, tbc::make_dof_map(lat, symmetry_bcs()), o);
  const auto f = tbc::external_forces(lat, {{"right", 1e-3, 0.0, false}});
  constexpr int kSteps = 10;
  for (auto _ : st) {
    s.step(f, 1.0, kSteps);
    benchmark::DoNotOptimize(s.displacement().data());
  }
  st.counters["bond_updates_per_s"] = benchmark::Counter(
      double(lat.bonds.size()) * kSteps * double(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ExplicitStep)->Arg(10000)->Arg(45000)->Unit(benchmark::kMillisecond)->UseRealTime();

// Dynamic relaxation steps (the damped route of relax: the Rayleigh damping estimate and the
// residual norm each step), 200 steps an iteration from rest.
void BM_ExplicitRelaxSteps(benchmark::State& st) {
  const tbc::Lattice& lat = lattice(int(st.range(0)));
  tbc::ExplicitOptions o;
  o.max_steps = 200;
  o.tolerance = 0;
  tbc::ExplicitSolver s(lat, tbc::make_dof_map(lat, symmetry_bcs()), o);
  const auto f = tbc::external_forces(lat, {{"right", 1e-3, 0.0, false}});
  const std::vector<double> zero(lat.dofs(), 0.0);
  std::int64_t steps = 0;
  for (auto _ : st) {
    s.set_displacement(zero);
    steps += s.relax(f).steps;
    benchmark::DoNotOptimize(s.displacement().data());
  }
  st.counters["bond_updates_per_s"] =
      benchmark::Counter(double(lat.bonds.size()) * double(steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ExplicitRelaxSteps)->Arg(45000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ImplicitFactoriseSolve(benchmark::State& st) {
  const tbc::Lattice& lat = lattice(int(st.range(0)));
  const auto f = tbc::external_forces(lat, {{"right", 1e6, 0.0, true}});
  double asm_s = 0, fac_s = 0, sol_s = 0;
  for (auto _ : st) {
    tbc::ImplicitSolver s(lat, tbc::make_dof_map(lat, symmetry_bcs()));
    benchmark::DoNotOptimize(s.solve(f).data());
    asm_s = s.timings().assembly, fac_s = s.timings().factorisation, sol_s = s.timings().solve;
  }
  st.counters["particles"] = double(lat.particles());
  st.counters["bonds"] = double(lat.bonds.size());
  st.counters["assembly_s"] = asm_s;
  st.counters["factorisation_s"] = fac_s;
  st.counters["solve_s"] = sol_s;
  st.counters["peak_rss_mb"] = peak_rss_mb();
  st.SetLabel(tbc::ImplicitSolver::backend());
}
BENCHMARK(BM_ImplicitFactoriseSolve)->Arg(10000)->Arg(45000)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_ImplicitFactoriseSolve)->Arg(200000)->Arg(1000000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
