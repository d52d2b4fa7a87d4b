#pragma once
// What a run writes at its output times (docs/case-format.md, "What a run writes"):
// particles.h5 + particles.xdmf, bodies.csv, moorings.csv, gauges.csv, probes.csv — only
// those the case declares — and the samples of them that its references are measured on.
// gauges.csv comes with the others, or at its own times when the case gives
// output.gauge_interval.
// Every row and snapshot is on disk when write() returns, so a killed run leaves readable
// files; a restart keeps them up to its checkpoint and continues them.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coupling/case_config.h"
#include "coupling/csv_table.h"
#include "coupling/reference_error.h"
#include "coupling/scene.h"
#include "coupling/snapshot_writer.h"

namespace isphbs {

class RunOutputs {
 public:
  /// Starts the files in `dir` afresh; or, for a restart from a checkpoint at
  /// `restart_time`, drops what they hold after it and continues them. A particles.h5 that
  /// a kill left unreadable is kept as particles.h5.unreadable and started anew, with a
  /// line in `warnings`.
  RunOutputs(const std::filesystem::path& dir, const CaseConfig& config, const Scene& scene,
             std::optional<double> restart_time, std::vector<std::string>& warnings);

  /// One output time: a snapshot, a row of each table, and their samples in `recorded`;
  /// gauges.csv's row only when the gauges have no interval of their own.
  void write(double time, const Scene& scene, const std::vector<BodyLoad>& loads, int coupling_iterations,
             RecordedSeries& recorded);
  /// One gauge time: a row of gauges.csv (when the case has gauges) and its samples.
  void write_gauges(double time, const Scene& scene, RecordedSeries& recorded);
  /// Every step: the front and the column height, when a reference asks for them.
  void sample_every_step(double time, const ParticleSet& particles, RecordedSeries& recorded) const;

 private:
  const CaseConfig& config_;
  std::unique_ptr<SnapshotWriter> snapshots_;
  std::unique_ptr<CsvTable> bodies_, moorings_, gauges_, probes_;
  std::map<std::string, std::size_t> body_index_;
  bool wants_front_ = false, wants_column_ = false;
  Eigen::AlignedBox2d tank_;  ///< the walls' box, where the front and the column are read
};

}  // namespace isphbs
