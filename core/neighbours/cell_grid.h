// Breach: neighbour search on a uniform cell grid (cell edge >= the kernel support 2h).
//
// Particles are sorted by linear cell index (x fastest), so the particles of one cell, and
// of three cells adjacent along x, are contiguous. A neighbour query therefore visits 9
// contiguous ranges in 3D (3 in 2D) instead of 27 cells. Periodic axes wrap the cell index
// and use the minimum-image separation. Cost per step: O(N) for the sort (counting sort on
// the CPU, radix sort on the GPU) and O(N * neighbours) for the queries.
#pragma once

#include <cstdint>

#include "core/exec/hd.h"

namespace breach {

struct GridView {
  Vec3 origin;              // lower corner of cell (0,0,0), m
  Vec3 inv_cell;            // 1 / cell edge per axis
  Vec3 period;              // domain length on periodic axes (0 on non-periodic ones)
  int nx, ny, nz;           // cells per axis (ny = 1 in 2D)
  int periodic_x, periodic_y, periodic_z;
  std::uint32_t n_cells;    // nx * ny * nz; key n_cells marks "no cell" (out of the domain)
  // Fluid and boundary particles are sorted into two parts: keys 0..n_cells-1 for fluid,
  // n_cells..2 n_cells-1 for boundary particles (key 2 n_cells: out of the domain).
  // cell_start[k] = number of sorted particles with key < k, for k = 0..2 n_cells, so the
  // particles of keys a..b are [cell_start[a], cell_start[b + 1]). A boundary particle only
  // needs the fluid part; a fluid particle visits both.
  const std::uint32_t* cell_start;
  Vec3 edge;                // cell edge per axis (1 / inv_cell), m
  real support2;            // (2h)^2
  int reach;                // cells visited on each side: 1 (cell edge 2h) or 2 (edge h)
  int cull;                 // 1: skip cells out of reach of the query (for_each_neighbour_direct)
};

// Cell culling in CUDA kernels (run.cell_cull) is compiled in only with
// -DBREACH_CUDA_CELL_CULL=ON (CMake), because its code alone, taken or not, pushes the force
// pass past the register cap of __launch_bounds__(128, 7) (exec_cuda.cuh): the Wendland /
// artificial / no-diffusion ForcePass went from 72 registers and no spills to 72 registers
// and 20 B of spill stores per thread (nvcc 13, sm_90, `-Xptxas -v`; the non-Newtonian ones,
// already spilling, from 492 to 544 B). Compiled out, the DualSPHysics case at 1 M runs 5.29
// ms per step on an H100 against 5.41 (one call; cull on: 5.44 at 1 M, but 0.98 against 1.05
// ms at 107 k; validation/results/gpu-h100-2026-12-21-s18/). Without it the CUDA walk is the
// whole block; the CPU always has both.
#if defined(__CUDA_ARCH__) && !defined(BREACH_CUDA_CELL_CULL)
inline constexpr bool kCellCullCompiled = false;
#else
inline constexpr bool kCellCullCompiled = true;
#endif

BREACH_HD int clamp_int(int v, int lo, int hi) { return v < lo ? lo : (v > hi ? hi : v); }

BREACH_HD int cell_coord(real x, real origin, real inv_cell, int n) {
  return clamp_int(static_cast<int>(floorf((x - origin) * inv_cell)), 0, n - 1);
}

BREACH_HD std::uint32_t cell_key(const GridView& g, Vec3 p) {
  const int cx = cell_coord(p.x, g.origin.x, g.inv_cell.x, g.nx);
  const int cy = cell_coord(p.y, g.origin.y, g.inv_cell.y, g.ny);
  const int cz = cell_coord(p.z, g.origin.z, g.inv_cell.z, g.nz);
  return static_cast<std::uint32_t>((cz * g.ny + cy) * g.nx + cx);
}

// Minimum-image separation on periodic axes.
BREACH_HD Vec3 wrap_separation(const GridView& g, Vec3 d) {
  if (g.periodic_x) d.x -= g.period.x * rintf(d.x / g.period.x);
  if (g.periodic_y) d.y -= g.period.y * rintf(d.y / g.period.y);
  if (g.periodic_z) d.z -= g.period.z * rintf(d.z / g.period.z);
  return d;
}

enum class NeighbourPart : int { fluid = 0, boundary = 1 };

// The candidate ranges of one query: for each row (dz, dy) of cells around the query's cell,
// the cells cx-reach..cx+reach along x, which are one contiguous range of sorted particles
// (non-periodic x) or 2 reach + 1 single cells (periodic x). Range q of count() gives
// [begin, end), empty for a row outside a non-periodic domain.
struct CandidateRanges {
  const std::uint32_t* cell_start;
  int cx, cy, cz, nx, ny, nz, reach, periodic_x, periodic_y, periodic_z;
  int y_lo, y_n, z_lo, z_n, x_n;  // first dy, dz and rows along y, z; ranges per row

