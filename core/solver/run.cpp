#include "core/solver/run.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include <fmt/core.h>

#include "core/io/output.h"
#include "core/scene/geometry.h"
#include "core/solver/setup.h"

namespace breach {

namespace fs = std::filesystem;

namespace {

class Progress {
 public:
  // t_start, steps_start: where this run starts (a resumed run: its checkpoint), so that the
  // rate and the ETA count this run's steps and wall time only.
  Progress(double t_end, double interval, bool quiet, double t_start = 0, long steps_start = 0)
      : t_end_(t_end), interval_(interval), t_start_(t_start), steps_start_(steps_start), quiet_(quiet),
        tty_(isatty(STDERR_FILENO)) {}
  void update(double t, long steps, double wall, bool force = false) {
    if (quiet_) return;
    if (!force && wall - last_ < interval_) return;
    const double sps = wall > 0 ? (steps - steps_start_) / wall : 0;
    const double frac = std::min(1.0, t / t_end_);
    const double done = t_end_ > t_start_ ? std::min(1.0, (t - t_start_) / (t_end_ - t_start_)) : 1.0;
    const double eta = done > 0 ? wall * (1 - done) / done : 0;
    const std::string line = fmt::format("t = {:.4f} s  {:5.1f} %  step {}  {:.1f} steps/s  ETA {:.0f} s", t,
                                         100 * frac, steps, sps, eta);
    if (tty_) fmt::print(stderr, "\r{:<78}", line);
    else fmt::print(stderr, "{}\n", line);
    last_ = wall;
    printed_ = true;
  }
  void finish() {
    if (tty_ && printed_ && !quiet_) fmt::print(stderr, "\n");
  }

