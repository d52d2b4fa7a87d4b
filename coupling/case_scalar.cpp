#include "coupling/case_scalar.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace isphbs {

ParsedNumber parse_number(std::string_view text) {
  using Status = ParsedNumber::Status;
  std::string_view digits = text;
  // from_chars takes no leading '+', YAML does.
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);

  std::string bare(digits);
  if (!bare.empty() && bare.front() == '-') bare.erase(0, 1);
  if (!bare.empty() && bare.front() == '.') bare.erase(0, 1);
  std::transform(bare.begin(), bare.end(), bare.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (bare == "nan" || bare == "inf" || bare == "infinity") return {Status::not_finite, 0.0};

  double value = 0.0;
  const char* end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, value);
  if (ec == std::errc::result_out_of_range) return {Status::not_finite, 0.0};
  if (digits.empty() || ec != std::errc() || ptr != end) return {Status::not_a_number, 0.0};
  if (!std::isfinite(value)) return {Status::not_finite, 0.0};
  return {Status::ok, value};
}

std::optional<bool> parse_bool(std::string_view text) {
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  return std::nullopt;
}

std::string format_number(double value) {
  std::array<char, 32> buffer{};
  const auto [ptr, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  (void)ec;  // 32 characters always hold the shortest round-trip form of a double
  return std::string(buffer.data(), ptr);
}

std::string brief(double value) {
  std::array<char, 32> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.4g", value);
  return buffer.data();
}

}  // namespace isphbs
