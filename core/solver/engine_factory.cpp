// Breach: choose the backend for a run.
#include <stdexcept>

#include "core/solver/engine_base.h"

namespace breach {

#if defined(BREACH_WITH_CUDA)
bool cuda_device_present();
#endif

bool cuda_available() {
#if defined(BREACH_WITH_CUDA)
  return cuda_device_present();
#else
  return false;
#endif
}

std::unique_ptr<EngineBase> make_engine(const std::string& backend, const SolverSetup& setup,
                                        const ParticleSet& particles) {
  if (backend == "cpu") return make_engine_cpu(setup, particles);
  if (backend == "cuda" || backend == "auto") {
#if defined(BREACH_WITH_CUDA)
    if (cuda_device_present()) return make_engine_cuda(setup, particles);
    if (backend == "cuda") throw std::runtime_error("backend 'cuda' requested but no CUDA device is present");
#else
    if (backend == "cuda")
      throw std::runtime_error("backend 'cuda' requested but this build has no CUDA backend (BREACH_CUDA=OFF)");
#endif
    return make_engine_cpu(setup, particles);
  }
  throw std::runtime_error("unknown backend '" + backend + "' (expected auto, cpu or cuda)");
}

}  // namespace breach
