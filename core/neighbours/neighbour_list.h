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
// the next step unless it stays below that bound through the next step's passes, up to the
// wall-contact clamp at x^(n+1) (dt (|v|max + dt (|a|max + |g|)) + 10 %, or a moving body's
// step). The cell grid under the list has
// cells of R / reach, so a query from any point (the boundary modules' ghost nodes, probes)
// still finds every particle within 2h of it. The pairs are those of the per-step query; the
// summation order is the build's, so results agree with per-step lists to rounding.
//
// Layout: particle i's k-th candidate is index[list_slot(i, k, stride)]: blocks of 8
// consecutive candidates of one particle (32 bytes, one memory sector), block b of all
// particles before block b + 1. The build writes a whole block at once (a CUDA thread stages
// its 8 in shared memory). It wrote word by word into k * stride + i before, each 4-byte store
// a sector of its own: the build of a 1 M-particle list then took about 3.8 ms on an H200
// (skin 0.1), more than a whole step (validation/results/gpu-h100-2026-12-22-s20).
// count[i] packs the number of fluid candidates (low 16 bits) and the total (high 16 bits),
// fluid first, then boundary candidates: for fluid particles always, for boundary particles
// only when `boundary_pairs` is set (the strain-rate pass of a non-Newtonian fluid with mDBC
// or ghost walls computes a rate at every wall particle from all its neighbours; otherwise a
// boundary particle never pairs with another boundary particle). With node lists (`node`:
// the mDBC and ghost modules without boundary pairs) a wall particle that has a ghost node
// lists instead the fluid within R of its node, which is what the module's pass walks; the
// force pass never walks from such a particle. A particle with more than `capacity`
// candidates gets count kListOverflow and its consumers fall back to the cell
// query for it (correct, only slower).
#pragma once

#include <cstdint>
#include <type_traits>

#include "core/neighbours/cell_grid.h"

// Candidates a list walk loads per iteration (for_each_neighbour_of): 1 or 2 (see there).
// Two on the GPU (H100, session 21: dsph_107k 0.292-0.296 ms per step against 0.305-0.309,
// dsph_1m 2.15-2.16 against 2.22), one on the CPU (2 cores of this project's machine:
// dsph_107k 133-136 ms per step against 142-145 with two; tests/benchmarks/README.md).
#ifndef BREACH_LIST_PAIRS_PER_ITERATION
#if defined(__CUDA_ARCH__)
#define BREACH_LIST_PAIRS_PER_ITERATION 2
#else
#define BREACH_LIST_PAIRS_PER_ITERATION 1
#endif
#endif

// Whether a list walk loads each candidate's payload (for_each_neighbour_loading: the fields
// its pair body reads) together with its position, before the support test (1), or only for
// candidates inside the support (0). One on the GPU, where the walks wait on load chains (index,
// then position, then the fields: ncu, session 22, long-scoreboard stalls half of ForcePass's
// cycles) and about 86 % of the candidates are inside anyway; zero on the CPU, whose cores
// speculate past the test themselves.
#ifndef BREACH_LIST_PREFETCH
#if defined(__CUDA_ARCH__)
#define BREACH_LIST_PREFETCH 1
#else
#define BREACH_LIST_PREFETCH 0
#endif
#endif

// Whether the list walk of several candidates per iteration loads the next iteration's
// indices ahead of this iteration's pair bodies (1, CUDA device code; it implies
// BREACH_LIST_PREFETCH) or at the top of each iteration (0, two candidates). The pairs and
// their order are the same either way.
#ifndef BREACH_LIST_INDEX_AHEAD
#if defined(__CUDA_ARCH__)
#define BREACH_LIST_INDEX_AHEAD 1
#else
#define BREACH_LIST_INDEX_AHEAD 0
#endif
#endif
#if BREACH_LIST_INDEX_AHEAD && !BREACH_LIST_PREFETCH
#error "BREACH_LIST_INDEX_AHEAD needs BREACH_LIST_PREFETCH"
#endif

