#include "coupling/case_validation.h"

#include <algorithm>
#include <climits>
#include <cmath>

#include "coupling/case_scalar.h"
#include "coupling/nearest_name.h"

namespace isphbs {
namespace {

/// Where a node was written: its key for map entries, itself for list entries.
YamlMark location(const CaseNode& node) {
  return node.key_mark.known() ? node.key_mark : node.mark;
}

std::string shown(const CaseNode& node) {
  switch (node.kind) {
    case CaseNode::Kind::null:
      return "nothing";
    case CaseNode::Kind::scalar:
      return node.quoted ? "the string \"" + node.text + "\"" : "'" + node.text + "'";
    case CaseNode::Kind::sequence:
      return "a list";
    case CaseNode::Kind::map:
      return "a map";
  }
  return "";
}

std::string joined(const std::vector<std::string>& names, const char* separator) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : separator) + name;
  return out;
}

std::string plural(std::size_t n, std::string noun) {
  if (n != 1) noun = noun.ends_with('y') ? noun.substr(0, noun.size() - 1) + "ies" : noun + "s";
  return std::to_string(n) + " " + noun;
}

class Validator {
 public:
  explicit Validator(const std::string& file) : file_(file) {}

  void map(const MapSpec& spec, CaseNode& node, const std::string& path) {
    if (!node.is_map()) fail(node, path, "expected a map of keys, got " + shown(node));
    refuse_unknown_keys(spec, node, path);
    add_defaults(spec, node);
    for (CaseNode& child : node.children)
      value(*spec.find(child.key), child, join_path(path, child.key));
    for (const KeySpec& key : spec.keys)
      if (key.presence == Presence::required && node.child(key.name) == nullptr)
        fail(node, join_path(path, key.name), "required key is missing (" + key.description + ")");
    for (const Alternatives& alternatives : spec.alternatives) one_of(alternatives, node, path);
    for (const CaseNode& child : node.children) {
      const KeySpec& key = *spec.find(child.key);
      if (!key.only_with.empty() && node.child(key.only_with) == nullptr)
        fail(child, join_path(path, child.key),
             "applies only together with '" + key.only_with + "'");
    }
    put_in_table_order(spec, node);
  }

 private:
  void refuse_unknown_keys(const MapSpec& spec, const CaseNode& node,
                           const std::string& path) const {
    for (const CaseNode& child : node.children)
      if (spec.find(child.key) == nullptr)
        fail(child, join_path(path, child.key),
             "unknown key" + suggestion_for(child.key, spec.names()));
  }

  /// Defaults are placed at the map's own position, so later errors about them point there.
  static void add_defaults(const MapSpec& spec, CaseNode& node) {
    for (const KeySpec& key : spec.keys) {
      if (key.presence != Presence::defaulted || node.child(key.name) != nullptr) continue;
      CaseNode& added = node.add(key.name, key.default_value);
      added.mark = location(node);
      added.origin = node.origin;
    }
  }

  static void put_in_table_order(const MapSpec& spec, CaseNode& node) {
    auto rank = [&spec](const CaseNode& entry) {
      return std::find_if(spec.keys.begin(), spec.keys.end(),
                          [&entry](const KeySpec& k) { return k.name == entry.key; }) -
             spec.keys.begin();
    };
    std::stable_sort(node.children.begin(), node.children.end(),
                     [&rank](const CaseNode& a, const CaseNode& b) { return rank(a) < rank(b); });
  }

  void one_of(const Alternatives& alternatives, const CaseNode& node,
              const std::string& path) const {
    std::vector<const CaseNode*> given;  // the first key present of each group given
    std::vector<std::string> names;
    for (const std::vector<std::string>& group : alternatives.groups) {
      names.push_back(
          std::string("'").append(joined(group, "/")).append("'"));  // GCC 12 -Wrestrict
      for (const std::string& name : group) {
        if (const CaseNode* present = node.child(name)) {
          given.push_back(present);
          break;
        }
      }
    }
    if (given.size() > 1) {
      std::string message =
          "'" + given[1]->key + "' cannot be given together with '" + given[0]->key + "'";
      message += alternatives.advice.empty() ? "; give only one of " + joined(names, ", ")
                                             : "; " + alternatives.advice;
      fail(*given[1], join_path(path, given[1]->key), message);
    }
    if (given.empty() && alternatives.required)
      fail(node, path, "needs one of " + joined(names, " or "));
  }

