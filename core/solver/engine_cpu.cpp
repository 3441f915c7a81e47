// Breach: the step engine instantiated for the CPU (OpenMP) backend.
#include "core/exec/exec_cpu.h"
#include "core/solver/engine.h"

namespace breach {

static_assert(CpuExec::neighbour_list_default == kCpuNeighbourListDefault,
              "setup.h's kCpuNeighbourListDefault (what `breach check` reports) must match the CPU backend");

template class Engine<CpuExec>;

std::unique_ptr<EngineBase> make_engine_cpu(const SolverSetup& setup, const ParticleSet& particles) {
  return std::make_unique<Engine<CpuExec>>(setup, particles);
}

}  // namespace breach
