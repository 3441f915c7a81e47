// Breach: the step engine instantiated for the CUDA backend: the same source as the CPU
// engine (engine.h), its loop bodies launched as kernels.
#include "core/exec/exec_cuda.cuh"
#include "core/solver/engine.h"

namespace breach {

static_assert(CudaExec::neighbour_list_default == kCudaNeighbourListDefault,
              "setup.h's kCudaNeighbourListDefault (what `breach check` reports) must match the CUDA backend");

template class Engine<CudaExec>;

std::unique_ptr<EngineBase> make_engine_cuda(const SolverSetup& setup, const ParticleSet& particles) {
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
