// Breach: modified dynamic boundary conditions, mDBC (English et al. 2022; PHYSICS.md 7.2):
// DBC particles whose density (and velocity, for every mode but density-only; the default
// no-slip-wall: the wall's velocity for the inviscid terms, 2 v_wall - v_ghost for the
// viscous ones) are set before every force pass from the fluid at their ghost nodes
// (mdbc_pass.h), with the ghost
// offsets of boundaries/normals (CGAL). Fluid particles next to the wall keep their density
// diffusion (the wall's density is a fluid-like value, not a DBC compression), and the
// non-Newtonian terms use the extrapolated wall velocity as it is (no mirror: it already is
// 2 v_wall - v_ghost in no-slip mode). mDBC walls have no repulsion of their own: without
// the wall-contact clamp (boundaries/contact/wall_contact.h, on by default) a thin, fast jet
// in slight tension (p < 0) is drawn into the bed through all three layers (3.5 dp at
// dp = 10 mm on the 2D gate scene); tests/stability/test_stability.cpp has the measurements.
#pragma once

#include "boundaries/boundary_module.h"
#include "boundaries/mdbc/mdbc_pass.h"

namespace breach {

class ModifiedDynamicBoundary final : public BoundaryModule {
 public:
  explicit ModifiedDynamicBoundary(BoundaryOptions o) : o_(o) {}
  std::string name() const override { return "mdbc"; }
  std::string reference() const override {
    return "English et al. (2022), Comput. Part. Mech. 9:1, doi:10.1007/s40571-021-00403-3";
  }
  BoundaryPairRule pair_rule() const override {
    BoundaryPairRule r;
    r.ddt_off_near_boundary = false;
    r.wall_velocity_mirror = o_.slip == int(MdbcSlip::density);
    // no-slip-viscous and no-slip-wall: the inviscid terms' velocity in the particle, the
    // no-slip one in the viscous velocity field for the viscous terms (mdbc_pass.h)
    r.viscous_velocity_field = mdbc_viscous_field(o_.slip);
    r.continuity_only_without_node = true;  // MdbcPass sets the density of every particle with a node
    return r;
  }
  std::size_t bytes_per_boundary_particle() const override {  // ghost offset (+ no-slip velocity)
    return mdbc_viscous_field(o_.slip) ? 32 : 16;
  }
  BoundaryPrepareKind prepare_kind() const override { return BoundaryPrepareKind::ghost_nodes; }
  BoundaryOptions options() const override { return o_; }

 private:
  BoundaryOptions o_;
};

}  // namespace breach
