// "Did you mean ...?" for unknown names in input files and on command lines.
// A Levenshtein edit distance and the closest of a list of valid names, so that a message can
// say `unknown key 'Ee' in [layers.BC]; did you mean 'E'?` and list the valid names. The one
// implementation: the materials, effects and scene readers use it.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace tbc {

/// Levenshtein distance (insertions, deletions, substitutions, each cost 1) between a and b.
/// Case-sensitive.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word` by edit distance (case-insensitive), or "" when none is close
/// enough: the distance must be at most max(1, word.size() / 3) + 1, so that a typo is matched and
/// an unrelated word is not. Ties go to the earlier candidate.
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

/// "; did you mean 'X'?" when closest_match finds X, otherwise "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

/// The names joined as "a, b, c" (in the given order).
std::string join_names(const std::vector<std::string>& names, std::string_view separator = ", ");

}  // namespace tbc
