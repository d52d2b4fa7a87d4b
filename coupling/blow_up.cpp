#include "coupling/blow_up.h"

#include <cmath>
#include <sstream>

#include "coupling/body_outline.h"
#include "fluid/polyline.h"

namespace isphbs {
namespace {

bool finite(const BodyKinematics& k) {
  return k.position.allFinite() && std::isfinite(k.angle) && k.velocity.allFinite() &&
         std::isfinite(k.angular_velocity) && k.acceleration.allFinite() &&
         std::isfinite(k.angular_acceleration);
}

std::string point_text(const Vec2& p) {
  std::ostringstream s;
  s << '[' << p.x() << ", " << p.y() << ']';
  return s.str();
}

}  // namespace

std::string body_blow_up(const Scene& scene, const std::vector<BodyLoad>& loads,
                         const std::vector<WallConfig>& walls, double dt, double h) {
  std::ostringstream why;
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const SceneBody& body = scene.bodies[b];
    const BodyKinematics k = body.model->kinematics();
    const std::string name = "body '" + body.name + "'";
    if (!finite(k)) return name + ": non-finite position, velocity or acceleration";
    if (b < loads.size() && !(loads[b].force.allFinite() && std::isfinite(loads[b].moment)))
      return name + ": non-finite hydrodynamic load";
    // The acceleration limit of eq. (22) applied to the body: a Δt² > h means the body
    // moves more than a smoothing length in one step from its acceleration alone.
    double reach = 0.0;
    for (const Vec2& v : body.outline) reach = std::max(reach, v.norm());
    const double a = k.acceleration.norm() + std::abs(k.angular_acceleration) * reach;
    if (a * dt * dt > h) {
      why << name << ": acceleration " << a << " m/s^2 exceeds what the step resolves (a dt^2 = "
          << a * dt * dt << " m > h = " << h << " m)";
      return why.str();
    }
    if ((k.position.array() < scene.domain_min.array()).any() ||
        (k.position.array() > scene.domain_max.array()).any())
      return name + " left the domain (centre of mass at " + point_text(k.position) + ")";
    for (const Vec2& v : place_outline(body.outline, k.position, k.angle))
      for (std::size_t w = 0; w < walls.size(); ++w)
        if (const double d = signed_distance(v, walls[w].polyline, false); d < 0.0) {
          why << name << " penetrates walls." << w << ": its outline point " << point_text(v)
              << " lies " << -d << " m behind the wall";
          return why.str();
        }
  }
  return "";
}

}  // namespace isphbs
