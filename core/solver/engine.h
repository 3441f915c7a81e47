// Breach: the step engine, written once for every backend (DESIGN.md "A step, as data
// flows"). Exec is CpuExec (OpenMP) or CudaExec (kernels, CUB); every loop body below is a
// BREACH_HD functor that both launchers run unchanged. Include only from engine_cpu.cpp and
// engine_cuda.cu, which instantiate it.
//
// Public member functions only: nvcc's extended lambdas may not live in private members.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <string>
#include <vector>

#include "core/exec/buffer.h"
#include "core/kernels/cubic_spline.h"
#include "core/kernels/wendland_c2.h"
#include "core/neighbours/cell_grid.h"
#include "core/neighbours/cell_list.h"
#include "core/neighbours/neighbour_list.h"
#include "core/solver/setup.h"
#include "core/physics/eos_tait.h"
#include "core/physics/interaction.h"
#include "core/solver/engine_base.h"
#include "core/time/integrators.h"
#include "boundaries/contact/wall_contact.h"
#include "boundaries/ghost/ghost_pass.h"
#include "boundaries/mdbc/mdbc_pass.h"
#include "boundaries/wall_shear/wall_shear.h"

namespace breach {

namespace passes {

// The five maxima behind the time-step limits and the watchdog, in one reduction
// (Exec::max_reduce): |a|^2 of fluid particles (NaN if anything of the particle is NaN),
// |v|^2 of fluid particles, the viscous-dt term, |rho / rho0 - 1| of fluid particles and the
// apparent kinematic viscosity (non-Newtonian only).
struct DtTerms {
  static constexpr int K = 5;
  const Real4* pos;
  const Real4* vel_rho;
  const Real4* ace_drho;
  const real* visc_dt;
  const real* nu;  // null for a Newtonian fluid
  real inv_rho0;
  BREACH_HD void operator()(int i, real* out) const {
    const bool fluid = is_fluid(code_of(pos[i]));
    const Real4 a = ace_drho[i];
    const Real4 v = vel_rho[i];
    // A NaN anywhere (also in a boundary density) must reach the watchdog.
    const bool bad = !(a.x == a.x && a.y == a.y && a.z == a.z && a.w == a.w && v.w == v.w);
    out[0] = bad ? a.x + a.y + a.z + a.w + v.w : (fluid ? a.x * a.x + a.y * a.y + a.z * a.z : real(0));
    out[1] = fluid ? v.x * v.x + v.y * v.y + v.z * v.z : real(0);
    out[2] = visc_dt[i];
    out[3] = fluid ? fabsf(v.w * inv_rho0 - real(1)) : real(0);
    out[4] = nu ? nu[i] : real(0);
  }
};

// A per-particle update that also yields the maxima of the force pass before it (Terms, e.g.
// DtTerms), in one kernel (Exec::max_reduce): the update of particle i reads and writes only
// particle i's fields, and Terms(i) reads only particle i's, before the update changes them, so
// the maxima and the update are those of a reduction followed by the update. It spares the
// Symplectic step two launches and two reads of every particle (session 22:
// tests/benchmarks/README.md).
template <class Terms, class Update>
struct TermsThenUpdate {
  static constexpr int K = Terms::K;
  Terms terms;
  Update update;
  BREACH_HD void operator()(int i, real* out) const {
    terms(i, out);
    update(i);
  }
};

// TermsThenUpdate with maxima of the particle after its update too (After, e.g. DriftTerms,
// which reads only particle i's fields): K = Terms::K + After::K values in one reduction.
template <class Terms, class Update, class After>
struct TermsUpdateTerms {
  static constexpr int K = Terms::K + After::K;
  Terms terms;
  Update update;
  After after;
  BREACH_HD void operator()(int i, real* out) const {
    terms(i, out);
    update(i);
    after(i, out + Terms::K);
  }
};

// How far the particles may have strayed from where the neighbour list was built
// (neighbour_list.h, its drift check), in one reduction after a step: the largest
// |x - x_build|^2 (minimum image on periodic axes; 3e38 for a particle whose code changed
// since, one that left the domain) and the largest |v|^2 of fluid particles, whose next
// predictor moves them by dt/2 v. Rounded as written (norm2_rn, core/exec/hd.h): the
// Symplectic corrector's kernel takes the same maxima (SolverSetup::fused_passes).
struct DriftTerms {
  static constexpr int K = 2;
  GridView g;
  const Real4* pos;
  const Real4* pos_build;
  const Real4* vel_rho;
  BREACH_HD void operator()(int i, real* out) const {
    const Real4 p = pos[i], b = pos_build[i];
    Vec3 d = make_vec3(p.x - b.x, p.y - b.y, p.z - b.z);
    if (g.periodic_x | g.periodic_y | g.periodic_z) d = wrap_separation(g, d);
    const real d2 = norm2_rn(d);
    out[0] = code_of(p) != code_of(b) ? real(3.0e38) : (d2 == d2 ? d2 : real(3.0e38));
    const Real4 v = vel_rho[i];
    out[1] = is_fluid(code_of(p)) ? norm2_rn(xyz(v)) : real(0);
  }
};

struct CountOut {
  const Real4* pos;
  std::int32_t* flag;
  BREACH_HD void operator()(int i) const { flag[i] = code_of(pos[i]) == kOut ? 1 : 0; }
};

// The volume probe's flag (Engine::count_fluid): 1 for a fluid particle inside the half-open
// box lo <= x < hi (each axis), 0 otherwise. Half-open, so that boxes sharing a face count a
// particle on it once.
struct FluidInBox {
  const Real4* pos;
  Vec3 lo, hi;
  std::int32_t* flag;
  BREACH_HD void operator()(int i) const {
    const Real4 p = pos[i];
    flag[i] = is_fluid(code_of(p)) && p.x >= lo.x && p.x < hi.x && p.y >= lo.y && p.y < hi.y && p.z >= lo.z &&
                      p.z < hi.z
                  ? 1
                  : 0;
  }
};

// Initial density: hydrostatic fluid (rho0 (1 + rho0 g (z_s - z)/B)^(1/gamma)); boundary
// particles that touch fluid get the same profile (floored at rho0) so that DBC walls start
// in balance with the column instead of being compressed in the first steps.
struct InitialDensityPass {
  GridView g;
  const Real4* pos;
  Real4* vel_rho;
  TaitEos eos;
  real surface_z, rho0_g;  // rho0 |g|
  int hydrostatic;
  int keep_fluid;  // the fluid's densities came with its positions (compress_hydrostatic)
  BREACH_HD real profile(real z) const {
    if (!hydrostatic || z >= surface_z) return eos.rho0;
    return eos.density(eos.p_back + rho0_g * (surface_z - z));  // gauge + background
  }
  BREACH_HD void operator()(int i) const {
    const Real4 p = pos[i];
    const code_t c = code_of(p);
    Real4 v = vel_rho[i];
    if (is_fluid(c)) {
      if (!keep_fluid) v.w = profile(p.z);
    } else if (c != kOut) {
      bool touches_fluid = false;
      for_each_neighbour_in(g, NeighbourPart::fluid, pos, xyz(p), [&](int, Vec3, real) { touches_fluid = true; });
      v.w = touches_fluid ? rmax(profile(p.z), eos.rho0) : eos.rho0;
    }
    vel_rho[i] = v;
  }
};

// The tip probe's term (Engine::tip, validation/probes.h), for Exec::max_reduce: for a fluid
// particle inside the box [lo, hi] with at least min_neighbours other fluid particles within
// sqrt(radius2), 1 + its distance from `start` along `axis` in direction `dir`; 0 otherwise.
// The maximum over the particles is then the tip (0: there is none).
struct TipTerm {
  static constexpr int K = 1;
  GridView g;
  const Real4* pos;
  Vec3 lo, hi;
  real start;
  int axis;
  real dir;
  real radius2;
  int min_neighbours;
  BREACH_HD void operator()(int i, real* v) const {
    v[0] = 0;
    const Real4 p = pos[i];
    if (!is_fluid(code_of(p))) return;
    const Vec3 x = xyz(p);
    if (x.x < lo.x || x.x > hi.x || x.y < lo.y || x.y > hi.y || x.z < lo.z || x.z > hi.z) return;
    int count = 0;
    // The direct walk: max_reduce's blocks are not the neighbour batch's 128 threads.
    for_each_neighbour_direct(g, NeighbourPart::fluid, pos, x, [&](int j, Vec3, real r2) {
      if (j != i && r2 < radius2) ++count;
    }, Lanes{});
    if (count < min_neighbours) return;
    const real c = axis == 0 ? x.x : axis == 1 ? x.y : x.z;
    v[0] = real(1) + dir * (c - start);
  }
};

template <class Kernel>
struct SamplePass {
  GridView g;
  Kernel kernel;
  TaitEos eos;
  real mass_fluid;
  const Real4* pos;
  const Real4* vel_rho;
  const Real4* points;
  Real4* out;  // x: kernel sum, y: Shepard-interpolated pressure
  BREACH_HD void operator()(int k) const {
    real ksum = 0, psum = 0;
    for_each_neighbour_in(g, NeighbourPart::fluid, pos, xyz(points[k]), [&](int j, Vec3, real r2) {
      const real rho = vel_rho[j].w;
      const real vw = mass_fluid / rho * kernel.w(sqrtf(r2));
      ksum += vw;
      psum += vw * eos.pressure(rho);
    });
    out[k] = Real4{ksum, ksum > 0 ? psum / ksum : real(0), 0, 0};
  }
};

}  // namespace passes

template <class Exec>
class Engine;
namespace passes {
template <class Exec, class Kernel>
struct SpsPassLauncher;
template <class Exec, class Kernel>
struct StrainRateLauncher;
}

template <class Exec>
class Engine final : public EngineBase {
 public:
  using ForceFn = void (*)(Engine&);

