#pragma once
// Checks a case tree against the schema and completes it with the defaults.
#include "coupling/case_schema.h"
#include "coupling/case_tree.h"

namespace isphbs {

/// Checks `document.root` against `spec`, key by key in document order: unknown keys
/// (with the nearest known one), types, finiteness, ranges, allowed values, list lengths,
/// required keys and one-of shapes. Missing defaulted keys are added and every map is put
/// in table order, so the tree becomes the fully resolved case. Throws the first CaseError.
void validate_and_complete(CaseDocument& document, const MapSpec& spec);

}  // namespace isphbs
