// isphbs — ISPH with SFDI solid boundaries coupled to Bullet rigid bodies.
//   isphbs run CASE.yaml [--out DIR] [--set KEY=VALUE ...] [--threads N] [--quiet]
//   isphbs run --restart DIR [--set time.end=T] [--threads N] [--quiet]
//   isphbs check CASE.yaml [--set KEY=VALUE ...]
//   isphbs --version
// Exit codes: 0 success, 1 a run that stopped with a diagnosis, 2 bad input.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include <omp.h>

#include "coupling/coupled_run.h"
#include "coupling/restart.h"
#include "coupling/scene.h"

namespace {

constexpr int exit_blow_up = 1;
constexpr int exit_bad_input = 2;

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"isphbs: incompressible SPH (ISPH_BS, SFDI walls) coupled to Bullet rigid bodies"};
  app.set_version_flag("--version", std::string("isphbs ") + ISPHBS_VERSION);
  app.require_subcommand(1);

  std::string case_file, out_dir, restart_dir;
  std::vector<std::string> overrides;
  int threads = 0;
  long kill_after_steps = 0;
  bool quiet = false;

  CLI::App* run = app.add_subcommand("run", "run a case");
  run->add_option("case", case_file, "case file (YAML)");
  run->add_option("--out", out_dir, "output directory (default out/<name>)");
  run->add_option("--set", overrides, "override a key: --set fluid.dx=0.005")->take_all()->allow_extra_args(false);
  run->add_option("--threads", threads, "OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);
  run->add_flag("--quiet", quiet, "print nothing but errors");
  run->add_option("--restart", restart_dir, "continue a run from DIR/checkpoint.h5, with DIR/case.yaml");
  // Tests only (tests/regression/test_restart.cpp): a kill -9 at a known step. Hidden.
  run->add_option("--kill-after-steps", kill_after_steps)->group("")->check(CLI::PositiveNumber);

  CLI::App* check = app.add_subcommand("check", "parse, validate and describe a case; runs nothing");
  check->add_option("case", case_file, "case file (YAML)")->required();
  check->add_option("--set", overrides, "override a key")->take_all()->allow_extra_args(false);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : exit_bad_input;
  }

  try {
    const bool restarting = run->parsed() && !restart_dir.empty();
    std::optional<isphbs::RestartPoint> restart;
    if (restarting) {
      if (!case_file.empty() || !out_dir.empty()) {
        std::fprintf(stderr, "isphbs run --restart DIR: the case is DIR/case.yaml and the outputs go to DIR; "
                             "give neither a case file nor --out\n");
        return exit_bad_input;
      }
      restart = isphbs::load_restart(restart_dir, overrides);
      case_file = (std::filesystem::path(restart_dir) / "case.yaml").string();
      out_dir = restart_dir;
    } else if (case_file.empty()) {
      std::fprintf(stderr, "isphbs run: a case file is required\n");
      return exit_bad_input;
    }
    const isphbs::LoadedCase loaded = restart ? restart->loaded : isphbs::load_case(case_file, overrides);
    isphbs::Scene scene = isphbs::build_scene(loaded);
    for (const std::string& w : scene.warnings) std::fprintf(stderr, "isphbs: warning: %s\n", w.c_str());
    if (check->parsed()) {
      std::printf("%s: valid case '%s'\n", case_file.c_str(), loaded.config.name.c_str());
      for (const std::string& line : scene.description) std::printf("  %s\n", line.c_str());
      return 0;
    }
    if (threads > 0) omp_set_num_threads(threads);
    isphbs::RunOptions options;
    options.out_dir = out_dir.empty() ? std::filesystem::path("out") / loaded.config.name : std::filesystem::path(out_dir);
    options.quiet = quiet;
    options.restart = restart ? &restart->checkpoint : nullptr;
    options.kill_after_steps = kill_after_steps;
    if (restart && !quiet)
      std::fprintf(stderr, "[%s] restarting from %s at t = %.6g s, step %ld\n", loaded.config.name.c_str(),
                   (std::filesystem::path(restart_dir) / "checkpoint.h5").c_str(), restart->checkpoint.run.t,
                   restart->checkpoint.run.stats.steps);
    const isphbs::RunOutcome outcome = isphbs::run_case(loaded, std::move(scene), options);
    if (!outcome.ok()) {
      std::fprintf(stderr, "isphbs: %s: %s\n", case_file.c_str(), outcome.status.c_str());
      return exit_blow_up;
    }
    return 0;
  } catch (const isphbs::CaseError& e) {
    std::fprintf(stderr, "isphbs: %s\n", e.what());
    return exit_bad_input;
  } catch (const isphbs::RestartError& e) {
    std::fprintf(stderr, "isphbs run --restart: %s\n", e.what());
    return exit_bad_input;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "isphbs: %s: %s\n", case_file.c_str(), e.what());
    return exit_bad_input;
  }
}
