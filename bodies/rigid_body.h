#pragma once
// Model `rigid` (docs/case-format.md, `bodies:`): a free planar rigid body integrated by
// Bullet (method.md §6). Bullet's mass is read as kg per metre of span and its forces as N
// per metre, so the 3D engine integrates the per-span equations
//   m dv/dt = F + m g,   I dω/dt = M,
// restricted to the free dofs (x, y, rz) by Bullet's linear and angular factors.
#include <Eigen/Core>
#include <memory>

#include "bodies/bullet_world.h"
#include "coupling/body_model.h"

class btCollisionShape;
class btRigidBody;

namespace isphbs {

/// Bullet's full 3D state of a body: a check that planar motion stays planar.
struct SpatialState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
};

/// A btRigidBody in a BulletWorld. The load of begin_step is applied, unchanged, before
/// every substep of the world step; end_step reads the pose and velocity back and takes the
/// step-mean acceleration a = (v(t + Δt) − v(t)) / Δt, which is what the moving wall needs
/// for the Neumann condition of the next PPE (method.md §6).
class RigidBody final : public BodyModel, public BulletBody {
 public:
  /// Throws std::invalid_argument for a world that is not a BulletWorld, an unknown dof
  /// name, non-positive mass or inertia, or a gravity different from the world's.
  explicit RigidBody(const BodyModelContext& ctx);
  ~RigidBody() override;
  RigidBody(const RigidBody&) = delete;
  RigidBody& operator=(const RigidBody&) = delete;

  void begin_step(double t, double dt, const BodyLoad& load) override;
  void end_step() override;
  BodyKinematics kinematics() const override { return kinematics_; }
  MassProperties mass_properties() const override { return mass_; }
  /// False only when every dof is locked.
  bool responds_to_load() const override { return any_dof_free_; }
  /// The model's cache (kinematics, load, step length); the Bullet body itself is saved by
  /// BulletWorld::save, so restore both.
  SavedState save() const override;
  void restore(const SavedState& state) override;

  SpatialState spatial_state() const;
  btRigidBody* bullet_body() const override { return body_.get(); }

 private:
  void apply_load() const;

  BulletWorld& world_;
  MassProperties mass_;
  bool any_dof_free_ = true;
  std::unique_ptr<btCollisionShape> shape_;
  std::unique_ptr<btRigidBody> body_;
  BulletWorld::HookId load_hook_ = 0;
  BodyKinematics kinematics_;  // at the end of the last step
  BodyLoad load_;              // held over the current step
  double step_length_ = 0.0;   // Δt of the current step
};

std::unique_ptr<BodyModel> make_rigid_body(const BodyModelContext& ctx);

}  // namespace isphbs
