// Breach: the checked, in-memory form of a scene file (cases/README.md is the key
// reference). Everything is SI. The reader (scene_reader.h) fills it from TOML and checks
// it; the geometry builder (geometry.h) turns it into particles; the solver reads only this.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace breach {

using Vec3d = std::array<double, 3>;

// A scene error names the file, the line, the key and what was expected. `breach` exits
// with code 2 on it, before any output directory is created.
class SceneError : public std::runtime_error {
 public:
  SceneError(std::string file, int line, std::string key, std::string what)
      : std::runtime_error(format(file, line, key, what)),
        file_(std::move(file)), line_(line), key_(std::move(key)) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  static std::string format(const std::string& f, int l, const std::string& k, const std::string& w) {
    std::string s = f;
    if (l > 0) {
      s += ':';
      s += std::to_string(l);
    }
    s += ": ";
    if (!k.empty()) s += "key '" + k + "': ";
    return s + w;
  }
  std::string file_;
  int line_;
  std::string key_;
};

enum class KernelKind { wendland, cubic };
// non_newtonian is not a scene choice: a material with a law other than "newtonian" selects
// it (with physics.viscosity = "laminar").
enum class ViscosityKind { artificial, laminar, laminar_sps, non_newtonian };
enum class DensityDiffusionKind { none, molteni, fourtakas, fourtakas_full };
enum class IntegratorKind { verlet, symplectic };
// Non-Newtonian materials (rheology/): how the shear rate is estimated and how the viscous
// stress enters momentum (PHYSICS.md 3.3; cases/README.md "Rheology").
enum class ShearRateKind { sph, fda };
enum class ViscousForm { morris, constitutive };
// hydrostatic_compressed: the hydrostatic density, and each fluid column's lattice compressed
// in z so that a particle's volume m / rho (m = rho0 dp^dim) is its spacing (setup.h).
enum class InitialDensity { hydrostatic, uniform, hydrostatic_compressed };
// Particle shifting (PHYSICS.md 6, Lind et al. 2012 / Skillen et al. 2013, DualSPHysics'
// Shifting 0..3): which particles' concentration gradients count, and who is shifted.
enum class ShiftingKind { none, nobound, nofixed, full };
enum class ShapeKind { box, mesh };
enum class ProbeKind { front, height, pressure, force, tip, volume };

struct DomainSpec {
  int dim = 3;                           // 2 (x-z plane, y = 0) or 3
  Vec3d min{0, 0, 0}, max{1, 1, 1};      // m; particles leaving it are counted as out
  std::array<bool, 3> periodic{false, false, false};
};

// A shape: an axis-aligned box or a closed triangle mesh (STL or OFF).
struct Shape {
  ShapeKind kind = ShapeKind::box;
  Vec3d min{0, 0, 0}, max{0, 0, 0};      // box corners, m
  std::string mesh_file;                  // mesh path, resolved against the scene's folder
  Vec3d mesh_offset{0, 0, 0};             // translation applied to the mesh, m
  double mesh_scale = 1.0;                // scale applied to the mesh before the offset
};

struct FluidBlock {
  Shape shape;                            // lattice nodes inside the shape become fluid
  std::string material = "water";
};

// Wall particles: `layers` lattice layers on and behind the shape's surface.
//  side = outside: the first layer on the surface, the others outward (a tank around fluid)
//  side = inside : the first layer on the surface, the others inward (a solid obstacle)
//  side = solid  : every lattice node inside the shape (a plate, a gate)
// `open_faces` (boxes only) lists faces left without particles, e.g. {"+z"} for an open top.
struct WallBlock {
  Shape shape;
  int layers = 2;
  std::string side = "outside";
  std::vector<std::string> open_faces;
  std::string body;                       // empty: fixed wall; else the name of a [[body]]
};

// Imposed motion: piecewise-constant velocity, segment k active for start <= t < stop.
struct MotionSegment {
  double start = 0, stop = 1e30;          // s
  Vec3d velocity{0, 0, 0};                // m/s
};

struct BodySpec {
  std::string name;
  std::vector<MotionSegment> motion;
};

struct MaterialSpec {
  std::string name = "water";
  double density = 1000.0;                // rho0, kg/m^3
  double viscosity = 1.0e-3;              // Newtonian dynamic viscosity mu, Pa s (laminar term uses mu/rho0)
  // Viscosity law (rheology/registry.h names): "newtonian" uses `viscosity`; any other law
  // takes its parameters by name (tau_y [Pa], K [Pa s^n], n, m [s], mu_p [Pa s], tau_c [Pa],
  // B), and optionally eta_max [Pa s], a cap on the apparent viscosity.
  std::string rheology = "newtonian";
  std::map<std::string, double> rheology_params;
  std::optional<double> eta_max;
  bool non_newtonian() const { return rheology != "newtonian"; }
};

