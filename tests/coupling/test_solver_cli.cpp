// The PPE solver pair of a case through the command line: `check` and `run` refuse a pair
// the run cannot solve at fluid.solver.preconditioner, with the file's line, exit code 2 and
// nothing written; a pair the run remaps is accepted and `check` prints what it solves with.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/coupling/case_test_support.h"

namespace isphbs {
namespace {

namespace fs = std::filesystem;

// A still tank of a few hundred particles; the solver is line 5.
const std::string kTank = R"(name: solver_pair
time: {end: 0.01, output_interval: 0.005, dt_max: 2.0e-3}
fluid:
  dx: 0.05
  solver: {method: cg, preconditioner: ilu}
  blocks:
    - box: {min: [0.0, 0.0], max: [1.0, 0.3]}
walls:
  - polyline: [[0.0, 0.6], [0.0, 0.0], [1.0, 0.0], [1.0, 0.6]]
)";

using Result = case_test::CliResult;

class SolverCli : public ::testing::Test {
 protected:
  fs::path write_case(const std::string& text) const { return scratch_.write("case.yaml", text); }
  Result isphbs(const std::string& args) const { return case_test::run_isphbs(args, dir_); }

  case_test::TempDir scratch_;
  const fs::path& dir_ = scratch_.path();
};

TEST_F(SolverCli, RunOfAPairTheSolverCannotTakeExitsWith2AtTheKeyAndWritesNothing) {
  const fs::path file = write_case(kTank);
  const fs::path out = dir_ / "out";
  const Result r = isphbs("run " + file.string() + " --quiet --threads 1 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  // FILE:LINE:COL: key: why, the line and column of `preconditioner` in the flow map.
  EXPECT_NE(r.err.find(file.string() + ":5:24: fluid.solver.preconditioner: preconditioner 'ilu' is not available "
                                       "with cg (jacobi | none)"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out)) << "the refused run left files in " << out;
  // check says the same, and so does a pair made by --set.
  const Result c = isphbs("check " + file.string());
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_NE(c.err.find(":5:24: fluid.solver.preconditioner: "), std::string::npos) << c.err;
  const Result s = isphbs("check " + file.string() + " --set fluid.solver.preconditioner=boomeramg");
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE(s.err.find("fluid.solver.preconditioner: preconditioner 'boomeramg' is not available with cg"),
            std::string::npos)
      << s.err;
}

TEST_F(SolverCli, ARemappedPairRunsAndCheckPrintsWhatTheRunSolvesWith) {
  std::string text = kTank;
  text.replace(text.find("preconditioner: ilu}"), 20, "preconditioner: ilu0}");
  const fs::path file = write_case(text);
  const Result c = isphbs("check " + file.string());
  EXPECT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(c.out.find("PPE solver: cg + jacobi (preconditioner: ilu0 as written; cg takes jacobi in its place)"),
            std::string::npos)
      << c.out;
  const fs::path out = dir_ / "out";
  const Result r = isphbs("run " + file.string() + " --quiet --threads 1 --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  // A pair taken as written says nothing more.
  const Result plain = isphbs("check " + file.string() + " --set fluid.solver.preconditioner=jacobi");
  EXPECT_NE(plain.out.find("PPE solver: cg + jacobi\n"), std::string::npos) << plain.out;
}

}  // namespace
}  // namespace isphbs