  Engine(const SolverSetup& s, const ParticleSet& ps) : s_(s), n_(ps.size()) {
    use_list_ = uses_neighbour_list(s_, Exec::neighbour_list_default);
    force_lanes_ = breach::force_lanes(s_.cuda_lanes, std::int64_t(ps.n_fluid), Exec::resident_threads());
    n_boundary_ = std::int64_t(ps.n_wall + ps.n_body);
    boundary_lanes_ =
        breach::force_lanes(s_.cuda_boundary_lanes > 0 ? s_.cuda_boundary_lanes : s_.cuda_lanes,
                            std::int64_t(ps.n_wall + ps.n_body), Exec::resident_threads(), 3);
    // The clamp's walkers are fluid particles, as the force pass's (auto: the same lanes).
    contact_lanes_ = breach::force_lanes(s_.cuda_contact_lanes > 0 ? s_.cuda_contact_lanes : s_.cuda_lanes,
                                         std::int64_t(ps.n_fluid), Exec::resident_threads());
    cells_.reset(s_.domain, s_.support, n_, s_.cell_reach > 0 ? s_.cell_reach : Exec::cell_reach,
                 grid_skin(s_, use_list_), s_.cell_cull);
    if (use_list_) {
      list_capacity_ = neighbour_list_capacity(s_);
      nl_index_.resize(std::size_t(list_capacity_) * n_);
      nl_count_.resize(n_);
      if (s_.list_steps > 1) pos_build_.resize(n_);
    }
    limits_.resize(kLimitSlots);
    std::vector<Real4> pos(n_), vr(n_, Real4{0, 0, 0, real(s.rho0)});
    std::vector<std::uint32_t> id(n_);
    // The scene's positions, or (hydrostatic-compressed start) a compressed copy of them.
    std::vector<Vec3d> compressed;
    const std::vector<Vec3d>* position = &ps.position;
    if (s_.initial_density == InitialDensity::hydrostatic_compressed) {
      std::vector<double> rho;
      compress_hydrostatic(s_, ps, compressed, rho);
      position = &compressed;
      for (std::size_t i = 0; i < n_; ++i)
        if (rho[i] > 0) vr[i].w = real(rho[i]);
    }
    for (std::size_t i = 0; i < n_; ++i) {
      const auto& x = (*position)[i];
      pos[i] = Real4{real(x[0]), real(x[1]), real(x[2]), code_as_real(ps.code[i])};
      id[i] = static_cast<std::uint32_t>(i);
    }
    pos_.upload(pos);
    vel_rho_.upload(vr);
    id_.upload(id);
    ace_drho_.resize(n_);
    press_.resize(n_);
    visc_dt_.resize(n_);
    tmp4_.resize(n_);
    tmp_u32_.resize(n_);
    flags_.resize(n_);
    if (s_.integrator == IntegratorKind::verlet) vel_rho_prev_.resize(n_);
    else {
      pos0_.resize(n_);
      vel_rho0_.resize(n_);
    }
    if (s_.viscosity == ViscosityKind::laminar_sps) sps_.resize(n_);
    // Non-Newtonian: the apparent viscosity per particle (SPH route) or per-particle maximum
    // over pairs (FDA route), the shear rate for output, and the stress of the constitutive
    // form. A Newtonian scene allocates none of them.
    if (s_.non_newtonian) {
      nu_.resize(n_);
      if (s_.shear_rate == ShearRateKind::sph) {
        rate_.resize(n_);
        if (s_.viscous_form == ViscousForm::constitutive) sps_.resize(n_);
      }
    }
    if (s_.force_body >= 0) body_force_.resize(n_);
    if (s_.wall_shear) wall_share_.resize(n_);  // S_k of the wall function's patches (wall_shear.h)
    if (s_.shifting != ShiftingKind::none) shift_.resize(n_);  // grad C, div r (core/physics/shifting.h)
    if (s_.compensated_positions) {  // the positions' rounding remainders (integrators.h)
      pos_carry_.resize(n_);
      Exec::fill_bytes(pos_carry_.data(), 0, pos_carry_.bytes());
    }
    boundary_ = make_boundary_module(s_.boundary, s_.boundary_options);
    // The ghost offsets: the mDBC and ghost modules' nodes, and the wall depths of the distance
    // mirror (physics.wall_mirror = "distance", DBC walls with a non-Newtonian fluid).
    if (uses_ghost_offsets(boundary_->prepare_kind()) || s_.wall_mirror_distance || s_.wall_shear) {
      std::vector<Real4> g(n_, Real4{0, 0, 0, 0});
      for (std::size_t i = 0; i < n_ && i < s_.ghost_offset.size(); ++i)
        g[i] = Real4{s_.ghost_offset[i][0], s_.ghost_offset[i][1], s_.ghost_offset[i][2], s_.ghost_offset[i][3]};
      ghost_.upload(g);
      ghost_by_id_ = std::move(g);  // for restore_state, which brings its own particle order
      s_.ghost_offset.clear();
      // The convex edges the ghost offsets' w points into (the wall-contact clamp's; clamp.h).
      if (s_.wall_contact_distance > 0 && !s_.convex_edges.empty()) {
        std::vector<Real4> e;
        for (const auto& a : s_.convex_edges) e.push_back(Real4{a[0], a[1], a[2], a[3]});
        contact_edges_.upload(e);
      }
    }
    // The module's no-slip velocities for the viscous terms (Marrone ghosts, mDBC
    // no-slip-viscous), when one reads
    // them; rewritten by the module's pass before every use, so never sorted or saved.
    if (boundary_->pair_rule().viscous_velocity_field && s_.viscosity != ViscosityKind::artificial)
      viscous_vel_.resize(n_);
    // physics.wall_viscous_velocity = "rest" (DualSPHysics' NN fork): the same field, zero for
    // good, which the viscous terms mirror in place of the walls' velocities (a mirrored
    // wall's module writes no viscous field, so nothing overwrites it).
    if (s_.wall_viscous_rest) {
      viscous_vel_.resize(n_);
      Exec::fill_bytes(viscous_vel_.data(), 0, viscous_vel_.bytes());
    }
    // The wall-contact clamp's counter (boundaries/contact/wall_contact.h), when it is on.
    if (s_.wall_contact_distance > 0) {
      contact_count_.resize(n_);
      Exec::fill_bytes(contact_count_.data(), 0, contact_count_.bytes());
      // Symplectic: the wall each fluid particle clamps against, found by the corrector's force
      // pass (InteractionParams::contact_wall) and read by the corrector in the same step, so
      // never sorted or saved.
      if (s_.integrator == IntegratorKind::symplectic) contact_wall_.resize(n_);
    }
    select_force();
    sort_particles();
    initial_density();
    if (s_.integrator == IntegratorKind::verlet) vel_rho_prev_.copy_from(vel_rho_);
    // First step (Symplectic uses it before any force is known): the acoustic limit and the
    // viscous one (laminar nu, or the law's viscosity at rest, its largest for every law here).
    double dt0 = s_.cfl * s_.h / s_.c0;
    if (s_.viscosity != ViscosityKind::artificial && s_.nu > 0)
      dt0 = std::min(dt0, s_.cfl * s_.h * s_.h / (s_.viscous_dt_relaxation * s_.nu));
    if (s_.non_newtonian) dt0 = std::min(dt0, s_.dt_viscous_rest);
    dt_next_ = s_.dt_fixed ? *s_.dt_fixed : dt0;
  }

  // --- EngineBase ---------------------------------------------------------------------
  double time() const override { return t_; }
  long steps() const override { return step_; }
  std::size_t size() const override { return n_; }
  std::string backend() const override { return Exec::name; }
  std::string device_name() const override { return Exec::device_name(); }

  std::size_t bytes_per_particle() const override {
    std::size_t b = pos_.bytes() + vel_rho_.bytes() + id_.bytes() + ace_drho_.bytes() + press_.bytes() + visc_dt_.bytes() +
                    nl_index_.bytes() + nl_count_.bytes() + cells_.bytes() + tmp4_.bytes() +
                    tmp_u32_.bytes() + flags_.bytes() + vel_rho_prev_.bytes() + pos0_.bytes() +
                    vel_rho0_.bytes() + sps_.bytes() + nu_.bytes() + rate_.bytes() + ghost_.bytes() +
                    viscous_vel_.bytes() + body_force_.bytes() + contact_count_.bytes() + contact_wall_.bytes() + wall_share_.bytes() + shift_.bytes() + pos_carry_.bytes() + pos_build_.bytes() + node_fluid_.bytes() +
                    node_index_.bytes() + node_count_.bytes();
    return n_ ? b / n_ : 0;
  }

