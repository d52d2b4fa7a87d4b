#pragma once
// Typed declaration of schema keys. A key is declared together with the CaseConfig member
// it fills, so its YAML type, its default (the member's initialiser) and its binding all
// come from case_config.h and cannot drift from it. Included by the table only.
#include <type_traits>

#include "coupling/case_scalar.h"
#include "coupling/case_schema.h"

namespace isphbs::schema {

/// Binds each key of `spec` present in `map` into the struct `owner` points to.
void bind_map(const MapSpec& spec, const CaseNode& map, const std::any& owner,
              const std::string& key_path);

// ---- a validated YAML value into a member ----

inline void assign(double& out, const CaseNode& n) {
  out = parse_number(n.text).value;
}
inline void assign(int& out, const CaseNode& n) {
  out = static_cast<int>(parse_number(n.text).value);
}
inline void assign(bool& out, const CaseNode& n) {
  out = parse_bool(n.text).value_or(false);
}
inline void assign(std::string& out, const CaseNode& n) {
  out = n.text;
}
inline Vec2 point_of(const CaseNode& n) {
  return {parse_number(n.children.at(0).text).value, parse_number(n.children.at(1).text).value};
}
inline void assign(Vec2& out, const CaseNode& n) {
  out = point_of(n);
}
inline void assign(std::vector<Vec2>& out, const CaseNode& n) {
  out.clear();  // built point by point: a default Vec2 is uninitialised
  for (const CaseNode& item : n.children) out.push_back(point_of(item));
}
inline void assign(std::vector<std::string>& out, const CaseNode& n) {
  out.clear();
  for (const CaseNode& item : n.children) out.push_back(item.text);
}
template <class T>
void assign(std::optional<T>& out, const CaseNode& n) {
  T value{};
  assign(value, n);
  out = std::move(value);
}

// ---- a member's initial value as YAML, the documented default ----

inline CaseNode yaml_of(double v) {
  return CaseNode::scalar(format_number(v));
}
inline CaseNode yaml_of(int v) {
  return CaseNode::scalar(std::to_string(v));
}
inline CaseNode yaml_of(bool v) {
  return CaseNode::scalar(v ? "true" : "false");
}
inline CaseNode yaml_of(const std::string& v) {
  return CaseNode::scalar(v, v.empty());
}
inline CaseNode yaml_of(const Vec2& v) {
  CaseNode list = CaseNode::sequence();
  list.children = {yaml_of(v.x()), yaml_of(v.y())};
  return list;
}
template <class T>
CaseNode yaml_of(const std::vector<T>& values) {
  CaseNode list = CaseNode::sequence();
  for (const T& v : values) list.children.push_back(yaml_of(v));
  return list;
}

// ---- the YAML type of a member ----

template <class T>
struct yaml_type;
template <>
struct yaml_type<double> {
  static constexpr ValueType value = ValueType::number;
};
template <>
struct yaml_type<int> {
  static constexpr ValueType value = ValueType::integer;
};
template <>
struct yaml_type<bool> {
  static constexpr ValueType value = ValueType::boolean;
};
template <>
struct yaml_type<std::string> {
  static constexpr ValueType value = ValueType::string;
};
template <>
struct yaml_type<Vec2> {
  static constexpr ValueType value = ValueType::vec2;
};
template <>
struct yaml_type<std::vector<Vec2>> {
  static constexpr ValueType value = ValueType::vec2_list;
};
template <>
struct yaml_type<std::vector<std::string>> {
  static constexpr ValueType value = ValueType::string_list;
};

template <class T>
struct optional_of {
  using type = void;
};
template <class T>
struct optional_of<std::optional<T>> {
  using type = T;
};
template <class T>
struct vector_of {
  using type = void;
};
template <class T>
struct vector_of<std::vector<T>> {
  using type = T;
};

/// A key of struct S under construction; converts to the KeySpec of the table.
template <class S>
class Key {
 public:
  explicit Key(KeySpec spec) : spec_(std::move(spec)) {}

  Key& required() {
    spec_.presence = Presence::required;
    return *this;
  }
  /// Absent stays absent, though the member is not a std::optional (one of several shapes).
  Key& optional() {
    spec_.presence = Presence::optional;
    return *this;
  }
  Key& range(NumberRange r) {
    spec_.range = r;
    return *this;
  }
  Key& choices(std::vector<std::string> c) {
    spec_.choices = std::move(c);
    return *this;
  }
  Key& min_entries(std::size_t n) {
    spec_.min_entries = n;
    return *this;
  }
  Key& exact_entries(std::size_t n) {
    spec_.exact_entries = n;
    return *this;
  }
  Key& distinct() {
    spec_.distinct_entries = true;
    return *this;
  }
  Key& only_with(std::string sibling) {
    spec_.only_with = std::move(sibling);
    return *this;
  }
  /// A list of maps that may also be written as one map: a key that took one map before it
  /// took a list keeps reading the files written for it.
  Key& or_single_map() {
    spec_.single_map = true;
    spec_.presence = Presence::optional;  // absent stays absent, as the map it was: no `[]` in case.yaml
    return *this;
  }

