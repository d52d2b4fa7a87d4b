#include "fluid/kernel.h"

#include <stdexcept>

namespace isphbs {

Kernel Kernel::from_name(const std::string& name, double h) {
  if (name == "wendland_c2") return {Type::wendland_c2, h};
  if (name == "cubic_spline") return {Type::cubic_spline, h};
  throw std::invalid_argument("unknown kernel '" + name + "' (wendland_c2 | cubic_spline)");
}

}  // namespace isphbs