  StepReport step() override {
    StepReport r;
    if (!list_still_valid_) sort_particles();
    real m[kLimitSlots];
    if (s_.integrator == IntegratorKind::verlet) {
      force_(*this);
      Exec::fill_bytes(limits_.data(), 0, limits_.bytes());
      dt_terms(0);
      Exec::to_host(m, limits_.data(), sizeof(m));  // the step's one device-to-host read
      const double limit = dt_from(m, r);
      const double dt = s_.dt_fixed ? *s_.dt_fixed : limit;
      ++verlet_counter_;
      // The leapfrog v(n+1) = v(n-1) + 2 dt a(n) is unstable for a diffusion term at any dt
      // (it amplifies the two-level mode), so a step whose dt the viscous limit sets is an
      // Euler step: a gel block held by its yield stress blew up otherwise (tests/stability,
      // RheologyStability). DualSPHysics' Verlet has no such switch.
      const bool euler = verlet_counter_ >= s_.verlet_steps || r.dt_viscous;
      if (euler) verlet_counter_ = 0;
      VerletUpdate u{coefficients(dt), euler, real(s_.verlet_filter), pos_.data(), vel_rho_.data(), vel_rho_prev_.data(),
                     ace_drho_.data(), shift_out(), shift_params(), carry()};
      Exec::for_each(n_, u);
      press_valid_ = false;  // VerletUpdate writes densities without their pressures
      wall_contact(u.c);
      if (drift_terms())  // Verlet's dt came before its update: a second, small read
        Exec::to_host(m + kDriftSlot, limits_.data() + kDriftSlot, passes::DriftTerms::K * sizeof(real));
      r.dt = dt;
    } else {
      // dt was fixed by the last step, so the whole step is queued without a host read; the
      // limits of both force passes come back in one read at its end, where the watchdog
      // looks at them (a NaN of the first pass is still there after the corrector).
      const double dt = dt_next_;
      const StepCoefficients c = coefficients(dt);
      // The first force pass at x^n; the last step may have queued it already
      // (run.step_overlap, below). Nothing in it writes the limits buffer.
      if (!force_queued_) {
        shift_pass_ = false;  // shifting is taken at n + 1/2 and applied by the corrector only
        force_(*this);
      }
      force_queued_ = false;
      Exec::fill_bytes(limits_.data(), 0, limits_.bytes());
      SymplecticPredictor pre{c, pos0_.data(), vel_rho0_.data(), ace_drho_.data(), pos_.data(), vel_rho_.data(), carry()};
      pre.press = fused_press();
      pre.eos = eos_();
      if (boundary_->options().update_predictor_only) {
        pre.keep_boundary = true;
        pre.keep_nodes = boundary_->prepare_kind() == BoundaryPrepareKind::ghost_nodes ? ghost_.data() : nullptr;
      }
      using PredictorAndTerms = passes::TermsThenUpdate<passes::DtTerms, SymplecticPredictor>;
      Exec::template max_reduce<PredictorAndTerms::K>(n_, PredictorAndTerms{dt_terms_of(), pre}, limits_.data());
      shift_pass_ = true;
      corrector_pass_ = true;
      force_(*this);
      corrector_pass_ = false;
      using CorrectorAndTerms = passes::TermsThenUpdate<passes::DtTerms, SymplecticCorrector>;
      SymplecticCorrector cor{c, pos0_.data(), vel_rho0_.data(), ace_drho_.data(), pos_.data(), vel_rho_.data(),
                              shift_out(), shift_params(), carry()};
      cor.press = fused_press();
      cor.eos = eos_();
      if (contact_wall_.size()) {  // the clamp, against the walls the corrector's force pass found
        cor.contact_wall = contact_wall_.data();
        cor.contact_ghost = ghost_.data();
        cor.contact_edges = contact_edges_.size() ? contact_edges_.data() : nullptr;
        cor.contact_s_min = real(s_.wall_contact_distance);
        cor.contact_depth_max = real(s_.dp);
        cor.contact_count = contact_count_.data();
      }
      if (drift_in_corrector()) {  // the drift maxima land in kDriftSlot, right after the corrector's
        static_assert(kDriftSlot == 2 * passes::DtTerms::K);
        using CorrectorAndDrift = passes::TermsUpdateTerms<passes::DtTerms, SymplecticCorrector, passes::DriftTerms>;
        Exec::template max_reduce<CorrectorAndDrift::K>(n_, CorrectorAndDrift{dt_terms_of(), cor, drift_terms_of()},
                                                        limits_.data() + passes::DtTerms::K);
      } else {
        Exec::template max_reduce<CorrectorAndTerms::K>(n_, CorrectorAndTerms{dt_terms_of(), cor},
                                                        limits_.data() + passes::DtTerms::K);
        drift_terms();
      }
      host_read_.start(m, limits_.data(), sizeof(m));  // the step's one device-to-host read
      r.dt = dt;
      t_ += r.dt;
      // run.step_overlap: the next step's first force pass needs x^(n+1) and t^(n+1), not the
      // limits, so it is queued before the host waits for them, and the device has work while
      // the read comes back. It serves the next step only if the list does (checked below,
      // after the read, by the same test as always); otherwise the next step sorts and runs
      // it again. It is queued only where the list is likely to serve: the drift measured at
      // the last read, plus two steps' reach, within the allowance.
      if (s_.step_overlap && overlap_pays() && list_likely_serves_two_steps()) {
        // The module's pass it runs (mDBC, ghost walls) derives every value it writes from the
        // fluid at x^(n+1) alone, and the sort's pass rewrites them all: a voided pass leaves
        // nothing to undo (boundary_values_at_state).
        shift_pass_ = false;
        force_(*this);
        force_queued_ = true;
        ++overlapped_steps_;
      }
      host_read_.wait();
      const double limit = std::min(dt_from(m, r), dt_from(m + passes::DtTerms::K, r));
      dt_next_ = s_.dt_fixed ? *s_.dt_fixed : limit;
    }
    if (s_.integrator == IntegratorKind::verlet) t_ += r.dt;
    ++step_;
    // Verlet's next dt comes from its next force pass: this one's, with room to grow.
    list_still_valid_ = list_serves_next_step(m, s_.integrator == IntegratorKind::verlet ? 1.5 * r.dt : dt_next_);
    if (!list_still_valid_ && force_queued_) {  // the queued pass used a list that does not serve: the sort redoes it
      force_queued_ = false;
      ++overlap_misses_;
    }
    r.time = t_;
    r.step = step_;
    return r;
  }

  EngineState save_state() override {
    boundary_values_at_state();
    Exec::synchronize();
    // The step after a checkpoint rebuilds the list, as a run resumed from it does (restore
    // sorts): so a resumed run continues bit for bit (tests/cli/kill_and_resume.sh).
    list_still_valid_ = false;
    EngineState st;
    st.time = t_;
    st.dt_next = dt_next_;
    st.step = step_;
    st.verlet_counter = verlet_counter_;
    st.position = pos_.download();
    st.velocity_density = vel_rho_.download();
    if (vel_rho_prev_.size()) st.velocity_density_prev = vel_rho_prev_.download();
    if (pos_carry_.size()) st.position_carry = pos_carry_.download();
    st.id = id_.download();
    return st;
  }

  void restore_state(const EngineState& st) override {
    if (st.position.size() != n_ || st.velocity_density.size() != n_ || st.id.size() != n_ ||
        (vel_rho_prev_.size() && st.velocity_density_prev.size() != n_))
      throw std::runtime_error("checkpoint does not match the scene: " + std::to_string(st.position.size()) +
                               " particles saved, " + std::to_string(n_) + " in the scene (or integrator changed)");
    t_ = st.time;
    dt_next_ = st.dt_next;
    step_ = st.step;
    verlet_counter_ = st.verlet_counter;
    pos_.upload(st.position);
    vel_rho_.upload(st.velocity_density);
    press_valid_ = false;
    if (vel_rho_prev_.size()) vel_rho_prev_.upload(st.velocity_density_prev);
    if (pos_carry_.size()) {  // a checkpoint without remainders (plain, or older) starts from 0
      if (st.position_carry.size() == n_) pos_carry_.upload(st.position_carry);
      else Exec::fill_bytes(pos_carry_.data(), 0, pos_carry_.bytes());
    }
    id_.upload(st.id);
    if (ghost_.size()) {  // the ghost offsets follow the restored particle order
      std::vector<Real4> g(n_);
      for (std::size_t k = 0; k < n_; ++k) g[k] = ghost_by_id_[st.id[k]];
      ghost_.upload(g);
    }
    // The cell list is rebuilt by the next step's sort; sample() before it needs it now.
    sort_particles();
  }

