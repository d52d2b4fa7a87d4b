#pragma once
// Whole-step timing mode of isphbs_bench: a still tank advanced for a number of steps,
// with the phase split of IsphStep::times(), PPE iterations and peak memory.
namespace isphbs::bench {

/// Whether argv asks for the timing mode (--steps or --particles present).
bool wants_step_timing(int argc, char** argv);

/// Parses --steps N (100) --particles P (80000) --threads T (OpenMP default) --warmup W (20)
/// --dt S (1e-3) --json FILE ("-": JSON on stdout instead of the summary) --case FILE
/// (fluid settings; default cases/still_water) --seed-walls (hydrostatic wall pressure
/// too, see make_still_tank) --state-out FILE (the final positions, velocities and
/// pressures as raw doubles, to compare builds beyond the state digest), runs, prints;
/// returns the exit code.
int run_step_timing(int argc, char** argv);

}  // namespace isphbs::bench