  void value(const KeySpec& key, CaseNode& node, const std::string& path) {
    if (node.is_null())
      fail(node, path, "has no value (expected " + std::string(type_name(key.type)) + ")");
    switch (key.type) {
      case ValueType::number:
      case ValueType::integer:
        number(key.type, key.range, node, path);
        break;
      case ValueType::string:
        string(key, node, path);
        break;
      case ValueType::boolean:
        if (!node.is_scalar() || node.quoted || !parse_bool(node.text))
          fail(node, path, "expected true or false, got " + shown(node));
        break;
      case ValueType::vec2:
        point(node, path);
        break;
      case ValueType::vec2_list:
        list(key, node, path, "point");
        for (std::size_t i = 0; i < node.children.size(); ++i)
          point(node.children[i], join_path(path, i));
        break;
      case ValueType::string_list:
        list(key, node, path, "entry");
        for (std::size_t i = 0; i < node.children.size(); ++i)
          string(key, node.children[i], join_path(path, i));
        if (key.distinct_entries) refuse_repeats(node, path);
        break;
      case ValueType::map:
        map(*key.entries, node, path);
        break;
      case ValueType::map_list:
        if (key.single_map && node.is_map()) {
          map(*key.entries, node, path);
          break;
        }
        list(key, node, path, "entry");
        for (std::size_t i = 0; i < node.children.size(); ++i)
          map(*key.entries, node.children[i], join_path(path, i));
        break;
    }
  }

  void number(ValueType type, const std::optional<NumberRange>& range, const CaseNode& node,
              const std::string& path) const {
    const std::string expected(type_name(type));
    if (!node.is_scalar()) fail(node, path, "expected " + expected + ", got " + shown(node));
    if (node.quoted)
      fail(node, path, "expected " + expected + ", got " + shown(node) + " (drop the quotes)");
    const ParsedNumber parsed = parse_number(node.text);
    if (parsed.status == ParsedNumber::Status::not_finite)
      fail(node, path, "must be a finite number, got " + shown(node));
    if (parsed.status != ParsedNumber::Status::ok)
      fail(node, path, "expected " + expected + ", got " + shown(node));
    if (type == ValueType::integer &&
        (parsed.value != std::floor(parsed.value) || std::abs(parsed.value) > INT_MAX))
      fail(node, path, "expected an integer, got " + shown(node));
    if (range && !range->contains(parsed.value))
      fail(node, path, "must be " + range->describe() + ", got " + node.text);
  }

  void string(const KeySpec& key, const CaseNode& node, const std::string& path) const {
    if (!node.is_scalar()) fail(node, path, "expected a string, got " + shown(node));
    if (key.presence == Presence::required && node.text.empty())
      fail(node, path, "must not be empty");
    if (key.choices.empty() ||
        std::find(key.choices.begin(), key.choices.end(), node.text) != key.choices.end())
      return;
    std::string message =
        "unknown value '" + node.text + "'; allowed: " + joined(key.choices, ", ");
    if (const auto near = nearest_name(node.text, key.choices))
      message += " (did you mean '" + *near + "'?)";
    fail(node, path, message);
  }

  void point(const CaseNode& node, const std::string& path) const {
    if (!node.is_sequence() || node.children.size() != 2) {
      const std::string got =
          node.is_sequence() ? plural(node.children.size(), "entry") : shown(node);
      fail(node, path, "expected a point [x, y] of 2 numbers, got " + got);
    }
    // Far beyond any tank, and so that distances and areas of points cannot overflow.
    constexpr NumberRange coordinate = between(-max_coordinate, max_coordinate);
    for (std::size_t i = 0; i < 2; ++i)
      number(ValueType::number, coordinate, node.children[i], join_path(path, i));
  }

  void list(const KeySpec& key, const CaseNode& node, const std::string& path,
            const char* noun) const {
    if (!node.is_sequence())
      fail(node, path,
           "expected " + std::string(key.single_map ? "a map of keys or a list of maps" : type_name(key.type)) +
               ", got " + shown(node));
    const std::size_t n = node.children.size();
    if (key.exact_entries && n != *key.exact_entries)
      fail(node, path,
           "needs exactly " + plural(*key.exact_entries, noun) + ", got " + std::to_string(n));
    if (n < key.min_entries)
      fail(node, path,
           "needs at least " + plural(key.min_entries, noun) + ", got " + std::to_string(n));
  }

  void refuse_repeats(const CaseNode& node, const std::string& path) const {
    for (std::size_t i = 0; i < node.children.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (node.children[i].text == node.children[j].text)
          fail(node.children[i], join_path(path, i),
               "'" + node.children[i].text + "' is listed twice");
  }

  [[noreturn]] void fail(const CaseNode& node, const std::string& path,
                         const std::string& message) const {
    if (!node.origin.empty())
      throw CaseError(file_, path, YamlMark{}, message + " (from " + node.origin + ")");
    throw CaseError(file_, path, location(node), message);
  }

  const std::string& file_;
};

}  // namespace

void validate_and_complete(CaseDocument& document, const MapSpec& spec) {
  if (document.root.is_null())
    throw CaseError(document.file, "", YamlMark{}, "the case file is empty");
  Validator(document.file).map(spec, document.root, "");
}

}  // namespace isphbs
