#pragma once
// Model `prescribed` (docs/case-format.md, `bodies: … motion:`): a body whose motion is
// given — a wavemaker-like oscillation or the replay of an earlier run — so the fluid load
// does not change it (method.md §6: the kinematics still become the moving wall).
#include <functional>
#include <memory>

#include "bodies/kinematic_body.h"
#include "coupling/body_model.h"

namespace isphbs {

/// The motion of a prescribed body, t ↦ kinematics.
using PrescribedMotion = std::function<BodyKinematics(double t)>;

/// From motion: x, y, angle each a sine about the initial value,
///   q(t) = q₀ + A sin(2π t / T + φ),  q̇ = A ω cos(ω t + φ),  q̈ = −A ω² sin(ω t + φ),
/// with ω = 2π/T (a dof without a sine stays at q₀); or from motion.table (a MotionTable,
/// path as given: the case schema resolves it against the case file). Throws
/// std::invalid_argument (naming config.key_path) for no motion, a table together with
/// sines, or a non-positive period; std::runtime_error for a bad table.
PrescribedMotion prescribed_motion(const BodyConfig& config);

/// Follows its PrescribedMotion; in a BulletWorld it also has a kinematic stand-in, so that
/// joints and moorings may attach to it.
class PrescribedBody final : public BodyModel, public BulletBody {
 public:
  explicit PrescribedBody(const BodyModelContext& ctx);

  void begin_step(double t, double dt, const BodyLoad& load) override;
  void end_step() override;
  BodyKinematics kinematics() const override { return kinematics_; }
  MassProperties mass_properties() const override { return mass_; }
  bool responds_to_load() const override { return false; }
  /// The time of the current kinematics; restore re-evaluates the motion there.
  SavedState save() const override;
  void restore(const SavedState& state) override;
  btRigidBody* bullet_body() const override {
    return stand_in_ ? stand_in_->bullet_body() : nullptr;
  }

 private:
  PrescribedMotion motion_;
  MassProperties mass_;
  double time_ = 0.0;         // time of kinematics_
  double target_time_ = 0.0;  // t + Δt of the current step
  BodyKinematics kinematics_;
  std::unique_ptr<KinematicBody> stand_in_;
};

std::unique_ptr<BodyModel> make_prescribed_body(const BodyModelContext& ctx);

}  // namespace isphbs
