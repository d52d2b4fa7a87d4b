#include "coupling/case_tree.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <optional>

namespace isphbs {
namespace {

YamlMark one_based(const YAML::Mark& m) {
  if (m.is_null()) return {};
  return {m.line + 1, m.column + 1};
}

CaseNode convert(const YAML::Node& node, const std::string& file, const std::string& path) {
  CaseNode out;
  out.mark = one_based(node.Mark());
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      out.kind = CaseNode::Kind::null;
      break;
    case YAML::NodeType::Scalar:
      out.kind = CaseNode::Kind::scalar;
      out.text = node.Scalar();
      // "?" is the tag of a plain scalar; quotes give "!" and explicit tags their own.
      out.quoted = node.Tag() != "?";
      break;
    case YAML::NodeType::Sequence:
      out.kind = CaseNode::Kind::sequence;
      for (const YAML::Node& item : node)
        out.children.push_back(convert(item, file, join_path(path, out.children.size())));
      break;
    case YAML::NodeType::Map:
      out.kind = CaseNode::Kind::map;
      for (auto it = node.begin(); it != node.end(); ++it) {
        const YamlMark key_mark = one_based(it->first.Mark());
        if (!it->first.IsScalar())
          throw CaseError(file, path, key_mark, "map keys must be plain names");
        const std::string name = it->first.Scalar();
        const std::string entry_path = join_path(path, name);
        // yaml-cpp keeps both entries of a repeated key and lookups see only the first, so
        // a second value would be silently ignored: refuse it.
        if (const CaseNode* first = out.child(name))
          throw CaseError(
              file, entry_path, key_mark,
              "duplicate key (first given at line " + std::to_string(first->key_mark.line) + ")");
        CaseNode& entry = out.add(name, convert(it->second, file, entry_path));
        entry.key_mark = key_mark;
      }
      break;
  }
  return out;
}

bool is_short_list(const CaseNode& node) {
  for (const CaseNode& item : node.children) {
    if (item.is_map()) return false;
    if (item.is_sequence())
      for (const CaseNode& inner : item.children)
        if (!inner.is_scalar()) return false;
  }
  return true;
}

void emit(YAML::Emitter& out, const CaseNode& node, bool flow) {
  switch (node.kind) {
    case CaseNode::Kind::null:
      out << YAML::Null;
      break;
    case CaseNode::Kind::scalar:
      if (node.quoted) out << YAML::DoubleQuoted;
      out << node.text;
      break;
    case CaseNode::Kind::sequence: {
      const bool inner_flow = flow || is_short_list(node);
      if (inner_flow) out << YAML::Flow;
      out << YAML::BeginSeq;
      for (const CaseNode& item : node.children) emit(out, item, inner_flow);
      out << YAML::EndSeq;
      break;
    }
    case CaseNode::Kind::map:
      if (flow || node.children.empty()) out << YAML::Flow;
      out << YAML::BeginMap;
      for (const CaseNode& entry : node.children) {
        out << YAML::Key << entry.key << YAML::Value;
        emit(out, entry, flow);
      }
      out << YAML::EndMap;
      break;
  }
}

std::optional<std::size_t> as_index(std::string_view segment) {
  std::size_t index = 0;
  const char* end = segment.data() + segment.size();
  auto [ptr, ec] = std::from_chars(segment.data(), end, index);
  if (segment.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return index;
}

/// The child of `node` named by one path segment: a key of a map, an index of a list.
const CaseNode* step(const CaseNode& node, const std::string& segment) {
  if (node.is_map()) return node.child(segment);
  if (node.is_sequence()) {
    const auto index = as_index(segment);
    if (index && *index < node.children.size()) return &node.children[*index];
  }
  return nullptr;
}

void index_into(const CaseNode& node, const std::string& path,
                std::map<std::string, YamlMark, std::less<>>& marks) {
  for (std::size_t i = 0; i < node.children.size(); ++i) {
    const CaseNode& child = node.children[i];
    const std::string child_path = node.is_map() ? join_path(path, child.key) : join_path(path, i);
    const YamlMark mark = node.is_map() ? child.key_mark : child.mark;
    if (mark.known()) marks.emplace(child_path, mark);
    index_into(child, child_path, marks);
  }
}

}  // namespace

CaseNode CaseNode::scalar(std::string text, bool quoted) {
  CaseNode node;
  node.kind = Kind::scalar;
  node.text = std::move(text);
  node.quoted = quoted;
  return node;
}

CaseNode CaseNode::sequence() {
  CaseNode node;
  node.kind = Kind::sequence;
  return node;
}

CaseNode CaseNode::map() {
  CaseNode node;
  node.kind = Kind::map;
  return node;
}

const CaseNode* CaseNode::child(std::string_view name) const {
  if (!is_map()) return nullptr;
  for (const CaseNode& entry : children)
    if (entry.key == name) return &entry;
  return nullptr;
}

CaseNode* CaseNode::child(std::string_view name) {
  return const_cast<CaseNode*>(static_cast<const CaseNode&>(*this).child(name));
}

CaseNode& CaseNode::add(std::string name, CaseNode value) {
  value.key = std::move(name);
  children.push_back(std::move(value));
  return children.back();
}

CaseNode parse_yaml(std::string_view text, const std::string& file_label) {
  YAML::Node document;
  try {
    document = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw CaseError(file_label, "", one_based(e.mark), "YAML syntax error: " + e.msg);
  }
  return convert(document, file_label, "");
}

std::string emit_yaml(const CaseNode& root) {
  YAML::Emitter out;
  out.SetIndent(2);
  emit(out, root, false);
  return std::string(out.c_str()) + "\n";
}

std::string flow_yaml(const CaseNode& value) {
  YAML::Emitter out;
  emit(out, value, true);
  return out.c_str();
}

void set_origin(CaseNode& value, const std::string& origin) {
  value.origin = origin;
  value.mark = {};
  value.key_mark = {};
  for (CaseNode& child : value.children) set_origin(child, origin);
}

std::string join_path(std::string_view parent, std::string_view key) {
  if (parent.empty()) return std::string(key);
  return std::string(parent) + "." + std::string(key);
}

std::string join_path(std::string_view parent, std::size_t index) {
  return join_path(parent, std::to_string(index));
}

std::vector<std::string> split_path(std::string_view path) {
  std::vector<std::string> segments;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    const std::size_t end = dot == std::string_view::npos ? path.size() : dot;
    segments.emplace_back(path.substr(start, end - start));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return segments;
}

const CaseNode* find_node(const CaseNode& root, std::string_view path) {
  const CaseNode* node = &root;
  if (path.empty()) return node;
  for (const std::string& segment : split_path(path)) {
    node = step(*node, segment);
    if (node == nullptr) return nullptr;
  }
  return node;
}

CaseNode* find_node(CaseNode& root, std::string_view path) {
  return const_cast<CaseNode*>(find_node(static_cast<const CaseNode&>(root), path));
}

std::map<std::string, YamlMark, std::less<>> index_marks(const CaseNode& root) {
  std::map<std::string, YamlMark, std::less<>> marks;
  index_into(root, "", marks);
  return marks;
}

CaseError CaseDocument::error_at(std::string_view path, const std::string& message) const {
  YamlMark mark = root.mark;
  const CaseNode* node = &root;
  if (!path.empty()) {
    for (const std::string& segment : split_path(path)) {
      const bool in_map = node->is_map();
      const CaseNode* next = step(*node, segment);
      if (next == nullptr) break;
      node = next;
      if (!node->origin.empty())
        return CaseError(file, std::string(path), YamlMark{},
                         message + " (from " + node->origin + ")");
      const YamlMark here = in_map ? node->key_mark : node->mark;
      if (here.known()) mark = here;
    }
  }
  return CaseError(file, std::string(path), mark, message);
}

}  // namespace isphbs
