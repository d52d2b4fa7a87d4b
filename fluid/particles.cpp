#include "fluid/particles.h"

#include <algorithm>

namespace isphbs {

std::size_t ParticleSet::add(Kind k, const Vec2& x) {
  position.push_back(x);
  velocity.push_back(Vec2::Zero());
  pressure.push_back(0.0);
  kind.push_back(k);
  body.push_back(-1);
  free_surface.push_back(0);
  pressure_gradient.push_back(Vec2::Zero());
  normal.push_back(Vec2::Zero());
  area.push_back(0.0);
  acceleration.push_back(Vec2::Zero());
  wall_of.push_back(-1);
  local.push_back(Vec2::Zero());
  local_normal.push_back(Vec2::Zero());
  surface_offset.push_back(Vec2::Zero());
  return position.size() - 1;
}

namespace {
template <class T>
void permute(std::vector<T>& field, std::span<const std::size_t> order) {
  std::vector<T> out(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) out[i] = field[order[i]];
  field.swap(out);
}
}  // namespace

void ParticleSet::reorder(std::span<const std::size_t> order) {
  // Old index → new index; −1 for particles the order leaves out (removed particles).
  std::vector<int> new_index(position.size(), -1);
  for (std::size_t i = 0; i < order.size(); ++i) new_index[order[i]] = static_cast<int>(i);
  permute(position, order);
  permute(velocity, order);
  permute(pressure, order);
  permute(kind, order);
  permute(body, order);
  permute(free_surface, order);
  permute(pressure_gradient, order);
  permute(normal, order);
  permute(area, order);
  permute(acceleration, order);
  permute(wall_of, order);
  permute(local, order);
  permute(local_normal, order);
  permute(surface_offset, order);
  for (int& w : wall_of)
    if (w >= 0) w = new_index[static_cast<std::size_t>(w)];
}

std::size_t ParticleSet::count(Kind k) const {
  return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

}  // namespace isphbs
