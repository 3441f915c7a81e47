// Breach: the step engine instantiated for the CPU (OpenMP) backend.
#include "core/exec/exec_cpu.h"
#include "core/solver/engine.h"

namespace breach {

template class Engine<CpuExec>;

std::unique_ptr<EngineBase> make_engine_cpu(const SolverSetup& setup, const ParticleSet& particles) {
  return std::make_unique<Engine<CpuExec>>(setup, particles);
}

}  // namespace breach
