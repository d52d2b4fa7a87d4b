#pragma once
// Body models by the name a case file gives them (`bodies: … model:`, docs/case-format.md),
// and the world they share. Adding a model is one file beside this one and one line in the
// table of registry.cpp.
#include <memory>
#include <string>
#include <vector>

#include "coupling/body_model.h"
#include "fluid/vec2.h"

namespace isphbs {

/// The factory of model `name`; throws std::invalid_argument naming the known models.
BodyModelFactory find_body_model(const std::string& name);

/// Known model names, in registration order.
std::vector<std::string> body_model_names();

/// The Bullet world of a scene (BulletWorld): gravity in the plane, internal substeps no
/// longer than fixed_substep (method.md §6).
std::unique_ptr<BodyWorld> make_body_world(double fixed_substep, Vec2 gravity);

}  // namespace isphbs
