// Effects benchmarks: "absent costs nothing". An elastic scene (uniform tension, 100 load
// increments) solved (a) by plain ImplicitSolver back-substitutions, no effects code involved, and
// (b) by run_time_loop with no effect listed, i.e. with the creep module compiled into the
// library but not in the scene. Issue 4: (b) within 3 % of (a). Also (c) the same scene with
// norton_creep below its onset (the creep code present in the scene but idle), for reference.
// The creep update kernels (rate, set_state) and Zhou's stress at 45,000 discs (issue 8).
#include <benchmark/benchmark.h>

#include "tbc/core/log.hpp"
#include "norton_creep/halo_smoothing.hpp"
#include "tbc/effects/registry.hpp"
#include "tbc/effects/time_loop.hpp"
#include "tbc/packing/pack.hpp"
#include "tbc/solver/implicit.hpp"

namespace {
using namespace tbc;

struct Scene {
  Lattice lat;
  DofMap map;
  MechanicalLoad load;
  MaterialSet mats;
  std::map<std::uint8_t, MicroMaterial> micro{{kBondCoat, {100e9, 0.5, 1.0}}};
  explicit Scene(int n) {
    PackOptions o;
    o.rcp.particles = n;
    o.rcp.seed = 1;
    const double side = std::sqrt(double(n) * M_PI * 5e-8 * 5e-8 * 1.03 / 0.85);
    lat = build_lattice(make_packing(*make_rectangle_domain(side, side), o), micro);
    map = make_dof_map(lat, {{BcKind::kSymmetry, "left", {}, {}, {}, {}}, {BcKind::kSymmetry, "bottom", {}, {}, {}, {}}});
    load.f_unit = external_forces(lat, {{"right", 1e-3, 0, false}});
    load.factor = [](double t) { return t / 100.0; };
    mats.add(MaterialTable("BC", 1, PiecewiseLinear(100e9), PiecewiseLinear(0.3), PiecewiseLinear(1e-5),
                           PiecewiseLinear(1e-13), PiecewiseLinear(1.0), 700));
  }
};

constexpr int kIncrements = 100;

void BM_ElasticPlainSolver(benchmark::State& state) {
  set_quiet(true);
  Scene s(int(state.range(0)));
  for (auto _ : state) {
    ImplicitSolver solver(s.lat, s.map);
    for (int k = 1; k <= kIncrements; ++k) {
      const double a = s.load.factor(k);
      std::vector<double> f(s.load.f_unit.size());
      for (std::size_t d = 0; d < f.size(); ++d) f[d] = a * s.load.f_unit[d];
      auto u = solver.solve(f, a);
      std::vector<double> fi;
      std::vector<BondForces> bf;
      internal_forces(s.lat, u, Kinematics::kLinear, fi, &bf);
      auto st = zhou_stress(s.lat, std::vector<double>(u.size(), 0.0), bf);
      benchmark::DoNotOptimize(st.xx.data());
    }
  }
}

void run_loop(benchmark::State& state, bool with_idle_creep) {
  set_quiet(true);
  Scene s(int(state.range(0)));
  TimeLoopOptions opt;
  for (int k = 1; k <= kIncrements; ++k) opt.output_times.push_back(k);
  for (auto _ : state) {
    std::vector<std::unique_ptr<Effect>> fx;
    if (with_idle_creep) fx.push_back(make_effect("norton_creep", ""));
    opt.max_increment = 1.0;
    auto rep = run_time_loop(s.lat, s.map, s.mats, s.micro, s.load, TemperatureHistory::constant(25), fx, opt);
    benchmark::DoNotOptimize(rep.steps);
  }
}
void BM_ElasticTimeLoopNoEffects(benchmark::State& state) { run_loop(state, false); }
void BM_ElasticTimeLoopIdleCreep(benchmark::State& state) { run_loop(state, true); }

/// The creep update kernels at the working point of a dwell (1100 degC, the tension state): the
/// Norton rate of every particle from Zhou's stress, and set_state (creep strains -> the bonds'
/// eigen-elongations). Items = particles.
struct CreepPoint {
  Scene s;
  EffectContext ctx;
  std::unique_ptr<Effect> creep;
  std::vector<double> u, state, rate;
  ParticleStress stress;
  explicit CreepPoint(int n, const std::string& params = "") : s(n), creep(make_effect("norton_creep", params)) {
    ctx.lattice = &s.lat;
    ctx.materials = &s.mats;
    ctx.micro = s.micro;
    ctx.temperature = 1100;
    creep->init(ctx);
    ImplicitSolver solver(s.lat, s.map);
    u = solver.solve(s.load.f_unit, 1.0);
    std::vector<double> fi;
    std::vector<BondForces> bf;
    internal_forces(s.lat, u, Kinematics::kLinear, fi, &bf);
    stress = zhou_stress(s.lat, std::vector<double>(u.size(), 0.0), bf);
    ctx.u = &u;
    ctx.stress = &stress;
    creep->get_state(state);
    for (std::size_t k = 0; k < state.size(); ++k) state[k] = 1e-4 * double(k % 7) / 7.0;
  }
};

void BM_CreepRate(benchmark::State& state) {
  set_quiet(true);
  CreepPoint c(int(state.range(0)));
  for (auto _ : state) {
    c.creep->rate(c.ctx, c.rate);
    benchmark::DoNotOptimize(c.rate.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

/// The same rate with stress_smoothing = "halo" (4 mean radii): two halo means per component on
/// top of the Norton law; the row scaling is built by the first call (before the timing).
void BM_CreepRateHalo(benchmark::State& state) {
  set_quiet(true);
  CreepPoint c(int(state.range(0)), "stress_smoothing = \"halo\"");
  c.creep->rate(c.ctx, c.rate);
  for (auto _ : state) {
    c.creep->rate(c.ctx, c.rate);
    benchmark::DoNotOptimize(c.rate.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

/// The one-off cost of the halo: neighbour lists and the symmetric Sinkhorn scaling (again after
/// each tgo_growth conversion).
void BM_HaloSetup(benchmark::State& state) {
  set_quiet(true);
  CreepPoint c(int(state.range(0)));
  for (auto _ : state) {
    HaloSmoothing h(c.s.lat, 4.0);
    h.update(c.s.lat, c.stress.omega);
    benchmark::DoNotOptimize(h.mean_halo_size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_CreepSetState(benchmark::State& state) {
  set_quiet(true);
  CreepPoint c(int(state.range(0)));
  for (auto _ : state) {
    c.creep->set_state(c.ctx, c.state);
    benchmark::DoNotOptimize(c.s.lat.bonds.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_ZhouStress(benchmark::State& state) {
  set_quiet(true);
  CreepPoint c(int(state.range(0)));
  std::vector<double> fi;
  std::vector<BondForces> bf;
  internal_forces(c.s.lat, c.u, Kinematics::kLinear, fi, &bf);
  const std::vector<double> zero(c.u.size(), 0.0);
  for (auto _ : state) {
    auto st = zhou_stress(c.s.lat, zero, bf);
    benchmark::DoNotOptimize(st.xx.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

BENCHMARK(BM_CreepRate)->Arg(45000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CreepRateHalo)->Arg(45000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HaloSetup)->Arg(45000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CreepSetState)->Arg(45000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ZhouStress)->Arg(45000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ElasticPlainSolver)->Arg(10000)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ElasticTimeLoopNoEffects)->Arg(10000)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ElasticTimeLoopIdleCreep)->Arg(10000)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
