// Breach: the cell list of one backend: keys, stable sort by cell, cell ranges. The engine
// and the neighbour-search benchmark and tests share it.
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/exec/buffer.h"
#include "core/neighbours/cell_grid.h"
#include "core/scene/scene.h"

namespace breach {

namespace passes {

struct CellKeys {
  GridView g;
  const Real4* pos;
  std::uint32_t* keys;
  std::uint32_t* order;
  BREACH_HD void operator()(int i) const {
    const Real4 p = pos[i];
    const code_t c = code_of(p);
    keys[i] = c == kOut ? 2 * g.n_cells : cell_key(g, xyz(p)) + (is_fluid(c) ? 0u : g.n_cells);
    order[i] = static_cast<std::uint32_t>(i);
  }
};

// cell_start[k] = first sorted index with key >= k, for k in 0..n_keys (= 2 n_cells): one
// binary search per key over the sorted keys. (It was one thread per particle filling the
// run of empty keys before its own, which left one thread to fill the whole gap between the
// last fluid cell and the first boundary cell: 0.49 ms per step of a 1 M-particle step on
// the H100, 7 % of it; tests/benchmarks/README.md.)
struct CellStart {
  const std::uint32_t* keys;
  int n;
  std::uint32_t* cell_start;
  BREACH_HD void operator()(int k) const {
    std::uint32_t lo = 0, hi = std::uint32_t(n);  // first index in [lo, hi) with keys >= k
    while (lo < hi) {
      const std::uint32_t mid = lo + (hi - lo) / 2;
      if (keys[mid] < std::uint32_t(k)) lo = mid + 1;
      else hi = mid;
    }
    cell_start[k] = lo;
  }
};

// A wall pass (MdbcPass, GhostPass) over the boundary particles only. The sort puts them
// after the fluid and before the particles out of the domain (CellKeys), so they are the
// sorted indices [cell_start[n_cells], cell_start[2 n_cells]): thread k takes the k-th of them.
// The launch covers the scene's boundary particles (`n_boundary` threads' worth); a body
// particle that has left the domain sorts among the out ones, and a thread past the range
// returns. On the GPU the fluid's threads (the first 55 % of the DualSPHysics case at 107 k)
// then no longer pass through the kernel before any wall's walk can start.
template <class F>
struct OnBoundary {
  static constexpr int cuda_min_blocks_per_sm = F::cuda_min_blocks_per_sm;
  F f;
  const std::uint32_t* first;  // cell_start + n_cells
  std::uint32_t n_cells;
  BREACH_HD void operator()(int k, Lanes ln = {}) const {
    const std::uint32_t i = first[0] + std::uint32_t(k);
    if (i >= first[n_cells]) return;  // all of a particle's lanes take the same branch
    f(int(i), ln);
  }
};

template <class T>
struct Gather {
  const T* src;
  const std::uint32_t* order;
  T* dst;
  BREACH_HD void operator()(int i) const { dst[i] = src[order[i]]; }
};

}  // namespace passes

// Grid geometry for a domain: cells of edge >= support / reach; periodic axes are tiled
// exactly.
inline GridView make_grid(const DomainSpec& d, double support, int reach = 1) {
  GridView g{};
  const double cell = support / reach;
  int n[3];
  double edge[3];
  for (int a = 0; a < 3; ++a) {
    const double len = d.max[a] - d.min[a];
    if (a == 1 && d.dim == 2) {
      n[a] = 1;
      edge[a] = 1;
      continue;
    }
    n[a] = std::max(1, d.periodic[a] ? int(std::floor(len / cell)) : int(std::ceil(len / cell)));
    edge[a] = d.periodic[a] ? len / n[a] : cell;
    if (d.periodic[a] && n[a] < 2 * reach + 1)
      throw std::runtime_error(std::string("periodic axis ") + "xyz"[a] + " is too short for the neighbour grid");
  }
  const double total = double(n[0]) * n[1] * n[2];
  if (total > 1.0e9)
    throw std::runtime_error("the cell grid would need " + std::to_string(total) +
                             " cells; shrink the domain or coarsen dp");
  g.origin = Vec3{real(d.min[0]), real(d.min[1]), real(d.min[2])};
  g.inv_cell = Vec3{real(1.0 / edge[0]), real(1.0 / edge[1]), real(1.0 / edge[2])};
  g.edge = Vec3{real(edge[0]), real(edge[1]), real(edge[2])};
  g.nx = n[0];
  g.ny = n[1];
  g.nz = n[2];
  g.periodic_x = d.periodic[0];
  g.periodic_y = d.periodic[1];
  g.periodic_z = d.periodic[2];
  g.period = Vec3{real(d.max[0] - d.min[0]), real(d.max[1] - d.min[1]), real(d.max[2] - d.min[2])};
  g.n_cells = static_cast<std::uint32_t>(total);
  g.support2 = real(support * support);
  g.reach = reach;
  g.cull = 0;
  g.cell_start = nullptr;
  return g;
}

template <class Exec>
class CellList {
 public:
  CellList() = default;
  CellList(const DomainSpec& d, double support, std::size_t n, int reach = Exec::cell_reach, double skin = 0,
           bool cull = false) {
    reset(d, support, n, reach, skin, cull);
  }

  // skin > 0: cells of edge >= support (1 + skin) / reach, so that a query of radius
  // support (1 + skin) (a neighbour list's, neighbour_list.h) stays inside the visited cells;
  // the view's support2 stays support^2.
  // cull: queries skip the cells of their block out of reach (cell_grid.h; run.cell_cull).
  void reset(const DomainSpec& d, double support, std::size_t n, int reach = Exec::cell_reach, double skin = 0,
             bool cull = false) {
    grid_ = make_grid(d, support * (1 + skin), reach);
    grid_.support2 = real(support * support);
    grid_.cull = cull ? 1 : 0;
    keys_.resize(n);
    order_.resize(n);
    cell_start_.resize(2 * std::size_t(grid_.n_cells) + 1);
  }

  // Computes keys and the sorting permutation for `pos` (n particles) and the cell ranges
  // of the sorted order. The caller gathers its fields with order() (see permute()).
  void sort(const Real4* pos, std::size_t n) {
    Exec::for_each(n, passes::CellKeys{grid_, pos, keys_.data(), order_.data()});
    Exec::sort_pairs(keys_.data(), order_.data(), n, 2 * grid_.n_cells, scratch_);
    Exec::for_each(2 * std::size_t(grid_.n_cells) + 1, passes::CellStart{keys_.data(), int(n), cell_start_.data()});
  }
  template <class T>
  void permute(Buffer<Exec, T>& field, Buffer<Exec, T>& tmp) const {
    tmp.resize(field.size());
    Exec::for_each(field.size(), passes::Gather<T>{field.data(), order_.data(), tmp.data()});
    field.swap(tmp);
  }

  GridView view() const {
    GridView g = grid_;
    g.cell_start = cell_start_.data();
    return g;
  }
  const GridView& geometry() const { return grid_; }
  const std::uint32_t* order() const { return order_.data(); }
  std::size_t bytes() const { return keys_.bytes() + order_.bytes(); }

 private:
  GridView grid_{};
  Buffer<Exec, std::uint32_t> keys_, order_, cell_start_;
  typename Exec::SortScratch scratch_;
};

}  // namespace breach
