#include "core/solver/setup.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "boundaries/mdbc/mdbc_pass.h"
#include "boundaries/normals/normals.h"
#include "rheology/registry.h"

namespace breach {

namespace {
// The ghost module's non-default options in its effect name: "(quadratic-noslip)",
// "(wall-inviscid)", both joined by "," or nothing.
std::string ghost_effect_suffix(const BoundaryOptions& o) {
  std::string s;
  if (o.quadratic_noslip) s += "quadratic-noslip";
  if (o.inviscid_wall_velocity) s += std::string(s.empty() ? "" : ",") + "wall-inviscid";
  return s.empty() ? s : "(" + s + ")";
}
}  // namespace

std::vector<std::string> SolverSetup::active_effects() const {
  std::vector<std::string> e;
  e.push_back(std::string("kernel:") + to_string(kernel));
  if (non_newtonian) {
    e.push_back(std::string("rheology:") + rheology::law_info(law.id).name + (law.clamped ? "+eta_max" : ""));
    e.push_back(std::string("shear_rate:") + to_string(shear_rate));
    if (fda_rate_dualsphysics) e.push_back("fda_rate:dualsphysics-nn");
    e.push_back(std::string("viscous_form:") + to_string(viscous_form));
    if (viscous_moments) e.push_back("viscous_moments:normalised");
    if (wall_mirror_distance) e.push_back("wall_mirror:distance");
    if (wall_viscous_rest) e.push_back("wall_viscous_velocity:rest");
  } else {
    e.push_back(std::string("viscosity:") + to_string(viscosity));
    if (viscous_moments) e.push_back("viscous_moments:normalised");
  }
  if (density_diffusion != DensityDiffusionKind::none)
    e.push_back(std::string("density_diffusion:") + to_string(density_diffusion));
  e.push_back(std::string("integrator:") + to_string(integrator));
  e.push_back("boundary:" + boundary +
              (boundary == "mdbc"                                ? std::string("(") + kMdbcSlipNames[boundary_options.slip] + ")"
               : boundary == "ghost" ? ghost_effect_suffix(boundary_options)
                                     : std::string()));
  if (boundary_options.update_predictor_only) e.push_back("boundary_update:predictor");
  if (!wall_tension) e.push_back("wall_tension:none");
  if (wall_contact_distance > 0) e.push_back("wall_contact:clamp");
  if (wall_shear) e.push_back("wall_shear:log-law");
  if (shifting != ShiftingKind::none)
    e.push_back(fmt::format("shifting:{}(A={:g},tfs={:g})", to_string(shifting), shifting_coefficient,
                            shifting_free_surface));
  if (!compensated_positions) e.push_back("position_update:plain");
  if (verlet_filter > 0) e.push_back(fmt::format("verlet_filter:{:g}", verlet_filter));
  if (background_pressure > 0) e.push_back(fmt::format("background_pressure:{:g}Pa", background_pressure));
  if (kernel == KernelKind::cubic) e.push_back("tensile_correction");
  if (motion.size() > 0) e.push_back("imposed_motion:" + std::to_string(motion.size()));
  for (int a = 0; a < 3; ++a)
    if (domain.periodic[a]) e.push_back(std::string("periodic:") + "xyz"[a]);
  return e;
}

SolverSetup make_setup(const Scene& scene, const ParticleSet& particles) {
  SolverSetup s;
  const auto& ph = scene.physics;
  s.dim = scene.domain.dim;
  s.dp = scene.run.dp;
  s.h = ph.hdp ? *ph.hdp * s.dp : ph.coefh * std::sqrt(double(s.dim)) * s.dp;
  s.support = 2 * s.h;
  if (scene.materials.size() != 1)
    throw SceneError(scene.file, 0, "material",
                     "exactly one [[material]] is supported until multiphase lands; got " +
                         std::to_string(scene.materials.size()));
  const MaterialSpec& mat = scene.materials.front();
  s.rho0 = mat.density;
  s.gamma = ph.gamma;
  s.background_pressure = ph.background_pressure;
  s.shifting = ph.shifting;
  s.shifting_coefficient = ph.shifting_coefficient;
  s.shifting_free_surface = ph.shifting_free_surface;
  s.gravity = ph.gravity;
  const double g = std::sqrt(s.gravity[0] * s.gravity[0] + s.gravity[1] * s.gravity[1] +
                             s.gravity[2] * s.gravity[2]);

  double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (particles.code[i] == kFluid) {
      zmin = std::min(zmin, particles.position[i][2]);
      zmax = std::max(zmax, particles.position[i][2]);
    }
  if (particles.n_fluid == 0)
    throw SceneError(scene.file, 0, "fluid", "the fluid blocks produced no particles at dp = " +
                                                 std::to_string(s.dp) + " m");
  // Lattice nodes stand for cells of edge dp: the water surface lies dp/2 above the top node.
  s.surface_z = zmax + 0.5 * s.dp;
  s.swl_height = ph.still_water_height ? *ph.still_water_height : (zmax - zmin) + s.dp;
  if (ph.speed_of_sound) {
    s.c0 = *ph.speed_of_sound;
  } else {
    if (g <= 0)
      throw SceneError(scene.file, 0, "physics.speed_of_sound",
                       "with zero gravity the speed of sound must be given explicitly (m/s)");
    s.c0 = ph.coefsound * std::sqrt(g * s.swl_height);
  }
  s.b_eos = s.c0 * s.c0 * s.rho0 / s.gamma;
  const double vol = std::pow(s.dp, s.dim);
  s.mass_fluid = s.rho0 * vol;
  s.mass_bound = s.rho0 * vol;
  s.nu = mat.viscosity / mat.density;
  s.viscous_dt_relaxation = ph.viscous_dt_relaxation;
  if (mat.non_newtonian()) {
    if (ph.viscosity != ViscosityKind::laminar)
      throw SceneError(scene.file, 0, "physics.viscosity",
                       std::string("material '") + mat.name + "' has rheology '" + mat.rheology +
                           "': its law replaces the laminar viscosity, so physics.viscosity must be 'laminar' (got '" +
                           to_string(ph.viscosity) + "'; " +
                           (ph.viscosity == ViscosityKind::artificial
                                ? "artificial viscosity would ignore the law"
                                : "an SPS turbulence closure on top of a viscoplastic law is not implemented") +
                           ")");
    s.non_newtonian = true;
    s.law = rheology::make_any_law(rheology::RheologySpec{mat.rheology, mat.rheology_params, mat.eta_max});
    s.shear_rate = ph.shear_rate;
    s.fda_rate_dualsphysics = ph.fda_rate == "dualsphysics-nn";
    s.viscous_form = ph.viscous_form;
    s.viscous_moments = ph.viscous_moments == "normalised";
    s.wall_mirror_distance = ph.wall_mirror == "distance";
    s.wall_viscous_rest = ph.wall_viscous_velocity == "rest";
    s.eta_rest = s.law.apparent_viscosity(0);
    s.nu = 0;  // the laminar term is off; the law gives the viscosity
  }
  // Options of the non-Newtonian terms: a Newtonian material must leave them at their defaults.
  struct LawOnly {
    const char* key;
    const std::string& value;
    const char* fallback;
    const char* why;
  };
  for (const LawOnly& o : {LawOnly{"physics.fda_rate", ph.fda_rate, "consistent", ""},
                           LawOnly{"physics.wall_viscous_velocity", ph.wall_viscous_velocity, "moving",
                                   "; the viscous terms of a Newtonian fluid do not mirror the wall velocity"},
                           LawOnly{"physics.wall_mirror", ph.wall_mirror, "midpoint", ""}})
    if (!mat.non_newtonian() && o.value != o.fallback)
      throw SceneError(scene.file, 0, o.key,
                       std::string("only used with a non-Newtonian material (a rheology law") + o.why +
                           "); material '" + mat.name + "' is Newtonian");
  if (!mat.non_newtonian() && ph.viscous_moments != "raw") {
    // A Newtonian fluid: the laminar Morris term is normalised (SPS's stress term is not).
    if (ph.viscosity == ViscosityKind::artificial)
      throw SceneError(scene.file, 0, "physics.viscous_moments",
                       "'normalised' applies to the Morris viscous term; artificial viscosity has none (set "
                       "physics.viscosity = 'laminar' or 'laminar+sps')");
    s.viscous_moments = true;
  }
  s.alpha = ph.artificial_alpha;
  s.alpha_bound = ph.artificial_alpha * ph.viscosity_bound_factor;
  s.ddt_delta = ph.density_diffusion_delta;
  s.kernel = ph.kernel;
  s.viscosity = s.non_newtonian ? ViscosityKind::non_newtonian : ph.viscosity;
  s.density_diffusion = ph.density_diffusion;
  s.integrator = ph.integrator;
  s.initial_density = ph.initial_density;
  s.verlet_steps = ph.verlet_steps;
  s.cfl = ph.cfl;
  // dt_min = coef_dt_min times the smallest step the scene expects: the acoustic h / c0 or,
  // for a viscous material, the viscous h^2 / (lambda nu) at its largest viscosity (a
  // non-Newtonian law's at rest). A floor above the viscous limit would force an unstable step.
  double dt_expected = s.h / s.c0;
  if (s.non_newtonian) {
    s.dt_viscous_rest = s.cfl * s.h * s.h / (s.viscous_dt_relaxation * s.eta_rest / s.rho0);
    dt_expected = std::min(dt_expected, s.dt_viscous_rest / s.cfl);
  } else if (s.viscosity != ViscosityKind::artificial && s.nu > 0) {
    dt_expected = std::min(dt_expected, s.h * s.h / (s.viscous_dt_relaxation * s.nu));
  }
  s.dt_min = scene.run.coef_dt_min * dt_expected;
  s.dt_fixed = scene.run.dt_fixed;
  s.t_end = scene.run.t_end;
  s.max_steps = scene.run.max_steps;
  s.domain = scene.domain;
  s.boundary = ph.boundary;
  s.wall_tension = ph.wall_tension == "allow";
  // The reader accepts only these names (scene_reader.cpp).
  s.boundary_options.slip = int(std::find(std::begin(kMdbcSlipNames), std::end(kMdbcSlipNames), ph.mdbc_slip) -
                                std::begin(kMdbcSlipNames));
  if (s.boundary_options.slip >= int(std::size(kMdbcSlipNames)))
    throw std::invalid_argument("unknown physics.mdbc_slip '" + ph.mdbc_slip + "'");
  s.boundary_options.condition_max = ph.corrected_condition_max;
  s.boundary_options.quadratic_noslip = ph.noslip_extrapolation == "quadratic";
  s.boundary_options.inviscid_wall_velocity = ph.ghost_inviscid_velocity == "wall";
  s.boundary_options.update_predictor_only = ph.boundary_update == "predictor";
  const bool has_normals = uses_ghost_offsets(make_boundary_module(s.boundary, s.boundary_options)->prepare_kind());
  {
    const std::string contact = ph.wall_contact.empty() ? (has_normals ? "clamp" : "none") : ph.wall_contact;
    if (contact == "clamp" && !has_normals)
      throw std::invalid_argument("physics.wall_contact = 'clamp' needs the wall normals of boundary = 'mdbc' or 'ghost'");
    s.wall_contact_distance = contact == "clamp" ? ph.wall_contact_distance * scene.run.dp : 0.0;
  }
  // Verlet's leapfrog with mDBC or ghost walls: the density diffusion, which these walls let
  // act next to them (DBC cancels it there), feeds the leapfrog's two-level mode; between
  // DualSPHysics' Euler steps (every 40) it grew to a blow-up in 5 stability cases
  // (tests/stability). A non-Newtonian law feeds it behind any wall: its viscosity at rest
  // (tens to thousands of Pa s) damps the velocity within a few steps, and a leapfrog turns
  // such damping into growth of that mode. Behind DBC walls the bi-viscosity block with a tiny
  // B (a 15 Pa s liquid) kicked particles to 1-5 m/s and one through the bed within 0.1 s
  // (tests/stability, RheologyStability; validation/results/cpu-2026-12-24-s26/
  // verlet_viscous_mode.md). The Robert-Asselin filter damps it; DBC with a Newtonian fluid
  // keeps DualSPHysics' scheme.
  s.verlet_filter = s.integrator != IntegratorKind::verlet ? 0.0
                    : ph.verlet_filter                     ? *ph.verlet_filter
                    : (has_normals || s.non_newtonian)     ? 0.1
                                                           : 0.0;
  // physics.wall_shear: the wall function reads the ghost offsets (its patches' surface and
  // normal) behind any module; its law needs a viscosity, which a non-Newtonian law's varies.
  if (ph.wall_shear == "log-law") {  // the reader holds it to a Newtonian material with a viscosity
    s.wall_shear = true;
    s.wall_shear_nu = mat.viscosity / mat.density;
  }
  if (has_normals || s.wall_mirror_distance || s.wall_shear) {  // the ghost offsets, also the distance mirror's wall depths
    const WallNormals wn = compute_wall_normals(scene, particles);
    pack_ghost_offsets(wn, s.ghost_offset, s.convex_edges);
  }
  s.density_band = scene.run.density_band;
  s.max_out_fraction = scene.run.max_out_fraction;
  s.dt_collapse_steps = scene.run.dt_collapse_steps;
  s.cell_reach = scene.run.cell_reach;
  s.cell_cull = scene.run.cell_cull == "on";
  s.cuda_lanes = scene.run.cuda_lanes;
  s.cuda_boundary_lanes = scene.run.cuda_boundary_lanes;
  s.generic_force_route = scene.run.force_route == "generic";
  s.separate_node_lists = scene.run.node_lists == "on";
  // "auto": on, until the run has redone more than one queued pass in 32 (Engine::overlap_pays):
  // a redone pass costs a module pass and a force pass, the overlap saves a few microseconds.
  s.step_overlap = scene.run.step_overlap != "off";
  s.step_overlap_adaptive = scene.run.step_overlap == "auto";
  s.cuda_contact_lanes = scene.run.cuda_contact_lanes;
  s.compensated_positions = scene.run.position_update == "compensated";
  s.neighbour_list = scene.run.neighbour_list == "on"    ? NeighbourListMode::on
                     : scene.run.neighbour_list == "off" ? NeighbourListMode::off
                                                         : NeighbourListMode::automatic;
  s.list_skin = scene.run.neighbour_list_skin;
  s.list_steps = scene.run.neighbour_list_steps;
  s.motion = ImposedMotion(scene.bodies);
  for (const auto& pr : scene.probes)
    if (pr.kind == ProbeKind::force)
      for (std::size_t b = 0; b < scene.bodies.size(); ++b)
        if (scene.bodies[b].name == pr.body) s.force_body = int(b);
  // Every particle must start inside the domain (wall layers included): one that does not
  // would be counted as lost at the first step.
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const auto& x = particles.position[i];
    for (int a = 0; a < 3; ++a) {
      if (s.dim == 2 && a == 1) continue;
      const double tol = 1e-6 * s.dp;
      if (x[a] < s.domain.min[a] - tol || x[a] > s.domain.max[a] + tol)
        throw SceneError(scene.file, 0, "domain",
                         std::string("a ") + (particles.code[i] == kFluid ? "fluid" : "wall") +
                             " particle starts outside the domain, at (" + std::to_string(x[0]) + ", " +
                             std::to_string(x[1]) + ", " + std::to_string(x[2]) + ") m; enlarge domain.min/max on " +
                             "xyz"[a] + " (wall layers sit up to (layers - 1/2) dp behind the wall surface)");
    }
  }
  for (int a = 0; a < 3; ++a) {
    if (!s.domain.periodic[a]) continue;
    const double len = s.domain.max[a] - s.domain.min[a];
    if (len < 3 * s.support)
      throw SceneError(scene.file, 0, "domain.periodic",
                       std::string("periodic axis ") + "xyz"[a] + " must be at least 3 kernel supports (" +
                           std::to_string(3 * s.support) + " m) long; it is " + std::to_string(len) + " m");
  }
  return s;
}

