#pragma once
// The absorbing zones of `waves.absorber` (docs/method.md §10): which end of the tank each
// absorbs toward, and the relaxation zones, descriptions and warnings a scene gets from them.
#include "coupling/case_config.h"
#include "fluid/relaxation_zone.h"

namespace isphbs {

struct Scene;

/// The x extent of the tank: of its walls, or of its fluid blocks when it has none.
struct TankEnds {
  double left = 0.0, right = 0.0;
};
TankEnds tank_ends(const CaseConfig& config);

/// The end a zone absorbs toward, where its weight reaches still water: `end` when the case
/// gives it, else the tank end nearer the zone (`from` to the left end against `to` to the
/// right end; the right on a tie, where the single absorber always was).
FlumeEnd absorber_end(const AbsorberConfig& absorber, const TankEnds& tank);

/// Appends the absorbing zones to scene.relaxation_zones (after a relaxation maker's), with
/// a line of scene.description and any warnings for each.
void add_absorbers(const CaseConfig& config, double still_water_level, Scene& scene);

}  // namespace isphbs
