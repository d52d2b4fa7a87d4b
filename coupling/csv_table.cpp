#include "coupling/csv_table.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>

namespace isphbs {

namespace {

/// Text that a reader would split or trim differently is quoted, RFC 4180 style.
std::string quoted_if_needed(std::string_view text) {
  if (text.find_first_of("\n\r") != std::string_view::npos)
    throw std::invalid_argument("CSV cell '" + std::string(text) + "': a cell cannot span lines");
  const bool needs_quotes = text.find_first_of(",\"") != std::string_view::npos ||
                            (!text.empty() && (text.front() == ' ' || text.back() == ' '));
  if (!needs_quotes) return std::string(text);
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

std::string_view trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

/// The cells of one line: unquoted cells trimmed, quoted ones verbatim with "" → ".
/// Returns nothing for an unterminated quote or text after a closing quote.
std::optional<std::vector<std::string>> split_line(std::string_view line) {
  std::vector<std::string> cells;
  std::size_t i = 0;
  while (true) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::string cell;
    if (i < line.size() && line[i] == '"') {
      for (++i;; ++i) {
        if (i == line.size()) return std::nullopt;
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            cell += '"';
            ++i;
          } else {
            break;
          }
        } else {
          cell += line[i];
        }
      }
      ++i;  // past the closing quote; only spaces may follow before the comma
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      if (i < line.size() && line[i] != ',') return std::nullopt;
    } else {
      const std::size_t comma = std::min(line.find(',', i), line.size());
      cell = trimmed(line.substr(i, comma - i));
      i = comma;
    }
    cells.push_back(std::move(cell));
    if (i >= line.size()) return cells;
    ++i;  // past the comma
  }
}

/// The whole cell as a double (std::from_chars: "nan", "inf", exponents; a leading '+'
/// is allowed too, as hand-written tables have it), or nothing.
std::optional<double> parse_number(std::string_view cell) {
  if (!cell.empty() && cell.front() == '+') cell.remove_prefix(1);
  if (cell.empty()) return std::nullopt;
  double value = 0.0;
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (error != std::errc() || end != cell.data() + cell.size()) return std::nullopt;
  return value;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) {
    if (!out.empty()) out += ',';
    out += quoted_if_needed(name);
  }
  return out;
}

std::string location(const std::filesystem::path& path, std::size_t line) {
  return path.string() + ":" + std::to_string(line);
}

/// Drops a row cut short by a kill (no final newline), so appending starts on a clean line.
void drop_partial_last_row(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (content.empty() || content.back() == '\n') return;
  const auto last_newline = content.rfind('\n');
  std::filesystem::resize_file(path, last_newline == std::string::npos ? 0 : last_newline + 1);
}

}  // namespace

CsvCell::CsvCell(double value) {
  if (std::isnan(value)) {
    text_ = "nan";  // not "-nan": one spelling for every reader
    return;
  }
  std::array<char, 32> buffer;
  text_.assign(buffer.data(),
               std::to_chars(buffer.data(), buffer.data() + buffer.size(), value).ptr);
}

CsvCell::CsvCell(std::string_view text) : text_(quoted_if_needed(text)) {}

CsvTable::CsvTable(const std::filesystem::path& path, std::vector<std::string> columns, Mode mode)
    : path_(path), columns_(std::move(columns)) {
  if (columns_.empty()) throw std::invalid_argument(path_.string() + ": a table needs columns");
  std::set<std::string_view> seen;
  for (const std::string& name : columns_) {
    if (trimmed(name).empty()) throw std::invalid_argument(path_.string() + ": empty column name");
    if (!seen.insert(name).second)
      throw std::invalid_argument(path_.string() + ": column '" + name + "' appears twice");
  }
  const std::string header = joined(columns_);

  bool continuing = false;
  if (mode == Mode::append && std::filesystem::exists(path_) &&
      std::filesystem::file_size(path_) > 0) {
    std::ifstream in(path_);
    std::string first;
    std::getline(in, first);
    if (!first.empty() && first.back() == '\r') first.pop_back();
    const auto existing = split_line(first);
    if (!existing || *existing != columns_)
      throw std::runtime_error(path_.string() + ": header is '" + first +
                               "' but this run writes '" + header + "'; cannot append");
    drop_partial_last_row(path_);
    continuing = true;
  }
  out_.open(path_, continuing ? std::ios::app : std::ios::trunc);
  if (!out_) throw std::runtime_error(path_.string() + ": cannot open for writing");
  if (!continuing) {
    out_ << header << '\n';
    out_.flush();
  }
}

