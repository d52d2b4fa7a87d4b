#pragma once
// The case file as a YAML tree that remembers where every value came from: its line and
// column in the file, or the --set argument that replaced it. yaml-cpp's own nodes are
// converted once, on reading, because they cannot report duplicate keys and share
// structure on assignment; a plain value tree is easier to validate, edit and emit.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "coupling/case_error.h"

namespace isphbs {

struct CaseNode {
  enum class Kind { null, scalar, sequence, map };

  Kind kind = Kind::null;
  std::string text;                ///< scalar value as written
  bool quoted = false;             ///< written in quotes or tagged: a string, never a number
  YamlMark mark;                   ///< of the value; unknown for defaults and --set values
  std::string key;                 ///< when this node is a map entry
  YamlMark key_mark;               ///< of that key in the file
  std::string origin;              ///< "--set KEY=VALUE" when the value came from the command line
  std::vector<CaseNode> children;  ///< sequence items, or map entries in order

  static CaseNode scalar(std::string text, bool quoted = false);
  static CaseNode sequence();
  static CaseNode map();

  bool is_null() const { return kind == Kind::null; }
  bool is_scalar() const { return kind == Kind::scalar; }
  bool is_sequence() const { return kind == Kind::sequence; }
  bool is_map() const { return kind == Kind::map; }

  const CaseNode* child(std::string_view name) const;
  CaseNode* child(std::string_view name);
  /// Appends a map entry and returns it.
  CaseNode& add(std::string name, CaseNode value);
};

/// Parses one YAML document; syntax errors and duplicate keys become CaseError at their mark.
CaseNode parse_yaml(std::string_view text, const std::string& file_label);

/// Block YAML, with short lists (points, names) in flow style so a polygon stays on one line.
std::string emit_yaml(const CaseNode& root);

/// One-line flow YAML of a value, for messages and documentation.
std::string flow_yaml(const CaseNode& value);

/// Marks `value` and everything below it as coming from `origin`, without a file position.
void set_origin(CaseNode& value, const std::string& origin);

// ---- dotted key paths: "bodies.0.position" ----

std::string join_path(std::string_view parent, std::string_view key);
std::string join_path(std::string_view parent, std::size_t index);
std::vector<std::string> split_path(std::string_view path);

/// The node at `path` (map keys and list indices), or nullptr.
const CaseNode* find_node(const CaseNode& root, std::string_view path);
CaseNode* find_node(CaseNode& root, std::string_view path);

/// Every key and list entry that the file itself wrote, with its mark: key marks for map
/// entries, the value's mark for list entries.
std::map<std::string, YamlMark, std::less<>> index_marks(const CaseNode& root);

/// A parsed case file: its tree and its name, so that any check can raise a located error.
struct CaseDocument {
  std::string file;
  CaseNode root;

  /// An error about the value at `path`: located at its key in the file, or, for values
  /// given by --set, naming the argument; for absent values, at the nearest ancestor.
  CaseError error_at(std::string_view path, const std::string& message) const;
};

}  // namespace isphbs
