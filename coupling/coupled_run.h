#pragma once
// The coupled time loop (docs/method.md §6): per step, body models advance under the
// last fluid loads, their particles move to t + Δt, the fluid takes its projection step,
// and the new wall pressures give the next loads. Writes every output of a run.
#include <filesystem>
#include <string>

#include "coupling/case_reader.h"
#include "coupling/scene.h"

namespace isphbs {

struct RunOptions {
  std::filesystem::path out_dir;
  bool quiet = false;
};

/// How a run ended; `status` is "ok" or the diagnosis written into summary.json.
struct RunOutcome {
  std::string status = "ok";
  bool ok() const { return status == "ok"; }
};

RunOutcome run_case(const LoadedCase& loaded, Scene scene, const RunOptions& options);

}  // namespace isphbs
