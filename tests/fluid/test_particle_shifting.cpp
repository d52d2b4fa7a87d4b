// Particle shifting's concentration gradient beside a wall (method.md eq. 6-6b): the solids
// must continue the fluid lattice, or the shift pushes the fluid off every wall.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fluid/fluid_parameters.h"
#include "fluid/neighbour_search.h"
#include "fluid/particle_shifting.h"
#include "fluid/wall_particles.h"

namespace isphbs {
namespace {

/// A lattice of fluid at ((i + ½)dx, (j + ½)dx) over a flat floor y = 0 walked left to
/// right (fluid above), with its dummy layers; `rows` rows of fluid, wide enough that the
/// middle column sees no end.
struct Floor {
  FluidParameters params;
  ParticleSet ps;
  NeighbourList neighbours;
  std::vector<std::size_t> middle;  ///< fluid of the middle column, bottom row first

  explicit Floor(int rows) {
    params.dx = 0.01;
    params.kernel = Kernel(Kernel::Type::wendland_c2, 1.3 * params.dx);
    const double dx = params.dx;
    const std::vector<Vec2> floor{{-0.2, 0.0}, {0.2, 0.0}};
    add_wall_particles(ps, WallSpec{floor, false, Kind::wall, Kind::dummy, -1}, dx,
                       dummy_layers_for(params.kernel.support(), dx));
    for (int i = -15; i < 15; ++i)
      for (int j = 0; j < rows; ++j) {
        const std::size_t id = ps.add(Kind::fluid, Vec2((i + 0.5) * dx, (j + 0.5) * dx));
        if (i == 0) middle.push_back(id);
      }
    CellGrid grid;
    grid.build(ps.position, 1.1 * params.kernel.support());
    grid.neighbours(ps.position, neighbours);
  }

  /// dx·∇C of fluid row `row` of the middle column with the solids counted `offset`·dx behind.
  Vec2 scaled_gradient(double offset, int row) const {
    std::vector<Vec2> centres;
    matter_centres(ps, ps.position, offset * params.dx, centres);
    const std::size_t i = middle[static_cast<std::size_t>(row)];
    return params.dx * shifting_concentration_gradient(ps.position[i], centres, neighbours.of(i), params.kernel,
                                                        params.volume(), params.kernel.value(params.dx),
                                                        [](int) { return true; });
  }
};

TEST(ParticleShifting, FluidInTheLatticeFarFromAnyWallFeelsNoShift) {
  // Row 4 is 4.5 dx over the floor, beyond the support 2.6 dx of every solid, and 5.5 dx
  // under the top: a full symmetric lattice, whose gradient vanishes to round-off.
  const Floor f(10);
  EXPECT_LT(f.scaled_gradient(0.0, 4).norm(), 1e-12);
}

TEST(ParticleShifting, SolidsCountedHalfASpacingBackContinueTheLatticeThroughAFlatWall) {
  const Floor f(10);
  // Counted where they stand, the wall row and dummies at y = 0, -dx, -2dx, -3dx overfill
  // the fluid's support: dx·∇C = -0.64 at the first row and -0.16 at the second (toward the
  // wall; measured), so that δr = -D∇C pushes the fluid off the wall. Moved dx/2 back they
  // mirror the fluid lattice but for the wall row's columns, which stand at whole spacings
  // where the fluid's stand at half ones: under the anti-clustering weight (W/W(dx))⁴ that
  // half-spacing leaves +0.018 at the first row (2.9 % of the push) and 2·10⁻⁴ at the
  // second; 5 % of the push bounds both. Tangentially the lattice is symmetric: zero.
  for (int row : {0, 1}) {
    SCOPED_TRACE("row " + std::to_string(row));
    const Vec2 standing = f.scaled_gradient(0.0, row), mirrored = f.scaled_gradient(0.5, row);
    EXPECT_LT(standing.y(), -0.1);
    EXPECT_LT(mirrored.norm(), 0.05 * standing.norm());
    EXPECT_NEAR(mirrored.x(), 0.0, 1e-12);
    // A quarter spacing, the wave flumes' setting (method.md 6b), takes off more than half.
    const Vec2 quarter = f.scaled_gradient(0.25, row);
    EXPECT_LT(quarter.y(), 0.0);
    EXPECT_LT(quarter.norm(), 0.5 * standing.norm());
  }
}

}  // namespace
}  // namespace isphbs
