#include "coupling/body_outline.h"

#include <cmath>
#include <numbers>

#include "fluid/wall_particles.h"

namespace isphbs {
namespace {
Mat2 rotation(double angle) {
  Mat2 r;
  r << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return r;
}
}  // namespace

std::vector<Vec2> body_outline(const BodyShape& shape, double dx, double behind) {
  switch (shape.type) {
    case BodyShape::Type::box: {
      const double w = 0.5 * shape.width, h = 0.5 * shape.height;
      return {{-w, -h}, {w, -h}, {w, h}, {-w, h}};
    }
    case BodyShape::Type::circle: {
      const double line_radius = std::max(shape.radius - behind, 0.5 * shape.radius);
      const int n = std::max(12, static_cast<int>(std::lround(2.0 * std::numbers::pi * line_radius / dx)));
      std::vector<Vec2> out;
      for (int k = 0; k < n; ++k) {
        const double a = 2.0 * std::numbers::pi * k / n;
        out.emplace_back(shape.radius * std::cos(a), shape.radius * std::sin(a));
      }
      return out;
    }
    case BodyShape::Type::polygon:
      return shape.polygon;
  }
  return {};
}

std::vector<Vec2> place_outline(const std::vector<Vec2>& local, const Vec2& position, double angle) {
  const Mat2 r = rotation(angle);
  std::vector<Vec2> out;
  out.reserve(local.size());
  for (const Vec2& p : local) out.push_back(position + r * p);
  return out;
}

void add_body_particles(ParticleSet& ps, const std::vector<Vec2>& local_outline, const BodyKinematics& pose,
                        int index, double dx, int layers, double behind) {
  // The outline is counter-clockwise with the fluid outside; walked clockwise, the
  // fluid is on the left, as add_wall_particles expects.
  std::vector<Vec2> clockwise(local_outline.rbegin(), local_outline.rend());
  ParticleSet local;
  add_wall_particles(local, WallSpec{clockwise, true, Kind::body_wall, Kind::body_dummy, index, behind}, dx, layers);
  const std::size_t offset = ps.size();
  for (std::size_t i = 0; i < local.size(); ++i) {
    const std::size_t id = ps.add(local.kind[i], local.position[i]);
    ps.body[id] = index;
    ps.area[id] = local.area[i];
    ps.local[id] = local.position[i];
    ps.local_normal[id] = local.normal[i];
    ps.surface_offset[id] = local.surface_offset[i];
    ps.wall_of[id] = local.wall_of[i] >= 0 ? static_cast<int>(offset) + local.wall_of[i] : -1;
  }
  move_body_particles(ps, index, pose);
}

void move_body_particles(ParticleSet& ps, int index, const BodyKinematics& k) {
  const Mat2 r = rotation(k.angle);
  const double w = k.angular_velocity, alpha = k.angular_acceleration;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.body[i] != index) continue;
    const Vec2 arm = r * ps.local[i];
    ps.position[i] = k.position + arm;
    ps.velocity[i] = k.velocity + perp_times(w, arm);
    ps.acceleration[i] = k.acceleration + perp_times(alpha, arm) - w * w * arm;
    if (is_wall(ps.kind[i])) ps.normal[i] = r * ps.local_normal[i];
  }
}

}  // namespace isphbs
