// Breach tests: particles handed to a pass the way the engine hands them, in cell order. The
// positions, velocity-densities and ghost offsets given are uploaded, sorted by cell (support
// `support`) and permuted together; a test then runs its pass over cells.view() and the buffers.
#pragma once

#include <vector>

#include "core/exec/buffer.h"
#include "core/exec/exec_cpu.h"
#include "core/neighbours/cell_list.h"
#include "core/scene/scene.h"

namespace breach::testing {

struct SortedParticles {
  Buffer<CpuExec, Real4> pos, vel_rho, ghost;
  CellList<CpuExec> cells;
  std::size_t n = 0;

  SortedParticles(const DomainSpec& d, double support, const std::vector<Real4>& p, const std::vector<Real4>& v,
                  const std::vector<Real4>& g)
      : cells(d, support, p.size()), n(p.size()) {
    pos.upload(p);
    vel_rho.upload(v);
    ghost.upload(g);
    Buffer<CpuExec, Real4> tmp;
    cells.sort(pos.data(), n);
    cells.permute(pos, tmp);
    cells.permute(vel_rho, tmp);
    cells.permute(ghost, tmp);
  }
};

}  // namespace breach::testing
