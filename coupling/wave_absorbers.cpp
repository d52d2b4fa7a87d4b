#include "coupling/wave_absorbers.h"

#include <algorithm>
#include <sstream>

#include "coupling/case_scalar.h"
#include "coupling/scene.h"
#include "fluid/wave_theory.h"

namespace isphbs {
namespace {

const char* name_of(FlumeEnd end) { return end == FlumeEnd::left ? "left" : "right"; }

/// The tank end nearer the zone: its `from` to the left end against its `to` to the right.
FlumeEnd nearer_end(const AbsorberConfig& a, const TankEnds& tank) {
  return a.from - tank.left < tank.right - a.to ? FlumeEnd::left : FlumeEnd::right;
}

}  // namespace

TankEnds tank_ends(const CaseConfig& c) {
  TankEnds t{1e300, -1e300};
  const auto take = [&t](double x) {
    t.left = std::min(t.left, x);
    t.right = std::max(t.right, x);
  };
  for (const WallConfig& w : c.walls)
    for (const Vec2& v : w.polyline) take(v.x());
  if (!c.walls.empty()) return t;
  for (const FluidBlock& b : c.fluid.blocks) {
    if (b.shape == FluidBlock::Shape::box) {
      take(b.min.x());
      take(b.max.x());
    } else {
      for (const Vec2& v : b.polygon) take(v.x());
    }
  }
  return t;
}

FlumeEnd absorber_end(const AbsorberConfig& a, const TankEnds& tank) {
  if (a.end) return *a.end == "left" ? FlumeEnd::left : FlumeEnd::right;
  return nearer_end(a, tank);
}

void add_absorbers(const CaseConfig& c, double still_water_level, Scene& scene) {
  const TankEnds tank = tank_ends(c);
  for (const AbsorberConfig& a : c.waves.absorbers) {
    const FlumeEnd end = absorber_end(a, tank);
    scene.relaxation_zones.push_back(absorption_zone(a.from, a.to, still_water_level, 0.0, end));
    const double still_x = end == FlumeEnd::left ? a.from : a.to;
    // "absorber" for the single map, "absorber 1" for waves.absorber.1.
    const std::string label =
        "absorber" + (a.key_path == "waves.absorber" ? std::string() : " " + a.key_path.substr(a.key_path.rfind('.') + 1));
    std::ostringstream d;
    d << label << ": relaxation zone x in [" << brief(a.from) << ", " << brief(a.to) << "] m towards still water at y = "
      << brief(still_water_level) << ", absorbing toward the " << name_of(end) << " end (still at x = " << brief(still_x)
      << (a.end ? ", as end: " + *a.end : std::string(", the tank end it is nearer")) << ")";
    if (const auto& m = c.waves.maker) {
      const double L = RegularWave(m->height, m->period, m->depth, WaveTheory::linear, c.fluid.gravity.norm()).wavelength();
      d << ", " << brief((a.to - a.from) / L) << " wavelengths long";
      if (a.to - a.from < L)
        scene.warnings.push_back(a.key_path + ": the zone is " + brief((a.to - a.from) / L) +
                                 " wavelengths long; shorter than one wavelength it reflects noticeably");
    }
    if (const FlumeEnd nearer = nearer_end(a, tank); end != nearer)
      scene.warnings.push_back(a.key_path + ".end: the zone is nearer the " + name_of(nearer) + " end of the tank, but end: " +
                               name_of(end) + " holds the water still at x = " + brief(still_x) +
                               ", on the side facing the tank, where the zone's steep edge reflects the waves it should absorb");
    scene.description.push_back(d.str());
  }
}

}  // namespace isphbs
