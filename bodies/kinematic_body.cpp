// Kinematic / static stand-ins in the Bullet world; see kinematic_body.h.
#include "bodies/kinematic_body.h"

#include "bodies/bullet_planar.h"
#include "bodies/collision_shape.h"

namespace isphbs {

KinematicBody::KinematicBody(BulletWorld& world, const BodyShape& shape,
                             const BodyKinematics& initial, PoseAt pose_at)
    : world_(world), pose_at_(std::move(pose_at)), shape_(make_collision_shape(shape)) {
  // Mass 0: Bullet neither integrates nor pushes it; its motion is the given one.
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape_.get());
  info.m_startWorldTransform = planar_transform(initial.position, initial.angle);
  body_ = std::make_unique<btRigidBody>(info);
  body_->setActivationState(DISABLE_DEACTIVATION);
  if (pose_at_) {
    body_->setCollisionFlags(body_->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    // Bullet's kinematic convention: the transform is set to the end of the substep before
    // it, and saveKinematicState derives the velocity from the previous transform.
    follow_hook_ = world_.add_substep_hook([this](double t, double h) {
      const BodyKinematics target = pose_at_(t + h);
      body_->setWorldTransform(planar_transform(target.position, target.angle));
    });
  }
  world_.dynamics_world().addRigidBody(body_.get());
}

KinematicBody::~KinematicBody() {
  if (pose_at_) world_.remove_substep_hook(follow_hook_);
  world_.dynamics_world().removeRigidBody(body_.get());
}

}  // namespace isphbs
