#pragma once
// `--set KEY=VALUE`: command-line edits of the case tree, applied before validation so
// that an overridden value meets exactly the checks a written one would.
#include <string>
#include <vector>

#include "coupling/case_schema.h"
#include "coupling/case_tree.h"

namespace isphbs {

/// Applies each "KEY=VALUE" in order. KEY is a dotted path with list indices
/// (bodies.0.density, fluid.gravity.1); it must be a path of `spec`, and an index must name
/// an existing entry. VALUE is read as YAML (a scalar, or a flow list or map, which replaces
/// the whole value). Maps on the way that the file lacks are created, so any known key
/// may be set. Relative file paths given this way are, like those in the file, relative to
/// the case file, so that a case and its --set lines mean the same from any directory.
/// Replaced values remember the argument, and errors about them quote it.
void apply_overrides(CaseDocument& document, const MapSpec& spec,
                     const std::vector<std::string>& overrides);

}  // namespace isphbs
