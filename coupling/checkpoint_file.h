#pragma once
// DIR/checkpoint.h5 on disk: a Checkpoint (checkpoint.h) in HDF5, every double stored as
// IEEE binary64, so that what is read back is bit for bit what was written. Layout
// (format_version 1):
//   /            attributes format = "isphbs checkpoint", format_version, isphbs_version,
//                case_name, time, steps, time_end; dataset case_yaml (1 string)
//   /particles   one dataset per ParticleSet field, named as the field (N or N×2)
//   /run         RunState scalars as attributes; limit_names/limit_counts, extremes (B×6:
//                min_disp x y, max_disp x y, min_rot, max_rot), fluid_times (5)
//   /run/recorded  names, counts, time, value: the RecordedSeries, concatenated
//   /bodies      names, state_sizes + states (each model's save(), concatenated), world
//   /coupling    loads (B×3), added_mass (n×n), added_mass_pose (k×2), last_acceleration,
//                last_change; counters as attributes
//   /paddle      particles (present when the scene has a paddle)
//   /warnings    strings
// Strings are fixed-length, NUL-padded (h5py reads them as bytes).
#include <filesystem>
#include <stdexcept>

#include "coupling/checkpoint.h"

namespace isphbs {

/// What is wrong with a checkpoint file (missing, not one, another format version).
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes `file` atomically: `file`.tmp is written, closed and synced to disk, then renamed
/// over `file`, so a kill at any moment leaves the previous checkpoint or the new one whole.
/// Throws std::runtime_error naming the file for I/O errors.
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& checkpoint);

/// Throws CheckpointError naming the file.
Checkpoint read_checkpoint(const std::filesystem::path& file);

}  // namespace isphbs
