// Benchmarks of the lattice and solvers at TBC-cell sizes: co-rotational and linear bond-force
// passes (bond updates per second, one core), and the implicit assembly + factorisation + solve.
// Run: build/bin/bench_lattice (the packings are made in memory; 45k discs take ~25 s to pack).
#include <benchmark/benchmark.h>

#include <memory>
#include <sstream>

#include "tbc/lattice/lattice.hpp"
#include "tbc/packing/pack.hpp"
#include "tbc/solver/implicit.hpp"

namespace {

const tbc::Lattice& lattice(int n) {
  static std::map<int, std::unique_ptr<tbc::Lattice>> cache;
  auto& l = cache[n];
  if (!l) {
    tbc::PackOptions opt;
    opt.rcp.particles = n;
    opt.rcp.seed = 1;
    const double side = 1e-5 * std::sqrt(n / 1000.0);
    const tbc::Packing pk = tbc::make_packing(*tbc::make_rectangle_domain(side, side), opt);
    l = std::make_unique<tbc::Lattice>(tbc::build_lattice(pk, {{tbc::kBondCoat, {3.9e11, 0.55, 7800}}}));
  }
  return *l;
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
BENCHMARK_CAPTURE(BM_BondForces, corotational, tbc::Kinematics::kCorotational)->Arg(10000)->Arg(45000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BondForces, linear, tbc::Kinematics::kLinear)->Arg(10000)->Arg(45000)->Unit(benchmark::kMillisecond);

void BM_ImplicitFactoriseSolve(benchmark::State& st) {
  const tbc::Lattice& lat = lattice(int(st.range(0)));
  const std::vector<tbc::BoundaryCondition> bcs = {{tbc::BcKind::kSymmetry, "left", {}, {}, {}, {}},
                                                   {tbc::BcKind::kSymmetry, "bottom", {}, {}, {}, {}}};
  const auto f = tbc::external_forces(lat, {{"right", 1e6, 0.0, true}});
  double asm_s = 0, fac_s = 0, sol_s = 0;
  for (auto _ : st) {
    tbc::ImplicitSolver s(lat, tbc::make_dof_map(lat, bcs));
    benchmark::DoNotOptimize(s.solve(f).data());
    asm_s = s.timings().assembly, fac_s = s.timings().factorisation, sol_s = s.timings().solve;
  }
  st.counters["assembly_s"] = asm_s;
  st.counters["factorisation_s"] = fac_s;
  st.counters["solve_s"] = sol_s;
  st.SetLabel(tbc::ImplicitSolver::backend());
}
BENCHMARK(BM_ImplicitFactoriseSolve)->Arg(10000)->Arg(45000)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
