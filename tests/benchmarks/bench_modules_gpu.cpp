// Google Benchmark cases of issue 6's cost point: one step of the DualSPHysics 3D dam break
// (cases/dambreak3d_dsph.toml, dp 11 mm, 107,930 particles) on the CUDA backend with each
// boundary module, timed as `breach bench` times it: 300 steps after 30 untimed ones, from rest
// (a fixed iteration count, so every module times the same stretch of the flow). Each step ends
// with the engine's one device-to-host read, so the wall time per iteration is the GPU's time
// per step. Skipped (an error row) without a CUDA device.
//   build-cuda/tests/benchmarks/breach_benchmarks --benchmark_filter=BM_DsphStepCuda
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "core/scene/geometry.h"
#include "core/scene/scene_reader.h"
#include "core/solver/engine_base.h"
#include "core/solver/setup.h"

namespace breach {
namespace {

void BM_DsphStepCuda(benchmark::State& state, std::string module) {
  if (!cuda_available()) {
    state.SkipWithError("no CUDA device");
    return;
  }
  const Scene scene = read_scene(std::string(BREACH_SOURCE_DIR) + "/cases/dambreak3d_dsph.toml",
                                 {"run.dp=0.011", "physics.boundary=" + module});
  const ParticleSet ps = build_particles(scene);
  const SolverSetup setup = make_setup(scene, ps);
  auto engine = make_engine("cuda", setup, ps);
  for (int k = 0; k < 30; ++k) engine->step();
  for (auto _ : state) engine->step();
  state.SetItemsProcessed(state.iterations() * int64_t(ps.size()));
  state.counters["particles"] = double(ps.size());
}
BENCHMARK_CAPTURE(BM_DsphStepCuda, dbc, std::string("dbc"))->Iterations(300)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_DsphStepCuda, mdbc, std::string("mdbc"))->Iterations(300)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_DsphStepCuda, ghost, std::string("ghost"))->Iterations(300)->UseRealTime()->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace breach
