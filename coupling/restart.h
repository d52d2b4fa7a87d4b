#pragma once
// `isphbs run --restart DIR` (docs/user-guide.md, "Checkpoint and restart"): a run
// continues from DIR/checkpoint.h5 with the resolved case it wrote at its start,
// DIR/case.yaml. The checkpoint names its case by content, so that a case.yaml edited since,
// or a checkpoint copied from another run, is refused rather than continued into nonsense.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "coupling/case_reader.h"
#include "coupling/checkpoint.h"

namespace isphbs {

/// Why a directory cannot be restarted (bad input: exit code 2).
class RestartError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RestartPoint {
  Checkpoint checkpoint;
  LoadedCase loaded;  ///< DIR/case.yaml with the overrides applied
};

/// Reads DIR/checkpoint.h5 and DIR/case.yaml. `overrides` ("KEY=VALUE") may set time.end
/// alone: a restart continues the same run, and any other change would make it another.
/// Throws RestartError for a missing or unreadable checkpoint, one another isphbs version
/// wrote, a case.yaml that is not the checkpoint's case (time.end aside), another key set,
/// or a time.end before the checkpoint; CaseError for a case.yaml that does not load.
RestartPoint load_restart(const std::filesystem::path& dir, const std::vector<std::string>& overrides);

}  // namespace isphbs
