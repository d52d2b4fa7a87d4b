#pragma once
// What the case-reader tests share: small valid cases to break, a temporary directory for
// file-related cases, and the assertion that a case is refused at a given key and line.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "coupling/case_reader.h"
#include "tests/read_text.h"

namespace isphbs::case_test {

namespace fs = std::filesystem;

/// A fresh directory under the system temp dir, removed with the object.
class TempDir {
 public:
  TempDir()
      : path_(fs::temp_directory_path() /
              ("isphbs_case_" + std::to_string(std::random_device{}()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  fs::path write(const std::string& name, const std::string& text) const {
    fs::create_directories((path_ / name).parent_path());
    std::ofstream(path_ / name) << text;
    return path_ / name;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

/// What the isphbs binary did: its exit code (−1 when it did not exit) and its output.
struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

using test::read_text;

/// Runs `isphbs ARGS` (the build's binary), its stdout and stderr captured in files in `dir`.
inline CliResult run_isphbs(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = std::string(ISPHBS_BINARY) + " " + args + " > " + out.string() + " 2> " + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(out), read_text(err)};
}

// A tank x in [-0.5, 3] m, 0.8 m tall, 0.4 m of water at dx = 0.04 (lines 1-9): scenes
// with waves or bodies appended from line 10.
inline const std::string kTank = R"(name: t
time: {end: 1.0}
fluid:
  dx: 0.04
  blocks:
    - box: {min: [-0.5, 0.0], max: [3.0, 0.4]}
walls:
  - polyline: [[-0.5, 0.8], [-0.5, 0.0], [3.0, 0.0], [3.0, 0.8]]
coupling: {scheme: explicit}
)";

// Lines 1-6; tests append sections from line 7 on.
inline const std::string kMinimal = R"(name: t
time: {end: 1.0}
fluid:
  dx: 0.01
  blocks:
    - box: {min: [0, 0], max: [1, 0.5]}
)";

inline const std::string kBody = kMinimal + R"(bodies:
  - name: box
    shape: {box: {width: 0.2, height: 0.1}}
    density: 500
    position: [0.5, 0.5]
)";  // the body entry is line 8; text appended to kBody starts at line 12

/// Passes when loading fails with a CaseError at `key_path`, line `line`, whose one-line
/// message names both and contains `text`.
inline ::testing::AssertionResult refused(const std::string& yaml, const std::string& key_path,
                                          int line, const std::string& text,
                                          const std::vector<std::string>& set = {}) {
  try {
    load_case_from_string(yaml, "case.yaml", set);
  } catch (const CaseError& e) {
    const std::string what = e.what();
    const std::string where = line > 0 ? "case.yaml:" + std::to_string(line) + ":" : "case.yaml: ";
    if (e.key_path != key_path || e.line != line || what.find(text) == std::string::npos ||
        what.find(key_path) == std::string::npos || what.rfind(where, 0) != 0)
      return ::testing::AssertionFailure() << "wrong error: " << what;
    return ::testing::AssertionSuccess() << what;
  }
  return ::testing::AssertionFailure() << "the case was accepted";
}

}  // namespace isphbs::case_test
