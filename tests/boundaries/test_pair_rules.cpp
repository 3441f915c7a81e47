// The pair rules of the boundary modules (boundaries/boundary_module.h), as the fused pass
// reads them, and which boundary particles walk their neighbours there (boundary_walks,
// core/physics/interaction.h):
//  * DBC: boundary particles integrate continuity, every one walks; the non-Newtonian terms
//    mirror the wall velocity; the density diffusion is cancelled next to a wall;
//  * mDBC: continuity only where a particle has no ghost node (its pass sets the others'
//    density before every force pass), so those with a node skip the walk; the wall velocity
//    is mirrored only in the density-only mode (the others extrapolate the flow's velocity);
//  * Marrone ghosts: no continuity, no walk.
// A field added to BoundaryPairRule in the wrong place once shifted mDBC's brace-initialised
// rule by one member, and mDBC walls were mirrored as DBC's: these checks catch that.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "boundaries/boundary_module.h"
#include "boundaries/mdbc/mdbc_pass.h"
#include "core/physics/interaction.h"

namespace breach {
namespace {

// Whether particle 0 (no ghost node: no wetted surface) and particle 1 (a node 1 cm above
// it) walk their neighbours in the fused pass, with module m's rule.
std::pair<bool, bool> walks(const BoundaryModule& m) {
  const std::vector<Real4> ghost = {Real4{0, 0, 0, 0}, Real4{0, 0, 0.01f, 0}};
  InteractionParams p{};
  p.rule = m.pair_rule();
  p.boundary_node = p.rule.continuity_only_without_node ? ghost.data() : nullptr;
  return {boundary_walks(p, 0), boundary_walks(p, 1)};
}

TEST(PairRules, DbcWallsIntegrateContinuityAndMirror) {
  const auto m = make_boundary_module("dbc", BoundaryOptions{});
  const BoundaryPairRule r = m->pair_rule();
  EXPECT_TRUE(r.ddt_off_near_boundary);
  EXPECT_TRUE(r.boundary_continuity);
  EXPECT_FALSE(r.continuity_only_without_node);
  EXPECT_TRUE(r.wall_velocity_mirror);
  EXPECT_FALSE(r.viscous_velocity_field);
  EXPECT_EQ(walks(*m), std::make_pair(true, true));  // DBC has no nodes to defer to
}

TEST(PairRules, MdbcWallsWithANodeSkipTheWalk) {
  for (int slip = 0; slip <= int(MdbcSlip::no_slip_wall); ++slip) {
    BoundaryOptions o;
    o.slip = slip;
    const auto m = make_boundary_module("mdbc", o);
    const BoundaryPairRule r = m->pair_rule();
    SCOPED_TRACE(kMdbcSlipNames[slip]);
    EXPECT_FALSE(r.ddt_off_near_boundary);
    EXPECT_TRUE(r.boundary_continuity);
    EXPECT_TRUE(r.continuity_only_without_node);
    EXPECT_EQ(r.wall_velocity_mirror, slip == int(MdbcSlip::density));
    EXPECT_EQ(r.viscous_velocity_field, mdbc_viscous_field(slip));
    EXPECT_EQ(walks(*m), std::make_pair(true, false));
  }
}

TEST(PairRules, GhostWallsNeverWalk) {
  const auto m = make_boundary_module("ghost", BoundaryOptions{});
  const BoundaryPairRule r = m->pair_rule();
  EXPECT_FALSE(r.boundary_continuity);
  EXPECT_FALSE(r.wall_velocity_mirror);
  EXPECT_TRUE(r.viscous_velocity_field);
  EXPECT_EQ(walks(*m), std::make_pair(false, false));
}

}  // namespace
}  // namespace breach
