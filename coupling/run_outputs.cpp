#include "coupling/run_outputs.h"

#include <stdexcept>

#include "coupling/body_outline.h"
#include "coupling/run_measures.h"

namespace isphbs {
namespace {

/// Opens a table; on a restart, without the rows after the checkpoint.
std::unique_ptr<CsvTable> open_table(const std::filesystem::path& path, std::vector<std::string> columns,
                                     std::optional<double> restart_time) {
  if (!restart_time) return std::make_unique<CsvTable>(path, std::move(columns));
  drop_rows_after(path, *restart_time);
  return std::make_unique<CsvTable>(path, std::move(columns), CsvTable::Mode::append);
}

std::unique_ptr<SnapshotWriter> open_snapshots(const std::filesystem::path& dir, const std::vector<std::string>& fields,
                                               std::optional<double> restart_time,
                                               std::vector<std::string>& warnings) {
  if (!restart_time) return std::make_unique<SnapshotWriter>(dir, fields);
  std::unique_ptr<SnapshotWriter> writer;
  try {
    writer = std::make_unique<SnapshotWriter>(dir, fields, SnapshotWriter::Mode::append);
  } catch (const std::runtime_error& error) {
    // A kill in the middle of HDF5's flush can leave the file unreadable. The run's other
    // outputs and its checkpoint are whole, so it goes on, with the snapshots from now on.
    const std::filesystem::path h5 = dir / "particles.h5";
    std::filesystem::path kept = h5;
    kept += ".unreadable";
    std::filesystem::rename(h5, kept);
    warnings.push_back("restart: particles.h5 could not be reopened (" + std::string(error.what()) +
                       "); kept as particles.h5.unreadable, snapshots start again at the checkpoint");
    return std::make_unique<SnapshotWriter>(dir, fields);
  }
  writer->discard_after(*restart_time);
  return writer;
}

}  // namespace

RunOutputs::RunOutputs(const std::filesystem::path& dir, const CaseConfig& c, const Scene& scene,
                       std::optional<double> restart_time, std::vector<std::string>& warnings)
    : config_(c), tank_(scene.walls_box) {
  snapshots_ = open_snapshots(dir, c.output.fields, restart_time, warnings);
  if (!scene.bodies.empty())
    bodies_ = open_table(dir / "bodies.csv",
                         {"time", "body", "x", "y", "angle", "vx", "vy", "omega", "fx", "fy", "mz", "coupling_iterations"},
                         restart_time);
  if (!scene.moorings.empty())
    moorings_ = open_table(dir / "moorings.csv", {"time", "line", "tension_fairlead", "tension_anchor"}, restart_time);
  std::vector<std::string> cols{"time"};
  for (const auto& g : c.gauges) cols.push_back(g.name);
  if (!c.gauges.empty()) gauges_ = open_table(dir / "gauges.csv", cols, restart_time);
  cols = {"time"};
  for (const auto& p : c.probes) cols.push_back(p.name);
  if (!c.probes.empty()) probes_ = open_table(dir / "probes.csv", cols, restart_time);
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) body_index_[scene.bodies[b].name] = b;
  for (const auto& r : c.references) {
    wants_front_ = wants_front_ || r.quantity == "front";
    wants_column_ = wants_column_ || r.quantity == "column_height";
  }
}

void RunOutputs::write(double time, const Scene& scene, const std::vector<BodyLoad>& loads, int coupling_iterations,
                       RecordedSeries& recorded) {
  const ParticleSet& ps = scene.particles;
  snapshots_->write(time, ps);
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const BodyKinematics k = scene.bodies[b].model->kinematics();
    const std::string& name = scene.bodies[b].name;
    bodies_->row(time, name, k.position.x(), k.position.y(), k.angle, k.velocity.x(), k.velocity.y(),
                 k.angular_velocity, loads[b].force.x(), loads[b].force.y(), loads[b].moment, coupling_iterations);
    recorded.add("body." + name + ".x", time, k.position.x());
    recorded.add("body." + name + ".y", time, k.position.y());
    recorded.add("body." + name + ".angle", time, k.angle);
  }
  for (const auto& line : scene.moorings) {
    const LineTensions tension = line->tensions();
    moorings_->row(time, line->name(), tension.fairlead, tension.anchor);
    recorded.add("mooring." + line->name() + ".tension_fairlead", time, tension.fairlead);
  }
  if (!config_.output.gauge_interval) write_gauges(time, scene, recorded);
  if (probes_) {
    std::vector<CsvCell> row{CsvCell(time)};
    for (const auto& p : config_.probes) {
      Vec2 at = p.point;
      if (p.body) {
        const BodyKinematics k = scene.bodies[body_index_.at(*p.body)].model->kinematics();
        at = place_outline({p.point}, k.position, k.angle)[0];
      }
      const double pr = pressure_at(ps, at, scene.fluid);
      row.emplace_back(pr);
      recorded.add("probe." + p.name, time, pr);
    }
    probes_->row(row);
  }
}

void RunOutputs::write_gauges(double time, const Scene& scene, RecordedSeries& recorded) {
  if (!gauges_) return;
  std::vector<CsvCell> row{CsvCell(time)};
  for (const auto& g : config_.gauges) {
    const double eta = surface_elevation(scene.particles, g.x, scene.fluid, scene.still_water_level);
    row.emplace_back(eta);
    recorded.add("gauge." + g.name, time, eta);
  }
  gauges_->row(row);
}

void RunOutputs::sample_every_step(double time, const ParticleSet& ps, RecordedSeries& recorded) const {
  const double dx = config_.fluid.dx;
  if (wants_front_) recorded.add("front", time, front_position(ps, dx, tank_));
  if (wants_column_) recorded.add("column_height", time, column_height(ps, dx, tank_));
}

}  // namespace isphbs
