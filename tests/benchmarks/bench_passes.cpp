// Google Benchmark cases for the passes of a step, on the CPU backend (the CUDA figures come
// from `breach run` summaries on the GPU; see README.md). Particle counts scale with the
// argument; items processed = particles, so the report shows particles per second.
//   build/tests/benchmarks/breach_benchmarks --benchmark_filter=Neighbour
#include <benchmark/benchmark.h>

#include <random>

#include "core/exec/exec_cpu.h"
#include "core/neighbours/cell_list.h"
#include "core/scene/geometry.h"
#include "core/scene/scene_reader.h"
#include "core/solver/engine.h"
#include "core/solver/engine_base.h"
#include "core/solver/setup.h"

namespace breach {
namespace {

// A lattice block of fluid of n^3 particles at spacing dp, jittered, as a dam-break column.
std::vector<Real4> block(int n, double dp) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.05 * dp, 0.05 * dp);
  std::vector<Real4> p;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        p.push_back(Real4{real((i + 0.5) * dp + u(rng)), real((j + 0.5) * dp + u(rng)), real((k + 0.5) * dp + u(rng)),
                          code_as_real(kFluid)});
  return p;
}

struct CountNeighbours {
  GridView g;
  const Real4* pos;
  int* count;
  BREACH_HD void operator()(int i) const {
    int c = 0;
    for_each_neighbour(g, pos, xyz(pos[i]), [&](int, Vec3, real) { ++c; });
    count[i] = c;
  }
};

void BM_NeighbourSort(benchmark::State& state) {
  const int n = int(state.range(0));
  const double dp = 0.01, h = std::sqrt(3.0) * dp;
  DomainSpec d;
  d.min = {0, 0, 0};
  d.max = {n * dp, n * dp, n * dp};
  auto host = block(n, dp);
  Buffer<CpuExec, Real4> pos, tmp;
  pos.upload(host);
  CellList<CpuExec> cells(d, 2 * h, host.size());
  for (auto _ : state) {
    cells.sort(pos.data(), host.size());
    cells.permute(pos, tmp);
  }
  state.SetItemsProcessed(state.iterations() * int64_t(host.size()));
}
BENCHMARK(BM_NeighbourSort)->Arg(20)->Arg(40)->Arg(60)->Unit(benchmark::kMillisecond);

// Args: particles per edge, cells per support (reach 1: cells of 2h; 2: cells of h), cell
// culling (1) or the whole block (0, the default); the same neighbours either way.
void BM_NeighbourQuery(benchmark::State& state) {
  const int n = int(state.range(0));
  const int reach = int(state.range(1));
  const bool cull = state.range(2) != 0;
  const double dp = 0.01, h = std::sqrt(3.0) * dp;
  DomainSpec d;
  d.min = {0, 0, 0};
  d.max = {n * dp, n * dp, n * dp};
  auto host = block(n, dp);
  Buffer<CpuExec, Real4> pos, tmp;
  pos.upload(host);
  Buffer<CpuExec, int> count(host.size());
  CellList<CpuExec> cells(d, 2 * h, host.size(), reach, 0.0, cull);
  cells.sort(pos.data(), host.size());
  cells.permute(pos, tmp);
  for (auto _ : state) {
    CpuExec::for_each(host.size(), CountNeighbours{cells.view(), pos.data(), count.data()});
    benchmark::DoNotOptimize(count.data());
  }
  state.SetItemsProcessed(state.iterations() * int64_t(host.size()));
  state.counters["neighbours"] = double(count.download()[host.size() / 2]);
}
BENCHMARK(BM_NeighbourQuery)->ArgsProduct({{20, 40, 60}, {1, 2}, {1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NeighbourQuery)->ArgsProduct({{40, 60}, {1, 2}, {0}})->Unit(benchmark::kMillisecond);

// One full step (sort + interaction passes + update) of the 3D gate dam break, per
// configuration; the interaction pass dominates. Arg: dp in mm.
void BM_GateStep(benchmark::State& state, std::vector<std::string> sets) {
  sets.push_back("run.dp=" + std::to_string(state.range(0) / 1000.0));
  const Scene scene = read_scene(std::string(BREACH_SOURCE_DIR) + "/cases/gate3d_water.toml", sets);
  const ParticleSet ps = build_particles(scene);
  const SolverSetup setup = make_setup(scene, ps);
  auto engine = make_engine("cpu", setup, ps);
  for (auto _ : state) engine->step();
  state.SetItemsProcessed(state.iterations() * int64_t(ps.size()));
  state.counters["particles"] = double(ps.size());
}
BENCHMARK_CAPTURE(BM_GateStep, symplectic_artificial_fourtakas, std::vector<std::string>{})
    ->Arg(20)->Arg(12)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GateStep, verlet_artificial_noddt,
                  std::vector<std::string>{"physics.integrator=verlet", "physics.density_diffusion=none"})
    ->Arg(20)->Arg(12)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GateStep, symplectic_laminar_sps, std::vector<std::string>{"physics.viscosity=laminar+sps"})
    ->Arg(20)->Unit(benchmark::kMillisecond);

