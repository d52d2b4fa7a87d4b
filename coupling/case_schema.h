#pragma once
// The schema of a case file: for every key, its type, whether it is required or what its
// default is, its allowed range or values, its unit and meaning, and where it lands in
// CaseConfig. One table (case_schema.cpp) drives validation (case_validation.cpp),
// --set (case_overrides.cpp), typed reading (bind_case) and docs/case-format.md.
#include <any>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "coupling/case_config.h"
#include "coupling/case_tree.h"

namespace isphbs {

enum class ValueType {
  number,  ///< finite real
  integer,
  string,
  boolean,
  vec2,         ///< [x, y]
  vec2_list,    ///< [[x, y], ...]
  string_list,  ///< [a, b, ...]
  map,          ///< nested keys
  map_list,     ///< list of maps with the same keys
};

/// Bound of every coordinate of a point (and component of a vector) in a case, m or SI.
constexpr double max_coordinate = 1.0e9;

/// "a number", "a list of [x, y] points", ... for messages and documentation.
std::string_view type_name(ValueType type);

/// An interval of allowed numbers, open or closed at either end.
struct NumberRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  bool contains(double value) const;
  /// "> 0", ">= 1", "in (0, 1]" — also the text of docs/case-format.md.
  std::string describe() const;
};

constexpr NumberRange above(double lo) {
  return {lo, NumberRange{}.hi, true, false};
}
constexpr NumberRange at_least(double lo) {
  return {lo, NumberRange{}.hi, false, false};
}
constexpr NumberRange at_most(double hi) {
  return {NumberRange{}.lo, hi, false, false};
}
constexpr NumberRange between(double lo, double hi, bool lo_open = false, bool hi_open = false) {
  return {lo, hi, lo_open, hi_open};
}

enum class Presence {
  required,   ///< no default: the case must give it
  defaulted,  ///< absent means `default_value`
  optional,   ///< absent means "not given" (a std::optional in CaseConfig, or a choice)
};

struct MapSpec;

/// Writes a validated value into the typed config. `owner` holds a pointer to the struct
/// that owns the key (std::any checks the type on the way out); `key_path` names the value.
using Binder =
    std::function<void(const std::any& owner, const CaseNode& value, const std::string& key_path)>;

struct KeySpec {
  std::string name;
  ValueType type = ValueType::number;
  Presence presence = Presence::defaulted;
  CaseNode default_value;                    ///< when defaulted
  std::optional<NumberRange> range;          ///< numbers, integers
  std::vector<std::string> choices;          ///< strings, or each entry of a string list
  std::size_t min_entries = 0;               ///< lists
  std::optional<std::size_t> exact_entries;  ///< lists of a fixed length (a joint's two bodies)
  bool distinct_entries = false;             ///< string lists: no entry twice
  std::string only_with;                     ///< a sibling key this key needs (surface → box)
  /// map_list: a single map is accepted too, as a list of that one entry whose key path has
  /// no index (`waves.absorber: {from, to}` as it was before it took a list).
  bool single_map = false;
  std::string unit;                          ///< SI, "-" when dimensionless, "" when not a quantity
  std::string description;
  std::shared_ptr<const MapSpec> entries;  ///< keys of a map, or of each map of a list
  Binder bind;
};

/// Sets of sibling keys of which at most one set may appear, and exactly one if
/// `required`: a block is a `box` or a `polygon`, a body has a `density` or a `mass`.
struct Alternatives {
  std::vector<std::vector<std::string>> groups;
  bool required = true;
  std::string advice;  ///< appended when more than one set is given
};

struct MapSpec {
  explicit(false) MapSpec(std::vector<KeySpec> keys_, std::vector<Alternatives> alternatives_ = {})
      : keys(std::move(keys_)), alternatives(std::move(alternatives_)) {}

  std::vector<KeySpec> keys;
  std::vector<Alternatives> alternatives;

  const KeySpec* find(std::string_view name) const;
  std::vector<std::string> names() const;
};

/// The whole case file.
const MapSpec& case_schema();

/// Visits every key of `spec` depth first, in table order, with its path; the entries of
/// lists of maps appear as `*` (bodies.*.density), except those of a list that may be
/// written as a single map, which appear as in that map (waves.absorber.from).
void for_each_key(const MapSpec& spec,
                  const std::function<void(const std::string& path, const KeySpec& key)>& visit);

/// Reads a validated, default-complete tree into CaseConfig through the schema's binders.
CaseConfig bind_case(const CaseNode& root);

}  // namespace isphbs