  /// Also sets `member = value` when the key is present: which of several shapes was given.
  template <class T, class V>
  Key& tags(T S::*member, V value) {
    spec_.bind = [member, value, bind = spec_.bind](const std::any& owner, const CaseNode& node,
                                                    const std::string& path) {
      std::any_cast<S*>(owner)->*member = value;
      bind(owner, node, path);
    };
    return *this;
  }

  operator KeySpec() const { return spec_; }  // NOLINT: the table is a list of KeySpec

 private:
  KeySpec spec_;
};

/// A value key: type and default from the member (std::optional members are optional).
template <class S, class M>
Key<S> field(std::string name, M S::*member, std::string unit, std::string description) {
  using Optional = typename optional_of<M>::type;
  using Value = std::conditional_t<std::is_void_v<Optional>, M, Optional>;
  KeySpec spec;
  spec.name = std::move(name);
  spec.type = yaml_type<Value>::value;
  spec.unit = std::move(unit);
  spec.description = std::move(description);
  if constexpr (std::is_void_v<Optional>) {
    spec.presence = Presence::defaulted;
    spec.default_value = yaml_of(S{}.*member);
  } else {
    spec.presence = Presence::optional;
  }
  spec.bind = [member](const std::any& owner, const CaseNode& value, const std::string&) {
    assign(std::any_cast<S*>(owner)->*member, value);
  };
  return Key<S>(std::move(spec));
}

/// A nested map filling a struct member (C), an optional struct (std::optional<C>, absent
/// when not given) or a list of structs (std::vector<C>, empty when not given; with
/// or_single_map, one map written alone is a list of one). List entries learn their key
/// path when the struct has a `key_path` member.
template <class S, class M>
Key<S> section(std::string name, M S::*member, MapSpec entries, std::string description) {
  using Optional = typename optional_of<M>::type;
  using Element = typename vector_of<M>::type;
  KeySpec spec;
  spec.name = std::move(name);
  spec.description = std::move(description);
  auto keys = std::make_shared<const MapSpec>(std::move(entries));
  spec.entries = keys;
  if constexpr (!std::is_void_v<Element>) {
    spec.type = ValueType::map_list;
    spec.default_value = CaseNode::sequence();
    spec.bind = [member, keys](const std::any& owner, const CaseNode& list,
                               const std::string& path) {
      M& items = std::any_cast<S*>(owner)->*member;
      if (list.is_map()) {  // a single map (or_single_map): one entry, named without an index
        items.assign(1, Element{});
        if constexpr (requires(Element & e) { e.key_path = path; }) items[0].key_path = path;
        bind_map(*keys, list, std::any(&items[0]), path);
        return;
      }
      items.assign(list.children.size(), Element{});
      for (std::size_t i = 0; i < items.size(); ++i) {
        const std::string item_path = join_path(path, i);
        if constexpr (requires(Element & e) { e.key_path = item_path; })
          items[i].key_path = item_path;
        bind_map(*keys, list.children[i], std::any(&items[i]), item_path);
      }
    };
  } else if constexpr (!std::is_void_v<Optional>) {
    spec.type = ValueType::map;
    spec.presence = Presence::optional;
    spec.bind = [member, keys](const std::any& owner, const CaseNode& map,
                               const std::string& path) {
      M& slot = std::any_cast<S*>(owner)->*member;
      slot.emplace();
      bind_map(*keys, map, std::any(&*slot), path);
    };
  } else {
    spec.type = ValueType::map;
    spec.default_value = CaseNode::map();
    spec.bind = [member, keys](const std::any& owner, const CaseNode& map,
                               const std::string& path) {
      bind_map(*keys, map, std::any(&(std::any_cast<S*>(owner)->*member)), path);
    };
  }
  return Key<S>(std::move(spec));
}

/// A nested map whose keys are members of S itself (a block's `box: {min, max}`): one of
/// several shapes, recorded by `tags`.
template <class S>
Key<S> inline_section(std::string name, MapSpec entries, std::string description) {
  KeySpec spec;
  spec.name = std::move(name);
  spec.description = std::move(description);
  spec.type = ValueType::map;
  spec.presence = Presence::optional;
  auto keys = std::make_shared<const MapSpec>(std::move(entries));
  spec.entries = keys;
  spec.bind = [keys](const std::any& owner, const CaseNode& map, const std::string& path) {
    bind_map(*keys, map, owner, path);
  };
  return Key<S>(std::move(spec));
}

}  // namespace isphbs::schema