 private:
  double t_end_, interval_, t_start_;
  long steps_start_;
  bool quiet_, tty_;
  double last_ = -1e30;
  bool printed_ = false;
};

}  // namespace

SceneReport check_scene(const Scene& scene) {
  const ParticleSet ps = build_particles(scene);
  const SolverSetup s = make_setup(scene, ps);
  SceneReport r;
  r.n_fluid = ps.n_fluid;
  r.n_wall = ps.n_wall;
  r.n_body = ps.n_body;
  r.h = s.h;
  r.c0 = s.c0;
  r.dt_estimate = s.cfl * s.h / s.c0;
  if (s.non_newtonian) r.dt_estimate = std::min(r.dt_estimate, s.dt_viscous_rest);
  r.effects = s.active_effects();
  r.bytes_per_particle = estimate_bytes_per_particle(s, uses_neighbour_list(s, kCpuNeighbourListDefault));
  r.bytes_per_particle_gpu = estimate_bytes_per_particle(s, uses_neighbour_list(s, kCudaNeighbourListDefault));
  return r;
}

RunResult run_scene(const Scene& scene, const RunOptions& opt, const ObserverFactory& make_observers) {
  using clock = std::chrono::steady_clock;
  // Everything that can fail on bad input happens before the output directory exists.
  const ParticleSet ps = build_particles(scene);
  const SolverSetup setup = make_setup(scene, ps);
  const std::string backend = opt.backend.empty() ? scene.run.backend : opt.backend;

  const fs::path out(opt.out_dir);
  fs::create_directories(out);
  if (!opt.resume) {
    std::ofstream f(out / "scene.toml");
    f << "# Effective scene of this run (after --set overrides), read from " << scene.file << "\n"
      << scene.effective_toml << "\n";
  }
  auto engine = make_engine(backend, setup, ps);
  EngineState resumed;
  std::vector<double> snapshot_times;
  double resume_time = -1;
  if (opt.resume) {
    resumed = read_checkpoint((out / "checkpoint.h5").string(), snapshot_times);
    engine->restore_state(resumed);
    resume_time = resumed.time;
  }
  std::vector<std::unique_ptr<Observer>> observers;
  if (make_observers) observers = make_observers(scene, setup, opt.out_dir, resume_time);
  std::unique_ptr<SnapshotWriter> snaps;
  if (opt.write_snapshots && scene.output.snapshot_interval > 0)
    snaps = opt.resume ? std::make_unique<SnapshotWriter>((out / "snapshots").string(), snapshot_times, ps.size())
                       : std::make_unique<SnapshotWriter>((out / "snapshots").string());

  RunResult res;
  res.backend = engine->backend();
  res.device = engine->device_name();
  if (!opt.quiet) {
    fmt::print(stderr, "Breach {}: {} particles ({} fluid, {} wall, {} body) on {} ({})\n", BREACH_VERSION,
               ps.size(), ps.n_fluid, ps.n_wall, ps.n_body, res.backend, res.device);
    std::string eff;
    for (const auto& e : setup.active_effects()) eff += (eff.empty() ? "" : ", ") + e;
    fmt::print(stderr, "  dp = {} m, h = {:.5g} m, c0 = {:.4g} m/s, effects: {}\n", setup.dp, setup.h, setup.c0, eff);
    fmt::print(stderr, "  memory: {} bytes per particle on the {}\n", engine->bytes_per_particle(), res.backend);
    if (setup.non_newtonian) {
      const double dt_sound = setup.cfl * setup.h / setup.c0;
      fmt::print(stderr,
                 "  rheology: eta at rest {:.4g} Pa s -> viscous step limit {:.3g} s there, {:.3g} x the acoustic "
                 "step {:.3g} s{}\n",
                 setup.eta_rest, setup.dt_viscous_rest, setup.dt_viscous_rest / dt_sound, dt_sound,
                 setup.dt_viscous_rest < dt_sound
                     ? fmt::format(" (a fluid at rest costs up to {:.3g} x the steps; cap it with eta_max or a "
                                   "regularised law)", dt_sound / setup.dt_viscous_rest)
                     : std::string());
    }
  }

  const auto t0 = clock::now();
  auto wall = [&] { return std::chrono::duration<double>(clock::now() - t0).count(); };
  // A resumed run's rate counts the steps it takes itself (summary.json: steps_this_run).
  const long steps_start = engine->steps();
  Progress progress(setup.t_end, scene.output.progress_interval, opt.quiet, opt.resume ? resume_time : 0.0,
                    steps_start);
  const double eps = 1e-12;
  // Output schedules; a resumed run replays them to the same floating-point values.
  double next_probe = 0, next_snap = 0, next_ckpt = 0;
  const double ckpt_dt = scene.run.checkpoint_interval;
  auto advance = [&](double& next, double interval, double t) {
    while (next <= t + eps) next += interval;
  };
  if (opt.resume) {
    advance(next_probe, scene.output.probe_interval, resume_time);
    if (scene.output.snapshot_interval > 0) advance(next_snap, scene.output.snapshot_interval, resume_time);
    if (ckpt_dt > 0) advance(next_ckpt, ckpt_dt, resume_time);
  } else if (ckpt_dt > 0) {
    next_ckpt = ckpt_dt;
  }
  long clamped = 0, clamped_in_a_row = 0, viscous_steps = 0;
  double nu_max = 0;
  double last_snap = opt.resume && !snapshot_times.empty() ? snapshot_times.back() : -1;
  double last_observe = opt.resume ? resume_time : -1;
  HostSnapshot last_good;
  const std::int64_t out_allowed = std::int64_t(setup.max_out_fraction * double(ps.n_fluid));
  auto observe = [&](bool force) {
    if (force || engine->time() >= next_probe - eps) {
      for (auto& o : observers) o->observe(*engine);
      last_observe = engine->time();
      advance(next_probe, scene.output.probe_interval, engine->time());
      // Watchdog, at every observation: particles that left the domain.
      const std::int64_t out_now = engine->count_out();
      if (out_now > out_allowed)
        throw NumericalBlowUp(fmt::format(
            "watchdog: {} particles left the domain (more than {} = {} of the fluid) by step {}, t = {} s; "
            "probable cause: fluid escaping through a wall (too few layers, or a gap) or an open domain "
            "too small for the flow",
            out_now, out_allowed, setup.max_out_fraction, engine->steps(), engine->time()));
      last_good = engine->snapshot();
    }
    if (snaps && (force || engine->time() >= next_snap - eps)) {
      snaps->write(last_observe == engine->time() ? last_good : engine->snapshot());
      last_snap = engine->time();
      advance(next_snap, scene.output.snapshot_interval, engine->time());
    }
    if (ckpt_dt > 0 && engine->time() >= next_ckpt - eps) {
      write_checkpoint((out / "checkpoint.h5").string(), engine->save_state(),
                       snaps ? snaps->times() : std::vector<double>{});
      advance(next_ckpt, ckpt_dt, engine->time());
    }
  };
  try {
    if (!opt.resume) observe(true);
    while (engine->time() < setup.t_end - eps) {
      if (setup.max_steps && engine->steps() >= *setup.max_steps) break;
      const StepReport r = engine->step();
      if (r.dt_viscous) ++viscous_steps;
      nu_max = std::max(nu_max, r.nu_max);
      if (r.dt_clamped) {
        ++clamped;
        if (++clamped_in_a_row >= setup.dt_collapse_steps)
          throw NumericalBlowUp(fmt::format(
              "watchdog: the time step collapsed: {} consecutive steps at dt_min = {:.3g} s, up to step {}, t = {} s; "
              "probable cause: particles colliding at high speed or a viscosity too large for dt_min",
              clamped_in_a_row, setup.dt_min, engine->steps(), engine->time()));
      } else {
        clamped_in_a_row = 0;
      }
      observe(false);
      progress.update(engine->time(), engine->steps(), wall());
    }
    res.completed = true;
  } catch (const NumericalBlowUp& e) {
    res.error = e.what();
    fmt::print(stderr, "\nerror: {}\n", e.what());
    // Keep the last good state and the failed one, for ParaView and for a post-mortem.
    if (!last_good.position.empty()) SnapshotWriter((out / "last_good").string()).write(last_good);
    SnapshotWriter((out / "failed").string()).write(engine->snapshot());
    fmt::print(stderr, "wrote {} (t = {} s) and {}\n", (out / "last_good").string(), last_good.time,
               (out / "failed").string());
  }
  progress.update(engine->time(), engine->steps(), wall(), true);
  progress.finish();
  res.wall_seconds = wall();
  res.steps = engine->steps();
  res.time = engine->time();
  if (res.completed) {
    // The final state is always observed and written, whatever the intervals.
    if (last_observe < engine->time())
      for (auto& o : observers) o->observe(*engine);
    if (snaps && last_snap < engine->time()) snaps->write(engine->snapshot());
  }
  res.particles_out = engine->count_out();
  res.particle_steps_per_second =
      res.wall_seconds > 0 ? double(ps.size()) * double(res.steps - steps_start) / res.wall_seconds : 0;

  nlohmann::json j;
  j["breach_version"] = BREACH_VERSION;
  j["scene"] = scene.name;
  j["scene_file"] = scene.file;
  j["completed"] = res.completed;
  if (!res.completed) j["error"] = res.error;
  j["particles"] = {{"total", ps.size()}, {"fluid", ps.n_fluid}, {"wall", ps.n_wall}, {"body", ps.n_body},
                    {"out_of_domain", res.particles_out}};
  j["steps"] = res.steps;
  j["simulated_time_s"] = res.time;
  j["wall_seconds"] = res.wall_seconds;
  j["particle_steps_per_second"] = res.particle_steps_per_second;
  j["dt_clamped_steps"] = clamped;
  if (setup.non_newtonian) {
    // What the viscosity cost: the steps whose dt the viscous limit set, and the largest
    // apparent viscosity seen (Pa s, with rho0).
    j["rheology"] = {{"dt_viscous_steps", viscous_steps},
                     {"dt_viscous_fraction", res.steps ? double(viscous_steps) / double(res.steps) : 0.0},
                     {"eta_max_seen_pa_s", nu_max * setup.rho0},
                     {"eta_rest_pa_s", setup.eta_rest},
                     {"dt_viscous_at_rest_s", setup.dt_viscous_rest}};
    if (!opt.quiet)
      fmt::print(stderr, "  rheology: the viscous limit set dt in {} of {} steps ({:.1f} %); largest apparent "
                         "viscosity {:.4g} Pa s\n",
                 viscous_steps, res.steps, res.steps ? 100.0 * double(viscous_steps) / double(res.steps) : 0.0,
                 nu_max * setup.rho0);
  }
  if (opt.resume) {
    // steps and simulated_time_s are the whole run's; wall_seconds and particle_steps_per_second
    // are this run's, from its checkpoint.
    j["resumed_from_time_s"] = resume_time;
    j["resumed_from_step"] = steps_start;
    j["steps_this_run"] = res.steps - steps_start;
  }
  j["active_effects"] = setup.active_effects();
  j["bytes_per_particle"] = engine->bytes_per_particle();
  j["force_pass_lanes"] = engine->force_lanes();
  j["boundary_pass_lanes"] = engine->boundary_lanes();
  j["contact_pass_lanes"] = engine->contact_lanes();
  if (setup.step_overlap)
    j["step_overlap"] = {{"queued", engine->overlapped_steps()}, {"redone", engine->overlap_misses()}};
  if (engine->neighbour_list_on()) {
    // Particles beyond the list's capacity take the cell-grid query (correct but slower);
    // counted over the last step's list.
    const std::int64_t over = engine->list_overflows();
    const std::int64_t builds = engine->list_builds();
    j["neighbour_list"] = {{"on", true},
                           {"capacity", neighbour_list_capacity(setup)},
                           {"overflows_last_step", over},
                           {"skin", grid_skin(setup, true)},
                           {"max_steps_per_list", setup.list_steps},
                           {"builds", builds},
                           {"steps_per_build", builds > 0 ? double(engine->steps()) / double(builds) : 0.0}};
    if (over > 0 && !opt.quiet)
      fmt::print(stderr, "note: {} particles overflowed the neighbour list (capacity {}) in the last step\n", over,
                 neighbour_list_capacity(setup));
  } else {
    j["neighbour_list"] = {{"on", false}};
  }
  if (setup.wall_contact_distance > 0) {
    // The no-penetration clamp of mDBC and ghost walls: how often it moved a fluid particle
    // (0 in a flow the wall pressure holds off the wall; boundaries/contact/wall_contact.h).
    const std::int64_t nc = engine->wall_contacts();
    j["wall_contact"] = {{"distance_m", setup.wall_contact_distance}, {"contacts", nc}};
    if (nc > 0 && !opt.quiet)
      fmt::print(stderr, "note: the wall-contact clamp moved a fluid particle {} times (physics.wall_contact)\n", nc);
  }
  j["backend"] = res.backend;
  j["device"] = res.device;
  j["dp_m"] = setup.dp;
  j["h_m"] = setup.h;
  j["c0_m_per_s"] = setup.c0;
  std::vector<std::string> obs;
  for (auto& o : observers) obs.push_back(o->name());
  j["probes"] = obs;
  {
    std::ofstream f(fs::path(opt.out_dir) / "summary.json");
    f << j.dump(2) << "\n";
  }
  if (!opt.quiet) {
    if (opt.resume)  // the wall seconds and the rate are this run's, from its checkpoint
      fmt::print(stderr, "done: {} steps to {:.4g} s, resumed at {:.4g} s (step {}): this run's {} steps in {:.2f} s "
                 "wall, {:.4g} particle-steps/s, {} particles out\n", res.steps, res.time, resume_time, steps_start,
                 res.steps - steps_start, res.wall_seconds, res.particle_steps_per_second, res.particles_out);
    else
      fmt::print(stderr, "done: {} steps, {:.4g} s simulated in {:.2f} s wall, {:.4g} particle-steps/s, {} particles out\n",
                 res.steps, res.time, res.wall_seconds, res.particle_steps_per_second, res.particles_out);
    if (res.particles_out > 0)
      fmt::print(stderr, "warning: {} particles left the domain (counted in summary.json)\n", res.particles_out);
  }
  return res;
}

}  // namespace breach
