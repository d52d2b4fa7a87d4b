#pragma once
// Internal to bodies/ (includes Bullet): conversions between a planar pose (centre of mass,
// angle about z) and Bullet's 3D transforms, for the 2D world of method.md §6.
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <numbers>

#include "fluid/vec2.h"

namespace isphbs {

inline btVector3 to_bullet(const Vec2& v) { return btVector3(v.x(), v.y(), 0.0); }
inline Vec2 planar(const btVector3& v) { return Vec2(v.x(), v.y()); }

/// Transform of a body at `position` rotated by `angle` about z.
inline btTransform planar_transform(const Vec2& position, double angle) {
  return btTransform(btQuaternion(btVector3(0.0, 0.0, 1.0), angle), to_bullet(position));
}

/// Rotation angle about z of a planar transform, in (−π, π].
inline double planar_angle(const btTransform& transform) {
  const btMatrix3x3& r = transform.getBasis();
  return std::atan2(r[1][0], r[0][0]);
}

/// The angle nearest `previous` among wrapped_angle + 2πk: keeps a body's angle continuous
/// across ±π, since Bullet stores only the orientation.
inline double unwrap_angle(double wrapped_angle, double previous) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  return previous + std::remainder(wrapped_angle - previous, two_pi);
}

}  // namespace isphbs
