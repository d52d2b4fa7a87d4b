#pragma once
// The benchmark scene: a still tank of aspect ratio L = 2.5 H built programmatically
// (walls [[0, H + 0.2], [0, 0], [L, 0], [L, H + 0.2]], water [0, 0]–[L, H] filled with
// fill_box and clipped at 0.4 dx from the walls), at hydrostatic pressure with ∇P = ρg
// seeded on the fluid, exactly as coupling/scene.cpp starts a case.
#include <cstddef>
#include <filesystem>
#include <string>

#include "fluid/fluid_parameters.h"
#include "fluid/particles.h"

namespace isphbs::bench {

/// Neighbour-search radius used by IsphStep (fluid/isph_step.cpp: search_skin × support).
inline constexpr double search_skin = 1.1;

/// The fluid settings of the shipped still-water case (cases/still_water/still_water.yaml:
/// Wendland C2, h = 1.3 dx, ν = 1e-6, BiCGSTAB + Jacobi to 1e-6), with dx forced to `dx`.
/// `case_file` empty: the shipped case.
FluidParameters still_water_parameters(double dx, const std::filesystem::path& case_file = {});

struct StillTank {
  ParticleSet particles;
  double length = 0.0, depth = 0.0;  ///< L, H in m
  int columns = 0, rows = 0;          ///< fluid lattice
  std::size_t fluid = 0, wall = 0, dummy = 0;
  std::size_t total() const { return particles.size(); }
  std::string describe() const;
};

/// A tank holding about `target_fluid` fluid particles: rows = round(√(N/2.5)),
/// columns = round(2.5 rows), H = rows dx, L = columns dx. Particles are reordered by
/// cell once, as the coupled run does every 50 steps. Like a case, only the fluid starts
/// hydrostatic; `seed_walls` also sets P = ρg(H − y)⁺ on walls and dummies, which spares
/// the first PPE solve its cold start (P = 0 on the walls: BiCGSTAB/Jacobi at 1e-6 then
/// needs > 1000 iterations from 80k particles up and falls back to UMFPACK).
StillTank make_still_tank(std::size_t target_fluid, const FluidParameters& params, bool seed_walls = false);

}  // namespace isphbs::bench
