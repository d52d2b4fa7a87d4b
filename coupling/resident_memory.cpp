#include "coupling/resident_memory.h"

#include <cstdlib>
#include <fstream>
#include <string>
#include <string_view>

namespace isphbs {
namespace {

/// A "Name:   1234 kB" line of /proc/self/status, in bytes.
double status_bytes(std::string_view field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.starts_with(field) && line.size() > field.size() && line[field.size()] == ':')
      return 1024.0 * std::strtod(line.c_str() + field.size() + 1, nullptr);
  return 0.0;
}

}  // namespace

double resident_bytes() { return status_bytes("VmRSS"); }

double peak_resident_bytes() { return status_bytes("VmHWM"); }

}  // namespace isphbs
