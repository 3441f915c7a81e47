// Breach: a per-step neighbour list on top of the cell grid (cell_grid.h).
//
// Why: a cell-grid query visits 27 cells of edge 2h (3D), about 6.4 candidates per true
// neighbour. On a GPU the threads of a warp walk the same candidate ranges and the pair
// body runs whenever any of the 32 threads has the candidate inside its support, so the
// warp pays the full pair cost on most candidates. A list built once per step (right after
// the sort) holds, per particle, the candidates within a radius R = 2h (1 + skin); the force
// pass (twice per Symplectic step) and the strain-rate/SPS pass then walk only those, each
// thread its own.
//
// Exactness: the list is the cell query's output in the cell query's order, filtered by the
// larger radius R, and every consumer re-applies the exact test 1e-18 <= r^2 <= (2h)^2 with
// current positions. So a pass sums the same pairs in the same order as the cell query
// whenever no pair enters the support from beyond R between the sort and the pass: the
// relative displacement over a step is at most 2 v_max dt <= 2 CFL h v_max / (10 v_max)
// = 0.2 CFL h (the acoustic dt limit takes max(c0, 10 v_max)), 0.04 h at CFL 0.2, well
// inside the skin of 0.1 h (skin fraction 0.05 of 2h). tests/core/test_neighbour_list.cpp
// checks bitwise equality with the cell query.
//
// Reuse (run.neighbour_list_steps > 1, with run.neighbour_list_skin): one list, and the sort
// under it, may serve several steps. A pair within 2h now was within 2h + d_i + d_j at the
// build, d the particles' displacements since, so the list stays complete while every
// displacement is below (R - 2h) / 2 = skin h. The engine (engine.h, list_serves_next_step)
// measures the largest displacement after each step (DriftTerms: minimum image; a particle
// whose code changed, one that left the domain, counts as infinitely far) and rebuilds before
// the next step unless it stays below that bound through the next step's passes (Symplectic:
// the predictor's dt/2 v, and half a moving body's step). The cell grid under the list has
// cells of R / reach, so a query from any point (the boundary modules' ghost nodes, probes)
// still finds every particle within 2h of it. The pairs are those of the per-step query; the
// summation order is the build's, so results agree with per-step lists to rounding.
//
// Layout: index[k * stride + i] is particle i's k-th candidate (consecutive threads read
// consecutive words); count[i] packs the number of fluid candidates (low 16 bits) and the
// total (high 16 bits), fluid first, then boundary candidates: for fluid particles always,
// for boundary particles only when `boundary_pairs` is set (the strain-rate pass of a
// non-Newtonian fluid with mDBC or ghost walls computes a rate at every wall particle from
// all its neighbours; otherwise a boundary particle never pairs with another boundary
// particle). A particle with more than
// `capacity` candidates gets count kListOverflow and its consumers fall back to the cell
// query for it (correct, only slower).
#pragma once

#include <cstdint>

#include "core/neighbours/cell_grid.h"

namespace breach {

inline constexpr std::uint32_t kListOverflow = 0xFFFFFFFFu;

struct NeighbourListView {
  const std::uint32_t* index = nullptr;  // null: no list, every query goes to the cell grid
  const std::uint32_t* count = nullptr;
  std::uint32_t stride = 0;              // particles (the column length)
  std::uint32_t capacity = 0;            // candidates per particle
};

namespace passes {

struct BuildNeighbourList {
  GridView g;  // support2 = R^2 (the list radius)
  const Real4* pos;
  std::uint32_t* index;
  std::uint32_t* count;
  std::uint32_t stride, capacity;
  int boundary_pairs;  // boundary particles also list their boundary neighbours
  BREACH_HD void operator()(int i) const {
    const Real4 pi = pos[i];
    const code_t c = code_of(pi);
    if (c == kOut) {
      count[i] = 0;
      return;
    }
    std::uint32_t k = 0;
    auto add = [&](int j, Vec3, real) {
      if (k < capacity) index[std::size_t(k) * stride + std::uint32_t(i)] = static_cast<std::uint32_t>(j);
      ++k;
    };
    for_each_neighbour_direct(g, NeighbourPart::fluid, pos, xyz(pi), add);
    const std::uint32_t n_fluid = k;
    if (is_fluid(c) || boundary_pairs) for_each_neighbour_direct(g, NeighbourPart::boundary, pos, xyz(pi), add);
    count[i] = (k > capacity || k > 0xFFFFu) ? kListOverflow : (n_fluid | (k << 16));
  }
};

}  // namespace passes

// Calls f(j, r_ij, r2) for the neighbours of sorted particle i (at position x) in one part,
// exactly as for_each_neighbour_in(g, part, positions, x, f, ln) would, through the list when
// there is one for i (lane ln.lane of ln.count takes every ln.count-th entry).
template <class F>
BREACH_HD void for_each_neighbour_of(const GridView& g, const NeighbourListView& nl, int i, NeighbourPart part,
                                     const Real4* positions, Vec3 x, F&& f, Lanes ln = {}) {
  if (nl.index) {
    const std::uint32_t c = nl.count[i];
    if (c != kListOverflow) {
      const std::uint32_t n_fluid = c & 0xFFFFu, n_total = c >> 16;
      const std::uint32_t k0 = part == NeighbourPart::fluid ? 0u : n_fluid;
      const std::uint32_t k1 = part == NeighbourPart::fluid ? n_fluid : n_total;
      const bool periodic = g.periodic_x | g.periodic_y | g.periodic_z;
      for (std::uint32_t k = k0 + std::uint32_t(ln.lane); k < k1; k += std::uint32_t(ln.count)) {
        const int j = static_cast<int>(nl.index[std::size_t(k) * nl.stride + std::uint32_t(i)]);
        const Real4 pj = positions[j];
        Vec3 d = make_vec3(x.x - pj.x, x.y - pj.y, x.z - pj.z);
        if (periodic) d = wrap_separation(g, d);
        const real r2 = norm2(d);
        if (r2 <= g.support2 && r2 >= real(1e-18)) f(j, d, r2);
      }
      return;
    }
  }
  for_each_neighbour_in(g, part, positions, x, f, ln);
}

}  // namespace breach