// Candidates per iteration of mDBC's node walk (MdbcPass: the Pairs of
// for_each_neighbour_loading). H100, session 23 (tests/benchmarks/README.md): MdbcPass 28.6 us
// against 29.4 with two at 107 k, and at 1 M 2.09 against 2.11 ms per step; GhostPass, whose
// sums take more registers, was slower with four (37.2 against 32.7 us) and keeps two.
#ifndef BREACH_NODE_WALK_PAIRS
#define BREACH_NODE_WALK_PAIRS 4
#endif

namespace breach {

inline constexpr int kNodeWalkPairs = BREACH_NODE_WALK_PAIRS;
inline constexpr std::uint32_t kListOverflow = 0xFFFFFFFFu;
inline constexpr std::uint32_t kListBlock = 8;  // candidates per block (one 32-byte sector)

BREACH_HD std::size_t list_slot(std::uint32_t i, std::uint32_t k, std::uint32_t stride) {
  return (std::size_t(k / kListBlock) * stride + i) * kListBlock + k % kListBlock;
}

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
  // Node lists (null: off): a boundary particle with a ghost node (node[i] = x_node - x_i,
  // has_ghost_node) lists the fluid around its node instead of around itself, for the mDBC
  // and ghost modules' pass; only where nothing walks from such a particle itself.
  const Real4* node = nullptr;
  // A list of the nodes alone (walls that list around themselves have it besides their own;
  // Engine::sort_particles): every particle without a ghost node gets an empty entry.
  bool nodes_only = false;
  BREACH_HD void operator()(int i) const {
    const Real4 pi = pos[i];
    const code_t c = code_of(pi);
    const bool at_node = c != kOut && node && !is_fluid(c) && has_ghost_node(node[i]);
    if (c == kOut || (nodes_only && !at_node)) {
      count[i] = 0;
      return;
    }
    Vec3 x = xyz(pi);
    if (at_node) x = x + xyz(node[i]);
    std::uint32_t k = 0;
#if defined(__CUDA_ARCH__)
    // This thread's block of 8 in shared memory (column threadIdx.x, so that the threads of a
    // warp write different banks), written out as two 16-byte stores when full.
    __shared__ std::uint32_t stage[kListBlock * kNeighbourBatchThreads];
    std::uint32_t* mine = stage + threadIdx.x;
    auto flush = [&](std::uint32_t block) {
      uint4* out = reinterpret_cast<uint4*>(index + (std::size_t(block) * stride + std::uint32_t(i)) * kListBlock);
      out[0] = make_uint4(mine[0], mine[kNeighbourBatchThreads], mine[2 * kNeighbourBatchThreads],
                          mine[3 * kNeighbourBatchThreads]);
      out[1] = make_uint4(mine[4 * kNeighbourBatchThreads], mine[5 * kNeighbourBatchThreads],
                          mine[6 * kNeighbourBatchThreads], mine[7 * kNeighbourBatchThreads]);
    };
    auto add = [&](int j, Vec3, real) {
      if (k < capacity) {
        mine[(k % kListBlock) * kNeighbourBatchThreads] = static_cast<std::uint32_t>(j);
        if (k % kListBlock == kListBlock - 1) flush(k / kListBlock);
      }
      ++k;
    };
#else
    auto add = [&](int j, Vec3, real) {
      if (k < capacity) index[list_slot(std::uint32_t(i), k, stride)] = static_cast<std::uint32_t>(j);
      ++k;
    };
#endif
    // From a node the list also keeps a particle on the node (r = 0): the module's pass drops it
    // only while it is there (the walks' 1e-18 bound), and it is a neighbour once it moves.
    for_each_neighbour_direct(g, NeighbourPart::fluid, pos, x, add, Lanes{}, at_node ? real(0) : real(1e-18));
    const std::uint32_t n_fluid = k;
    if (!at_node && (is_fluid(c) || boundary_pairs)) for_each_neighbour_direct(g, NeighbourPart::boundary, pos, x, add);
#if defined(__CUDA_ARCH__)
    if (k < capacity && k % kListBlock != 0) flush(k / kListBlock);  // the last, partial block
#endif
    count[i] = (k > capacity || k > 0xFFFFu) ? kListOverflow : (n_fluid | (k << 16));
  }
};

