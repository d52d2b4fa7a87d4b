#pragma once
// Suggestions for misspelt keys and values: "fluid.dxx: unknown key (did you mean 'dx'?)".
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace isphbs {

/// Optimal string alignment distance: inserting, deleting or replacing a character, or
/// swapping two neighbours ("desnity"), each costs 1.
std::size_t spelling_distance(std::string_view a, std::string_view b);

/// The known name `written` most likely meant: the closest within a third of its length
/// (at least 2 edits), else the only known name it abbreviates; none if neither.
std::optional<std::string> nearest_name(std::string_view written,
                                        const std::vector<std::string>& known);

/// " (did you mean 'dx'?)" when a name is near, else " (expected one of: a, b, c)".
std::string suggestion_for(std::string_view written, const std::vector<std::string>& known);

}  // namespace isphbs
