// Breach: boundary module registry. One line per module.
#include <stdexcept>

#include "boundaries/boundary_module.h"
#include "boundaries/dbc/dbc.h"
#include "boundaries/ghost/ghost.h"
#include "boundaries/mdbc/mdbc.h"

namespace breach {

std::vector<std::string> boundary_module_names() { return {"dbc", "mdbc", "ghost"}; }

std::unique_ptr<BoundaryModule> make_boundary_module(const std::string& name, const BoundaryOptions& options) {
  if (name == "dbc") return std::make_unique<DynamicBoundary>();
  if (name == "mdbc") return std::make_unique<ModifiedDynamicBoundary>(options);
  if (name == "ghost") return std::make_unique<MarroneGhostBoundary>(options);
  std::string avail;
  for (const auto& n : boundary_module_names()) avail += (avail.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown boundary module '" + name + "'; available: " + avail);
}

}  // namespace breach