  double tip(const Vec3d& start, const Vec3d& end, double radius, int min_neighbours) override {
    if (radius > 2 * s_.h)
      throw std::invalid_argument("tip probe: its neighbour radius " + std::to_string(radius) +
                                  " m exceeds the kernel support 2h = " + std::to_string(2 * s_.h) + " m");
    passes::TipTerm t{grid(), pos_.data(), {}, {}, 0, 0, 1, real(radius * radius), min_neighbours};
    for (int a = 1; a < 3; ++a)
      if (std::fabs(end[a] - start[a]) > std::fabs(end[t.axis] - start[t.axis])) t.axis = a;
    t.dir = end[t.axis] > start[t.axis] ? real(1) : real(-1);
    t.start = real(start[t.axis]);
    t.lo = Vec3{real(std::min(start[0], end[0])), real(std::min(start[1], end[1])), real(std::min(start[2], end[2]))};
    t.hi = Vec3{real(std::max(start[0], end[0])), real(std::max(start[1], end[1])), real(std::max(start[2], end[2]))};
    Buffer<Exec, real> out(1);
    Exec::fill_bytes(out.data(), 0, out.bytes());
    Exec::template max_reduce<1>(n_, t, out.data());
    const real m = out.download()[0];
    return m > 0 ? start[t.axis] + double(t.dir) * (double(m) - 1.0) : start[t.axis];
  }
  HostSnapshot snapshot() override {
    // mDBC's and the ghosts' boundary values at the current positions (the integrators carry
    // a boundary particle's state from the start of the step, and the boundary pass of the
    // next force pass overwrites it before anything reads it, so this changes no result).
    if (boundary_->prepare_kind() != BoundaryPrepareKind::none) {
      if (s_.kernel == KernelKind::wendland) boundary_pass(wendland());
      else boundary_pass(cubic());
    }
    Exec::synchronize();
    const auto pos = pos_.download();
    const auto vr = vel_rho_.download();
    const auto id = id_.download();
    HostSnapshot h;
    h.time = t_;
    h.step = step_;
    h.position.resize(n_);
    h.velocity_density.resize(n_);
    h.pressure.resize(n_);
    h.code.resize(n_);
    const TaitEos eos = eos_();
    std::vector<real> nu, rate;
    if (s_.non_newtonian && s_.shear_rate == ShearRateKind::sph) {
      nu = nu_.download();
      rate = rate_.download();
      h.viscosity.resize(n_);
      h.shear_rate.resize(n_);
    }
    for (std::size_t k = 0; k < n_; ++k) {
      const std::uint32_t i = id[k];
      if (!nu.empty()) {
        h.viscosity[i] = nu[k] * vr[k].w;
        h.shear_rate[i] = rate[k];
      }
      h.position[i] = pos[k];
      h.velocity_density[i] = vr[k];
      h.code[i] = code_of(pos[k]);
      h.pressure[i] = eos.pressure(vr[k].w);
    }
    return h;
  }

  std::vector<Sample> sample(const std::vector<Vec3d>& points) override {
    std::vector<Sample> out(points.size());
    if (points.empty()) return out;
    std::vector<Real4> hp(points.size());
    for (std::size_t k = 0; k < points.size(); ++k)
      hp[k] = Real4{real(points[k][0]), real(points[k][1]), real(points[k][2]), 0};
    Buffer<Exec, Real4> dp, dout(points.size());
    dp.upload(hp);
    if (s_.kernel == KernelKind::wendland)
      Exec::for_each(points.size(), passes::SamplePass<WendlandC2>{grid(), wendland(), eos_(), real(s_.mass_fluid),
                                                                   pos_.data(), vel_rho_.data(), dp.data(), dout.data()});
    else
      Exec::for_each(points.size(), passes::SamplePass<CubicSpline>{grid(), cubic(), eos_(), real(s_.mass_fluid),
                                                                    pos_.data(), vel_rho_.data(), dp.data(), dout.data()});
    const auto h = dout.download();
    for (std::size_t k = 0; k < points.size(); ++k) out[k] = Sample{h[k].x, h[k].y};
    return out;
  }

  // Force of the fluid on the force probe's body (N; N/m in 2D), from the last force pass:
  // minus the sum over fluid particles of m_i times their acceleration from the body's
  // particles (pressure and viscous terms; gravity acts on the fluid, not here).
  Vec3d body_force() override {
    if (!body_force_.size()) return Vec3d{0, 0, 0};
    const auto f = body_force_.download();
    double s[3] = {0, 0, 0};
    for (const auto& a : f) {
      s[0] += a.x;
      s[1] += a.y;
      s[2] += a.z;
    }
    const double m = s_.mass_fluid;
    return Vec3d{-m * s[0], -m * s[1], -m * s[2]};
  }

  std::int64_t count_out() override {
    Exec::for_each(n_, passes::CountOut{pos_.data(), flags_.data()});
    return Exec::reduce_sum(flags_.data(), n_, reduce_scratch_);
  }

  std::int64_t count_fluid(const Vec3d& a, const Vec3d& b) override {
    // The bounds as the smallest reals at or above them, so that the test on the positions
    // (reals) is the test lo <= x < hi in double; in 2D y is not tested.
    auto up = [](double v) {
      real r = real(v);
      if (double(r) < v) r = std::nextafter(r, std::numeric_limits<real>::infinity());
      return r;
    };
    Vec3 lo{up(std::min(a[0], b[0])), up(std::min(a[1], b[1])), up(std::min(a[2], b[2]))};
    Vec3 hi{up(std::max(a[0], b[0])), up(std::max(a[1], b[1])), up(std::max(a[2], b[2]))};
    if (s_.dim == 2) lo.y = -std::numeric_limits<real>::infinity(), hi.y = std::numeric_limits<real>::infinity();
    Exec::for_each(n_, passes::FluidInBox{pos_.data(), lo, hi, flags_.data()});
    return Exec::reduce_sum(flags_.data(), n_, reduce_scratch_);
  }

  // --- building blocks (public for nvcc's extended-lambda rules; not part of the API) --
  TaitEos eos_() const { return TaitEos::make(s_.rho0, s_.c0, s_.gamma, s_.background_pressure); }
  WendlandC2 wendland() const { return WendlandC2::make(s_.h, s_.dim); }
  CubicSpline cubic() const { return CubicSpline::make(s_.h, s_.dim, s_.dp); }

  GridView grid() const { return cells_.view(); }

  // Particle shifting (core/physics/shifting.h): the force pass's grad C / div r buffer, or
  // null when shifting is off; and its parameters for the integrator.
  Real4* shift_out() { return shift_.size() ? shift_.data() : nullptr; }
  // The positions' rounding remainders (run.position_update), or null.
  Real4* carry() { return pos_carry_.size() ? pos_carry_.data() : nullptr; }
  ShiftParams shift_params() const {
    ShiftParams p;
    p.coef_h = real(s_.shifting_coefficient * s_.h);
    p.tfs = real(s_.shifting_free_surface);
    p.dim = real(s_.dim);
    p.max_step = real(0.1 * s_.dp);
    return p;
  }

  // Neighbour search: key by cell, stable sort, permute the fields, cell ranges.
  void sort_particles() {
    force_queued_ = false;  // a pass queued on the old order is void
    press_valid_ = false;   // the pressures are not permuted: the next force pass computes them
    cells_.sort(pos_.data(), n_);
    cells_.permute(pos_, tmp4_);
    cells_.permute(vel_rho_, tmp4_);
    if (vel_rho_prev_.size()) cells_.permute(vel_rho_prev_, tmp4_);
    if (ghost_.size()) cells_.permute(ghost_, tmp4_);
    if (pos_carry_.size()) cells_.permute(pos_carry_, tmp4_);
    cells_.permute(id_, tmp_u32_);
    if (use_list_) {
      GridView g = grid();
      const double r = s_.support * (1 + grid_skin(s_, true));
      g.support2 = real(r * r);
      // Wall particles pair with wall particles only in the strain-rate pass of a fluid
      // whose walls carry the flow's velocity (interaction.h, StrainRatePass).
      const int boundary_pairs = s_.non_newtonian && !boundary_->pair_rule().wall_velocity_mirror;
      // Node lists (neighbour_list.h): the module's pass walks the list from each wall
      // particle's ghost node, where no pass walks from the wall particle itself.
      list_at_nodes_ = uses_ghost_offsets(boundary_->prepare_kind()) && !boundary_pairs && ghost_.size();
      Exec::for_each(n_, passes::BuildNeighbourList{g, pos_.data(), nl_index_.data(), nl_count_.data(),
                                                    std::uint32_t(n_), list_capacity_, boundary_pairs,
                                                    list_at_nodes_ ? ghost_.data() : nullptr});
      list_boundary_pairs_ = boundary_pairs;
      // Walls that list around themselves (the strain-rate pass walks from them): with
      // run.node_lists = "on" a second list, of the fluid around each ghost node, serves the
      // module's pass as the node lists above do (the same candidates in the same order as the
      // cell grid's walk from the node); with "off", which ghost nodes see fluid (NodeSeesFluid),
      // and the pass walks the cell grid from the others. At 300 k (the Carbopol gate) the
      // grid walk took 104 us per pass (H100, session 24).
      const bool walls_list_themselves = uses_ghost_offsets(boundary_->prepare_kind()) && boundary_pairs && ghost_.size();
      separate_node_lists_ = walls_list_themselves && s_.separate_node_lists;
      node_flags_ = walls_list_themselves && !separate_node_lists_;
      if (separate_node_lists_) {
        if (node_count_.size() != n_) {
          node_index_.resize(std::size_t(list_capacity_) * n_);
          node_count_.resize(n_);
        }
        passes::BuildNeighbourList b{g, pos_.data(), node_index_.data(), node_count_.data(), std::uint32_t(n_),
                                     list_capacity_, 0, ghost_.data()};
        b.nodes_only = true;
        Exec::for_each(n_, b);
      }
      if (node_flags_) {
        if (node_fluid_.size() != n_) node_fluid_.resize(n_);
        Exec::for_each(n_, passes::NodeSeesFluid{g, pos_.data(), ghost_.data(), node_fluid_.data()});
      }
      ++list_builds_;
      list_age_ = 0;
      if (s_.list_steps > 1) pos_build_.copy_from(pos_);
    }
    list_still_valid_ = false;
  }

