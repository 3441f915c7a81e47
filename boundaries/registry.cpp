// Breach: boundary module registry. One line per module.
#include <stdexcept>

#include "boundaries/boundary_module.h"
#include "boundaries/dbc/dbc.h"

namespace breach {

std::vector<std::string> boundary_module_names() { return {"dbc"}; }

std::unique_ptr<BoundaryModule> make_boundary_module(const std::string& name) {
  if (name == "dbc") return std::make_unique<DynamicBoundary>();
  std::string avail;
  for (const auto& n : boundary_module_names()) avail += (avail.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown boundary module '" + name + "'; available: " + avail);
}

}  // namespace breach
