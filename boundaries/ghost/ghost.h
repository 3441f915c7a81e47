// Breach: Marrone-style ghost particles (Marrone et al. 2011, Comput. Methods Appl. Mech.
// Engrg. 200:1526-1542; pressure extrapolation as Adami, Hu & Adams 2012, J. Comput. Phys.
// 231:7057-7075; PHYSICS.md 7.4). The wall layers are ghost particles whose pressure,
// density and velocities are set before every force pass from the fluid at their mirrored
// interpolation nodes (ghost_pass.h has the formulas), with the node offsets of
// boundaries/normals (CGAL). The pair rule:
//  * fluid particles keep their density diffusion next to the wall (ghost values are
//    fluid-like, the hydrostatic continuation of the fluid's pressure);
//  * ghosts do not integrate continuity (the pass sets their density every force pass);
//  * no 2 v_wall - v_i mirror in the non-Newtonian terms: the viscous terms read the ghosts'
//    no-slip velocities 2 v_wall - v_g from the viscous velocity field instead, while
//    continuity, pressure and artificial viscosity see the free-slip velocities;
//  * the walls carry the fluid's tension (p < 0) by default, so a thin, fast jet in tension
//    is drawn towards the wall: 4.9 dp into the bed at dp = 10 mm on the 2D gate scene
//    without the wall-contact clamp (boundaries/contact/wall_contact.h, on by default),
//    which holds it 0.25 dp off; physics.wall_tension = "none" floors a fluid-wall pair's
//    pressures at 0 instead (0.1 dp there).
#pragma once

#include "boundaries/boundary_module.h"
#include "boundaries/ghost/ghost_pass.h"

namespace breach {

class MarroneGhostBoundary final : public BoundaryModule {
 public:
  explicit MarroneGhostBoundary(BoundaryOptions o = {}) : o_(o) {}
  std::string name() const override { return "ghost"; }
  std::string reference() const override {
    return "Marrone et al. (2011), Comput. Methods Appl. Mech. Engrg. 200:1526; Adami et al. (2012), "
           "J. Comput. Phys. 231:7057";
  }
  BoundaryPairRule pair_rule() const override {
    BoundaryPairRule r;
    r.ddt_off_near_boundary = false;
    r.boundary_continuity = false;
    r.wall_velocity_mirror = false;
    r.viscous_velocity_field = true;
    return r;
  }
  // node offset; no-slip velocity (allocated only when a viscous term reads it)
  std::size_t bytes_per_boundary_particle() const override { return 16 + 16; }
  BoundaryPrepareKind prepare_kind() const override { return BoundaryPrepareKind::ghost_particles; }
  BoundaryOptions options() const override { return o_; }

 private:
  BoundaryOptions o_;
};

}  // namespace breach