void compress_hydrostatic(const SolverSetup& s, const ParticleSet& particles, std::vector<Vec3d>& position,
                          std::vector<double>& fluid_density) {
  position = particles.position;
  fluid_density.assign(particles.size(), 0.0);
  const double g = std::sqrt(s.gravity[0] * s.gravity[0] + s.gravity[1] * s.gravity[1] + s.gravity[2] * s.gravity[2]);
  const double a = s.rho0 * g / s.b_eos;  // 1/m: p / B per metre of depth
  const double k = 1 - 1 / s.gamma;
  // rho0 / rho(s) = (1 + a (surface_z - s))^(-1/gamma); its integral from the cell bottom,
  // with expm1/log1p so that the small compression keeps its digits.
  auto lift = [&](double depth) { return a > 0 ? std::expm1(k * std::log1p(a * depth)) / (a * k) : depth; };
  auto rho_at = [&](double depth) { return s.rho0 * std::pow(1 + a * depth, 1 / s.gamma); };
  // Columns: fluid nodes with the same (x, y) to a hundredth of dp.
  std::map<std::pair<long long, long long>, double> bottom;
  auto key = [&](const Vec3d& x) {
    return std::make_pair(std::llround(x[0] / s.dp * 100), s.dim == 3 ? std::llround(x[1] / s.dp * 100) : 0LL);
  };
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (particles.code[i] != kFluid) continue;
    const auto [it, fresh] = bottom.try_emplace(key(particles.position[i]), particles.position[i][2]);
    if (!fresh) it->second = std::min(it->second, particles.position[i][2]);
  }
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (particles.code[i] != kFluid) continue;
    const double z = particles.position[i][2];
    const double zb = bottom.at(key(particles.position[i])) - 0.5 * s.dp;
    const double db = std::max(0.0, s.surface_z - zb), dz = std::max(0.0, s.surface_z - z);
    // z_b + integral = z - (the integral of 1 - rho0 / rho): exact when nothing compresses
    position[i][2] = z - ((db - dz) - (lift(db) - lift(dz)));
    fluid_density[i] = rho_at(dz);
  }
}

}  // namespace breach

