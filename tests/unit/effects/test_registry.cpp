// The registry and the scene tables: every effect registered by its TBC_EFFECT line, unknown
// names and keys rejected with the valid ones and a suggestion, ranges and types checked with
// file:line, all problems reported together; the temperature history and its preset.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "tbc/core/errors.hpp"
#include "tbc/effects/registry.hpp"
#include "tbc/effects/temperature_history.hpp"

namespace {
using namespace tbc;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Registry, KnowsTheFourEffects) {
  const auto names = known_effects();
  for (const char* n : {"norton_creep", "temperature_dependent_elasticity", "tgo_growth", "thermal_expansion"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  for (const auto& n : names) EXPECT_EQ(make_effect(n, "")->name(), n);
}

TEST(Registry, UnknownEffectListsKnownAndSuggests) {
  const std::string m = error_of([] { parse_effects("[effects.norton_crep]\n", "scene.toml"); });
  EXPECT_NE(m.find("scene.toml:1: unknown effect 'norton_crep'; did you mean 'norton_creep'?"), std::string::npos) << m;
  // Every registered effect, sorted (the list grows with each effect folder).
  std::string known;
  for (const auto& n : known_effects()) known += (known.empty() ? "" : ", ") + n;
  EXPECT_NE(known.find("bond_failure, norton_creep, "), std::string::npos) << known;
  EXPECT_NE(m.find("known effects: " + known), std::string::npos) << m;
}

TEST(Registry, EveryBadKeyReportedWithLineUnitAndSuggestion) {
  const std::string scene =
      "[mesh]\nfile = 'x.h5'\n"                          // other tables belong to the scene parser
      "[effects.norton_creep]\nhalo_radus = 4\n"          // line 4
      "safety = -1\n"                                    // line 5
      "norton_form = 'papr'\n"                           // line 6
      "[effects.tgo_growth]\nonset_temperature = 'hot'\n";  // line 8
  const std::string m = error_of([&] { parse_effects(scene, "s.toml"); });
  EXPECT_NE(m.find("s.toml:4: [effects.norton_creep] unknown key 'halo_radus'; did you mean 'halo_radius'?"), std::string::npos) << m;
  EXPECT_NE(m.find("s.toml:5: [effects.norton_creep] safety = -1: must be in (0, 1.5] (-)"), std::string::npos) << m;
  EXPECT_NE(m.find("s.toml:6: [effects.norton_creep] norton_form = 'papr': must be one of von_mises, paper; did you mean 'paper'?"),
            std::string::npos) << m;
  EXPECT_NE(m.find("s.toml:8: [effects.tgo_growth] onset_temperature: must be a number (degC)"), std::string::npos) << m;
}

// norton_creep's `tolerance` never reached the time loop, whose [solver] step_tolerance controls
// the error of every rate effect: a scene that gives it is told where the setting is.
TEST(Registry, RetiredKeySaysWhereItsSettingWent) {
  const std::string m = error_of([] { parse_effects("[effects.norton_creep]\ntolerance = 1e-4\n", "s.toml"); });
  EXPECT_NE(m.find("s.toml:2: [effects.norton_creep] tolerance: not a key of this effect any more: "), std::string::npos) << m;
  EXPECT_NE(m.find("[solver] step_tolerance"), std::string::npos) << m;
  for (const auto& p : effect_schema("norton_creep")) EXPECT_NE(p.key, "tolerance");
}

TEST(Registry, EffectsInFileOrderAndOnlyThoseGiven) {
  const auto fx = parse_effects("[effects.tgo_growth]\n[effects.thermal_expansion]\n", "s.toml");
  ASSERT_EQ(fx.size(), 2u);
  EXPECT_EQ(fx[0]->name(), "tgo_growth");
  EXPECT_EQ(fx[1]->name(), "thermal_expansion");
  EXPECT_TRUE(parse_effects("[mesh]\n", "s.toml").empty());
  // Hooks: creep is a rate effect only; thermal expansion a temperature effect only.
  EXPECT_EQ(make_effect("norton_creep", "")->hooks(), unsigned(kHookRate));
  EXPECT_EQ(make_effect("thermal_expansion", "")->hooks(), unsigned(kHookTemperature));
}

TEST(TemperatureHistory, ReferenceCyclePoints) {
  const auto h = TemperatureHistory::preset("reference_cycle");
  EXPECT_DOUBLE_EQ(h(0), 25);
  EXPECT_DOUBLE_EQ(h(kCycleA), 1100);
  EXPECT_DOUBLE_EQ(h(150), 562.5);
  EXPECT_DOUBLE_EQ(h(kCycleB), 1100);
  EXPECT_DOUBLE_EQ(h(kCycleC), 1100);
  EXPECT_DOUBLE_EQ(h(kCycleD), 25);
  EXPECT_DOUBLE_EQ(h(1e6), 25);  // held
  EXPECT_NEAR(h.time_above(1100, kCycleD), 36000, 1e-9);
  EXPECT_NEAR(h.time_above(700, kCycleD), 36000 + 2 * 300 * 400.0 / 1075, 1e-9);
  EXPECT_NE(error_of([] { TemperatureHistory::preset("reference_cylce"); }).find("did you mean 'reference_cycle'"),
            std::string::npos);
  EXPECT_NE(error_of([] { TemperatureHistory::table({0, 0}, {25, 30}); }).find("strictly"), std::string::npos);
}

}  // namespace
