// Breach: dynamic boundary particles, DBC (Crespo, Gomez-Gesteira & Dalrymple 2007,
// CMC 5(3):173-184; PHYSICS.md 7.1). Boundary particles obey continuity (over fluid
// neighbours) and the equation of state, with density floored at rho0; their positions are
// fixed or imposed; they enter momentum, continuity and viscosity as ordinary neighbours.
// Known behaviour: a repulsion gap of about one smoothing length between fluid and wall.
#pragma once

#include "boundaries/boundary_module.h"

namespace breach {

class DynamicBoundary final : public BoundaryModule {
 public:
  std::string name() const override { return "dbc"; }
  std::string reference() const override { return "Crespo et al. (2007), Comput. Mater. Contin. 5:173"; }
  BoundaryPairRule pair_rule() const override { return BoundaryPairRule{}; }  // the defaults are DBC's
};

}  // namespace breach