// The interaction (force) pass alone, on the sorted particles of the 3D gate scene at rest.
// Arg: dp in mm.
void BM_InteractionPass(benchmark::State& state, std::vector<std::string> sets) {
  sets.push_back("run.dp=" + std::to_string(state.range(0) / 1000.0));
  const Scene scene = read_scene(std::string(BREACH_SOURCE_DIR) + "/cases/gate3d_water.toml", sets);
  const ParticleSet ps = build_particles(scene);
  const SolverSetup setup = make_setup(scene, ps);
  Engine<CpuExec> engine(setup, ps);
  for (auto _ : state) engine.force_(engine);
  state.SetItemsProcessed(state.iterations() * int64_t(ps.size()));
  state.counters["particles"] = double(ps.size());
}
BENCHMARK_CAPTURE(BM_InteractionPass, wendland_artificial_fourtakas, std::vector<std::string>{})
    ->Arg(20)->Arg(12)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_InteractionPass, wendland_artificial_fourtakas_cull,
                  std::vector<std::string>{"run.cell_cull=on"})
    ->Arg(12)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_InteractionPass, wendland_artificial_noddt,
                  std::vector<std::string>{"physics.density_diffusion=none"})
    ->Arg(12)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_InteractionPass, cubic_laminar_molteni,
                  std::vector<std::string>{"physics.kernel=cubic", "physics.viscosity=laminar",
                                           "physics.density_diffusion=molteni"})
    ->Arg(12)->Unit(benchmark::kMillisecond);

// Sort plus neighbour-list build (the list the CUDA backend uses by default) against the
// sort alone. Arg: dp in mm; second arg: 1 list on, 0 off.
void BM_SortAndList(benchmark::State& state) {
  const Scene scene = read_scene(std::string(BREACH_SOURCE_DIR) + "/cases/gate3d_water.toml",
                                 {"run.dp=" + std::to_string(state.range(0) / 1000.0)});
  const ParticleSet ps = build_particles(scene);
  SolverSetup setup = make_setup(scene, ps);
  setup.neighbour_list = state.range(1) ? NeighbourListMode::on : NeighbourListMode::off;
  Engine<CpuExec> engine(setup, ps);
  for (auto _ : state) engine.sort_particles();
  state.SetItemsProcessed(state.iterations() * int64_t(ps.size()));
}
BENCHMARK(BM_SortAndList)->ArgsProduct({{12}, {0, 1}})->Unit(benchmark::kMillisecond);

