// Checkpoints of the time loop (issue 9): a run resumed from an Archive taken between increments
// ends bit-identical to the uninterrupted run (every double compared exactly), checkpointing does
// not perturb a run, a stop request checkpoints and throws Interrupted, and NaN/Inf in the state
// stops the run naming the bond or the state entry and the time. A BC/TC bilayer in plane strain
// with thermal expansion, temperature-dependent moduli and Norton creep (creep_ezz and the CG
// factor reuse are part of the state), 25 -> 1100 degC in 300 s and a dwell.
#include <gtest/gtest.h>

#include <csignal>
#include <cstring>

#include "effects_test_util.hpp"
#include "tbc/core/archive.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/effects/registry.hpp"
#include "tbc/effects/time_loop.hpp"
#include "tbc/materials/material_file.hpp"

namespace {
using namespace tbc;

const char* kEffects = "[effects.thermal_expansion]\n[effects.temperature_dependent_elasticity]\n[effects.norton_creep]\n";

struct LoopRun {
  std::vector<std::vector<double>> frames;  ///< u at each output
  TimeLoopReport report;
};

/// The bilayer run; `configure` may add checkpoint/stop/resume options. Every call builds the
/// lattice and the effects afresh, as a new process would.
LoopRun run(const std::function<void(TimeLoopOptions&)>& configure = {}, std::vector<std::unique_ptr<Effect>> fx = {}) {
  const Packing pk = test::rectangle_packing(6e-6, 6e-6, 300, 4, 3e-6);
  const double ratio = test::micro_ratio(pk, 0.5);
  std::map<std::uint8_t, MicroMaterial> micro = {{kBondCoat, {183e9 * ratio, 0.5, 1.0}}, {kTopCoat, {17.5e9 * ratio, 0.5, 1.0}}};
  Lattice lat = build_lattice(pk, micro);
  const MaterialSet mats = read_material_set(std::string(TBC_SOURCE_DIR) + "/data/materials/tbc_paper.toml");
  const DofMap map = make_dof_map(lat, {{BcKind::kSymmetry, "left", {}, {}, {}, {}}, {BcKind::kSymmetry, "bottom", {}, {}, {}, {}}});
  MechanicalLoad load;
  load.f_unit.assign(lat.dofs(), 0.0);
  if (fx.empty()) fx = parse_effects(kEffects, "checkpoint.toml");
  TimeLoopOptions opt;
  opt.plane_strain = true;
  opt.output_times = {0, 150, 300, 600, 1200};
  opt.tolerance = 1e-2;
  LoopRun r;
  opt.on_output = [&](const TimeLoopFrame& f) { r.frames.push_back(*f.u); };
  if (configure) configure(opt);
  r.report = run_time_loop(lat, map, mats, micro, load, TemperatureHistory::table({0, 300, 1200}, {25, 1100, 1100}), fx, opt);
  return r;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(Checkpoint, ResumedRunIsBitIdenticalToTheUninterruptedOne) {
  const LoopRun ref = run();
  ASSERT_GT(ref.report.steps, 12u);
  ASSERT_GT(ref.report.refinement_iterations, 0u) << "the factor reuse (CG) should be part of the tested state";
  // Checkpoints after every increment change nothing.
  std::vector<Archive> saved;
  std::vector<std::size_t> frames_at;
  std::size_t frames = 0;
  const LoopRun every = run([&](TimeLoopOptions& o) {
    o.checkpoint_due = [](std::size_t) { return true; };
    o.on_checkpoint = [&](Archive& a) { saved.push_back(a), frames_at.push_back(frames); };
    auto out = o.on_output;
    o.on_output = [&, out](const TimeLoopFrame& f) { out(f), ++frames; };
  });
  ASSERT_EQ(every.frames.size(), ref.frames.size());
  for (std::size_t k = 0; k < ref.frames.size(); ++k) EXPECT_TRUE(same_bits(every.frames[k], ref.frames[k])) << "frame " << k;
  ASSERT_EQ(saved.size(), ref.report.steps);
  // Resumed from an early, a middle (inside an output interval) and a late checkpoint.
  for (std::size_t c : {std::size_t(2), saved.size() / 2, saved.size() - 2}) {
    const LoopRun res = run([&](TimeLoopOptions& o) { o.resume = &saved[c]; });
    ASSERT_EQ(res.frames.size() + frames_at[c], ref.frames.size()) << "checkpoint " << c;
    for (std::size_t k = 0; k < res.frames.size(); ++k)
      EXPECT_TRUE(same_bits(res.frames[k], ref.frames[frames_at[c] + k])) << "checkpoint " << c << ", frame " << frames_at[c] + k;
    EXPECT_EQ(res.report.steps, ref.report.steps);
    EXPECT_EQ(res.report.factorisations, ref.report.factorisations);
    EXPECT_EQ(res.report.step_size, ref.report.step_size);
  }
}

TEST(Checkpoint, StopRequestWritesACheckpointAndThrowsInterrupted) {
  int checkpoints = 0, polls = 0;
  try {
    run([&](TimeLoopOptions& o) {
      o.on_checkpoint = [&](Archive&) { ++checkpoints; };
      o.checkpoint_due = [](std::size_t) { return false; };
      o.stop_requested = [&] { return ++polls == 3 ? SIGTERM : 0; };  // polled once per increment
    });
    FAIL() << "expected Interrupted";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.signal(), SIGTERM);
    EXPECT_NE(std::string(e.what()).find("stopped by SIGTERM after increment 3"), std::string::npos) << e.what();
  }
  EXPECT_EQ(checkpoints, 1);
}

/// Sets bond 7's rest length to NaN in the first increment that ends after 100 s.
class PoisonBond : public Effect {
 public:
  std::string name() const override { return "poison_bond"; }
  unsigned hooks() const override { return kHookIncrement; }
  void end_increment(EffectContext& ctx, double, double t1) override {
    if (t1 > 100) ctx.lattice->bonds[7].rest_length = std::numeric_limits<double>::quiet_NaN();
  }
};

/// A rate state whose entry 4 turns NaN after 100 s. (The error estimate does not see it: max()
/// passes NaN by; the check of the accepted state does.)
class PoisonRate : public Effect {
 public:
  std::string name() const override { return "poison_rate"; }
  unsigned hooks() const override { return kHookRate; }
  std::size_t state_size() const override { return 6; }
  void get_state(std::vector<double>& s) const override { s = y_; }
  void set_state(EffectContext&, const std::vector<double>& s) override { y_ = s; }
  void rate(const EffectContext& ctx, std::vector<double>& r) const override {
    r.assign(6, 1e-6);
    if (ctx.time > 100) r[4] = std::numeric_limits<double>::quiet_NaN();
  }
  double state_scale(const EffectContext&) const override { return 1e-3; }

 private:
  std::vector<double> y_ = std::vector<double>(6, 0.0);
};

TEST(Checkpoint, NonFiniteBondStopsTheRunNamingBondAndTime) {
  std::vector<std::unique_ptr<Effect>> fx = parse_effects("[effects.thermal_expansion]\n", "nan.toml");
  fx.push_back(std::make_unique<PoisonBond>());
  try {
    run({}, std::move(fx));
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("non-finite rest length of bond 7 (particles "), std::string::npos) << m;
    EXPECT_NE(m.find("time loop at t = 150 s"), std::string::npos) << m;
  }
}

TEST(Checkpoint, NonFiniteRateStopsTheRunNamingTheStateEntry) {
  std::vector<std::unique_ptr<Effect>> fx;
  fx.push_back(std::make_unique<PoisonRate>());
  try {
    run({}, std::move(fx));
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("non-finite state of effect poison_rate: state entry 4"), std::string::npos) << m;
    EXPECT_NE(m.find("(time loop at t = "), std::string::npos) << m;
  }
}

}  // namespace
