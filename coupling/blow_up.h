#pragma once
// The body side of the run's blow-up diagnosis (coupled_run.cpp checks the fluid's):
// after every step, each body's state and loads must be finite, its acceleration within
// what the step can resolve, its outline in front of every wall and its centre of mass
// inside the domain. The first failure is the run's status: "blow-up at t = …, step …: …".
#include <string>
#include <vector>

#include "coupling/case_config.h"
#include "coupling/fluid_body_coupling.h"
#include "coupling/scene.h"

namespace isphbs {

/// Why the bodies stop the run after a step of `dt` (smoothing length `h`), or "" when
/// nothing is wrong. `loads` are the step's hydrodynamic loads, one per scene body.
std::string body_blow_up(const Scene& scene, const std::vector<BodyLoad>& loads,
                         const std::vector<WallConfig>& walls, double dt, double h);

}  // namespace isphbs
