#pragma once
// The whole content of a file, for tests that read what a run or a command wrote (stderr,
// case.yaml, gauges.csv) or a document they check against. One helper for the unit tests
// (through tests/coupling/case_test_support.h) and the regression tests (through
// tests/regression/regression_support.h), which do not link the same libraries.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace isphbs::test {

/// The whole content of `file`, byte for byte ("" when it cannot be read).
inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace isphbs::test
