#include "coupling/case_error.h"

namespace isphbs {
namespace {

std::string one_line(const std::string& file, const std::string& key_path, int line, int column,
                     const std::string& message) {
  std::string text = file;
  if (line > 0) {
    text += ':' + std::to_string(line);
    if (column > 0) text += ':' + std::to_string(column);
  }
  text += ": ";
  if (!key_path.empty()) text += key_path + ": ";
  return text + message;
}

}  // namespace

CaseError::CaseError(std::string file_, std::string key_path_, int line_, int column_,
                     std::string message_)
    : std::runtime_error(one_line(file_, key_path_, line_, column_, message_)),
      file(std::move(file_)),
      key_path(std::move(key_path_)),
      line(line_),
      column(column_),
      message(std::move(message_)) {}

CaseError::CaseError(std::string file_, std::string key_path_, YamlMark mark, std::string message_)
    : CaseError(std::move(file_), std::move(key_path_), mark.line, mark.column,
                std::move(message_)) {}

}  // namespace isphbs
