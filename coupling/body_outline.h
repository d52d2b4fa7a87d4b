#pragma once
// A body's outline and its particles: the shape of the case file as a polygon in the
// body frame (origin at the centre of mass), and the rigid motion of its wall and dummy
// particles from the body's kinematics (docs/method.md §4, eq. 20).
#include <vector>

#include "coupling/body_model.h"
#include "coupling/case_config.h"
#include "fluid/particles.h"

namespace isphbs {

/// Counter-clockwise outline in the body frame; a circle becomes a polygon whose sides
/// are about dx long where its wall particles stand, `behind` inside it (eq. 15c), so that
/// they keep the fluid's spacing there.
std::vector<Vec2> body_outline(const BodyShape& shape, double dx, double behind);

/// The outline placed in the world at the body's pose.
std::vector<Vec2> place_outline(const std::vector<Vec2>& local, const Vec2& position, double angle);

/// Adds the wall and dummy particles of body `index` at its initial pose, the wall line
/// `behind` inside the outline (eq. 15c).
void add_body_particles(ParticleSet& particles, const std::vector<Vec2>& local_outline,
                        const BodyKinematics& pose, int index, double dx, int layers, double behind);

/// Moves every particle of body `index` rigidly: x = c + R r, v = v_c + ω × r,
/// a = a_c + α × r − ω² r (eq. 20); normals turn with the body.
void move_body_particles(ParticleSet& particles, int index, const BodyKinematics& k);

}  // namespace isphbs
