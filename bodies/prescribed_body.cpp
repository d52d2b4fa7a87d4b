// Prescribed sine or table motion; see prescribed_body.h.
#include "bodies/prescribed_body.h"

#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "bodies/motion_table.h"

namespace isphbs {
namespace {

const std::string& where_of(const BodyConfig& config) {
  return config.key_path.empty() ? config.name : config.key_path;
}

/// One coordinate and its first two time derivatives.
struct DofState {
  double value, rate, acceleration;
};

DofState sine_dof(double initial, const std::optional<SineMotion>& sine, double t) {
  if (!sine) return {initial, 0.0, 0.0};
  const double omega = 2.0 * std::numbers::pi / sine->period;
  const double phase = omega * t + sine->phase;
  const double a = sine->amplitude;
  return {initial + a * std::sin(phase), a * omega * std::cos(phase),
          -a * omega * omega * std::sin(phase)};
}

PrescribedMotion sine_motion(const BodyConfig& config) {
  const MotionConfig& motion = config.motion;
  for (const auto& [name, sine] :
       {std::pair{"x", motion.x}, std::pair{"y", motion.y}, std::pair{"angle", motion.angle}})
    if (sine && !(sine->period > 0.0))
      throw std::invalid_argument(where_of(config) + ".motion." + name +
                                  ".period: must be positive");
  return [motion, x0 = config.position, angle0 = config.angle](double t) {
    const DofState x = sine_dof(x0.x(), motion.x, t);
    const DofState y = sine_dof(x0.y(), motion.y, t);
    const DofState angle = sine_dof(angle0, motion.angle, t);
    BodyKinematics k;
    k.position = {x.value, y.value};
    k.velocity = {x.rate, y.rate};
    k.acceleration = {x.acceleration, y.acceleration};
    k.angle = angle.value;
    k.angular_velocity = angle.rate;
    k.angular_acceleration = angle.acceleration;
    return k;
  };
}

}  // namespace

PrescribedMotion prescribed_motion(const BodyConfig& config) {
  const MotionConfig& motion = config.motion;
  const bool has_sine = motion.x || motion.y || motion.angle;
  if (motion.table && has_sine)
    throw std::invalid_argument(where_of(config) +
                                ".motion: give a table or sines of x, y, angle, not both");
  if (motion.table) {
    // Shared, so that the model and its Bullet stand-in read one copy.
    auto table = std::make_shared<const MotionTable>(MotionTable::read(*motion.table, config.name));
    return [table](double t) { return table->at(t); };
  }
  if (has_sine) return sine_motion(config);
  throw std::invalid_argument(
      where_of(config) + ".motion: model prescribed needs a sine of x, y or angle, or a table");
}

PrescribedBody::PrescribedBody(const BodyModelContext& ctx)
    : motion_(prescribed_motion(ctx.config)), mass_(ctx.mass), kinematics_(motion_(0.0)) {
  if (auto* world = dynamic_cast<BulletWorld*>(&ctx.world))
    stand_in_ = std::make_unique<KinematicBody>(*world, ctx.config.shape, kinematics_, motion_);
}

void PrescribedBody::begin_step(double t, double dt, const BodyLoad& /*load: no effect*/) {
  target_time_ = t + dt;
}

void PrescribedBody::end_step() {
  time_ = target_time_;
  kinematics_ = motion_(time_);
}

SavedState PrescribedBody::save() const { return {{time_}}; }

void PrescribedBody::restore(const SavedState& state) {
  if (state.values.size() != 1)
    throw std::invalid_argument("PrescribedBody::restore: expected 1 value, got " +
                                std::to_string(state.values.size()));
  time_ = target_time_ = state.values[0];
  kinematics_ = motion_(time_);
}

std::unique_ptr<BodyModel> make_prescribed_body(const BodyModelContext& ctx) {
  return std::make_unique<PrescribedBody>(ctx);
}

}  // namespace isphbs