void CsvTable::row(std::span<const CsvCell> cells) {
  if (cells.size() != columns_.size())
    throw std::invalid_argument(path_.string() + ": row of " + std::to_string(cells.size()) +
                                " values for " + std::to_string(columns_.size()) + " columns");
  std::string line;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (c > 0) line += ',';
    line += cells[c].text();
  }
  line += '\n';
  out_ << line;
  out_.flush();  // a killed run keeps every finished row
  if (!out_) throw std::runtime_error(path_.string() + ": write failed");
}

void drop_rows_after(const std::filesystem::path& path, double time) {
  if (!std::filesystem::exists(path)) return;
  std::ifstream in(path, std::ios::binary);
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  std::string kept;
  std::size_t start = 0;
  bool header = true;
  for (std::size_t end; (end = content.find('\n', start)) != std::string::npos; start = end + 1) {
    const std::string_view line(content.data() + start, end - start + 1);  // with its newline
    if (!header) {
      // Rows are in time order; the first later one ends what is kept.
      const auto first = split_line(line.substr(0, line.find_first_of(",\r\n")));
      const auto t = first && !first->empty() ? parse_number(first->front()) : std::nullopt;
      if (!t || *t > time) break;
    }
    kept += line;
    header = false;
  }
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << kept;
    out.close();
    if (!out) throw std::runtime_error(temporary.string() + ": cannot write");
  }
  std::filesystem::rename(temporary, path);
}

std::size_t CsvColumns::rows() const {
  return numbers.empty() ? 0 : numbers.begin()->second.size();
}

const std::vector<double>& CsvColumns::column(std::string_view name) const {
  const auto found = numbers.find(name);
  if (found == numbers.end())
    throw std::runtime_error(path.string() + ": no column '" + std::string(name) +
                             "' (columns: " + joined(names) + ")");
  return found->second;
}

CsvColumns read_csv_columns(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!std::filesystem::is_regular_file(path) || !in)
    throw std::runtime_error(path.string() + ": cannot open CSV file (missing or unreadable)");

  CsvColumns table;
  table.path = path;
  std::vector<std::vector<std::string>> cells;  // cells[column][row]
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    // Blank lines and '#' comments (the provenance notes of reference data) are skipped.
    if (trimmed(line).empty() || trimmed(line).front() == '#') continue;
    auto row = split_line(line);
    if (!row) throw std::runtime_error(location(path, number) + ": unbalanced quotes");
    if (table.names.empty()) {
      for (const std::string& name : *row)
        if (std::count(row->begin(), row->end(), name) > 1 || name.empty())
          throw std::runtime_error(location(path, number) + ": column name '" + name +
                                   "' is empty or repeated");
      table.names = std::move(*row);
      cells.resize(table.names.size());
      continue;
    }
    if (row->size() != table.names.size())
      throw std::runtime_error(location(path, number) + ": " + std::to_string(row->size()) +
                               " cells, but the header has " + std::to_string(table.names.size()) +
                               " columns");
    for (std::size_t c = 0; c < row->size(); ++c) cells[c].push_back(std::move((*row)[c]));
  }
  if (table.names.empty())
    throw std::runtime_error(path.string() + ": empty CSV file, expected a header line");

  for (std::size_t c = 0; c < table.names.size(); ++c) {
    std::vector<double> values(cells[c].size());
    bool has_text = false;
    for (std::size_t r = 0; r < cells[c].size(); ++r) {
      const auto number = parse_number(cells[c][r]);
      values[r] = number.value_or(std::numeric_limits<double>::quiet_NaN());
      has_text = has_text || (!number && !cells[c][r].empty());
    }
    table.numbers.emplace(table.names[c], std::move(values));
    if (has_text) table.text.emplace(table.names[c], std::move(cells[c]));
  }
  return table;
}

}  // namespace isphbs
