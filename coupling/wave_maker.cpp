#include "coupling/wave_maker.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "fluid/wall_particles.h"

namespace isphbs {

PaddleWall::PaddleWall(const PaddleSettings& settings, ParticleSet& ps, double dx, int layers, double behind,
                       double top)
    : motion_(settings), type_(settings.type), hinge_(motion_.hinge()) {
  const double bottom = settings.still_water_level - settings.depth + dx;
  if (!(top > bottom + dx)) throw std::invalid_argument("paddle: its top must lie above the floor");
  // Walked downwards, the fluid (+x) is on the left.
  const std::vector<Vec2> face{{settings.x, top}, {settings.x, bottom}};
  const std::size_t first = ps.size();
  add_wall_particles(ps, WallSpec{face, false, Kind::wall, Kind::dummy, -1, behind}, dx, layers);
  for (std::size_t i = first; i < ps.size(); ++i) {
    index_.push_back(i);
    rest_.push_back(ps.position[i]);
    rest_normal_.push_back(ps.normal[i]);
    // A flap hinged above the floor turns above its hinge; the wall below it is fixed.
    moves_.push_back(type_ == PaddleType::piston || ps.position[i].y() >= hinge_.y() - 1e-9 * dx);
  }
}

void PaddleWall::move(ParticleSet& ps, double t, double dt) const {
  if (!(dt > 0.0)) throw std::invalid_argument("PaddleWall::move: dt must be positive");
  const PaddleState end = motion_.at(t + dt);
  const double c = std::cos(end.angle), s = std::sin(end.angle);
  for (std::size_t k = 0; k < index_.size(); ++k) {
    const std::size_t i = index_[k];
    if (!moves_[k]) {
      ps.position[i] = rest_[k];
      ps.velocity[i] = Vec2::Zero();
      ps.acceleration[i] = Vec2::Zero();
      continue;
    }
    const PointKinematics now = motion_.point(rest_[k], t + dt), before = motion_.point(rest_[k], t);
    ps.position[i] = now.position;
    ps.velocity[i] = now.velocity;
    ps.acceleration[i] = (now.velocity - before.velocity) / dt;
    if (type_ == PaddleType::flap && is_wall(ps.kind[i])) {
      const Vec2& n = rest_normal_[k];
      ps.normal[i] = Vec2(c * n.x() - s * n.y(), s * n.x() + c * n.y());
    }
  }
}

void PaddleWall::reindex(std::span<const std::size_t> order, std::size_t old_size) {
  std::vector<long> new_index(old_size, -1);
  for (std::size_t i = 0; i < order.size(); ++i) new_index[order[i]] = static_cast<long>(i);
  for (std::size_t& i : index_) {
    if (i >= old_size || new_index[i] < 0) throw std::logic_error("PaddleWall::reindex: a paddle particle was removed");
    i = static_cast<std::size_t>(new_index[i]);
  }
}

void PaddleWall::restore_indices(const std::vector<std::size_t>& indices, std::size_t particle_count) {
  if (indices.size() != index_.size())
    throw std::invalid_argument("paddle: saved with " + std::to_string(indices.size()) + " particles, this one has " +
                                std::to_string(index_.size()));
  for (std::size_t i : indices)
    if (i >= particle_count) throw std::invalid_argument("paddle: a saved particle index is out of range");
  index_ = indices;
}

}  // namespace isphbs
