#pragma once
// The coupled time loop (docs/method.md §6): per step, body models advance under the
// last fluid loads, their particles move to t + Δt, the fluid takes its projection step,
// and the new wall pressures give the next loads. Writes every output of a run (gauges.csv
// at its own times with output.gauge_interval), and checkpoints every
// output.checkpoint_interval (checkpoint.h).
#include <filesystem>
#include <string>

#include "coupling/case_reader.h"
#include "coupling/scene.h"

namespace isphbs {

struct Checkpoint;

struct RunOptions {
  std::filesystem::path out_dir;
  bool quiet = false;
  /// Continue from this checkpoint (restart.h) instead of the case's initial state; the
  /// outputs in out_dir are kept up to its time and continued.
  const Checkpoint* restart = nullptr;
  /// Tests only: the process kills itself (SIGKILL, nothing flushed or destroyed) once this
  /// many steps are done, outputs and any checkpoint of that step written; 0 = never.
  long kill_after_steps = 0;
};

/// How a run ended; `status` is "ok" or the diagnosis written into summary.json.
struct RunOutcome {
  std::string status = "ok";
  bool ok() const { return status == "ok"; }
};

RunOutcome run_case(const LoadedCase& loaded, Scene scene, const RunOptions& options);

}  // namespace isphbs
