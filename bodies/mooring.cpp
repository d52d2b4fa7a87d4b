// Moorings as per-substep force elements on Bullet bodies; see mooring.h.
#include "bodies/mooring.h"

#include <stdexcept>
#include <utility>

#include "bodies/bullet_planar.h"
#include "bodies/catenary_line.h"
#include "bodies/lumped_mass_line.h"
#include "bodies/spring_line.h"

namespace isphbs {
namespace {

const std::string& where_of(const MooringConfig& config) {
  return config.key_path.empty() ? config.name : config.key_path;
}

std::unique_ptr<MooringLine> make_spring(const MooringConfig& c, const MooringEnvironment&,
                                         const Vec2&) {
  return std::make_unique<LinearSpringLine>(
      SpringLineProperties{c.stiffness, c.damping, c.length, c.tension_only}, c.anchor);
}

std::unique_ptr<MooringLine> make_catenary(const MooringConfig& c, const MooringEnvironment& env,
                                           const Vec2&) {
  const ElasticCatenaryLine line{c.length, submerged_weight(c.mass_per_length, c.diameter, env),
                                 c.EA, c.seabed};
  return std::make_unique<QuasiStaticCatenaryLine>(line, c.anchor);
}

std::unique_ptr<MooringLine> make_lumped(const MooringConfig& c, const MooringEnvironment& env,
                                         const Vec2& fairlead_world) {
  LumpedLineProperties p;
  p.length = c.length;
  p.mass_per_length = c.mass_per_length;
  p.EA = c.EA;
  p.diameter = c.diameter;
  p.axial_damping = c.axial_damping;
  p.cdn = c.cdn;
  p.cdt = c.cdt;
  p.can = c.can;
  p.segments = c.segments;
  p.seabed = c.seabed;
  return std::make_unique<LumpedMassLine>(p, env, c.anchor, fairlead_world);
}

struct RegisteredLine {
  const char* type;
  std::unique_ptr<MooringLine> (*make)(const MooringConfig&, const MooringEnvironment&,
                                       const Vec2&);
};

// One line per type.
constexpr RegisteredLine registered_lines[] = {
    {"spring", make_spring},
    {"catenary", make_catenary},
    {"lumped", make_lumped},
};

}  // namespace

Mooring::Mooring(std::string name, BulletWorld& world, btRigidBody* body, const Vec2& fairlead,
                 std::unique_ptr<MooringLine> line)
    : name_(std::move(name)), world_(world), body_(body), fairlead_(fairlead),
      line_(std::move(line)) {
  if (!body_ || !line_) throw std::invalid_argument("mooring " + name_ + ": no body or no line");
  hook_ = world_.add_substep_hook([this](double, double h) { apply(h); });
  state_ = world_.add_saved_state([this] { return line_->save(); },
                                  [this](const SavedState& s) { line_->restore(s); });
}

Mooring::~Mooring() {
  world_.remove_saved_state(state_);
  world_.remove_substep_hook(hook_);
}

Vec2 Mooring::fairlead_position() const {
  const btTransform& pose = body_->getCenterOfMassTransform();
  return planar(pose.getOrigin() + pose.getBasis() * to_bullet(fairlead_));
}

void Mooring::apply(double h) const {
  const btTransform& pose = body_->getCenterOfMassTransform();
  const btVector3 arm = pose.getBasis() * to_bullet(fairlead_);  // R r_f, world frame
  const btVector3 position = pose.getOrigin() + arm;
  const btVector3 velocity = body_->getLinearVelocity() + body_->getAngularVelocity().cross(arm);
  const Vec2 force = line_->pull(h, planar(position), planar(velocity));
  // Bullet scales by the linear and angular factors, so locked dofs feel nothing.
  body_->applyForce(to_bullet(force), arm);
}

std::unique_ptr<MooringLine> make_mooring_line(const MooringConfig& config,
                                               const MooringEnvironment& environment,
                                               const Vec2& fairlead_world) {
  for (const RegisteredLine& entry : registered_lines) {
    if (config.type != entry.type) continue;
    try {
      return entry.make(config, environment, fairlead_world);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument(where_of(config) + ": " + error.what());
    }
  }
  std::string known;
  for (const RegisteredLine& entry : registered_lines)
    known += (known.empty() ? "" : ", ") + std::string(entry.type);
  throw std::invalid_argument(where_of(config) + ": unknown mooring type '" + config.type +
                              "' (known: " + known + ")");
}

std::unique_ptr<Mooring> attach_mooring(BulletWorld& world, BodyModel& body,
                                        const MooringConfig& config,
                                        const MooringEnvironment& environment) {
  auto* bullet = dynamic_cast<BulletBody*>(&body);
  if (!bullet || !bullet->bullet_body())
    throw std::invalid_argument(where_of(config) + ": body '" + config.body +
                                "' has no Bullet body to moor");
  if (environment.gravity != world.gravity())
    throw std::invalid_argument(where_of(config) +
                                ": the line's gravity differs from the Bullet world's");
  btRigidBody* rigid = bullet->bullet_body();
  const btTransform& pose = rigid->getCenterOfMassTransform();
  const btVector3 arm = pose.getBasis() * to_bullet(config.fairlead);
  const Vec2 fairlead_world = planar(pose.getOrigin() + arm);
  const Vec2 fairlead_velocity =
      planar(rigid->getLinearVelocity() + rigid->getAngularVelocity().cross(arm));
  std::unique_ptr<MooringLine> line = make_mooring_line(config, environment, fairlead_world);
  // One pull over an empty substep (h = 0: a lumped line's nodes do not move): the tensions
  // of the initial state, for the t = 0 row of moorings.csv, and a geometry the line cannot
  // take (a catenary's fairlead below its seabed) refused with the case, not at the first
  // substep.
  try {
    line->pull(0.0, fairlead_world, fairlead_velocity);
  } catch (const std::exception& e) {
    const bool below = config.seabed && fairlead_world.y() < config.anchor.y();
    throw std::invalid_argument(where_of(config) + ": the line cannot hang from where its fairlead starts: " +
                                e.what() + (below ? " (a line hanging below its anchor needs seabed: false)" : ""));
  }
  return std::make_unique<Mooring>(config.name, world, rigid, config.fairlead, std::move(line));
}

}  // namespace isphbs
