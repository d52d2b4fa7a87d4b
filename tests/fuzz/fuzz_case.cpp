// libFuzzer target: the case reader (YAML → --set → schema → checks) and the scene builder
// (walls, bodies, moorings, joints, waves, fluid fill) on arbitrary bytes. Built only with
// -DISPHBS_BUILD_FUZZERS=ON and clang (tests/fuzz/CMakeLists.txt); run it with
// tests/fuzz/run_fuzzer.sh (docs/user-guide.md, "Fuzzing and mutation tests").
//
// The input is a case file; every line after a line "#--set" is one --set argument, so a
// shipped case is a valid seed and the overrides are fuzzed too. A refusal is a CaseError;
// any other exception escaping, a crash, a sanitizer report or a hang is a finding. A case
// whose scene would hold more than kMaxParticles particles is read again with a coarser
// dx (a --set appended), and dropped if that does not bring it down, so that one input
// costs milliseconds (the real CLI refuses only far larger scenes, see
// estimated_particles in coupling/scene.h).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "coupling/case_reader.h"
#include "coupling/scene.h"

namespace {

constexpr double kMaxParticles = 4000;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::string_view yaml = input;
  std::vector<std::string> overrides;
  constexpr std::string_view marker = "\n#--set\n";
  if (const std::size_t at = input.find(marker); at != std::string_view::npos) {
    yaml = input.substr(0, at + 1);
    std::string_view rest = input.substr(at + marker.size());
    while (!rest.empty()) {
      const std::size_t end = rest.find('\n');
      const std::string_view line = rest.substr(0, end);
      if (!line.empty()) overrides.emplace_back(line);
      if (end == std::string_view::npos) break;
      rest.remove_prefix(end + 1);
    }
  }
  try {
    // Relative files (reference csvs) resolve against the dam break's directory.
    const auto load = [&] {
      return isphbs::load_case_from_string(yaml, ISPHBS_SOURCE_DIR "/cases/dam_break/fuzz.yaml", overrides);
    };
    isphbs::LoadedCase loaded = load();
    for (int coarsening = 0;; ++coarsening) {
      const double n = isphbs::estimated_particles(loaded.config).total;
      if (n <= kMaxParticles) break;
      if (coarsening == 2 || !std::isfinite(n)) return 0;
      // Blocks scale with 1/dx², walls with 1/dx: the square root first, then linearly.
      const double factor = coarsening == 0 ? std::sqrt(n / kMaxParticles) : n / kMaxParticles;
      char dx[40];
      std::snprintf(dx, sizeof dx, "fluid.dx=%.17g", 1.05 * factor * loaded.config.fluid.dx);
      overrides.emplace_back(dx);
      loaded = load();
    }
    const isphbs::Scene scene = isphbs::build_scene(loaded);
    (void)scene;
  } catch (const isphbs::CaseError&) {
    // A refusal with file, key path and line: what bad input must give.
  }
  return 0;
}
