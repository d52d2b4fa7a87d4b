#pragma once
// The one error type of case-file handling: every bad input names the file, the dotted
// key path and, where the value came from the file, its line and column, so that a user
// can jump straight to it (docs/case-format.md, "Errors").
#include <stdexcept>
#include <string>

namespace isphbs {

/// A position in a YAML file, 1-based; 0 means unknown (a default, a --set value).
struct YamlMark {
  int line = 0;
  int column = 0;
  bool known() const { return line > 0; }
  friend bool operator==(const YamlMark&, const YamlMark&) = default;
};

/// An invalid case: what() is one line, `FILE:LINE:COL: KEY.PATH: message`, with
/// LINE:COL left out when unknown and KEY.PATH left out when the error concerns the
/// file as a whole (syntax errors, a missing file).
class CaseError : public std::runtime_error {
 public:
  CaseError(std::string file, std::string key_path, int line, int column, std::string message);
  CaseError(std::string file, std::string key_path, YamlMark mark, std::string message);

  // Read-only: what() is formatted from these once, at construction.
  const std::string file;
  const std::string key_path;  ///< dotted, list indices as numbers: bodies.0.position
  const int line;              ///< 1-based, 0 = unknown
  const int column;            ///< 1-based, 0 = unknown
  const std::string message;
};

}  // namespace isphbs
