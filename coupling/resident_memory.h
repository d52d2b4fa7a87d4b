#pragma once
// The process's resident memory, from /proc/self/status (Linux): summary.json `memory`
// says whether a long run's memory stays flat, and the benchmark reports bytes per particle.
namespace isphbs {

/// Resident set size now (VmRSS), in bytes; 0 where /proc is not available.
double resident_bytes();

/// Peak resident set size of the process (VmHWM), in bytes; 0 where /proc is not available.
double peak_resident_bytes();

/// Resident memory of a run (summary.json `memory`): at the first snapshot after a step
/// of this session, when the step's arrays, the PPE and the output files have their sizes,
/// and at the end. Flat memory means the two agree however long the run.
struct RunMemory {
  double first_output_bytes = 0.0;
  void sample_first_output() {
    if (first_output_bytes == 0.0) first_output_bytes = resident_bytes();
  }
};

}  // namespace isphbs
