#include "coupling/restart.h"

#include <array>
#include <charconv>
#include <sstream>

#include "coupling/checkpoint_file.h"

namespace isphbs {
namespace {

/// Shortest decimal text that reads back as the same double.
std::string exact_text(double value) {
  std::array<char, 32> text;
  return {text.data(), std::to_chars(text.data(), text.data() + text.size(), value).ptr};
}

/// The first line where two texts differ, for the message.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream x(a), y(b);
  std::string p, q;
  for (int line = 1;; ++line) {
    const bool more_x = static_cast<bool>(std::getline(x, p)), more_y = static_cast<bool>(std::getline(y, q));
    if (!more_x && !more_y) return "";
    if (!more_x) p = "(end)";
    if (!more_y) q = "(end)";
    if (p != q) return "line " + std::to_string(line) + " of the resolved case: checkpoint '" + p + "', case.yaml '" + q + "'";
  }
}

}  // namespace

RestartPoint load_restart(const std::filesystem::path& dir, const std::vector<std::string>& overrides) {
  const std::filesystem::path file = dir / "checkpoint.h5", case_file = dir / "case.yaml";
  if (!std::filesystem::is_directory(dir)) throw RestartError(dir.string() + ": no such run directory to restart");
  if (!std::filesystem::exists(file))
    throw RestartError(dir.string() + ": no checkpoint.h5 to restart from (the run had output.checkpoint_interval: 0, "
                                      "or stopped before its first checkpoint)");
  for (const std::string& o : overrides)
    if (o.substr(0, o.find('=')) != "time.end")
      throw RestartError("--restart continues the run's own case; only time.end may be --set (got '" + o + "')");

  Checkpoint checkpoint;
  try {
    checkpoint = read_checkpoint(file);
  } catch (const CheckpointError& e) {
    throw RestartError(e.what());
  }
  if (checkpoint.program_version != ISPHBS_VERSION)
    throw RestartError(file.string() + ": written by isphbs " + checkpoint.program_version + ", this is isphbs " +
                       ISPHBS_VERSION + "; a bit-for-bit continuation needs the program that wrote it");

  // Both read with the checkpoint's time.end, so that only the rest of the case is compared
  // (and both go through the same resolution, whatever the texts' number formats).
  const std::vector<std::string> same_end{"time.end=" + exact_text(checkpoint.time_end)};
  const std::string saved = load_case_from_string(checkpoint.case_yaml, file.string(), same_end).resolved_yaml;
  const std::string current = load_case(case_file, same_end).resolved_yaml;
  if (saved != current)
    throw RestartError(file.string() + ": " + case_file.string() + " is not the case this checkpoint was written for (" +
                       first_difference(saved, current) + ")");

  LoadedCase loaded = load_case(case_file, overrides);
  if (loaded.config.time.end < checkpoint.run.t)
    throw RestartError("time.end = " + exact_text(loaded.config.time.end) + " s lies before the checkpoint's t = " +
                       exact_text(checkpoint.run.t) + " s");
  return RestartPoint{std::move(checkpoint), std::move(loaded)};
}

}  // namespace isphbs
