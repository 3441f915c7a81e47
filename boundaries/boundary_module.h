// Breach: the interface every boundary module implements (DESIGN.md "Boundary modules";
// STYLE.md practice 8). It is deliberately narrow:
//   - the fields the module owns (their bytes per boundary particle, for the memory report),
//   - prepare(): called before every interaction pass, to fill boundary values from the
//     fluid (mDBC: extrapolation from ghost nodes; Marrone: ghost values). DBC needs none.
//   - the pair rule: plain data telling the fused pass how boundary neighbours enter.
// Core loops never branch on the module type; adding a module is one folder plus one line
// in boundaries/registry.cpp. One pass is shared rather than owned: the wall-contact clamp
// (boundaries/contact/wall_contact.h), which the engine applies after each position update for
// any module with ghost offsets (uses_ghost_offsets) when physics.wall_contact is "clamp" (in
// the Symplectic corrector's kernel, or as a pass of its own after Verlet's update).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "core/exec/hd.h"
#include "core/neighbours/cell_grid.h"

namespace breach {

// How boundary particles enter the fluid's neighbour pass (BREACH_HD-copyable data).
struct BoundaryPairRule {
  // Density diffusion of a fluid particle that has a boundary neighbour: DBC cancels it
  // (DualSPHysics' rule for modes molteni and fourtakas, PHYSICS.md 4), mDBC keeps it.
  bool ddt_off_near_boundary = true;
  // Boundary particles integrate continuity over their fluid neighbours (DBC). A module that
  // sets false (Marrone ghosts) sets every boundary particle's density itself, and the fused
  // pass skips their neighbour walk.
  bool boundary_continuity = true;
  // Non-Newtonian terms see a wall neighbour at the mirrored velocity 2 v_b - v_i (DBC: the
  // wall particle carries the wall's velocity; PHYSICS.md 11, pitfall 2). A module whose
  // boundary particles already carry an extrapolated no-slip velocity (mDBC) sets false.
  bool wall_velocity_mirror = true;
  // The viscous terms (laminar, SPS, non-Newtonian: momentum and the velocity gradient) read
  // a boundary neighbour's velocity from a separate per-particle field that the module's
  // pass writes (Marrone ghosts: no-slip 2 v_wall - v_g there, free-slip in vel_rho for the
  // inviscid terms). The engine allocates the field only when this is set and a viscous term
  // is on (estimate_bytes_per_particle mirrors it).
  bool viscous_velocity_field = false;
  // The pressure term of a fluid-wall pair uses max(p, 0) for both pressures: the wall pushes
  // the fluid and never pulls it (scene physics.wall_tension = "none"; the engine sets it,
  // for every module).
  bool wall_pressure_no_tension = false;
  // Only boundary particles without a ghost node integrate continuity (mDBC: the pass before
  // every force pass overwrites the density of every particle that has one, so its continuity
  // sum would be thrown away; the few without one, on a surface that no fluid can wet, keep
  // DBC's rule). The engine then hands the fused pass the ghost offsets.
  bool continuity_only_without_node = false;
};

// What a module sees in prepare(): the sorted particle arrays of the backend in use.
struct PrepareContext {
  const char* backend;      // "cpu" or "cuda": the memory space of the pointers below
  std::size_t n;
  GridView grid;
  const Real4* position;    // w = particle code
  Real4* velocity_density;  // boundary values may be overwritten
  double time;
};

// The device pass a module runs before every force pass, chosen at one dispatch point in the
// engine like the kernel (the pass itself lives in the module's folder):
//   none          DBC: boundary particles evolve by continuity only
//   ghost_nodes   mDBC: density (and velocity) from the fluid at each particle's ghost node
//                 (boundaries/mdbc/mdbc_pass.h); needs the ghost offsets of boundaries/normals
//   ghost_particles  Marrone ghosts: pressure (with the hydrostatic correction), free-slip and
//                 no-slip velocities from the fluid at each particle's mirrored node
//                 (boundaries/ghost/ghost_pass.h); the same offsets
enum class BoundaryPrepareKind { none, ghost_nodes, ghost_particles };

// Whether a module's pass needs the ghost-node offsets of boundaries/normals.
inline bool uses_ghost_offsets(BoundaryPrepareKind k) { return k != BoundaryPrepareKind::none; }

// Scene options a module may take (physics.mdbc_slip).
struct BoundaryOptions {
  int slip = 4;  // MdbcSlip: 0 density only, 1 no-slip, 2 free-slip, 3 no-slip-viscous, 4 no-slip-wall
  // mdbc, ghost: the corrected interpolation's condition-number bound (physics.corrected_condition_max)
  double condition_max = 20;  // = kCorrectedConditionMax (core/physics/small_solve.h)
  // ghost: the no-slip velocity continued as a quadratic (physics.noslip_extrapolation)
  bool quadratic_noslip = false;
  // ghost: the inviscid terms see the wall's velocity, not the free-slip one
  // (physics.ghost_inviscid_velocity = "wall", the default; false: "free-slip")
  bool inviscid_wall_velocity = true;
  // mdbc, ghost: the Symplectic corrector reuses the predictor's boundary values
  // (physics.boundary_update = "predictor")
  bool update_predictor_only = false;
};

class BoundaryModule {
 public:
  virtual ~BoundaryModule() = default;
  virtual std::string name() const = 0;
  virtual std::string reference() const = 0;
  virtual BoundaryPairRule pair_rule() const = 0;
  virtual std::size_t bytes_per_boundary_particle() const { return 0; }
  virtual BoundaryPrepareKind prepare_kind() const { return BoundaryPrepareKind::none; }
  virtual BoundaryOptions options() const { return {}; }
  virtual void prepare(const PrepareContext&) {}
};

// Registry (boundaries/registry.cpp): scene name -> module. Throws std::invalid_argument
// naming the available modules when the name is unknown.
std::unique_ptr<BoundaryModule> make_boundary_module(const std::string& name, const BoundaryOptions& options = {});
std::vector<std::string> boundary_module_names();

}  // namespace breach
