#pragma once
// Comma-separated tables: the time series a run writes (bodies.csv, moorings.csv,
// gauges.csv, probes.csv; docs/case-format.md) and the ones a case reads (motion tables,
// reference data). Numbers are written in the shortest form that reads back as the same
// double, so a table written by one run and read by the next loses nothing.
#include <concepts>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace isphbs {

/// One cell of a row, formatted when it is made: a double exactly (0.1 → "0.1",
/// -1/3 → "-0.3333333333333333", NaN → "nan"), an integer in full, text as it is (quoted
/// when it holds a comma or a quote).
class CsvCell {
 public:
  CsvCell(double value);
  template <std::integral T>
  CsvCell(T value) : text_(std::to_string(value)) {}
  CsvCell(std::string_view text);
  CsvCell(const char* text) : CsvCell(std::string_view(text)) {}
  CsvCell(const std::string& text) : CsvCell(std::string_view(text)) {}

  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

/// A table being written: header on creation, then one row per call, each flushed to the
/// file at once so that whatever a killed run had written stays readable.
class CsvTable {
 public:
  enum class Mode {
    create,  ///< start the file anew
    append,  ///< continue an existing file (restart) whose header must be `columns`;
             ///< a missing or empty file is started anew
  };

  /// Throws std::invalid_argument for empty or repeated column names,
  /// std::runtime_error if the file cannot be opened or its header differs (append).
  CsvTable(const std::filesystem::path& path, std::vector<std::string> columns,
           Mode mode = Mode::create);

  /// Appends one row, e.g. row(time, "box", x, y, angle); throws std::invalid_argument
  /// unless it has one value per column.
  template <class... Values>
  requires(sizeof...(Values) > 0 && (std::constructible_from<CsvCell, const Values&> &&
                                     ...)) void row(const Values&... values) {
    const CsvCell cells[] = {CsvCell(values)...};
    row(std::span<const CsvCell>(cells));
  }
  /// Appends one row whose width is known only at run time (gauges.csv, probes.csv).
  void row(std::span<const CsvCell> cells);

  const std::vector<std::string>& columns() const { return columns_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::ofstream out_;
};

/// Keeps the header of a table written by CsvTable and the rows whose first cell (time) is
/// not later than `time`; drops the rest, a last row cut short by a kill included, and
/// rewrites the file atomically. A missing file stays missing. A restart discards this way
/// what its run wrote after the checkpoint it continues from.
void drop_rows_after(const std::filesystem::path& path, double time);

/// A table read whole, column by column.
struct CsvColumns {
  std::vector<std::string> names;  ///< header order
  /// Every column as numbers; a cell that is not a number (or is empty) reads as NaN.
  std::map<std::string, std::vector<double>, std::less<>> numbers;
  /// The cells, verbatim, of each column holding any text that is not a number (`body`
  /// in bodies.csv); numeric columns are not repeated here.
  std::map<std::string, std::vector<std::string>, std::less<>> text;
  std::filesystem::path path;  ///< for messages

  std::size_t rows() const;
  bool has(std::string_view name) const { return numbers.contains(name); }
  /// The numbers of one column; throws std::runtime_error naming the file and the
  /// columns it has if there is no such column.
  const std::vector<double>& column(std::string_view name) const;
};

/// Reads a table written by CsvTable or by hand: a header line of names, then rows of the
/// same width; blank lines are skipped, spaces around cells and CRLF line ends are allowed.
/// Throws std::runtime_error naming the file (and the line, for a ragged row or a repeated
/// column name) if it is missing, empty or malformed.
CsvColumns read_csv_columns(const std::filesystem::path& path);

}  // namespace isphbs