  // --- the list's reuse over several steps (run.neighbour_list_steps; neighbour_list.h) --
  // The largest displacement a particle may have before the list (radius r_l = 2h (1 + skin))
  // misses a pair: two particles that came within 2h moved together by at most r_l - 2h. The
  // cell grid under it (cells of r_l / reach) holds any particle within 2h of a query point
  // while it has moved less than r_l - 2h, so the module's and the probes' queries stay exact.
  double list_drift_allowance() const {
    const double r_list = s_.support * (1 + grid_skin(s_, true));
    return 0.5 * (r_list - s_.support);
  }
  // After a step: the reduction of DriftTerms into the limits buffer (read with the limits).
  passes::DriftTerms drift_terms_of() { return passes::DriftTerms{grid(), pos_.data(), pos_build_.data(), vel_rho_.data()}; }
  bool drift_terms() {
    if (!use_list_ || s_.list_steps <= 1) return false;
    Exec::template max_reduce<passes::DriftTerms::K>(n_, drift_terms_of(), limits_.data() + kDriftSlot);
    return true;
  }
  // Whether the Symplectic corrector's kernel takes the drift maxima (SolverSetup::fused_passes):
  // a list kept over steps. The wall-contact clamp, the last thing to move a particle in a
  // step, is part of that kernel (SymplecticCorrector::contact).
  bool drift_in_corrector() const {
    return s_.fused_passes && use_list_ && s_.list_steps > 1;
  }
  // Whether the next step may keep this list (and skip the sort): it has served fewer than
  // list_steps steps and no particle can move more than the allowance from its place at the
  // build before the next rebuild's chance. The next step's passes see x^n, the predictor's
  // x^n + dt/2 v^n and, in the wall-contact clamp, x^(n+1) = x^n + dt (v^n + v^(n+1)) / 2
  // (Verlet: x^n + dt v^n + dt^2/2 a^n), so the reach is the measured drift plus
  // dt (|v|max + dt (|a|max + |g|)) with this step's maxima, 10 % added for the next step's
  // change, or a moving body's step. m: the limits buffer of the step just taken (DtTerms of
  // its passes, then DriftTerms); dt: the next step's (a bound of it for Verlet).
  bool list_serves_next_step(const real* m, double dt) {
    if (!use_list_) return false;
    ++list_age_;
    if (list_age_ >= s_.list_steps) return false;
    if (!s_.list_drift_check) return true;
    const real* drift = m + kDriftSlot;
    const double a = std::sqrt(std::max(double(m[0]), double(m[passes::DtTerms::K])));
    const double g = std::sqrt(s_.gravity[0] * s_.gravity[0] + s_.gravity[1] * s_.gravity[1] +
                               s_.gravity[2] * s_.gravity[2]);
    double step = dt * (std::sqrt(double(drift[1])) + dt * (a + g));
    if (s_.motion.size() > 0) {
      const BodyKinematics k = s_.motion.over_step(t_, dt);
      for (int b = 0; b < k.n; ++b) step = std::max(step, double(std::sqrt(norm2(k.delta[b]))));
    }
    last_drift_ = std::sqrt(double(drift[0]));
    last_reach_ = 1.1 * step;
    return last_drift_ + last_reach_ <= list_drift_allowance();
  }
  // Whether run.step_overlap = "auto" goes on queueing: until more than one queued pass in 32
  // (after the first 32) has been redone, and from then on for the rest of the run. A redone
  // pass costs a module pass and a force pass (100-300 us on an H100 at 0.1-0.3 M particles),
  // the overlap saves 4-10 us a step, so it pays below a miss rate of about 3 %. The list's
  // drift test cannot foresee a jump in a body's imposed velocity, nor a push the step does
  // not integrate: in session 30 the wall-contact clamp's kicks at the 3D water gate's lower
  // edge (behind mDBC walls, dp = 10 mm) voided 54 of 353 queued passes, and the gate lost
  // 1.5 % with "on"; since session 31 the clamp measures the faces there and 4 of 353 are.
  bool overlap_pays() const {
    return !s_.step_overlap_adaptive || overlapped_steps_ < 32 || 32 * overlap_misses_ <= overlapped_steps_;
  }

  // The values of mDBC's and the ghost walls' particles that a state holds (save_state): those
  // the module's pass gives at the state's positions, the ones the next force pass sees. They
  // are derived from the fluid (the pass rewrites every one it owns before each use), so no
  // result depends on them; fixing them here makes a state the same with run.step_overlap and
  // without, where a queued pass has already computed them at x^(n+1) and the step's end
  // holds the integrator's. A module without a pass (DBC) has nothing to refresh.
  void boundary_values_at_state() {
    if (force_queued_ || boundary_->prepare_kind() == BoundaryPrepareKind::none) return;
    if (s_.kernel == KernelKind::wendland) boundary_pass(wendland());
    else boundary_pass(cubic());
  }
  // Whether, at the end of a step and before its limits are read, the list will likely serve
  // the next step: list_serves_next_step's test with the drift of the last read (0 after a
  // build) plus two steps' reach, this one's and the next. A guess only; the real test follows
  // the read.
  bool list_likely_serves_two_steps() const {
    if (!use_list_ || s_.list_steps <= 1) return false;
    if (list_age_ + 1 >= s_.list_steps) return false;
    if (!s_.list_drift_check) return true;
    const double drift = list_age_ == 0 ? 0.0 : last_drift_;
    return drift + 2 * last_reach_ <= list_drift_allowance();
  }

  // The step's neighbour list, or an empty view (every query through the cell grid).
  NeighbourListView neighbour_list() const {
    if (!use_list_) return NeighbourListView{};
    return NeighbourListView{nl_index_.data(), nl_count_.data(), std::uint32_t(n_), list_capacity_};
  }
  // The list for the module's pass from the ghost nodes, or an empty view (the cell grid).
  NeighbourListView node_list() const {
    if (separate_node_lists_) return NeighbourListView{node_index_.data(), node_count_.data(), std::uint32_t(n_), list_capacity_};
    return list_at_nodes_ ? neighbour_list() : NeighbourListView{};
  }
  // Particles whose candidates overflowed the list's capacity (they use the cell grid).
  bool neighbour_list_on() const override { return use_list_; }
  int force_lanes() const override { return force_lanes_; }
  int boundary_lanes() const override { return boundary_lanes_; }
  // The clamp's own pass's lanes; 0 where it has none (no clamp, or Symplectic, whose corrector
  // applies it: contact_wall_).
  int contact_lanes() const override { return contact_count_.size() && !contact_wall_.size() ? contact_lanes_ : 0; }
  std::int64_t overlapped_steps() const override { return overlapped_steps_; }
  std::int64_t overlap_misses() const override { return overlap_misses_; }
  std::int64_t list_overflows() override {
    if (!use_list_) return 0;
    std::int64_t k = 0;
    for (auto x : nl_count_.download()) k += x == kListOverflow;
    if (separate_node_lists_)
      for (auto x : node_count_.download()) k += x == kListOverflow;
    return k;
  }
  std::int64_t list_builds() const override { return use_list_ ? list_builds_ : 0; }

