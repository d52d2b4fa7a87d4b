#pragma once
// The output directory of a run (`--out DIR`, default out/<name>; docs/case-format.md).
#include <filesystem>

namespace isphbs {

/// Makes `path` a directory, creating missing parents; an existing directory is reused
/// (its files are replaced by the run's). Throws std::runtime_error naming the path if it,
/// or one of its parents, exists but is not a directory, or if it cannot be created.
/// Returns `path`.
std::filesystem::path prepare_run_directory(const std::filesystem::path& path);

}  // namespace isphbs