// Wall particles whose own list is a list around themselves (boundary pairs: the strain-rate
// pass of a non-Newtonian fluid walks from them), not around their ghost node: whether any
// fluid particle lies within the list radius of the node, out[i] = 1 if so, else 0 (1 for
// fluid and for walls without a node). Built with the list; while the list serves, a node
// without fluid at the build has none within 2h (the drift check bounds both ends' motion),
// so the module's pass returns early there as it does for an empty node list.
struct NodeSeesFluid {
  GridView g;  // support2 = R^2 (the list radius)
  const Real4* pos;
  const Real4* node;  // x_node - x_i (has_ghost_node)
  std::uint32_t* out;
  BREACH_HD void operator()(int i) const {
    const Real4 pi = pos[i];
    const Real4 gi = node[i];
    if (is_fluid(code_of(pi)) || code_of(pi) == kOut || !has_ghost_node(gi)) {
      out[i] = 1;
      return;
    }
    std::uint32_t found = 0;
    for_each_neighbour_direct(g, NeighbourPart::fluid, pos, make_vec3(pi.x + gi.x, pi.y + gi.y, pi.z + gi.z),
                              [&](int, Vec3, real) { found = 1; }, Lanes{}, real(0));
    out[i] = found;
  }
};

}  // namespace passes

// Calls f(j, r_ij, r2, x_j, load(j)) for the neighbours of sorted particle i (at position x)
// in one part, exactly as for_each_neighbour_in(g, part, positions, x, ...) would, through the
// list when there is one for i (lane ln.lane of ln.count takes every ln.count-th entry).
// x_j is positions[j] as the walk loaded it (with its code), so that the pair body does not
// load it again; load(j) returns what the pair body reads of neighbour j besides its position
// (its velocity and density, its pressure...): with BREACH_LIST_PREFETCH the list walk issues
// it together with the position load, before the support test, so that the two loads
// overlap. The pairs, their order and the values f sees are the same either way.
// Pairs (CUDA device code with BREACH_LIST_INDEX_AHEAD; 2 or 4): candidates per iteration
// of a list walk before the two-at-a-time remainder; 4 for mDBC's node walk, whose few
// walkers leave the schedulers idle (kNodeWalkPairs).
template <int Pairs = 2, class Load, class F>
BREACH_HD void for_each_neighbour_loading(const GridView& g, const NeighbourListView& nl, int i, NeighbourPart part,
                                          const Real4* positions, Vec3 x, Load&& load, F&& f, Lanes ln = {}) {
  static_assert(Pairs == 2 || Pairs == 4, "two or four candidates per iteration");
  if (nl.index) {
    const std::uint32_t c = nl.count[i];
    if (c != kListOverflow) {
      const std::uint32_t n_fluid = c & 0xFFFFu, n_total = c >> 16;
      const std::uint32_t k0 = part == NeighbourPart::fluid ? 0u : n_fluid;
      const std::uint32_t k1 = part == NeighbourPart::fluid ? n_fluid : n_total;
      const bool periodic = g.periodic_x | g.periodic_y | g.periodic_z;
      const std::uint32_t step = std::uint32_t(ln.count);
      // payload(): the preloaded value, or the load itself (BREACH_LIST_PREFETCH 0).
      auto visit = [&](int j, const Real4& pj, auto&& payload) {
        Vec3 d = make_vec3(x.x - pj.x, x.y - pj.y, x.z - pj.z);
        if (periodic) d = wrap_separation(g, d);
        const real r2 = norm2(d);
        if (r2 <= g.support2 && r2 >= real(1e-18)) f(j, d, r2, pj, payload());
      };
      auto index_at = [&](std::uint32_t kk) {
        return static_cast<int>(nl.index[list_slot(std::uint32_t(i), kk, nl.stride)]);
      };
      std::uint32_t k = k0 + std::uint32_t(ln.lane);
#if BREACH_LIST_PAIRS_PER_ITERATION >= 2
      // Several candidates per iteration (Pairs, then two): all their indices, then all their
      // positions (and payloads) are loaded before any pair body runs, so a thread has that
      // many load chains in flight (the walks are latency-bound: few warps per scheduler at
      // 10^5 particles). The pairs reach f in the same order as one at a time, so the sums
      // are unchanged.
#if BREACH_LIST_INDEX_AHEAD
      // The next iteration's indices are loaded before this iteration's pair bodies run, so
      // that their latency (the lists are read from DRAM: tens of MB per pass) overlaps this
      // iteration's position loads and arithmetic instead of starting the next chain.
      auto pipelined = [&](auto width) {
        constexpr int P = decltype(width)::value;
        if (k + (P - 1) * step >= k1) return;
        int j[P];
#pragma unroll
        for (int q = 0; q < P; ++q) j[q] = index_at(k + q * step);
        for (;;) {
          Real4 pj[P];
          decltype(load(0)) payload[P];
#pragma unroll
          for (int q = 0; q < P; ++q) pj[q] = positions[j[q]];
#pragma unroll
          for (int q = 0; q < P; ++q) payload[q] = load(j[q]);
          const std::uint32_t kn = k + P * step;
          const bool more = kn + (P - 1) * step < k1;
          int next[P] = {};
          if (more) {
#pragma unroll
            for (int q = 0; q < P; ++q) next[q] = index_at(kn + q * step);
          }
#pragma unroll
          for (int q = 0; q < P; ++q) visit(j[q], pj[q], [&] { return payload[q]; });
          k = kn;
          if (!more) return;
#pragma unroll
          for (int q = 0; q < P; ++q) j[q] = next[q];
        }
      };
      if constexpr (Pairs > 2) pipelined(std::integral_constant<int, Pairs>{});
      pipelined(std::integral_constant<int, 2>{});
#else
      for (; k + step < k1; k += 2 * step) {
        const int j0 = index_at(k);
        const int j1 = index_at(k + step);
        const Real4 p0 = positions[j0], p1 = positions[j1];
#if BREACH_LIST_PREFETCH
        const auto q0 = load(j0);
        const auto q1 = load(j1);
        visit(j0, p0, [&] { return q0; });
        visit(j1, p1, [&] { return q1; });
#else
        visit(j0, p0, [&] { return load(j0); });
        visit(j1, p1, [&] { return load(j1); });
#endif
      }
#endif
#endif
      for (; k < k1; k += step) {
        const int j = index_at(k);
        const Real4 pj = positions[j];
#if BREACH_LIST_PREFETCH
        const auto q = load(j);
        visit(j, pj, [&] { return q; });
#else
        visit(j, pj, [&] { return load(j); });
#endif
      }
      return;
    }
  }
  for_each_neighbour_in(g, part, positions, x, [&](int j, Vec3 d, real r2) {
    const Real4 pj = positions[j];
    f(j, d, r2, pj, load(j));
  }, ln);
}