  // Pairs within the support 2h now that the current list lacks (brute force over all
  // pairs on the host: tests only). A fluid particle lists every neighbour; a wall particle
  // its fluid neighbours (and its wall neighbours with boundary pairs). Particles that
  // overflowed the list, and those that left the domain, are skipped.
  // With separate node lists (separate_node_lists_), those are checked too: each wall
  // particle with a ghost node must list the fluid around the node there.
  std::int64_t list_missing_pairs() override {
    if (!use_list_) return -1;
    const auto pos = pos_.download();
    std::int64_t missing = list_missing_pairs_in(pos, nl_index_.download(), nl_count_.download(),
                                                 list_at_nodes_ ? ghost_.download() : std::vector<Real4>(), false);
    if (separate_node_lists_)
      missing += list_missing_pairs_in(pos, node_index_.download(), node_count_.download(), ghost_.download(), true);
    return missing;
  }
  // One list's missing pairs; nodes_only: the separate node lists (entries of the nodes alone).
  std::int64_t list_missing_pairs_in(const std::vector<Real4>& pos, const std::vector<std::uint32_t>& idx,
                                     const std::vector<std::uint32_t>& cnt, const std::vector<Real4>& node,
                                     bool nodes_only) const {
    const GridView g = grid();
    std::int64_t missing = 0;
    std::vector<char> listed(n_, 0);
    for (std::size_t i = 0; i < n_; ++i) {
      const code_t ci = code_of(pos[i]);
      if (ci == kOut || cnt[i] == kListOverflow) continue;
      if (nodes_only && (is_fluid(ci) || !has_ghost_node(node[i]))) continue;
      const std::uint32_t n_fluid = cnt[i] & 0xFFFFu, n_total = cnt[i] >> 16;
      for (std::uint32_t k = 0; k < n_total; ++k) listed[idx[list_slot(std::uint32_t(i), k, n_)]] = k < n_fluid ? 1 : 2;
      // A wall particle with node lists: the fluid around its ghost node.
      const bool at_node = !node.empty() && !is_fluid(ci) && has_ghost_node(node[i]);
      const Vec3 x = at_node ? xyz(pos[i]) + xyz(node[i]) : xyz(pos[i]);
      for (std::size_t j = 0; j < n_; ++j) {
        const code_t cj = code_of(pos[j]);
        if (j == i || cj == kOut) continue;
        const bool fluid_j = is_fluid(cj);
        if (!fluid_j && (at_node || (!is_fluid(ci) && !list_boundary_pairs_))) continue;
        Vec3 d = make_vec3(x.x - pos[j].x, x.y - pos[j].y, x.z - pos[j].z);
        if (g.periodic_x | g.periodic_y | g.periodic_z) d = wrap_separation(g, d);
        const real r2 = norm2(d);
        if (r2 > g.support2 || r2 < real(1e-18)) continue;
        if (listed[j] != (fluid_j ? 1 : 2)) ++missing;
      }
      for (std::uint32_t k = 0; k < n_total; ++k) listed[idx[list_slot(std::uint32_t(i), k, n_)]] = 0;
    }
    return missing;
  }

  // Times the wall-contact clamp acted since this engine started (a resumed run counts from
  // the resume: the counter is not in checkpoints); 0 when the clamp is off.
  std::int64_t wall_contacts() override {
    if (!contact_count_.size()) return 0;
    return Exec::reduce_sum(contact_count_.data(), n_, reduce_scratch_);
  }
  // The no-penetration clamp after Verlet's position update (mDBC, ghost; physics.wall_contact),
  // as a pass of its own; the Symplectic corrector does it itself (contact_wall_).
  void wall_contact(const StepCoefficients& c) {
    if (!contact_count_.size()) return;
    const WallContactPass w{grid(), neighbour_list(), real(s_.wall_contact_distance), real(s_.dp), c.bodies, ghost_.data(),
                            contact_edges_.size() ? contact_edges_.data() : nullptr, pos_.data(), vel_rho_.data(),
                            vel_rho_prev_.size() ? vel_rho_prev_.data() : nullptr,
                            contact_count_.data()};
    Exec::for_each_lanes(n_, contact_lanes_, w);
  }

  void initial_density() {
    const double g = std::sqrt(s_.gravity[0] * s_.gravity[0] + s_.gravity[1] * s_.gravity[1] +
                               s_.gravity[2] * s_.gravity[2]);
    Exec::for_each(n_, passes::InitialDensityPass{grid(), pos_.data(), vel_rho_.data(), eos_(),
                                                  real(s_.surface_z), real(s_.rho0 * g),
                                                  s_.initial_density != InitialDensity::uniform,
                                                  s_.initial_density == InitialDensity::hydrostatic_compressed});
  }

  StepCoefficients coefficients(double dt) const {
    StepCoefficients c;
    c.dt = real(dt);
    c.gravity = Vec3{real(s_.gravity[0]), real(s_.gravity[1]), real(s_.gravity[2])};
    c.rho0 = real(s_.rho0);
    const auto& d = s_.domain;
    c.domain.lo = Vec3{real(d.min[0]), real(d.min[1]), real(d.min[2])};
    c.domain.hi = Vec3{real(d.max[0]), real(d.max[1]), real(d.max[2])};
    if (s_.dim == 2) c.domain.lo.y = c.domain.hi.y = 0;
    c.domain.period = cells_.geometry().period;
    c.domain.periodic_x = d.periodic[0];
    c.domain.periodic_y = d.periodic[1];
    c.domain.periodic_z = d.periodic[2];
    c.bodies = s_.motion.over_step(t_, dt);
    return c;
  }

  InteractionParams interaction_params() {
    InteractionParams p;
    p.grid = grid();
    p.nl = neighbour_list();
    p.eos = eos_();
    p.mass_fluid = real(s_.mass_fluid);
    p.mass_bound = real(s_.mass_bound);
    p.h = real(s_.h);
    p.eta2 = real(0.01 * s_.h * s_.h);
    p.alpha = real(s_.alpha);
    p.alpha_bound = real(s_.alpha_bound);
    p.cbar = real(s_.c0);
    p.nu = real(s_.nu);
    p.ddt_coef = real(s_.ddt_delta * 2 * s_.h * s_.c0);
    const double g = std::sqrt(s_.gravity[0] * s_.gravity[0] + s_.gravity[1] * s_.gravity[1] +
                               s_.gravity[2] * s_.gravity[2]);
    p.ddt_h = HydrostaticDensity::make(s_.rho0, s_.rho0 * g / s_.b_eos, s_.gamma);
    p.tensile_coef_pos = real(0.01);
    p.tensile_coef_neg = real(0.2);
    p.rule = boundary_->pair_rule();
    p.rule.wall_pressure_no_tension = !s_.wall_tension;
    p.law = s_.law;
    p.fda = s_.shear_rate == ShearRateKind::fda;
    p.fda_rate_dualsphysics = s_.fda_rate_dualsphysics ? 1 : 0;
    p.constitutive = s_.viscous_form == ViscousForm::constitutive;
    p.force_code = s_.force_body >= 0 ? code_t(kBodyBase + s_.force_body) : code_t(-2);
    p.viscous_velocity = viscous_vel_.size() ? viscous_vel_.data() : nullptr;
    p.shift_mode = int(s_.shifting);
    p.shift = shift_pass_ ? shift_out() : nullptr;
    p.viscous_moments = s_.viscous_moments ? 1 : 0;
    p.inv_dim = real(1.0 / s_.dim);
    p.wall_offset = s_.wall_mirror_distance ? ghost_.data() : nullptr;
    p.wall_d_min = real(0.5 * s_.dp);
    p.boundary_node = p.rule.continuity_only_without_node && ghost_.size() ? ghost_.data() : nullptr;
    return p;
  }

  template <class F>
  passes::OnBoundary<F> on_boundary(const F& f) const {
    const GridView g = grid();
    return passes::OnBoundary<F>{f, g.cell_start + g.n_cells, g.n_cells};
  }

  // The boundary module's device pass (one dispatch point, like the kernel's), before every
  // force pass; and before a snapshot (mDBC, Marrone ghosts: the boundary state is derived
  // from the fluid), so that the snapshot shows what the force pass sees.
  // The bodies' imposed velocities at t_ (no displacement), for the passes that read a wall's
  // velocity between steps.
  BodyKinematics bodies_now() const {
    BodyKinematics bk;
    bk.n = s_.motion.size();
    for (int b = 0; b < bk.n && b < kMaxBodies; ++b) {
      const Vec3d v = s_.motion.velocity(b, t_);
      bk.velocity[b] = Vec3{real(v[0]), real(v[1]), real(v[2])};
      bk.delta[b] = Vec3{0, 0, 0};
    }
    return bk;
  }

  // physics.wall_shear = "log-law" (boundaries/wall_shear/wall_shear.h): the wall function's
  // two passes, after the force pass, adding the wall shear to ace_drho (and to the force
  // probe's body_force).
  template <class Kernel>
  void wall_shear_pass(const Kernel& k, code_t force_code) {
    if (!(wall_share_full_ > 0)) wall_share_full_ = wall_shear_full_share(k, s_.dp, s_.dim);  // once: the lattice's
    const WallShearNodePass<Kernel> node{grid(), k, real(s_.mass_fluid), real(s_.dp), pos_.data(),
                                         vel_rho_.data(), ghost_.data(), wall_share_.data()};
    Exec::for_each_lanes(n_boundary_, 1, on_boundary(node));
    WallShearPass<Kernel> w{grid(), neighbour_list(), k, real(s_.dp), real(std::pow(s_.dp, s_.dim - 1)),
                            real(s_.wall_shear_nu), bodies_now(), pos_.data(), vel_rho_.data(), ghost_.data(),
                            wall_share_.data(), wall_share_full_, ace_drho_.data()};
    if (body_force_.size()) {
      w.force_code = force_code;
      w.body_force = body_force_.data();
    }
    Exec::for_each(n_, w);
  }