struct PhysicsSpec {
  KernelKind kernel = KernelKind::wendland;
  double coefh = 1.0;                     // h = coefh * sqrt(dim) * dp
  std::optional<double> hdp;              // alternatively h = hdp * dp
  Vec3d gravity{0, 0, -9.81};             // m/s^2
  double coefsound = 20.0;                // c0 = coefsound * sqrt(g H_swl), unless speed_of_sound
  std::optional<double> speed_of_sound;   // m/s
  std::optional<double> still_water_height;  // H_swl, m; default: from the highest fluid particle
  double gamma = 7.0;                     // Tait exponent
  double background_pressure = 0;         // Pa, added to the Tait pressure (no free surface)
  ViscosityKind viscosity = ViscosityKind::artificial;
  double artificial_alpha = 0.01;         // alpha of the artificial viscosity
  double viscosity_bound_factor = 1.0;    // alpha multiplier for fluid-boundary pairs
  DensityDiffusionKind density_diffusion = DensityDiffusionKind::none;
  double density_diffusion_delta = 0.1;
  IntegratorKind integrator = IntegratorKind::symplectic;
  int verlet_steps = 40;
  // Robert-Asselin coefficient of the Verlet leapfrog; unset: 0.1 with mdbc or ghost walls,
  // 0 (DualSPHysics' scheme) with dbc. cases/README.md.
  std::optional<double> verlet_filter;
  ShearRateKind shear_rate = ShearRateKind::sph;  // non-Newtonian only
  ViscousForm viscous_form = ViscousForm::morris;  // non-Newtonian only
  // shear_rate = "fda" only: "consistent" (the pair's sqrt(2 D:D)) or "dualsphysics-nn" (the NN
  // fork's |II_D| in place of |D|, i.e. the law at gamma^2 / 2; cases/README.md).
  std::string fda_rate = "consistent";
  // Non-Newtonian only: "raw", or "normalised" (the SPH velocity gradient and the Morris
  // viscous term divided by their kernel moments; core/physics/interaction.h).
  std::string viscous_moments = "raw";
  // Non-Newtonian with DBC walls only: the wall velocity the viscous terms see, "midpoint"
  // (2 v_wall - v_i) or "distance" (Morris et al. 1997: extrapolated through the wall surface).
  std::string wall_mirror = "midpoint";
  // Non-Newtonian with mirrored wall velocities (dbc; mdbc with mdbc_slip = "density") only:
  // the wall velocity the viscous terms and the velocity gradient mirror, "moving" (each wall
  // at its body's imposed velocity) or "rest" (every wall at rest, as DualSPHysics' NN fork
  // v5.0 computes it: a rising gate then drags no gel; cases/README.md).
  std::string wall_viscous_velocity = "moving";
  double viscous_dt_relaxation = 1.0;     // lambda in dt_nu = h^2 / (lambda nu_max), before the CFL (DualSPHysics: 0.2; cases/README.md)
  double cfl = 0.2;
  std::string boundary = "dbc";
  std::string wall_tension = "allow";     // "allow" or "none": fluid-wall pairs floor p at 0
  // "none" or "log-law": a turbulent wall-shear model (Spalding's law of the wall on every
  // wetted wall surface; boundaries/wall_shear/wall_shear.h). Newtonian materials only.
  std::string wall_shear = "none";
  std::string mdbc_slip = "no-slip-wall";    // mdbc only: "no-slip", "free-slip", "density", "no-slip-viscous" or "no-slip-wall"
  // "clamp" or "none"; empty: the module's default ("clamp" for mdbc and ghost, "none" for
  // dbc, which has no wall normals). boundaries/contact/wall_contact.h.
  std::string wall_contact;
  double wall_contact_distance = 0.25;    // s_min of the clamp, in dp
  // mdbc and ghost: the largest condition number of the corrected interpolation at a ghost
  // node (dimensionless with h; 1 for a full support) at which its first-order values are
  // used; above it, the Shepard ones (core/physics/small_solve.h).
  double corrected_condition_max = 20;  // = kCorrectedConditionMax
  // ghost only: how the no-slip velocity of the viscous terms continues through the wall,
  // "mirror" (2 v_wall - v_g) or "quadratic" (boundaries/ghost/ghost_pass.h).
  std::string noslip_extrapolation = "mirror";
  // ghost only: the velocity the inviscid terms (continuity, artificial viscosity) see at a
  // ghost, "wall" (the default since session 24: the wall's own velocity, as Adami et al. 2012
  // and mDBC's default no-slip-wall split) or "free-slip" (Marrone et al. 2011: the node's
  // velocity with its normal part mirrored); boundaries/ghost/ghost_pass.h.
  std::string ghost_inviscid_velocity = "wall";
  // mdbc and ghost: when the module recomputes its boundary values from the fluid,
  // "every-pass" (before each force pass) or "predictor" (Symplectic only: before the
  // predictor's force pass; the corrector's reuses them, as DualSPHysics 5.4 does with its
  // MdbcCorrector off). The second spares one boundary pass per step.
  std::string boundary_update = "every-pass";
  InitialDensity initial_density = InitialDensity::hydrostatic;
  // Particle shifting: dr = A h |v| dt grad C (PHYSICS.md 6). A < 0 moves particles down the
  // concentration gradient (DualSPHysics' ShiftCoef, default -2). free_surface: the threshold
  // of div r below which a particle is not shifted (0: no free-surface test; DualSPHysics'
  // ShiftTFS, suggested 1.5 in 2D and 2.75 in 3D).
  ShiftingKind shifting = ShiftingKind::none;
  double shifting_coefficient = -2.0;
  double shifting_free_surface = 0.0;
};

