#pragma once
// summary.json (docs/case-format.md): what a script needs of a run without reading the
// rest — status, counts, cost, Δt statistics, drift, energy, body extremes, the error
// against each declared reference, warnings, the coupling's cost.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "coupling/case_config.h"
#include "coupling/fluid_body_coupling.h"
#include "coupling/resident_memory.h"
#include "coupling/run_state.h"
#include "coupling/scene.h"
#include "fluid/isph_step.h"

namespace isphbs {

/// The summary of a run that ended with `status` after `wall_seconds` of wall time (all its
/// sessions, for a restarted run); `memory` is of this session.
nlohmann::ordered_json run_summary(const CaseConfig& config, const Scene& scene, const IsphStep& fluid,
                                   const FluidBodyCoupling& coupling, const RunState& run, const std::string& status,
                                   double wall_seconds, const RunMemory& memory);

/// Writes `summary` to `file` atomically (a temporary renamed over it).
void write_summary(const std::filesystem::path& file, const nlohmann::ordered_json& summary);

}  // namespace isphbs
