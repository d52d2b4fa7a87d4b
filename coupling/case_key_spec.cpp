// What the schema table is made of, and the generic walks over it: lookup, visiting
// every key, and binding a validated tree into CaseConfig.
#include <cmath>

#include "coupling/case_scalar.h"
#include "coupling/case_schema.h"
#include "coupling/case_schema_builder.h"

namespace isphbs {

std::string_view type_name(ValueType type) {
  switch (type) {
    case ValueType::number:
      return "a number";
    case ValueType::integer:
      return "an integer";
    case ValueType::string:
      return "a string";
    case ValueType::boolean:
      return "true or false";
    case ValueType::vec2:
      return "a point [x, y]";
    case ValueType::vec2_list:
      return "a list of points [[x, y], ...]";
    case ValueType::string_list:
      return "a list of names [a, b, ...]";
    case ValueType::map:
      return "a map of keys";
    case ValueType::map_list:
      return "a list of maps";
  }
  return "a value";
}

bool NumberRange::contains(double value) const {
  const bool above_lo = lo_open ? value > lo : value >= lo;
  const bool below_hi = hi_open ? value < hi : value <= hi;
  return above_lo && below_hi;
}

std::string NumberRange::describe() const {
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return std::string("in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " +
           format_number(hi) + (hi_open ? ")" : "]");
  if (has_lo) return (lo_open ? "> " : ">= ") + format_number(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + format_number(hi);
  return "any";
}

const KeySpec* MapSpec::find(std::string_view name) const {
  for (const KeySpec& key : keys)
    if (key.name == name) return &key;
  return nullptr;
}

std::vector<std::string> MapSpec::names() const {
  std::vector<std::string> out;
  for (const KeySpec& key : keys) out.push_back(key.name);
  return out;
}

namespace {

void visit_keys(const MapSpec& spec, const std::string& prefix,
                const std::function<void(const std::string&, const KeySpec&)>& visit) {
  for (const KeySpec& key : spec.keys) {
    const std::string path = join_path(prefix, key.name);
    visit(path, key);
    if (key.entries == nullptr) continue;
    const bool indexed = key.type == ValueType::map_list && !key.single_map;
    visit_keys(*key.entries, indexed ? join_path(path, "*") : path, visit);
  }
}

}  // namespace

void for_each_key(const MapSpec& spec,
                  const std::function<void(const std::string& path, const KeySpec& key)>& visit) {
  visit_keys(spec, "", visit);
}

namespace schema {

void bind_map(const MapSpec& spec, const CaseNode& map, const std::any& owner,
              const std::string& key_path) {
  for (const KeySpec& key : spec.keys)
    if (const CaseNode* value = map.child(key.name))
      key.bind(owner, *value, join_path(key_path, key.name));
}

}  // namespace schema

CaseConfig bind_case(const CaseNode& root) {
  CaseConfig config;
  schema::bind_map(case_schema(), root, std::any(&config), "");
  return config;
}

}  // namespace isphbs
