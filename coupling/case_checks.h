#pragma once
// Checks of a case that look across keys — geometry, names and the references between
// them, files on disk — and need no scene. Run after schema validation and binding.
#include <filesystem>

#include "coupling/case_config.h"
#include "coupling/case_tree.h"

namespace isphbs {

/// Makes the relative file paths of the case (motion tables, reference data) absolute
/// against `case_directory`, in `config` and in the tree (so the resolved YAML reads the
/// same files from anywhere), and checks that each file exists and can be read.
void resolve_case_files(CaseConfig& config, CaseDocument& document,
                        const std::filesystem::path& case_directory);

/// Geometry, uniqueness of names, cross references and per-model requirements; throws
/// the first CaseError, located at the offending key.
void check_case(const CaseConfig& config, const CaseDocument& document);

}  // namespace isphbs