namespace breach {

std::uint32_t neighbour_list_capacity(const SolverSetup& s) {
  if (s.list_capacity > 0) return (s.list_capacity + 7) / 8 * 8;  // whole blocks (neighbour_list.h)
  const double pi = 3.14159265358979323846;
  const double r = s.support * (1 + grid_skin(s, true)) / s.dp;
  const double full = s.dim == 3 ? 4.0 / 3.0 * pi * r * r * r : pi * r * r;
  const auto cap = static_cast<std::uint32_t>(std::ceil(1.4 * full / 32.0)) * 32u;
  return std::max<std::uint32_t>(cap, 32u);
}

std::size_t estimate_bytes_per_particle(const SolverSetup& s, bool list) {
  std::size_t b = 16 /*pos*/ + 16 /*vel_rho*/ + 4 /*id*/ + 16 /*ace_drho*/ + 4 /*pressure*/ + 4 /*viscous dt term*/ +
                  4 * 2 /*keys, order*/ + 16 + 4 /*permutation scratch*/ + 4 /*flags*/;
  b += s.integrator == IntegratorKind::verlet ? 16 : 32;
  if (s.viscosity == ViscosityKind::laminar_sps) b += 24;
  if (!s.ghost_offset.empty()) b += 16;  // mdbc / ghost: ghost-node offsets
  if (s.wall_shear) b += 4;              // the wall function's patch sums S_k
  // ghost: the no-slip velocities of the viscous terms (Engine::viscous_vel_)
  if ((make_boundary_module(s.boundary, s.boundary_options)->pair_rule().viscous_velocity_field &&
       s.viscosity != ViscosityKind::artificial) ||
      s.wall_viscous_rest)
    b += 16;
  if (s.force_body >= 0) b += 16;        // force probe accumulator
  if (s.wall_contact_distance > 0) {
    b += 4;                                                    // the wall-contact clamp's counter
    if (s.integrator == IntegratorKind::symplectic) b += 4;    // and each fluid particle's wall
  }
  if (s.shifting != ShiftingKind::none) b += 16;  // grad C and div r of the shifting pass
  if (s.compensated_positions) b += 16;  // the positions' rounding remainders
  if (s.non_newtonian) {
    b += 4;  // apparent viscosity (per particle, or the per-pair maximum with FDA)
    if (s.shear_rate == ShearRateKind::sph) {
      b += 4;  // shear rate, for output
      if (s.viscous_form == ViscousForm::constitutive) b += 24;  // stress tensor
    }
  }
  if (list) b += 4 * std::size_t(neighbour_list_capacity(s)) + 4;  // candidates, counts
  if (list && s.list_steps > 1) b += 16;  // the positions at the list's build (its drift check)
  {  // walls that list around themselves: a second list around their ghost nodes
     // (run.node_lists = "on"), or which ghost nodes see fluid (passes::NodeSeesFluid)
    const auto module = make_boundary_module(s.boundary, s.boundary_options);
    if (list && !s.ghost_offset.empty() && uses_ghost_offsets(module->prepare_kind()) && s.non_newtonian &&
        !module->pair_rule().wall_velocity_mirror)
      b += s.separate_node_lists ? 4 * std::size_t(neighbour_list_capacity(s)) + 4 : 4;
  }
  return b;
}

}  // namespace breach
