// Breach: the step engine instantiated for the CUDA backend: the same source as the CPU
// engine (engine.h), its loop bodies launched as kernels.
#include <cstdio>

#include "core/exec/exec_cuda.cuh"
#include "core/solver/engine.h"

namespace breach {

static_assert(CudaExec::neighbour_list_default == kCudaNeighbourListDefault,
              "setup.h's kCudaNeighbourListDefault (what `breach check` reports) must match the CUDA backend");

template class Engine<CudaExec>;

std::unique_ptr<EngineBase> make_engine_cuda(const SolverSetup& setup, const ParticleSet& particles) {
#if !defined(BREACH_CUDA_CELL_CULL)
  // Culling never changes which pairs are visited (cell_grid.h), so a scene that asks for it
  // runs unchanged with the whole block; say so, once per engine.
  if (setup.cell_cull)
    std::fprintf(stderr,
                 "note: run.cell_cull = \"on\" has no effect on the CUDA backend of this build (configure "
                 "with -DBREACH_CUDA_CELL_CULL=ON to compile it in); the results are the same\n");
#endif
  return std::make_unique<Engine<CudaExec>>(setup, particles);
}

bool cuda_device_present() {
  int n = 0;
  if (cudaGetDeviceCount(&n) != cudaSuccess) {
    cudaGetLastError();
    return false;
  }
  return n > 0;
}

}  // namespace breach
