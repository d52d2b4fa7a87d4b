// A body that never moves; see fixed_body.h.
#include "bodies/fixed_body.h"

#include <stdexcept>
#include <string>

namespace isphbs {

FixedBody::FixedBody(const BodyModelContext& ctx) : mass_(ctx.mass) {
  kinematics_.position = ctx.config.position;
  kinematics_.angle = ctx.config.angle;
  if (auto* world = dynamic_cast<BulletWorld*>(&ctx.world))
    stand_in_ = std::make_unique<KinematicBody>(*world, ctx.config.shape, kinematics_);
}

void FixedBody::restore(const SavedState& state) {
  if (!state.values.empty())
    throw std::invalid_argument("FixedBody::restore: expected no values, got " +
                                std::to_string(state.values.size()));
}

std::unique_ptr<BodyModel> make_fixed_body(const BodyModelContext& ctx) {
  return std::make_unique<FixedBody>(ctx);
}

}  // namespace isphbs
