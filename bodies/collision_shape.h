#pragma once
// Bullet collision shape of a planar body (method.md §6): its 2D shape extruded over one
// metre of span, z ∈ [−½, ½], so that all bodies overlap in z and collide in the plane.
// Collisions are secondary here; mass properties come from mass_properties_of, never from
// the collision shape.
#include <memory>

#include "coupling/case_config.h"

class btCollisionShape;

namespace isphbs {

/// Box → btBoxShape, circle → btCylinderShapeZ, polygon → btConvexHullShape of its
/// vertices at z = ±½ (a concave polygon collides as its convex hull). The collision
/// margin is 1 % of the smallest body dimension, instead of Bullet's fixed 4 cm, so that
/// small bodies keep their corners.
std::unique_ptr<btCollisionShape> make_collision_shape(const BodyShape& shape);

}  // namespace isphbs
