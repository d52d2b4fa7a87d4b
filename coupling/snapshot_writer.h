#pragma once
// Field snapshots of every particle: DIR/particles.h5 holds the data, DIR/particles.xdmf
// indexes it so that ParaView opens the run as a time series (docs/case-format.md,
// "What a run writes"). Layout of particles.h5:
//   /snapshots/000000, /snapshots/000001, ...  one group per snapshot, attribute `time` (s):
//     position (N×2 double), kind (N int32), body (N int32, -1 if none)     always
//     velocity (N×2 double), pressure (N double), free_surface (N uint8 0/1),
//     normal (N×2 double)                                                    if asked for
//   /xdmf/vertex_ids_<N>  int32 0..N-1: the point cells particles.xdmf refers to
// The file is held without HDF5's file lock, so that h5py or ParaView can read it while the
// run goes on; a reader in this same process must disable file locking too (HDF5 refuses
// to open one file twice with different settings). HDF5 stays out of this header (the
// coupling target keeps it a private dependency).
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "fluid/particles.h"

namespace isphbs {

class SnapshotWriter {
 public:
  enum class Mode {
    create,  ///< start a new particles.h5, replacing any earlier one
    append,  ///< reopen particles.h5 (restart) and continue its numbering; a missing
             ///< file is started afresh, a snapshot group a kill left without its time
             ///< or positions is removed
  };

  /// `fields` are names from output.fields: velocity, pressure, free_surface, normal;
  /// position, kind and body are accepted too and always written. `directory` must exist.
  /// Throws std::invalid_argument for an unknown field, std::runtime_error for I/O.
  SnapshotWriter(const std::filesystem::path& directory, const std::vector<std::string>& fields,
                 Mode mode = Mode::create);
  ~SnapshotWriter();

  SnapshotWriter(const SnapshotWriter&) = delete;  // two writers would number over each other
  SnapshotWriter& operator=(const SnapshotWriter&) = delete;

  /// Writes every particle as the next snapshot at simulated time `time` (s), flushes
  /// particles.h5 to disk and replaces particles.xdmf atomically, so that both stay readable
  /// if the process is killed afterwards. Returns the snapshot's number (its group name).
  std::size_t write(double time, const ParticleSet& particles);

  /// Removes the snapshots later than `time` — what a run wrote after the checkpoint that a
  /// restart continues from — and rewrites particles.xdmf; numbering continues after the
  /// last snapshot kept. (HDF5 does not give the space back: the file keeps its size.)
  void discard_after(double time);

  /// Snapshots in the file, those found on reopening in append mode included.
  std::size_t snapshot_count() const { return index_.size(); }

  const std::filesystem::path& h5_path() const { return h5_path_; }
  const std::filesystem::path& xdmf_path() const { return xdmf_path_; }

 private:
  /// What particles.xdmf needs to know about one snapshot, kept so that it can be rewritten
  /// without reading particles.h5 back.
  struct Entry {
    std::string group;                ///< "000042"
    double time = 0.0;                ///< s
    std::size_t count = 0;            ///< particles
    std::vector<std::string> fields;  ///< datasets besides position, in canonical order
  };
  struct Hdf5;  // the open file

  void read_index();
  void write_xdmf() const;

  std::filesystem::path h5_path_, xdmf_path_;
  std::vector<std::string> optional_fields_;  ///< requested, in canonical order
  std::unique_ptr<Hdf5> h5_;
  std::vector<Entry> index_;
  std::size_t next_number_ = 0;
};

}  // namespace isphbs
