// Bullet-integrated planar rigid body; see rigid_body.h and method.md §6.
#include "bodies/rigid_body.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "bodies/bullet_planar.h"
#include "bodies/collision_shape.h"

namespace isphbs {
namespace {

const std::string& where_of(const BodyConfig& config) {
  return config.key_path.empty() ? config.name : config.key_path;
}

BulletWorld& bullet_world_of(const BodyModelContext& ctx) {
  auto* world = dynamic_cast<BulletWorld*>(&ctx.world);
  if (!world)
    throw std::invalid_argument(where_of(ctx.config) +
                                ": model rigid needs a Bullet body world (make_body_world)");
  return *world;
}

/// Bullet's per-axis factors: a locked dof has factor 0, and z, rx, ry are always locked.
struct DofFactors {
  btVector3 linear{0.0, 0.0, 0.0};
  btVector3 angular{0.0, 0.0, 0.0};
};

DofFactors dof_factors(const BodyConfig& config) {
  DofFactors factors;
  for (const std::string& dof : config.dofs) {
    if (dof == "x")
      factors.linear.setX(1.0);
    else if (dof == "y")
      factors.linear.setY(1.0);
    else if (dof == "rz")
      factors.angular.setZ(1.0);
    else
      throw std::invalid_argument(where_of(config) + ".dofs: unknown dof '" + dof +
                                  "' (known: x, y, rz)");
  }
  return factors;
}

}  // namespace

RigidBody::RigidBody(const BodyModelContext& ctx) : world_(bullet_world_of(ctx)), mass_(ctx.mass) {
  const BodyConfig& config = ctx.config;
  if (!(mass_.mass > 0.0) || !(mass_.inertia > 0.0))
    throw std::invalid_argument(where_of(config) + ": model rigid needs a positive mass and " +
                                "inertia, got " + std::to_string(mass_.mass) + " and " +
                                std::to_string(mass_.inertia));
  if (ctx.gravity != world_.gravity())
    throw std::invalid_argument(where_of(config) + ": the body's gravity differs from the " +
                                "Bullet world's, which is the one that acts on it");
  const DofFactors factors = dof_factors(config);
  any_dof_free_ = !factors.linear.isZero() || !factors.angular.isZero();

  shape_ = make_collision_shape(config.shape);
  // Isotropic local inertia: only I_zz acts (the angular factor locks rx, ry), and an
  // isotropic tensor keeps the world-frame inverse inertia exact under any rotation.
  const btVector3 local_inertia(mass_.inertia, mass_.inertia, mass_.inertia);
  btRigidBody::btRigidBodyConstructionInfo info(mass_.mass, nullptr, shape_.get(), local_inertia);
  info.m_startWorldTransform = planar_transform(config.position, config.angle);
  body_ = std::make_unique<btRigidBody>(info);
  // No gyroscopic term: ω ∥ z is a principal axis, so ω × Iω = 0 in the plane anyway.
  body_->setFlags(0);
  body_->setActivationState(DISABLE_DEACTIVATION);  // a floating body must never sleep
  body_->setLinearFactor(factors.linear);
  body_->setAngularFactor(factors.angular);
  body_->setLinearVelocity(to_bullet(config.velocity) * factors.linear);
  body_->setAngularVelocity(btVector3(0.0, 0.0, config.angular_velocity) * factors.angular);
  world_.dynamics_world().addRigidBody(body_.get());  // gives it the world's gravity

  kinematics_.position = config.position;
  kinematics_.angle = config.angle;
  kinematics_.velocity = planar(body_->getLinearVelocity());
  kinematics_.angular_velocity = body_->getAngularVelocity().z();
  // The initial acceleration is left zero: the state of a body at rest in equilibrium.

  load_hook_ = world_.add_substep_hook([this](double, double) { apply_load(); });
}

RigidBody::~RigidBody() {
  world_.remove_substep_hook(load_hook_);
  world_.dynamics_world().removeRigidBody(body_.get());
}

void RigidBody::begin_step(double /*t*/, double dt, const BodyLoad& load) {
  load_ = load;
  step_length_ = dt;
}

void RigidBody::apply_load() const {
  // Bullet multiplies by the linear / angular factors, so locked dofs feel no load.
  body_->applyCentralForce(to_bullet(load_.force));
  body_->applyTorque(btVector3(0.0, 0.0, load_.moment));
}

void RigidBody::end_step() {
  if (!(step_length_ > 0.0)) throw std::logic_error("RigidBody::end_step without begin_step");
  const btTransform& pose = body_->getCenterOfMassTransform();
  const Vec2 velocity = planar(body_->getLinearVelocity());
  const double angular_velocity = body_->getAngularVelocity().z();

  kinematics_.acceleration = (velocity - kinematics_.velocity) / step_length_;
  kinematics_.angular_acceleration =
      (angular_velocity - kinematics_.angular_velocity) / step_length_;
  kinematics_.position = planar(pose.getOrigin());
  kinematics_.angle = unwrap_angle(planar_angle(pose), kinematics_.angle);
  kinematics_.velocity = velocity;
  kinematics_.angular_velocity = angular_velocity;
}

SavedState RigidBody::save() const {
  const BodyKinematics& k = kinematics_;
  return {{k.position.x(), k.position.y(), k.angle, k.velocity.x(), k.velocity.y(),
           k.angular_velocity, k.acceleration.x(), k.acceleration.y(), k.angular_acceleration,
           load_.force.x(), load_.force.y(), load_.moment, step_length_}};
}

void RigidBody::restore(const SavedState& state) {
  const std::vector<double>& v = state.values;
  if (v.size() != 13)
    throw std::invalid_argument("RigidBody::restore: expected 13 values, got " +
                                std::to_string(v.size()));
  kinematics_.position = {v[0], v[1]};
  kinematics_.angle = v[2];
  kinematics_.velocity = {v[3], v[4]};
  kinematics_.angular_velocity = v[5];
  kinematics_.acceleration = {v[6], v[7]};
  kinematics_.angular_acceleration = v[8];
  load_.force = {v[9], v[10]};
  load_.moment = v[11];
  step_length_ = v[12];
}

SpatialState RigidBody::spatial_state() const {
  const btTransform& pose = body_->getCenterOfMassTransform();
  auto to_eigen = [](const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); };
  SpatialState state;
  state.position = to_eigen(pose.getOrigin());
  for (int row = 0; row < 3; ++row) state.rotation.row(row) = to_eigen(pose.getBasis()[row]);
  state.linear_velocity = to_eigen(body_->getLinearVelocity());
  state.angular_velocity = to_eigen(body_->getAngularVelocity());
  return state;
}

std::unique_ptr<BodyModel> make_rigid_body(const BodyModelContext& ctx) {
  return std::make_unique<RigidBody>(ctx);
}

}  // namespace isphbs
