// Breach: the constants a run derives once from its scene and particles (h, c0, masses,
// time-step limits), in physical units, with the formulas of PHYSICS.md sections 1, 2, 5.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/motion/imposed_motion.h"
#include "core/scene/geometry.h"
#include "core/scene/scene.h"
#include "boundaries/boundary_module.h"
#include "rheology/any_law.h"

namespace breach {

// The neighbour list (core/neighbours/neighbour_list.h): the backend's default, or forced on
// or off (scene key run.neighbour_list). A backend's default is a flag. CUDA: on for every
// scene, since one list serves up to run.neighbour_list_steps steps (session 20, H200: the
// DualSPHysics case at 1 M 2.168 against 3.551 ms per step, at 107 k 0.294 against 0.528;
// whole runs to t = 0.4 s 1.38x and 1.46x; tests/benchmarks/README.md). The CPU: on too
// (2 cores, the same case at 107 k: 127.5 against 179.4 ms per step; exec_cpu.h).
enum class NeighbourListMode { automatic, on, off };
inline constexpr bool kCpuNeighbourListDefault = true;    // CpuExec::neighbour_list_default
inline constexpr bool kCudaNeighbourListDefault = true;   // CudaExec::neighbour_list_default

struct SolverSetup {
  int dim = 3;
  double dp = 0, h = 0, support = 0;
  double rho0 = 1000, gamma = 7, c0 = 0, b_eos = 0;
  double background_pressure = 0;  // Pa, added to the EOS (eos_tait.h)
  double surface_z = 0;      // free surface of the initial hydrostatic profile, m
  double swl_height = 0;     // still-water depth used for c0, m
  double mass_fluid = 0, mass_bound = 0;
  double nu = 0;             // kinematic viscosity (laminar term), m^2/s
  double alpha = 0, alpha_bound = 0;
  double ddt_delta = 0;
  double viscous_dt_relaxation = 1.0;  // lambda in dt_nu = h^2 / (lambda nu) (scene.h)
  // Non-Newtonian material: the law, the shear-rate estimator and the stress form. A
  // Newtonian material leaves non_newtonian false and allocates no rheology field.
  bool non_newtonian = false;
  rheology::AnyLaw law;
  ShearRateKind shear_rate = ShearRateKind::sph;
  ViscousForm viscous_form = ViscousForm::morris;
  bool fda_rate_dualsphysics = false;  // physics.fda_rate = "dualsphysics-nn": the law at gamma^2 / 2
  bool viscous_moments = false;       // physics.viscous_moments = "normalised"
  bool wall_mirror_distance = false;  // physics.wall_mirror = "distance" (DBC): needs the wall offsets
  // physics.wall_viscous_velocity = "rest": the mirrored walls' velocity in the viscous terms
  // and the velocity gradient is 0 (DualSPHysics' NN fork), read from a zeroed viscous
  // velocity field (Engine::viscous_vel_)
  bool wall_viscous_rest = false;
  // physics.wall_shear = "log-law": the wall function of boundaries/wall_shear (needs the wall
  // offsets), at the material's kinematic viscosity wall_shear_nu (m^2/s)
  bool wall_shear = false;
  double wall_shear_nu = 0;
  double eta_rest = 0;       // apparent viscosity at rate 0 (the floor), Pa s: the stiffest case
  double dt_viscous_rest = 0;  // CFL h^2 / (lambda eta_rest / rho0), s: the step it would force
  Vec3d gravity{0, 0, -9.81};
  KernelKind kernel = KernelKind::wendland;
  ViscosityKind viscosity = ViscosityKind::artificial;
  DensityDiffusionKind density_diffusion = DensityDiffusionKind::none;
  IntegratorKind integrator = IntegratorKind::symplectic;
  InitialDensity initial_density = InitialDensity::hydrostatic;
  int verlet_steps = 40;
  double verlet_filter = 0;
  double cfl = 0.2;
  double dt_min = 0;
  std::optional<double> dt_fixed;
  double t_end = 1;
  std::optional<long> max_steps;
  DomainSpec domain;
  ImposedMotion motion;
  std::string boundary = "dbc";
  BoundaryOptions boundary_options;
  bool wall_tension = true;  // physics.wall_tension: walls may pull fluid (p < 0 in fluid-wall pairs)
  // physics.wall_contact: the no-penetration clamp's s_min in m (0: off);
  // boundaries/contact/wall_contact.h
  double wall_contact_distance = 0;
  // physics.shifting (PHYSICS.md 6; core/physics/shifting.h): the mode, A and the
  // free-surface threshold of div r (0: none).
  ShiftingKind shifting = ShiftingKind::none;
  double shifting_coefficient = -2.0;
  double shifting_free_surface = 0.0;
  // mdbc: x_ghost - x_b per particle (index = particle id; zero for fluid), from
  // boundaries/normals (CGAL), and in [3] k + 1 where the closest surface point lies on
  // convex edge k of convex_edges, 0 elsewhere; empty for modules that need no ghost nodes.
  std::vector<std::array<float, 4>> ghost_offset;
  // The distinct convex edges of the walls (normals.h rule 5): unit axis (0: a vertex) and
  // cos beta; the wall-contact clamp's distance there (boundaries/contact/clamp.h).
  std::vector<std::array<float, 4>> convex_edges;
  int force_body = -1;       // body whose fluid force is measured (a force probe), or -1
  double density_band = 0.3;
  double max_out_fraction = 0.01;
  long dt_collapse_steps = 100;
  // Neighbour-grid cells per kernel support (cell edge = 2h / cell_reach); 0 takes the
  // backend's default (2 on both). A tuning knob for `breach bench --cell-reach`.
  int cell_reach = 0;
  // Queries skip the cells of their block that lie out of reach (cell_grid.h); false visits
  // the whole block. The same pairs in the same order either way. Off by default: on the
  // CPU it was measured slower (tests/benchmarks/README.md); not yet measured on a GPU.
  bool cell_cull = false;
  // Threads per particle in the CUDA force pass (Lanes, core/exec/hd.h); 0: auto
  // (force_lanes). The CPU always uses one.
  int cuda_lanes = 0;
  int cuda_boundary_lanes = 0;  // run.cuda_boundary_lanes: the module pass's lanes; 0 = auto (boundary_lanes)
  int cuda_contact_lanes = 0;   // run.cuda_contact_lanes: the wall-contact clamp's lanes; 0 = auto (cuda_lanes' rule)
  bool generic_force_route = false;  // run.force_route = "generic"
  bool separate_node_lists = false;  // run.node_lists = "on" (engine.h, walls_list_themselves)
  // run.step_overlap ("on" or "auto"): a Symplectic step with a neighbour list queues the next
  // step's first force pass before it waits for its own limits (Engine::step). Bit for bit the
  // same. Adaptive ("auto"): it stops once more than one queued pass in 32 had to be redone.
  bool step_overlap = false;
  bool step_overlap_adaptive = false;
  // Passes folded into the kernels before them, bit for bit the same (tests compare true and
  // false; not a scene key):
  // - the EOS pressure written by the kernels that write the density (the Symplectic predictor
  //   and corrector, the mDBC and ghost passes), so a force pass after them needs no
  //   PressurePass of its own (Engine::press_valid_);
  // - the neighbour list's drift maxima (DriftTerms) taken in the Symplectic corrector's
  //   kernel, after the update and the wall-contact clamp (SymplecticCorrector::contact).
  bool fused_passes = true;
  NeighbourListMode neighbour_list = NeighbourListMode::automatic;
  // run.position_update: positions carry their rounding remainder (integrators.h,
  // add_compensated); false: plain float32 additions.
  bool compensated_positions = true;
  // Extra cell edge as a fraction of 2h; < 0: list_skin with the neighbour list, 0 without.
  // Tests set it to compare list and cell queries on the same grid.
  double grid_skin = -1;
  // run.neighbour_list_skin and run.neighbour_list_steps (core/neighbours/neighbour_list.h):
  // the list's radius is 2h (1 + list_skin); one list (and the sort under it) serves up to
  // list_steps steps, and is rebuilt sooner when a particle may have moved list_skin h since.
  double list_skin = 0.05;
  long list_steps = 10;
  bool list_drift_check = true;  // false only in the test that shows what the check prevents
  std::uint32_t list_capacity = 0;  // > 0: candidates per particle (tests of the overflow path)

