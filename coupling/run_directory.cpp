#include "coupling/run_directory.h"

#include <stdexcept>
#include <system_error>

namespace isphbs {

std::filesystem::path prepare_run_directory(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  if (path.empty()) throw std::runtime_error("output directory: empty path");
  // Checked first so that the message says what is wrong rather than "File exists".
  if (fs::exists(path) && !fs::is_directory(path))
    throw std::runtime_error("output directory '" + path.string() +
                             "' exists and is not a directory; choose another --out");
  std::error_code error;
  fs::create_directories(path, error);
  if (error || !fs::is_directory(path))
    throw std::runtime_error("output directory '" + path.string() + "' cannot be created: " +
                             (error ? error.message() : "a parent is not a directory"));
  return path;
}

}  // namespace isphbs