  BREACH_HD CandidateRanges(const GridView& g, NeighbourPart part, Vec3 x)
      : cell_start(g.cell_start + (part == NeighbourPart::boundary ? g.n_cells : 0u)),
        cx(cell_coord(x.x, g.origin.x, g.inv_cell.x, g.nx)),
        cy(cell_coord(x.y, g.origin.y, g.inv_cell.y, g.ny)),
        cz(cell_coord(x.z, g.origin.z, g.inv_cell.z, g.nz)),
        nx(g.nx), ny(g.ny), nz(g.nz), reach(g.reach),
        periodic_x(g.periodic_x), periodic_y(g.periodic_y), periodic_z(g.periodic_z),
        y_lo(g.ny > 1 ? -g.reach : 0), y_n(g.ny > 1 ? 2 * g.reach + 1 : 1),
        z_lo(g.nz > 1 ? -g.reach : 0), z_n(g.nz > 1 ? 2 * g.reach + 1 : 1), x_n(g.periodic_x ? 2 * g.reach + 1 : 1) {}

  BREACH_HD int count() const { return z_n * y_n * x_n; }

  BREACH_HD void range(int q, std::uint32_t& begin, std::uint32_t& end) const {
    const int r = q % x_n;
    const int dy = (q / x_n) % y_n + y_lo;
    const int dz = q / (x_n * y_n) + z_lo;
    int z = cz + dz, y = cy + dy;
    begin = end = 0;
    if (z < 0 || z >= nz) {
      if (!periodic_z) return;
      z = ((z % nz) + nz) % nz;
    }
    if (y < 0 || y >= ny) {
      if (!periodic_y) return;
      y = ((y % ny) + ny) % ny;
    }
    const int row = (z * ny + y) * nx;
    int x0, x1;
    if (!periodic_x) {
      x0 = cx - reach > 0 ? cx - reach : 0;
      x1 = cx + reach < nx - 1 ? cx + reach : nx - 1;
    } else {
      x0 = x1 = (((cx + r - reach) % nx) + nx) % nx;
    }
    begin = cell_start[row + x0];
    end = cell_start[row + x1 + 1];
  }
};

// The candidate test of every query: r_ij = x - x_j (minimum image on periodic axes) within
// the support and not the particle itself.
BREACH_HD bool candidate_in_support(const GridView& g, const Real4* positions, Vec3 x, std::uint32_t j, Vec3& d,
                                    real& r2) {
  const Real4 pj = positions[j];
  d = make_vec3(x.x - pj.x, x.y - pj.y, x.z - pj.z);
  if (g.periodic_x | g.periodic_y | g.periodic_z) d = wrap_separation(g, d);
  r2 = norm2(d);
  return r2 <= g.support2 && r2 >= real(1e-18);
}

// Calls f(j, r_ij, r2) for every particle j of one part (fluid or boundary) with
// 1e-18 <= |r_ij|^2 <= (2h)^2, where r_ij = x - x_j, candidate by candidate (the rows of
// CandidateRanges in order, j ascending in each). `positions` are the sorted particle
// positions (w = code). The nested loops, not CandidateRanges' flat index, are the form
// measured on the H100 (no integer division per range).
// With `ln` (Lanes, hd.h) this thread takes only candidates ln.lane, ln.lane + ln.count, ...
// of each range: its share of a walk split over ln.count threads, in the same order.
// r2_min: the self-exclusion bound (a particle at distance 0 is the query's own); 0 for a
// query point that is not a particle (a ghost node), where a particle on the point counts.
template <class F>
BREACH_HD void for_each_neighbour_direct(const GridView& g, NeighbourPart part, const Real4* positions, Vec3 x,
                                         F&& f, Lanes ln = {}, real r2_min = real(1e-18)) {
  const std::uint32_t* cell_start = g.cell_start + (part == NeighbourPart::boundary ? g.n_cells : 0u);
  const int cx = cell_coord(x.x, g.origin.x, g.inv_cell.x, g.nx);
  const int cy = cell_coord(x.y, g.origin.y, g.inv_cell.y, g.ny);
  const int cz = cell_coord(x.z, g.origin.z, g.inv_cell.z, g.nz);
  const int y_lo = g.ny > 1 ? -g.reach : 0, y_hi = g.ny > 1 ? g.reach : 0;
  const int z_lo = g.nz > 1 ? -g.reach : 0, z_hi = g.nz > 1 ? g.reach : 0;
  // Cell culling (g.cull): rows of cells, and cells at either end of a row, whose box lies
  // farther than rc = 1.05 * sqrt(support2) from x are skipped. Their particles sat there
  // at the sort, so now they are at least rc - (their displacement since the sort) away,
  // which is beyond the support while that displacement stays below 0.05 of the support
  // (0.1 h; a step moves a particle by at most about 0.02 CFL h). What is skipped would have
  // failed the test below, so the calls and their order are those of the whole block.
  // Everything culling needs is computed inside its branch, per row, so that the default
  // walk (no culling) holds no extra registers across the loops (GPU kernels run at the
  // register cap of __launch_bounds__).
  // Gap along one axis between x (at t in its cell) and the cell k cells away: 0 for k = 0
  // (and so on a flat axis of one cell), never negative (x outside its clamped cell).
  auto gap = [](int k, real t, real edge) {
    const real cells = k > 0 ? real(k) - t : (k < 0 ? t - real(k + 1) : real(0));
    return cells > real(0) ? cells * edge : real(0);
  };
  for (int dz = z_lo; dz <= z_hi; ++dz) {
    int z = cz + dz;
    if (z < 0 || z >= g.nz) {
      if (!g.periodic_z) continue;
      z = ((z % g.nz) + g.nz) % g.nz;
    }
    for (int dy = y_lo; dy <= y_hi; ++dy) {
      int y = cy + dy;
      if (y < 0 || y >= g.ny) {
        if (!g.periodic_y) continue;
        y = ((y % g.ny) + g.ny) % g.ny;
      }
      int lo = -g.reach, hi = g.reach;  // offsets along x of the cells to visit
      if (kCellCullCompiled && g.cull) {
        // t: x's place in its cell along each axis, in cells; gaps to other cells in metres.
        const real rc2 = g.support2 * real(1.1025);
        const real tx = (x.x - g.origin.x) * g.inv_cell.x - real(cx);
        const real ty = (x.y - g.origin.y) * g.inv_cell.y - real(cy);
        const real tz = (x.z - g.origin.z) * g.inv_cell.z - real(cz);
        const real gy = gap(dy, ty, g.edge.y), gz = gap(dz, tz, g.edge.z);
        const real left = rc2 - gy * gy - gz * gz;  // room left along x, squared
        if (left < real(0)) continue;               // the whole row is out of reach
        // Gaps grow away from x's cell, so counting the cells out of reach on each side
        // gives the ends (no early exit: these branches would not predict).
        for (int k = 1; k <= g.reach; ++k) {
          const real el = gap(-k, tx, g.edge.x), er = gap(k, tx, g.edge.x);
          lo += el * el > left;
          hi -= er * er > left;
        }
      }
      const int row = (z * g.ny + y) * g.nx;
      // Non-periodic x: the cells cx+lo..cx+hi are one contiguous range of particles.
      // Periodic x: visit them one by one with wrapped indices.
      const int n_ranges = g.periodic_x ? hi - lo + 1 : 1;
      for (int r = 0; r < n_ranges; ++r) {
        int x0, x1;
        if (!g.periodic_x) {
          x0 = cx + lo > 0 ? cx + lo : 0;
          x1 = cx + hi < g.nx - 1 ? cx + hi : g.nx - 1;
          if (x0 > x1) continue;
        } else {
          x0 = x1 = (((cx + lo + r) % g.nx) + g.nx) % g.nx;
        }
        const std::uint32_t begin = cell_start[row + x0];
        const std::uint32_t end = cell_start[row + x1 + 1];
        for (std::uint32_t j = begin + std::uint32_t(ln.lane); j < end; j += std::uint32_t(ln.count)) {
          const Real4 pj = positions[j];
          Vec3 d = make_vec3(x.x - pj.x, x.y - pj.y, x.z - pj.z);
          if (g.periodic_x | g.periodic_y | g.periodic_z) d = wrap_separation(g, d);
          const real r2 = norm2(d);
          if (r2 <= g.support2 && r2 >= r2_min) f(static_cast<int>(j), d, r2);
        }
      }
    }
  }
}

// The same calls in the same order, in batches: the thread first collects up to K
// neighbours into `batch` (candidate tests only), then calls f on them. The idea (GPU): the
// 32 threads of a warp walk different candidates in lockstep and about 1 candidate in 3.7
// passes the test (cells of h), so in the direct walk the warp might pay for f on nearly
// every candidate; batched, f would run about once per true neighbour. MEASURED SLOWER, so
// it is off (BREACH_CUDA_NEIGHBOUR_BATCH 0): on an H100, one call, 300 steps
// (validation/results/gpu-h100-2026-12-13-s6/), dsph_107k 1.420 ms per step with batches of
// 16 and 1.230 with 32, against 0.985 walking directly; dsph_1m 8.05 / 7.64 against 4.85.
// The force pass at 1 M took 3.89 ms at the same IPC (2.59) as the direct walk's 2.6 ms: it
// executes more instructions, so the warp was not paying the pair body on every candidate
// (branch efficiency was 89 % already). Kept, with its unit test, for the next experiment
// on the walk (tests/benchmarks/README.md). On the GPU the batch is K words per thread in a
// column of shared memory (threads of a warp write different banks).
template <int K, class F>
BREACH_HD void for_each_neighbour_batched(const GridView& g, NeighbourPart part, const Real4* positions, Vec3 x,
                                          std::uint32_t* batch, int batch_stride, F&& f) {
  const CandidateRanges c(g, part, x);
  const int n_ranges = c.count();
  int q = 0;
  std::uint32_t j = 0, end = 0;
  for (;;) {
    int n = 0;
    while (n < K) {
      while (j >= end && q < n_ranges) c.range(q++, j, end);
      if (j >= end) break;  // every range walked
      Vec3 d;
      real r2;
      if (candidate_in_support(g, positions, x, j, d, r2)) batch[n++ * batch_stride] = j;
      ++j;
    }
    for (int m = 0; m < n; ++m) {
      const std::uint32_t jm = batch[m * batch_stride];
      Vec3 d;
      real r2;
      candidate_in_support(g, positions, x, jm, d, r2);
      f(static_cast<int>(jm), d, r2);
    }
    if (n < K) return;
  }
}

// Threads per block of every kernel that queries neighbours (exec_cuda.cuh checks it): the
// batch's shared-memory columns are indexed by threadIdx.x.
inline constexpr int kNeighbourBatchThreads = 128;
// Neighbours per batch in CUDA kernels; 0 (the default) walks candidate by candidate, the
// faster on an H100 (above).
#ifndef BREACH_CUDA_NEIGHBOUR_BATCH
#define BREACH_CUDA_NEIGHBOUR_BATCH 0
#endif

// Calls f(j, r_ij, r2) for every particle j of one part with 1e-18 <= |r_ij|^2 <= (2h)^2, in
// the same order on both backends: directly, or batched in CUDA kernels when
// BREACH_CUDA_NEIGHBOUR_BATCH > 0 (whole walks only: the batch takes no lanes).
template <class F>
BREACH_HD void for_each_neighbour_in(const GridView& g, NeighbourPart part, const Real4* positions, Vec3 x,
                                     F&& f, Lanes ln = {}) {
#if defined(__CUDA_ARCH__) && BREACH_CUDA_NEIGHBOUR_BATCH > 0
  (void)ln;
  __shared__ std::uint32_t batch[BREACH_CUDA_NEIGHBOUR_BATCH * kNeighbourBatchThreads];
  for_each_neighbour_batched<BREACH_CUDA_NEIGHBOUR_BATCH>(g, part, positions, x, batch + threadIdx.x,
                                                          kNeighbourBatchThreads, f);
#else
  for_each_neighbour_direct(g, part, positions, x, f, ln);
#endif
}

// Every neighbour, fluid first, then boundary particles.
template <class F>
BREACH_HD void for_each_neighbour(const GridView& g, const Real4* positions, Vec3 x, F&& f) {
  for_each_neighbour_in(g, NeighbourPart::fluid, positions, x, f);
  for_each_neighbour_in(g, NeighbourPart::boundary, positions, x, f);
}

}  // namespace breach
