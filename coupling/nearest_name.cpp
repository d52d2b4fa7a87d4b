#include "coupling/nearest_name.h"

#include <algorithm>

namespace isphbs {

std::size_t spelling_distance(std::string_view a, std::string_view b) {
  // d[i][j]: distance between the first i characters of a and the first j of b.
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t replace = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + replace});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

std::optional<std::string> nearest_name(std::string_view written,
                                        const std::vector<std::string>& known) {
  const std::size_t allowed = std::max<std::size_t>(2, written.size() / 3);
  std::optional<std::string> best;
  std::size_t best_distance = allowed + 1;
  for (const std::string& name : known) {
    const std::size_t distance = spelling_distance(written, name);
    if (distance < best_distance) {
      best = name;
      best_distance = distance;
    }
  }
  if (best) return best;
  // "max_iter" is far from "max_iterations" by edits but plainly meant it.
  std::optional<std::string> abbreviated;
  for (const std::string& name : known) {
    if (written.size() < 3 || !name.starts_with(written)) continue;
    if (abbreviated) return std::nullopt;
    abbreviated = name;
  }
  return abbreviated;
}

std::string suggestion_for(std::string_view written, const std::vector<std::string>& known) {
  if (const auto near = nearest_name(written, known)) return " (did you mean '" + *near + "'?)";
  std::string list;
  for (const std::string& name : known) list += (list.empty() ? "" : ", ") + name;
  return " (expected one of: " + list + ")";
}

}  // namespace isphbs