// The force pass through the neighbour list (compare BM_InteractionPass, cell queries).
void BM_InteractionPassWithList(benchmark::State& state) {
  const Scene scene = read_scene(std::string(BREACH_SOURCE_DIR) + "/cases/gate3d_water.toml",
                                 {"run.dp=" + std::to_string(state.range(0) / 1000.0)});
  const ParticleSet ps = build_particles(scene);
  SolverSetup setup = make_setup(scene, ps);
  setup.neighbour_list = NeighbourListMode::on;
  Engine<CpuExec> engine(setup, ps);
  for (auto _ : state) engine.force_(engine);
  state.SetItemsProcessed(state.iterations() * int64_t(ps.size()));
}
BENCHMARK(BM_InteractionPassWithList)->Arg(12)->Unit(benchmark::kMillisecond);

// The non-Newtonian strain-rate pass (SPH velocity gradient, law evaluation) of the 3D
// Carbopol gate scene. Arg: dp in mm.
void BM_StrainRatePass(benchmark::State& state) {
  const Scene scene = read_scene(std::string(BREACH_SOURCE_DIR) + "/cases/gate3d_carbopol.toml",
                                 {"run.dp=" + std::to_string(state.range(0) / 1000.0)});
  const ParticleSet ps = build_particles(scene);
  Engine<CpuExec> engine(make_setup(scene, ps), ps);
  const WendlandC2 k = engine.wendland();
  for (auto _ : state) passes::StrainRateLauncher<CpuExec, WendlandC2>::run(engine, k);
  state.SetItemsProcessed(state.iterations() * int64_t(ps.size()));
}
BENCHMARK(BM_StrainRatePass)->Arg(12)->Unit(benchmark::kMillisecond);

// mDBC's prepare pass (corrected interpolation at every wetted wall particle's ghost node)
// on the 3D gate scene. Items = all particles, as for the other passes.
void BM_MdbcPrepare(benchmark::State& state) {
  const Scene scene = read_scene(std::string(BREACH_SOURCE_DIR) + "/cases/gate3d_water.toml",
                                 {"run.dp=" + std::to_string(state.range(0) / 1000.0), "physics.boundary=mdbc"});
  const ParticleSet ps = build_particles(scene);
  Engine<CpuExec> engine(make_setup(scene, ps), ps);
  BodyKinematics bk;
  bk.n = 0;
  for (auto _ : state)
    CpuExec::for_each(ps.size(), MdbcPass<WendlandC2>{engine.grid(), engine.wendland(), real(engine.s_.mass_fluid),
                                                      real(engine.s_.rho0), 3, 1, bk, engine.pos_.data(),
                                                      engine.ghost_.data(), engine.vel_rho_.data()});
  state.SetItemsProcessed(state.iterations() * int64_t(ps.size()));
}
BENCHMARK(BM_MdbcPrepare)->Arg(12)->Unit(benchmark::kMillisecond);

// Each boundary module's prepare step, as the engine runs it before every force pass
// (Engine::boundary_pass): nothing for DBC, the corrected interpolation at every wetted wall
// particle's ghost node for mDBC, the ghost particles' pressure, density and two velocity
// fields for Marrone ghosts, and the ghosts with the quadratic no-slip continuation (a five-
// field corrected system). The 3D gate scene with laminar viscosity (so that the no-slip
// field exists). Arg 0: dp in mm; arg 1: 0 dbc, 1 mdbc, 2 ghost, 3 ghost + quadratic no-slip.
void BM_BoundaryPrepare(benchmark::State& state) {
  static const char* const modules[] = {"dbc", "mdbc", "ghost", "ghost"};
  const int m = int(state.range(1));
  std::vector<std::string> sets = {"run.dp=" + std::to_string(state.range(0) / 1000.0),
                                   std::string("physics.boundary=") + modules[m], "physics.viscosity=laminar"};
  if (m == 3) sets.push_back("physics.noslip_extrapolation=quadratic");
  const Scene scene = read_scene(std::string(BREACH_SOURCE_DIR) + "/cases/gate3d_water.toml", sets);
  const ParticleSet ps = build_particles(scene);
  Engine<CpuExec> engine(make_setup(scene, ps), ps);
  const WendlandC2 k = engine.wendland();
  for (auto _ : state) engine.boundary_pass(k);
  state.SetLabel(m == 3 ? "ghost+quadratic" : modules[m]);
  state.SetItemsProcessed(state.iterations() * int64_t(ps.size()));
}
BENCHMARK(BM_BoundaryPrepare)->ArgsProduct({{12}, {0, 1, 2, 3}})->Unit(benchmark::kMillisecond);