  template <class Kernel>
  void boundary_pass(const Kernel& k) {
    const BoundaryPrepareKind prep = boundary_->prepare_kind();
    if (prep != BoundaryPrepareKind::none) {
      const BodyKinematics bk = bodies_now();
      if (prep == BoundaryPrepareKind::ghost_nodes) {
        MdbcPass<Kernel> m{grid(), k, real(s_.mass_fluid), real(s_.rho0), s_.dim,
                           boundary_->options().slip, bk, pos_.data(), ghost_.data(),
                           vel_rho_.data(), module_viscous_vel(),
                           real(boundary_->options().condition_max)};
        m.press = fused_press();
        m.eos = eos_();
        m.nl = node_list();
        m.node_fluid = node_flags_ ? node_fluid_.data() : nullptr;
        Exec::for_each_lanes(n_boundary_, boundary_lanes_, on_boundary(m));
      } else {  // ghost_particles; wall accelerations 0: Breach's motions are piecewise-constant velocities
        GhostPass<Kernel> gp{grid(), k, eos_(), real(s_.mass_fluid), s_.dim,
                             Vec3{real(s_.gravity[0]), real(s_.gravity[1]), real(s_.gravity[2])},
                             bk, BodyAccelerations{}, pos_.data(), ghost_.data(), vel_rho_.data(),
                             module_viscous_vel(),
                             real(boundary_->options().condition_max),
                             boundary_->options().quadratic_noslip,
                             boundary_->options().inviscid_wall_velocity};
        gp.press = fused_press();
        gp.nl = node_list();
        gp.node_fluid = node_flags_ ? node_fluid_.data() : nullptr;
        Exec::for_each_lanes(n_boundary_, boundary_lanes_, on_boundary(gp));
      }
    }
  }

  template <class Kernel, ViscosityKind V, DensityDiffusionKind D, bool Extras,
            NonNewtonianRoute Route = NonNewtonianRoute::runtime>
  static void run_force(Engine& e) {
    e.boundary_->prepare(PrepareContext{Exec::name, e.n_, e.grid(), e.pos_.data(), e.vel_rho_.data(), e.t_});
    Kernel k;
    if constexpr (std::is_same_v<Kernel, WendlandC2>) k = e.wendland();
    else k = e.cubic();
    // physics.boundary_update = "predictor": the corrector's pass sees the boundary values the
    // predictor's pass computed from the fluid at t^n (SymplecticPredictor keeps them).
    if (!(e.corrector_pass_ && e.boundary_->options().update_predictor_only)) e.boundary_pass(k);
    if constexpr (V == ViscosityKind::laminar_sps) {
      // Smagorinsky constant Cs = 0.12, C_I = 0.0066, Delta = dp / sqrt(dim) (DualSPHysics'
      // dp_sps). DualSPHysics 5.4 also folds a factor 2/3 into (Cs Delta)^2; Breach keeps the
      // textbook nu_t = (Cs Delta)^2 |S| (Dalrymple & Rogers 2006).
      const double delta = e.s_.dp / std::sqrt(double(e.s_.dim));
      passes::SpsPassLauncher<Exec, Kernel>::run(e, k, real(0.12 * 0.12 * delta * delta),
                                                 real(2.0 / 3.0 * 0.0066 * delta * delta));
    }
    if constexpr (V == ViscosityKind::non_newtonian) {
      if (e.s_.shear_rate == ShearRateKind::sph)
        passes::StrainRateLauncher<Exec, Kernel>::run(e, k);
    }
    // Every density written since the last PressurePass came with its pressure (fused_press):
    // after the first force pass of a run, a sort or a Verlet step, this pass only.
    if (!e.press_valid_) {
      Exec::for_each(e.n_, PressurePass{e.eos_(), e.vel_rho_.data(), e.press_.data()});
      e.press_valid_ = e.s_.fused_passes;
    }
    ForcePass<Kernel, V, D, Extras, Route> f{e.interaction_params(), k, e.pos_.data(), e.vel_rho_.data(), e.press_.data(), e.sps_.data(),
                              e.nu_.data(), e.ace_drho_.data(), e.visc_dt_.data(), e.nu_.data(),
                              e.body_force_.data()};
    if (e.corrector_pass_ && e.contact_wall_.size()) {  // the clamp's walls, for SymplecticCorrector
      f.p.contact_ghost = e.ghost_.data();
      f.p.contact_wall = e.contact_wall_.data();
    }
    if constexpr (!Extras) {  // select_force's promise: none of the sums the lean pass drops is asked for
      if (f.p.shift || f.p.force_code != code_t(-2) || f.p.viscous_moments)
        throw std::logic_error("ForcePass without extras was picked for a scene that needs them");
    }
    if constexpr (Route == NonNewtonianRoute::sph_morris) {  // pick_extras' promise
      if (f.p.fda || f.p.constitutive)
        throw std::logic_error("the SPH-rate Morris force pass was picked for a scene with another route");
    }
    Exec::for_each_lanes(e.n_, e.force_lanes_, f);
    if (e.s_.wall_shear) e.wall_shear_pass(k, f.p.force_code);
  }

  // Whether the force pass must carry shifting's sums, the force probe or the viscous
  // moments (ForcePass's `Extras`); the lean pass otherwise.
  bool force_extras() const {
    return s_.shifting != ShiftingKind::none || s_.force_body >= 0 || s_.viscous_moments;
  }
  template <class Kernel, ViscosityKind V, DensityDiffusionKind D>
  ForceFn pick_extras() {
    if (force_extras()) return &run_force<Kernel, V, D, true>;
    // The lean non-Newtonian pass of the default pair (SPH rate, Morris form) compiles without
    // the other routes (NonNewtonianRoute, interaction.h): fewer registers, more blocks per SM.
    if constexpr (V == ViscosityKind::non_newtonian) {
      if (!s_.generic_force_route && s_.shear_rate == ShearRateKind::sph && s_.viscous_form == ViscousForm::morris)
        return &run_force<Kernel, V, D, false, NonNewtonianRoute::sph_morris>;
    }
    return &run_force<Kernel, V, D, false>;
  }
  template <class Kernel, ViscosityKind V>
  ForceFn pick_ddt() {
    switch (s_.density_diffusion) {
      case DensityDiffusionKind::none: return pick_extras<Kernel, V, DensityDiffusionKind::none>();
      case DensityDiffusionKind::molteni: return pick_extras<Kernel, V, DensityDiffusionKind::molteni>();
      case DensityDiffusionKind::fourtakas: return pick_extras<Kernel, V, DensityDiffusionKind::fourtakas>();
      case DensityDiffusionKind::fourtakas_full:
        return pick_extras<Kernel, V, DensityDiffusionKind::fourtakas_full>();
    }
    return nullptr;
  }
  template <class Kernel>
  ForceFn pick_visc() {
    switch (s_.viscosity) {
      case ViscosityKind::artificial: return pick_ddt<Kernel, ViscosityKind::artificial>();
      case ViscosityKind::laminar: return pick_ddt<Kernel, ViscosityKind::laminar>();
      case ViscosityKind::laminar_sps: return pick_ddt<Kernel, ViscosityKind::laminar_sps>();
      case ViscosityKind::non_newtonian: return pick_ddt<Kernel, ViscosityKind::non_newtonian>();
    }
    return nullptr;
  }
  // The one dispatch point from scene names to a compiled configuration.
  void select_force() {
    force_ = s_.kernel == KernelKind::wendland ? pick_visc<WendlandC2>() : pick_visc<CubicSpline>();
  }

  // The maxima of this force pass into limits slot `slot` (0: first pass, 1: second).
  // (The Symplectic step folds them into its updates: TermsThenUpdate.)
  passes::DtTerms dt_terms_of() {
    return passes::DtTerms{pos_.data(), vel_rho_.data(), ace_drho_.data(), visc_dt_.data(),
                           s_.non_newtonian ? nu_.data() : nullptr, real(1.0 / s_.rho0)};
  }
  void dt_terms(int slot) {
    Exec::template max_reduce<passes::DtTerms::K>(n_, dt_terms_of(), limits_.data() + slot * passes::DtTerms::K);
  }