struct RunSpec {
  double dp = 0.01;                       // particle spacing, m
  double t_end = 1.0;                     // s
  std::optional<double> dt_fixed;         // s; overrides the variable step
  double coef_dt_min = 0.05;              // dt_min = coef_dt_min * h / c0
  std::optional<long> max_steps;          // stop after this many steps
  std::string backend = "auto";          // auto | cpu | cuda
  std::string neighbour_list = "auto";   // auto (the backend's default: off) | on | off
  // The list's skin (radius 2h (1 + skin)) and the most steps one list (and one sort) serves;
  // it is rebuilt sooner when particles may have moved skin h since (neighbour_list.h).
  double neighbour_list_skin = 0.05;
  long neighbour_list_steps = 10;
  // "compensated": float32 positions with a Kahan remainder per particle (integrators.h,
  // add_compensated); "plain": float32 positions alone (16 bytes per particle less)
  std::string position_update = "compensated";
  int cell_reach = 0;                     // neighbour-grid cells per support; 0 = the backend's
  std::string cell_cull = "off";          // on: queries skip cells out of reach; off: whole block
  int cuda_lanes = 0;                     // threads per particle in the CUDA force pass; 0 = auto
  int cuda_boundary_lanes = 0;            // threads per wall particle in the CUDA mDBC/ghost pass; 0 = auto
  int cuda_contact_lanes = 0;             // threads per fluid particle in the CUDA wall-contact clamp; 0 = auto
  // "auto": the non-Newtonian force pass of the default route (SPH rate, Morris form) is the
  // kernel compiled for it alone; "generic": the one that reads the route from its parameters
  // (the same arithmetic; for A/B timing, engine.h pick_extras)
  std::string force_route = "auto";
  // Walls that list around themselves (a non-Newtonian fluid behind mDBC or ghost walls):
  // "on" gives them a second list, around their ghost node, for the module's pass; "off" lets
  // that pass walk the cell grid from the node (engine.h sort_particles). "off" until "on" is
  // timed on a GPU: it costs 4 x the list capacity bytes per particle.
  std::string node_lists = "on";
  std::string step_overlap = "auto";      // queue the next step's first force pass before the step's read
  // Watchdog (every step): the run stops with a diagnostic and keeps the last good state
  double density_band = 0.3;              // fluid density must stay within rho0 (1 +- band)
  double max_out_fraction = 0.01;         // fraction of fluid particles allowed to leave
  long dt_collapse_steps = 100;           // consecutive steps clamped at dt_min that stop a run
  double checkpoint_interval = 0.1;       // s of simulated time between checkpoints; 0 = off
};

struct OutputSpec {
  double snapshot_interval = 0.05;        // s; 0 disables snapshots
  double probe_interval = 0.005;          // s
  double progress_interval = 2.0;         // wall seconds between progress lines
};

struct ProbeSpec {
  ProbeKind kind = ProbeKind::front;
  std::string name;
  Vec3d start{0, 0, 0}, end{0, 0, 0};     // line probes (front, height), m
  Vec3d point{0, 0, 0};                   // pressure probe, m
  double spacing = 0;                     // m between samples; 0 = dp/2
  double threshold = 0;                   // kernel-sum threshold; 0 = 0.5 (3D) / 0.4 (2D)
  std::string body;                       // force probe: the [[body]] whose fluid force is measured
  int component = 0;                      // force probe: 0 x, 1 y, 2 z
  int min_neighbours = 0;                 // tip probe: fluid neighbours within 2 dp; 0 = 6 (3D) / 3 (2D)
};

struct Scene {
  std::string file;                       // path it was read from
  std::string directory;                  // folder holding it (mesh paths are relative to it)
  std::string name;
  std::string description;
  DomainSpec domain;
  RunSpec run;
  PhysicsSpec physics;
  std::vector<MaterialSpec> materials;
  std::vector<FluidBlock> fluids;
  std::vector<WallBlock> walls;
  std::vector<BodySpec> bodies;
  OutputSpec output;
  std::vector<ProbeSpec> probes;
  std::string effective_toml;             // the scene after --set overrides, as TOML

  const MaterialSpec& material(const std::string& n) const {
    for (const auto& m : materials)
      if (m.name == n) return m;
    throw std::runtime_error("no material named '" + n + "'");
  }
};

// Names used in scene files and in the run log; one place for both directions.
const char* to_string(KernelKind);
const char* to_string(ViscosityKind);
const char* to_string(DensityDiffusionKind);
const char* to_string(IntegratorKind);
const char* to_string(ProbeKind);
const char* to_string(ShearRateKind);
const char* to_string(ViscousForm);
const char* to_string(ShiftingKind);

}  // namespace breach
