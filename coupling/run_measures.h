#pragma once
// What a run measures from the particle field: body loads (eq. 21), free-surface
// elevation at gauges, pressure at probes, the dam-break front and column height,
// fluid area and energy. Free functions of the particles; no state.
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "coupling/body_model.h"
#include "fluid/fluid_parameters.h"
#include "fluid/particles.h"

namespace isphbs {

/// Hydrodynamic load on body `index`: F = Σ −Pˢᵢ nᵢ ΔSᵢ, M = Σ (xˢᵢ − x_c) × fᵢ about the
/// centre of mass (eq. 21, pressure part; viscous_load adds the rest), at the surface points
/// xˢᵢ the wall particles stand for, Pˢᵢ = Pᵢ + (xˢᵢ − xᵢ)·∇Pᵢ the wall pressure carried
/// there along its imposed gradient (16) (eq. 21b; xˢᵢ = xᵢ in the surface layout).
BodyLoad pressure_load(const ParticleSet& particles, int index, const Vec2& centre);
/// The viscous part Σ tᵢ ΔSᵢ of the load (eq. 21), tractions tᵢ per particle, about `centre`.
BodyLoad viscous_load(const ParticleSet& particles, std::span<const Vec2> traction, int index, const Vec2& centre);
/// The same for a pressure field and wall gradients other than the particles' own (one
/// value per particle): the added-mass operator's responses to a unit acceleration.
BodyLoad pressure_load(const ParticleSet& particles, std::span<const double> pressure,
                       std::span<const Vec2> wall_gradient, int index, const Vec2& centre);

/// Free-surface elevation at x relative to `still_level`: the highest point of the vertical
/// line through x where the kernel sum σ(y) = Σⱼ V W(|(x, y) − xⱼ|) reaches half the
/// full-lattice σ₀ (docs/method.md §8, gauges); j runs over the fluid and, beside a wall,
/// the solid particles below the highest fluid particle. On a lattice that is the top row
/// + dx/2 to within 0.02 dx; a lone splash particle (σ ≤ V W(0) ≈ σ₀/3) does not count.
/// NaN when nothing reaches σ₀/2 on the line.
double surface_elevation(const ParticleSet& particles, double x, const FluidParameters& fluid, double still_level);

/// Pressure at a point: Shepard average of fluid and wall particles within the kernel
/// support (dummies left out: they carry extrapolated values); NaN when none is near.
double pressure_at(const ParticleSet& particles, const Vec2& point, const FluidParameters& fluid);

/// Leading edge of the fluid along the floor: the right-most particle among those within
/// 1.5 dx of the lowest, plus dx/2 (the OpenFOAM reference crosses α = 0.5 there); the
/// band ends at the first gap wider than 2 dx, so droplets ahead of it do not count.
/// Fluid outside `tank` (the walls' bounding box; an empty box excludes nothing) is
/// left out: spray that flew over a wall's top is no longer the tank's water.
double front_position(const ParticleSet& particles, double dx, const Eigen::AlignedBox2d& tank);

/// Height of the fluid at the left-most fluid column, plus dx/2; the column ends at the
/// first gap wider than 2 dx, so droplets of spray above it do not count. Fluid outside
/// `tank` is left out, as for front_position: one drop above the left wall's top at
/// x < 0 made the column of the dam break read 0.64 m at t = 0.34 s.
double column_height(const ParticleSet& particles, double dx, const Eigen::AlignedBox2d& tank);

/// Fluid area from the particle number density (eq. 23): V σ₀/σᵢ inside, V at the surface;
/// NaN when the positions cannot be searched (non-finite, or scattered by a blow-up).
double fluid_area(const ParticleSet& particles, const FluidParameters& fluid, double sigma0);

/// Kinetic + potential energy of the fluid per metre of span (potential from y = 0).
double fluid_energy(const ParticleSet& particles, const FluidParameters& fluid);

}  // namespace isphbs
