// `isphbs run --restart DIR` through the command line (docs/user-guide.md, "Checkpoint and
// restart"): what it refuses, with exit code 2 and a message saying why, and the simplest
// thing it does — extending a finished run. The bit-for-bit continuation of killed runs is
// tests/regression/test_restart.cpp.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/coupling/case_test_support.h"

namespace isphbs {
namespace {

namespace fs = std::filesystem;

// A tank of a few hundred particles and a floating box: a run of a few steps is quick.
const std::string kTank = R"(name: tiny_tank
time: {end: 0.03, output_interval: 0.01, dt_max: 2.0e-3}
fluid:
  dx: 0.05
  blocks:
    - box: {min: [0.0, 0.0], max: [1.0, 0.3]}
walls:
  - polyline: [[0.0, 0.6], [0.0, 0.0], [1.0, 0.0], [1.0, 0.6]]
bodies:
  - {name: box, shape: {box: {width: 0.3, height: 0.2}}, density: 500, position: [0.5, 0.3]}
output:
  checkpoint_interval: 0.01
)";

using Result = case_test::CliResult;

class RestartCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("isphbs_restart_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write_case(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }

  Result isphbs(const std::string& args) const { return case_test::run_isphbs(args + " --threads 1", dir_); }

  /// A finished run of `case_text` in dir_/name, with its checkpoint at the end.
  fs::path finished_run(const std::string& name, const std::string& case_text, const std::string& set = "") const {
    const fs::path out = dir_ / name;
    const Result r = isphbs("run " + write_case(name + ".yaml", case_text).string() + " --quiet --out " +
                            out.string() + " " + set);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(out / "checkpoint.h5"));
    return out;
  }

  fs::path dir_;
};

::testing::AssertionResult refused(const Result& r, const std::string& text) {
  if (r.exit_code != 2) return ::testing::AssertionFailure() << "exit code " << r.exit_code << ": " << r.err;
  if (r.err.find(text) == std::string::npos) return ::testing::AssertionFailure() << "message: " << r.err;
  return ::testing::AssertionSuccess() << r.err;
}

TEST_F(RestartCliTest, ADirectoryWithoutACheckpointIsRefused) {
  fs::create_directories(dir_ / "empty");
  EXPECT_TRUE(refused(isphbs("run --restart " + (dir_ / "empty").string()), "no checkpoint.h5 to restart from"));
  EXPECT_TRUE(refused(isphbs("run --restart " + (dir_ / "missing").string()), "no such run directory"));
  // A run without checkpoints leaves none.
  const fs::path out = dir_ / "off";
  ASSERT_EQ(isphbs("run " + write_case("off.yaml", kTank).string() + " --quiet --out " + out.string() +
                   " --set output.checkpoint_interval=0").exit_code, 0);
  EXPECT_FALSE(fs::exists(out / "checkpoint.h5"));
  EXPECT_TRUE(refused(isphbs("run --restart " + out.string()), "output.checkpoint_interval: 0"));
}

TEST_F(RestartCliTest, ACheckpointOfAnotherCaseIsRefused) {
  const fs::path run = finished_run("run", kTank);
  // The case edited since the run.
  std::string edited = kTank;
  edited.replace(edited.find("density: 500"), 12, "density: 600");
  const fs::path other = finished_run("other", edited);
  fs::copy_file(other / "case.yaml", run / "case.yaml", fs::copy_options::overwrite_existing);
  EXPECT_TRUE(refused(isphbs("run --restart " + run.string()), "is not the case this checkpoint was written for"));
  EXPECT_TRUE(refused(isphbs("run --restart " + run.string()), "density: 600"));  // the line that differs
  // A checkpoint copied from another run (same case name, other case).
  const fs::path fresh = finished_run("fresh", kTank);
  fs::copy_file(other / "checkpoint.h5", fresh / "checkpoint.h5", fs::copy_options::overwrite_existing);
  EXPECT_TRUE(refused(isphbs("run --restart " + fresh.string()), "is not the case this checkpoint was written for"));
  // Not a checkpoint at all.
  std::ofstream(fresh / "checkpoint.h5") << "garbage\n";
  EXPECT_TRUE(refused(isphbs("run --restart " + fresh.string()), "not an HDF5 file"));
}

TEST_F(RestartCliTest, OnlyTimeEndMayBeChangedAndNotToBeforeTheCheckpoint) {
  const fs::path run = finished_run("run", kTank);
  EXPECT_TRUE(refused(isphbs("run --restart " + run.string() + " --set fluid.dx=0.02"), "only time.end may be --set"));
  EXPECT_TRUE(refused(isphbs("run --restart " + run.string() + " --set time.end=0.01"), "lies before the checkpoint"));
  EXPECT_TRUE(refused(isphbs("run " + (dir_ / "run.yaml").string() + " --restart " + run.string()),
                      "give neither a case file nor --out"));
  EXPECT_TRUE(refused(isphbs("run --restart " + run.string() + " --out " + (dir_ / "elsewhere").string()),
                      "give neither a case file nor --out"));
}

TEST_F(RestartCliTest, AFinishedRunIsExtendedToALaterEnd) {
  const fs::path run = finished_run("run", kTank);
  const Result r = isphbs("run --restart " + run.string() + " --quiet --set time.end=0.05");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(run / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s["status"], "ok");
  EXPECT_DOUBLE_EQ(s["simulated_time"].get<double>(), 0.05);
  EXPECT_NE(case_test::read_text(run / "case.yaml").find("end: 0.05"), std::string::npos) << "case.yaml holds the case the run continued with";
  // ... and a second restart accepts the rewritten case.yaml.
  EXPECT_EQ(isphbs("run --restart " + run.string() + " --quiet --set time.end=0.06").exit_code, 0);
}

TEST_F(RestartCliTest, AParticlesFileAKillLeftUnreadableIsKeptAsideAndStartedAgain) {
  const fs::path run = finished_run("run", kTank);
  std::ofstream(run / "particles.h5", std::ios::trunc) << "a flush cut short\n";
  const Result r = isphbs("run --restart " + run.string() + " --quiet --set time.end=0.05");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(run / "particles.h5.unreadable"));
  EXPECT_TRUE(fs::exists(run / "particles.h5"));
  std::ifstream in(run / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  ASSERT_FALSE(s["warnings"].empty());
  EXPECT_NE(s["warnings"].back().get<std::string>().find("particles.h5.unreadable"), std::string::npos);
}

}  // namespace
}  // namespace isphbs