  // Next dt from one force pass's maxima m (DtTerms): CFL * min(sqrt(h/|a|max),
  // h/(max(c0,10 vmax) + h visc_max), h^2/(lambda nu)); PHYSICS.md section 5. Stops with a
  // diagnostic on NaN or a density outside the band.
  double dt_from(const real* m, StepReport& r) {
    const double a2 = m[0], v2 = m[1], vm = m[2], dev = m[3], nu_max = m[4];
    if (!(a2 == a2) || !(v2 == v2) || !(vm == vm) || !(nu_max == nu_max))
      blow_up("NaN in acceleration, velocity or density", [](const Real4& p, const Real4& v, const Real4& a) {
        (void)p;
        return !(a.x == a.x && a.y == a.y && a.z == a.z && a.w == a.w && v.w == v.w && v.x == v.x);
      }, "the time step was too large for the forces, or particles overlapped");
    if (dev > s_.density_band) {
      const double lo = s_.rho0 * (1 - s_.density_band), hi = s_.rho0 * (1 + s_.density_band);
      blow_up("fluid density left the band [" + std::to_string(lo) + ", " + std::to_string(hi) + "] kg/m^3",
              [lo, hi](const Real4& p, const Real4& v, const Real4&) {
                return is_fluid(code_of(p)) && (v.w < lo || v.w > hi);
              }, [this](real rho) -> std::string {
                if (rho > s_.rho0)
                  return "strong compression against a wall or a gap in the boundary (particles squeezed "
                         "through DBC layers); try a smaller CFL or more wall layers";
                const std::string what =
                    "fluid stretched in tension (a splash or jet pulled apart, or fluid pulled off a wall: "
                    "weakly compressible SPH's tensile instability); ";
                // The hint names what held such a run: the Koshizuka & Oka scene at dp = L/800 behind
                // DBC walls stopped here with plain Verlet and completed with the filter or with
                // Symplectic (validation/results/gpu-2026-12-25-s36/).
                if (s_.integrator == IntegratorKind::symplectic)
                  return what + "try density diffusion or a smaller CFL";
                if (s_.verlet_filter == 0)
                  return what + "plain Verlet is the more fragile integrator here: try physics.verlet_filter = 0.1 "
                                "(a Robert-Asselin filter), symplectic, density diffusion or a smaller CFL";
                return what + "Verlet is the more fragile integrator here, try symplectic, density diffusion or a "
                              "smaller CFL";
              });
    }
    const double amax = std::sqrt(std::max(a2, 1e-30));
    const double dt_f = std::sqrt(s_.h / amax);
    const double dt_cv = s_.h / (std::max(s_.c0, 10.0 * std::sqrt(v2)) + s_.h * std::max(vm, 0.0));
    double dt = std::min(dt_f, dt_cv);
    if (s_.viscosity != ViscosityKind::artificial && s_.nu > 0) {
      const double dt_nu = s_.h * s_.h / (s_.viscous_dt_relaxation * s_.nu);
      if (dt_nu < dt) {
        dt = dt_nu;
        r.dt_viscous = true;
      }
    }
    if (s_.non_newtonian) {
      // dt_nu = h^2 / (lambda nu_max) with the largest apparent viscosity of this pass
      // (per particle, or per pair with FDA): the cost of a stiff plug (PHYSICS.md 11, 7).
      r.nu_max = std::max(r.nu_max, nu_max);
      if (nu_max > 0) {
        const double dt_nu = s_.h * s_.h / (s_.viscous_dt_relaxation * nu_max);
        if (dt_nu < dt) {
          dt = dt_nu;
          r.dt_viscous = true;
        }
      }
    }
    dt *= s_.cfl;
    if (dt < s_.dt_min) {
      dt = s_.dt_min;
      r.dt_clamped = true;
    }
    return dt;
  }

  // Stops the run: names the first particle that `bad` selects (id, code, position,
  // density), the step and time, and the probable cause (a string, or a function of the
  // offending particle's density giving one).
  template <class Pred, class Cause>
  [[noreturn]] void blow_up(const std::string& what, Pred bad, const Cause& probable_cause) {
    Exec::synchronize();
    const auto pos = pos_.download();
    const auto vr = vel_rho_.download();
    const auto a = ace_drho_.download();
    const auto id = id_.download();
    std::ostringstream os;
    os << "watchdog: " << what << " at step " << step_ << ", t = " << t_ << " s";
    real rho_bad = real(s_.rho0);
    for (std::size_t k = 0; k < n_; ++k) {
      if (!bad(pos[k], vr[k], a[k])) continue;
      os << "; first offending particle id " << id[k] << " (code " << code_of(pos[k]) << ") at (" << pos[k].x
         << ", " << pos[k].y << ", " << pos[k].z << ") m, density " << vr[k].w << " kg/m^3";
      rho_bad = vr[k].w;
      break;
    }
    if constexpr (std::is_invocable_v<Cause, real>) os << "; probable cause: " << probable_cause(rho_bad);
    else os << "; probable cause: " << probable_cause;
    throw NumericalBlowUp(os.str());
  }

  // --- state --------------------------------------------------------------------------
  SolverSetup s_;
  std::size_t n_;
  CellList<Exec> cells_;
  double t_ = 0, dt_next_ = 0;
  long step_ = 0;
  int verlet_counter_ = 0;
  ForceFn force_ = nullptr;
  std::unique_ptr<BoundaryModule> boundary_;
  Buffer<Exec, Real4> pos_, vel_rho_, vel_rho_prev_, pos0_, vel_rho0_, ace_drho_, tmp4_, ghost_, body_force_;
  Buffer<Exec, Real4> contact_edges_;  // the convex edges of the walls (a few entries; clamp.h)
  Buffer<Exec, real> wall_share_;  // physics.wall_shear: each patch's S_k, rewritten by every force pass
  real wall_share_full_ = 0;       // and S_full (wall_shear_full_share), computed at the first pass
  Buffer<Exec, Real4> viscous_vel_;  // the boundary module's no-slip velocities (rule viscous_velocity_field)
  // The field the boundary module writes, or null: only a module whose rule says it has one
  // (with physics.wall_viscous_velocity = "rest" the field holds zeros the module must keep).
  Real4* module_viscous_vel() {
    return boundary_->pair_rule().viscous_velocity_field && viscous_vel_.size() ? viscous_vel_.data() : nullptr;
  }
  Buffer<Exec, real> press_, visc_dt_, nu_, rate_, limits_;
  Buffer<Exec, std::uint32_t> id_, tmp_u32_, nl_index_, nl_count_, node_fluid_;
  // The walls' second list, around their ghost nodes (separate_node_lists_; sort_particles).
  Buffer<Exec, std::uint32_t> node_index_, node_count_;
  bool use_list_ = false;
  // The list's reuse (list_serves_next_step): the next step keeps the list and the sort.
  bool list_still_valid_ = false;
  int list_boundary_pairs_ = 0;
  bool node_flags_ = false;       // node_fluid_ holds NodeSeesFluid's flags for the current list
  bool separate_node_lists_ = false;  // node_index_/node_count_ hold the lists around the ghost nodes
  bool list_at_nodes_ = false;    // wall particles with a ghost node list the fluid around it
  long list_age_ = 0;             // steps the current list has served
  std::int64_t list_builds_ = 0;  // sorts with a list build since the engine started
  Buffer<Exec, Real4> pos_build_;  // the positions at the build (list_steps > 1)
  // limits_: the two force passes' DtTerms, then DriftTerms.
  static constexpr int kDriftSlot = 2 * passes::DtTerms::K;
  static constexpr int kLimitSlots = kDriftSlot + passes::DriftTerms::K;
  int force_lanes_ = 1;  // threads per particle in the force pass (force_lanes, setup.h)
  std::int64_t n_boundary_ = 0;  // the scene's wall and body particles (OnBoundary's launch)
  int boundary_lanes_ = 1;  // and in the boundary module's pass (MdbcPass, GhostPass): walkers are wall particles
  int contact_lanes_ = 1;   // and in the wall-contact clamp (run.cuda_contact_lanes)
  // run.step_overlap (Engine::step): the next step's first force pass is queued before the read
  typename Exec::HostRead host_read_;
  bool force_queued_ = false;
  // press_ holds the EOS pressure of every particle's density (SolverSetup::fused_passes):
  // set by PressurePass, kept by every kernel given fused_press(), cleared by whatever writes
  // densities without their pressures (a sort, an upload, Verlet's update).
  bool press_valid_ = false;
  real* fused_press() { return s_.fused_passes ? press_.data() : nullptr; }
  double last_drift_ = 0, last_reach_ = 0;  // list_serves_next_step's last measure, m
  std::int64_t overlapped_steps_ = 0, overlap_misses_ = 0;
  bool shift_pass_ = true;  // the next force pass writes shift_ (Verlet: every pass)
  bool corrector_pass_ = false;  // the next force pass is the Symplectic corrector's
  Buffer<Exec, Real4> shift_, pos_carry_;
  std::uint32_t list_capacity_ = 0;
  Buffer<Exec, std::int32_t> flags_, contact_count_;
  Buffer<Exec, std::int32_t> contact_wall_;  // Symplectic with the clamp: the wall of each fluid particle (-1: none)
  Buffer<Exec, SymTensor> sps_;
  std::vector<Real4> ghost_by_id_;
  typename Exec::ReduceScratch reduce_scratch_;
};

namespace passes {
template <class Exec, class Kernel>
struct StrainRateLauncher {
  static void run(Engine<Exec>& e, const Kernel& k) {
    const bool cons = e.s_.viscous_form == ViscousForm::constitutive;
    StrainRatePass<Kernel> p{e.grid(), e.neighbour_list(), k, real(e.s_.mass_fluid), real(e.s_.mass_bound), e.s_.law,
                             e.boundary_->pair_rule().wall_velocity_mirror, cons, e.pos_.data(),
                             e.vel_rho_.data(), e.nu_.data(), e.rate_.data(), e.sps_.data(),
                             e.viscous_vel_.size() ? e.viscous_vel_.data() : nullptr};
    p.wall_offset = e.s_.wall_mirror_distance ? e.ghost_.data() : nullptr;
    p.wall_d_min = real(0.5 * e.s_.dp);
    p.moments = e.s_.viscous_moments ? 1 : 0;
    p.inv_dim = real(1.0 / e.s_.dim);
    Exec::for_each_lanes(e.n_, e.force_lanes_, p);
  }
};
template <class Exec, class Kernel>
struct SpsPassLauncher {
  static void run(Engine<Exec>& e, const Kernel& k, real smag, real blin) {
    SpsPass<Kernel> p{e.grid(), e.neighbour_list(), k, real(e.s_.mass_fluid), real(e.s_.mass_bound), smag, blin,
                      e.pos_.data(), e.vel_rho_.data(), e.sps_.data(),
                      e.viscous_vel_.size() ? e.viscous_vel_.data() : nullptr};
    Exec::for_each_lanes(e.n_, e.force_lanes_, p);
  }
};
}  // namespace passes

}  // namespace breach
