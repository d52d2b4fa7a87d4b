#include "coupling/case_reader.h"

#include <fstream>
#include <iterator>

#include "coupling/case_checks.h"
#include "coupling/case_overrides.h"
#include "coupling/case_schema.h"
#include "coupling/case_validation.h"

namespace isphbs {
namespace {

namespace fs = std::filesystem;

LoadedCase load(std::string_view yaml, const std::string& label, const std::string& source_path,
                const fs::path& directory, const std::vector<std::string>& overrides) {
  CaseDocument document{label, parse_yaml(yaml, label)};
  apply_overrides(document, case_schema(), overrides);
  validate_and_complete(document, case_schema());
  CaseConfig config = bind_case(document.root);
  config.source_path = source_path;
  check_case(config, document);
  resolve_case_files(config, document, directory);
  return LoadedCase{std::move(config), emit_yaml(document.root), label, index_marks(document.root)};
}

}  // namespace

YamlMark LoadedCase::mark_of(std::string_view key_path) const {
  const auto found = marks.find(key_path);
  return found == marks.end() ? YamlMark{} : found->second;
}

CaseError LoadedCase::error_at(std::string_view key_path, std::string message) const {
  // A key the file does not write (a default) is located at the nearest enclosing key it does.
  std::string_view at = key_path;
  YamlMark mark = mark_of(at);
  while (!mark.known() && at.find('.') != std::string_view::npos) {
    at = at.substr(0, at.rfind('.'));
    mark = mark_of(at);
  }
  return CaseError(file, std::string(key_path), mark, std::move(message));
}

LoadedCase load_case(const fs::path& file, const std::vector<std::string>& overrides) {
  const std::string label = file.string();
  std::error_code ec;
  if (!fs::exists(file, ec)) throw CaseError(label, "", YamlMark{}, "case file does not exist");
  if (fs::is_directory(file, ec))
    throw CaseError(label, "", YamlMark{}, "is a directory, not a case file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CaseError(label, "", YamlMark{}, "case file cannot be read");
  // Not `text << in.rdbuf()`: that fails on an empty file, which is "empty", not unreadable.
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw CaseError(label, "", YamlMark{}, "case file cannot be read");
  const fs::path absolute = fs::absolute(file).lexically_normal();
  return load(text, label, absolute.string(), absolute.parent_path(), overrides);
}

LoadedCase load_case_from_string(std::string_view yaml, std::string_view file_label,
                                 const std::vector<std::string>& overrides) {
  const std::string label(file_label);
  const fs::path directory = fs::absolute(fs::path(label)).lexically_normal().parent_path();
  return load(yaml, label, label, directory, overrides);
}

}  // namespace isphbs
