#pragma once
// Reading numbers and booleans out of YAML scalars, strictly: the case format has one
// spelling per value, so "yes", "0x10" or ".nan" are refused rather than guessed at.
#include <optional>
#include <string>
#include <string_view>

namespace isphbs {

struct ParsedNumber {
  enum class Status { ok, not_a_number, not_finite } status = Status::not_a_number;
  double value = 0.0;
};

/// A decimal number as YAML writes one ("1", "-2.5", "+1.0e-3"); NaN and infinities, in any
/// spelling (nan, .nan, inf, -.inf, 1e999), are reported as not finite.
ParsedNumber parse_number(std::string_view text);

/// true/false (also True/TRUE/False/FALSE, the YAML 1.2 core spellings).
std::optional<bool> parse_bool(std::string_view text);

/// The shortest text that reads back as exactly `value`.
std::string format_number(double value);

/// Four significant digits ("%.4g"): what scene descriptions and warnings print, where a
/// round-trip form would bury the figure in digits.
std::string brief(double value);

}  // namespace isphbs
