// The registry of effects: name -> (parameter schema, factory), built from the TBC_EFFECT lines
// that CMake gathers from libs/effects/*/*.cpp into the generated effects_list.inc. Adding an
// effect touches no file here. Scene tables are validated against the schema: unknown keys, wrong
// types and out-of-range values are reported all together, each as
//   scene.toml:23: [effects.norton_creep] safety = -1: must be in (0, 1.5] (-)
// with a "did you mean" for unknown names and keys.
#pragma once
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "tbc/effects/effect.hpp"

namespace tbc {

/// Registered effect names, sorted.
std::vector<std::string> known_effects();

/// The parameter schema of a registered effect; InputError listing the known names otherwise.
const std::vector<ParamSpec>& effect_schema(const std::string& name);

/// Makes an effect from already validated parameters.
std::unique_ptr<Effect> make_effect(const std::string& name, const EffectParams& params);

/// Makes an effect from the body of its TOML table ("safety = 0.5\nplane = 'stress'"; empty:
/// defaults). `source` names the text in messages. InputError listing every problem.
std::unique_ptr<Effect> make_effect(const std::string& name, std::string_view table_body,
                                    const std::string& source = "effect");

/// The effects of a scene: every sub-table of the top-level [effects] table of `scene_text`, in
/// file order (other top-level tables are ignored here; the scene parser owns them). An effect is
/// on iff its table is present. InputError listing every problem (unknown effect names, keys,
/// types, ranges) with file:line.
std::vector<std::unique_ptr<Effect>> parse_effects(std::string_view scene_text,
                                                   const std::string& source);

/// Parameters resolved against a schema: the defaults (no table given).
EffectParams default_params(const std::vector<ParamSpec>& schema);

/// "key = value unit" lines of resolved parameters, in schema order.
std::vector<std::string> describe_params(const std::vector<ParamSpec>& schema, const EffectParams& p);

}  // namespace tbc
