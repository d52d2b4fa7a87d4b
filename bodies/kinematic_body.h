#pragma once
// The Bullet-world stand-in of a body whose motion is not Bullet's to integrate — a
// prescribed or fixed body (method.md §6) — so that joints, moorings and contacts can
// attach to it like to any other body.
#include <functional>
#include <memory>

#include "bodies/bullet_world.h"
#include "coupling/body_model.h"

class btCollisionShape;
class btRigidBody;

namespace isphbs {

/// A massless Bullet body following a given pose. Following bodies are Bullet kinematic
/// objects: before each substep [t, t + h] the body is moved to pose(t + h) and Bullet takes
/// the secant velocity of that move for contacts and joints. A still body (no pose function)
/// is a Bullet static object.
class KinematicBody {
 public:
  using PoseAt = std::function<BodyKinematics(double t)>;

  /// Adds the body at `initial`; with `pose_at` it follows it from then on.
  KinematicBody(BulletWorld& world, const BodyShape& shape, const BodyKinematics& initial,
                PoseAt pose_at = nullptr);
  ~KinematicBody();
  KinematicBody(const KinematicBody&) = delete;
  KinematicBody& operator=(const KinematicBody&) = delete;

  btRigidBody* bullet_body() const { return body_.get(); }

 private:
  BulletWorld& world_;
  PoseAt pose_at_;
  std::unique_ptr<btCollisionShape> shape_;
  std::unique_ptr<btRigidBody> body_;
  BulletWorld::HookId follow_hook_ = 0;
};

}  // namespace isphbs
