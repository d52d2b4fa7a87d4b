#include "coupling/case_overrides.h"

#include <charconv>
#include <optional>

#include "coupling/nearest_name.h"

namespace isphbs {
namespace {

/// What the schema expects at one position of a path.
struct Slot {
  ValueType type = ValueType::map;
  const MapSpec* entries = nullptr;  ///< map and map_list
};

Slot slot_of(const KeySpec& key) {
  return {key.type, key.entries.get()};
}

/// The slot of one entry of a list slot; nullopt when the slot holds a single value.
std::optional<Slot> entry_of(const Slot& list) {
  switch (list.type) {
    case ValueType::map_list:
      return Slot{ValueType::map, list.entries};
    case ValueType::vec2_list:
      return Slot{ValueType::vec2, nullptr};
    case ValueType::vec2:
      return Slot{ValueType::number, nullptr};
    case ValueType::string_list:
      return Slot{ValueType::string, nullptr};
    default:
      return std::nullopt;
  }
}

std::optional<std::size_t> as_index(const std::string& segment) {
  std::size_t index = 0;
  const char* end = segment.data() + segment.size();
  const auto [ptr, ec] = std::from_chars(segment.data(), end, index);
  if (segment.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return index;
}

std::string entries(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " entry" : " entries");
}

class Override {
 public:
  Override(CaseDocument& document, const MapSpec& spec, const std::string& argument)
      : document_(document), spec_(spec), argument_("--set " + argument) {
    const std::size_t equals = argument.find('=');
    if (equals == std::string::npos || equals == 0)
      throw CaseError(document.file, "", YamlMark{},
                      "malformed --set '" + argument + "': expected KEY=VALUE");
    key_ = argument.substr(0, equals);
    value_text_ = argument.substr(equals + 1);
  }

  void apply() {
    CaseNode value = parse_value();
    const std::vector<std::string> segments = split_path(key_);
    Slot slot{ValueType::map, &spec_};
    CaseNode* node = &document_.root;
    std::string path;
    for (std::size_t i = 0; i < segments.size(); ++i) {
      const std::string& segment = segments[i];
      const bool last = i + 1 == segments.size();
      if (slot.type == ValueType::map) {
        const KeySpec* key = slot.entries->find(segment);
        if (key == nullptr)
          fail(join_path(path, segment),
               "unknown key" + suggestion_for(segment, slot.entries->names()));
        path = join_path(path, segment);
        CaseNode* child = node->child(segment);
        if (last) {
          if (child == nullptr) child = &node->add(segment, CaseNode{});
          replace(*child, value);
          return;
        }
        // A list that may be one map (waves.absorber) is a map where the file writes one, and
        // is created as one when a key of its entries follows; an index finds it empty.
        const bool as_map =
            key->type == ValueType::map ||
            (key->single_map && (child ? !child->is_sequence() : !as_index(segments[i + 1])));
        if (child == nullptr) {
          if (!as_map)
            fail(join_path(path, segments[i + 1]),
                 "index is past the end of '" + path + "', which has " + entries(0));
          child = &node->add(segment, CaseNode::map());
          set_origin(*child, argument_);
        }
        node = child;
        slot = as_map ? Slot{ValueType::map, key->entries.get()} : slot_of(*key);
      } else if (const std::optional<Slot> entry = entry_of(slot)) {
        const std::optional<std::size_t> index = as_index(segment);
        if (!index) fail(join_path(path, segment), "expected a list index after '" + path + "'");
        if (!node->is_sequence() || *index >= node->children.size())
          fail(join_path(path, segment),
               "index is past the end of '" + path + "', which has " +
                   entries(node->is_sequence() ? node->children.size() : 0));
        path = join_path(path, segment);
        node = &node->children[*index];
        if (last) {
          replace(*node, value);
          return;
        }
        slot = *entry;
      } else {
        fail(join_path(path, segment),
             "'" + path + "' is a single value, it has no '" + segment + "'");
      }
      if (slot.type == ValueType::map && !node->is_map())
        fail(path, "is not a map in the case file, so '" + key_ + "' cannot be set");
    }
  }

 private:
  CaseNode parse_value() const {
    try {
      CaseNode value = parse_yaml(value_text_, document_.file);
      set_origin(value, argument_);
      return value;
    } catch (const CaseError& e) {
      throw CaseError(document_.file, key_, YamlMark{},
                      "cannot read the value of '" + argument_ + "': " + e.message);
    }
  }

  /// Keeps the key and its place in the file, so mark_of still finds the key.
  static void replace(CaseNode& target, CaseNode value) {
    value.key = target.key;
    value.key_mark = target.key_mark;
    target = std::move(value);
  }

  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw CaseError(document_.file, path, YamlMark{}, message + " (in " + argument_ + ")");
  }

  CaseDocument& document_;
  const MapSpec& spec_;
  std::string argument_;
  std::string key_;
  std::string value_text_;
};

}  // namespace

void apply_overrides(CaseDocument& document, const MapSpec& spec,
                     const std::vector<std::string>& overrides) {
  if (!document.root.is_map()) return;  // validation refuses such a file with a better message
  for (const std::string& argument : overrides) Override(document, spec, argument).apply();
}

}  // namespace isphbs