  // Names of the active effects, for the run log and summary.json.
  std::vector<std::string> active_effects() const;
};

SolverSetup make_setup(const Scene& scene, const ParticleSet& particles);

// InitialDensity::hydrostatic_compressed: the fluid's initial positions and densities in the
// Tait fluid's hydrostatic equilibrium. A lattice of spacing dp with m = rho0 dp^dim and the
// hydrostatic density rho(z) > rho0 is not in SPH equilibrium: each particle's volume m / rho
// is smaller than the dp^dim its neighbours' spacing gives, so the pressure gradient the force
// pass needs to carry the weight is steeper than rho g by about 3 (rho - rho0) / rho0 and the
// bed pressure settles above the column's weight (about +0.4 % of rho0 g H at c0 = 20 sqrt(gH)).
// Here each vertical column of fluid nodes (same x, y) keeps its lowest node's cell bottom
// z_b and its nodes' material coordinates s (the lattice heights); a node moves to
// z = z_b + integral_{z_b}^{s} rho0 / rho(s') ds', rho(s) the Tait density at the pressure
// rho0 |g| (surface_z - s) (the weight above the node, whatever the compression), and takes
// that density. The block's height is the fluid's volume at rho0. Fills `position` (all
// particles; others unchanged) and `fluid_density` (per particle, 0 for non-fluid).
void compress_hydrostatic(const SolverSetup& s, const ParticleSet& particles, std::vector<Vec3d>& position,
                          std::vector<double>& fluid_density);

// Threads per particle in a neighbour pass (Lanes, core/exec/hd.h): `requested`
// (run.cuda_lanes) when > 0; else (auto) the most lanes, up to 4, that keep the walking
// particles' threads (`walkers` x lanes) within `waves` x `resident`, the device's resident
// threads (0 on the CPU: one lane). The force pass (walkers: fluid particles) takes 4 waves,
// the boundary module's pass (walkers: wall particles, each walking only the fluid around its
// node) 3. Measured on an H100 (tests/benchmarks/README.md, session 19): the force pass is
// fastest with 4 lanes for 58 k fluid particles (8 is slower: each lane walks every cell
// row), 2-4 for 144 k and 1 for 760 k; the module's pass with 267 k wall particles was
// slower with 2 lanes than with 1 (the mDBC case at 1 M, 4.31 against 4.21 ms per step) and
// with 160 k faster (the 300 k water gate, 0.728 against 0.755 of base's time per step).
inline int force_lanes(int requested, std::int64_t walkers, std::int64_t resident, int waves = 4) {
  if (resident <= 0) return 1;
  if (requested > 0) return requested;
  int lanes = 1;
  while (lanes < 4 && walkers * (2 * lanes) <= std::int64_t(waves) * resident) lanes *= 2;
  return lanes;
}

inline bool uses_neighbour_list(const SolverSetup& s, bool backend_default) {
  return s.neighbour_list == NeighbourListMode::on ||
         (s.neighbour_list == NeighbourListMode::automatic && backend_default);
}
inline double grid_skin(const SolverSetup& s, bool list) {
  return s.grid_skin >= 0 ? s.grid_skin : (list ? s.list_skin : 0.0);
}
// Candidates per particle the list holds: 1.4 x a full lattice neighbourhood of radius
// 2h (1 + skin) (particles closer than dp after compression are rare; an overflowing
// particle falls back to the cell grid), a multiple of 32.
std::uint32_t neighbour_list_capacity(const SolverSetup& s);
// Bytes per particle of the engine's fields for a setup, with or without the neighbour list
// (mirrors Engine's buffers; `breach check` reports it).
std::size_t estimate_bytes_per_particle(const SolverSetup& s, bool list);

}  // namespace breach
