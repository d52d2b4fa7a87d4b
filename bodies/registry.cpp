// The table of body models; see registry.h.
#include "bodies/registry.h"

#include <stdexcept>
#include <utility>

#include "bodies/bullet_world.h"
#include "bodies/fixed_body.h"
#include "bodies/prescribed_body.h"
#include "bodies/rigid_body.h"

namespace isphbs {
namespace {

struct RegisteredModel {
  const char* name;
  std::unique_ptr<BodyModel> (*make)(const BodyModelContext&);
};

// One line per model.
constexpr RegisteredModel registered_models[] = {
    {"rigid", make_rigid_body},
    {"prescribed", make_prescribed_body},
    {"fixed", make_fixed_body},
};

}  // namespace

BodyModelFactory find_body_model(const std::string& name) {
  for (const RegisteredModel& model : registered_models)
    if (name == model.name) return model.make;
  std::string known;
  for (const std::string& n : body_model_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown body model '" + name + "' (known: " + known + ")");
}

std::vector<std::string> body_model_names() {
  std::vector<std::string> names;
  for (const RegisteredModel& model : registered_models) names.emplace_back(model.name);
  return names;
}

std::unique_ptr<BodyWorld> make_body_world(double fixed_substep, Vec2 gravity) {
  return std::make_unique<BulletWorld>(fixed_substep, gravity);
}

}  // namespace isphbs
