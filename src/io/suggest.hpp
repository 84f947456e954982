#pragma once
// "Did you mean": the nearest of a list of names, for unknown keys, tables and options.

#include <algorithm>
#include <string>
#include <string_view>

namespace boidloop::io {

/// The optimal string alignment distance of a and b without case: an insertion, a deletion, a
/// substitution or a swap of two neighbouring characters each cost one.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// Names further than this from every candidate get no suggestion.
inline constexpr std::size_t kMaxSuggestionDistance = 3;

/// The candidate closest to `name` (ties to the earlier one), or "" when none is within
/// kMaxSuggestionDistance; `name_of` maps a candidate to its name.
template <class Range, class NameOf>
std::string closest_name(std::string_view name, const Range& candidates, NameOf name_of) {
  std::string best;
  std::size_t best_distance = kMaxSuggestionDistance + 1;
  for (const auto& c : candidates) {
    const std::string_view candidate = name_of(c);
    // The distance is at least the difference in length: a long name (a megabyte pasted by
    // mistake) is far from every candidate without computing it.
    const std::size_t gap = name.size() > candidate.size() ? name.size() - candidate.size()
                                                           : candidate.size() - name.size();
    if (gap > kMaxSuggestionDistance) continue;
    const std::size_t d = edit_distance(name, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = std::string(candidate);
    }
  }
  return best;
}

/// The same over a list of names.
template <class Range>
std::string closest_name(std::string_view name, const Range& candidates) {
  return closest_name(name, candidates, [](std::string_view c) { return c; });
}

}  // namespace boidloop::io