// No payload: f(j, r_ij, r2).
struct NoPayload {
  BREACH_HD NoPayload operator()(int) const { return {}; }
};
template <class F>
BREACH_HD void for_each_neighbour_of(const GridView& g, const NeighbourListView& nl, int i, NeighbourPart part,
                                     const Real4* positions, Vec3 x, F&& f, Lanes ln = {}) {
  for_each_neighbour_loading(g, nl, i, part, positions, x, NoPayload{},
                             [&](int j, Vec3 d, real r2, const Real4&, NoPayload) { f(j, d, r2); }, ln);
}

// Whether i's list proves that no fluid particle lies within the support of its query point:
// there is a list, i's entry did not overflow, and it holds no fluid candidate. Exact while
// the list serves (every fluid particle within 2h of the point is listed). The boundary
// modules' passes return early for such a node (most wall particles of a tank are dry), where
// the walk would only sum zeros and reduce them over the lanes.
BREACH_HD bool list_holds_no_fluid(const NeighbourListView& nl, int i) {
  if (!nl.index) return false;
  const std::uint32_t c = nl.count[i];
  return c != kListOverflow && (c & 0xFFFFu) == 0;
}
// The same for the module's pass at wall particle i's ghost node: its node list holds no
// fluid, or (scenes whose walls list around themselves) passes::NodeSeesFluid found none.
BREACH_HD bool node_sees_no_fluid(const NeighbourListView& nl, const std::uint32_t* node_fluid, int i) {
  return list_holds_no_fluid(nl, i) || (node_fluid && node_fluid[i] == 0);
}

}  // namespace breach