// Integration: the Symplectic predictor (which keeps the state at n) and corrector over every
// particle.
void BM_SymplecticUpdate(benchmark::State& state) {
  const Scene scene = read_scene(std::string(BREACH_SOURCE_DIR) + "/cases/gate3d_water.toml",
                                 {"run.dp=" + std::to_string(state.range(0) / 1000.0)});
  const ParticleSet ps = build_particles(scene);
  Engine<CpuExec> engine(make_setup(scene, ps), ps);
  const StepCoefficients c = engine.coefficients(1e-5);
  for (auto _ : state) {
    CpuExec::for_each(ps.size(), SymplecticPredictor{c, engine.pos0_.data(), engine.vel_rho0_.data(),
                                                     engine.ace_drho_.data(), engine.pos_.data(),
                                                     engine.vel_rho_.data()});
    CpuExec::for_each(ps.size(), SymplecticCorrector{c, engine.pos0_.data(), engine.vel_rho0_.data(),
                                                     engine.ace_drho_.data(), engine.pos_.data(),
                                                     engine.vel_rho_.data()});
  }
  state.SetItemsProcessed(state.iterations() * int64_t(ps.size()));
}
BENCHMARK(BM_SymplecticUpdate)->Arg(12)->Unit(benchmark::kMillisecond);

// The tip probe (Engine::tip: a pass over every particle, a neighbour count for each fluid
// particle inside the box, one reduction) on the study scene at its start, with the box over
// the reservoir's lowest 5 cm and the channel. Arg: dp in mm. The counter tip_m is the
// reservoir's face, x = 0.30 m less about a spacing.
void BM_TipProbe(benchmark::State& state) {
  const Scene scene = read_scene(std::string(BREACH_SOURCE_DIR) + "/cases/gate3d_carbopol_study.toml",
                                 {"run.dp=" + std::to_string(state.range(0) / 1000.0)});
  const ParticleSet ps = build_particles(scene);
  Engine<CpuExec> engine(make_setup(scene, ps), ps);
  double tip = 0;
  for (auto _ : state) {
    tip = engine.tip({0.0, 0.0, 0.0}, {1.5, 0.3, 0.05}, 2 * scene.run.dp, 6);
    benchmark::DoNotOptimize(tip);
  }
  state.counters["tip_m"] = tip;
  state.SetItemsProcessed(state.iterations() * int64_t(ps.size()));
}
BENCHMARK(BM_TipProbe)->Arg(8)->Unit(benchmark::kMillisecond);

// The volume probe (Engine::count_fluid: a flag per particle and one sum) on the same scene
// and dp, with the study scene's box passed_gate (the channel downstream of the gate). The
// counter fluid_in_box is 0: at the start all the gel is behind the gate.
void BM_VolumeProbe(benchmark::State& state) {
  const Scene scene = read_scene(std::string(BREACH_SOURCE_DIR) + "/cases/gate3d_carbopol_study.toml",
                                 {"run.dp=" + std::to_string(state.range(0) / 1000.0)});
  const ParticleSet ps = build_particles(scene);
  Engine<CpuExec> engine(make_setup(scene, ps), ps);
  std::int64_t n = 0;
  for (auto _ : state) {
    n = engine.count_fluid({0.33, 0.0, 0.0}, {1.5, 0.3, 0.25});
    benchmark::DoNotOptimize(n);
  }
  state.counters["fluid_in_box"] = double(n);
  state.SetItemsProcessed(state.iterations() * int64_t(ps.size()));
}
BENCHMARK(BM_VolumeProbe)->Arg(8)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace breach
