// Breach: the CUDA launcher. Same loop bodies as exec_cpu.h, run as kernels; device sort and
// reductions through CUB. Only translation units compiled by nvcc include this header.
#pragma once

#include <cuda_runtime.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "core/exec/hd.h"
#include "core/neighbours/cell_grid.h"

namespace breach {

void cuda_check(cudaError_t e, const char* what);

namespace detail {
// Launch geometry of every per-particle kernel. Left free, the force pass takes 75 registers
// per thread: 6 blocks of 128 threads per H100 SM (occupancy 37.5 %, Nsight). Asking for 7
// blocks per SM caps it at 73 registers: dsph_1m 4.85 ms per step against 5.64, dsph_107k
// unchanged (tests/benchmarks/README.md). BREACH_CUDA_MIN_BLOCKS_PER_SM=1 builds the free form
// (for the comparison in one run).
#ifndef BREACH_CUDA_MIN_BLOCKS_PER_SM
#define BREACH_CUDA_MIN_BLOCKS_PER_SM 7
#endif
inline constexpr int kBlockSize = 128;
inline constexpr int kMinBlocksPerSm = BREACH_CUDA_MIN_BLOCKS_PER_SM;
static_assert(kBlockSize == kNeighbourBatchThreads, "the neighbour batch (cell_grid.h) has one shared-memory column per thread of a block");
static_assert(kBlockSize == kLaneScratchThreads, "lane_sum_first (hd.h) has one shared-memory column per thread of a block");
// A loop body may ask for its own bound with `static constexpr int cuda_min_blocks_per_sm`
// (> 0; ForcePass does for the viscous laws, whose pair body does not fit 72 registers).
template <class F, class = void>
struct MinBlocksPerSm {
  static constexpr int value = kMinBlocksPerSm;
};
template <class F>
struct MinBlocksPerSm<F, std::void_t<decltype(F::cuda_min_blocks_per_sm)>> {
  static constexpr int value = F::cuda_min_blocks_per_sm > 0 ? F::cuda_min_blocks_per_sm : kMinBlocksPerSm;
};
template <class F>
__global__ void __launch_bounds__(kBlockSize, MinBlocksPerSm<F>::value) for_each_kernel(int n, F f) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) f(i);
}

// n particles, 2^log2_lanes adjacent threads each (Lanes, hd.h): f(i, lanes). A particle's
// lanes are in one warp, and all of them return here or call f.
template <class F>
__global__ void __launch_bounds__(kBlockSize, MinBlocksPerSm<F>::value)
    for_each_lanes_kernel(int n, int log2_lanes, F f) {
  const int t = blockIdx.x * blockDim.x + threadIdx.x;
  const int i = t >> log2_lanes;
  if (i >= n) return;
  Lanes ln;
  ln.count = 1 << log2_lanes;
  ln.lane = t & (ln.count - 1);
  const unsigned group = ln.count == 32 ? 0xffffffffu : (1u << ln.count) - 1u;
  ln.mask = group << ((threadIdx.x & 31) & ~(ln.count - 1));
  f(i, ln);
}

// Max that propagates NaN (as the positive quiet NaN, whose bits order above +inf).
__device__ __forceinline__ real nan_max(real a, real b) {
  if (a != a || b != b) return __int_as_float(0x7fc00000);
  return a > b ? a : b;
}

// K maxima of non-negative values in one pass: per-thread, warp shuffle, block, then an
// integer atomicMax on the float bits (non-negative floats order like their bits).
template <int K, class F>
__global__ void max_reduce_kernel(int n, F f, real* out) {
  real m[K];
  for (int k = 0; k < K; ++k) m[k] = 0;
  for (int i = blockIdx.x * blockDim.x + threadIdx.x; i < n; i += blockDim.x * gridDim.x) {
    real v[K];
    f(i, v);
    for (int k = 0; k < K; ++k) m[k] = nan_max(m[k], v[k]);
  }
  for (int k = 0; k < K; ++k)
    for (int o = 16; o > 0; o >>= 1) m[k] = nan_max(m[k], __shfl_down_sync(0xffffffffu, m[k], o));
  __shared__ real s[K][32];
  const int lane = threadIdx.x & 31, warp = threadIdx.x >> 5;
  if (lane == 0)
    for (int k = 0; k < K; ++k) s[k][warp] = m[k];
  __syncthreads();
  if (warp != 0) return;
  const int n_warps = (blockDim.x + 31) >> 5;
  for (int k = 0; k < K; ++k) {
    real x = lane < n_warps ? s[k][lane] : real(0);
    for (int o = 16; o > 0; o >>= 1) x = nan_max(x, __shfl_down_sync(0xffffffffu, x, o));
    if (lane == 0 && __float_as_int(x) > 0) atomicMax(reinterpret_cast<int*>(out + k), __float_as_int(x));
  }
}
}  // namespace detail

struct CudaExec {
  // Neighbour-grid cells per kernel support (cell_grid.h): cells of h, as on the CPU
  // (exec_cpu.h). Measured on an H100 (session 5, tests/benchmarks/README.md), once the cell
  // ranges were built in parallel: dsph_1m 5.63 ms per step against 7.28 ms with cells of 2h
  // (3.7 instead of 6.4 candidates per neighbour), dsph_107k 0.956 against 1.015 ms. (With
  // the serial cell-range fill of before, cells of h were the slower: 8x the cells to fill.)
  static constexpr int cell_reach = 2;
  static constexpr const char* name = "cuda";
  static constexpr int block_size = detail::kBlockSize;
  // The neighbour list (neighbour_list.h), one list serving up to run.neighbour_list_steps
  // steps, for every scene (setup.h). Built every step it paid only with several walks per
  // force evaluation (sessions 5-8); kept for 10 steps and written in 32-byte blocks it pays
  // everywhere (session 20, tests/benchmarks/README.md).
  static constexpr bool neighbour_list_default = true;  // = kCudaNeighbourListDefault (setup.h; engine_cuda.cu checks)

  template <class F>
  static void for_each(std::int64_t n, F f) {
    if (n <= 0) return;
    const int blocks = static_cast<int>((n + block_size - 1) / block_size);
    detail::for_each_kernel<<<blocks, block_size>>>(static_cast<int>(n), f);
    cuda_check(cudaGetLastError(), "kernel launch");
  }
  template <class F>
  static void for_each_dynamic(std::int64_t n, F f) { for_each(n, f); }
  // Each of n particles on `lanes` adjacent threads (1, 2, 4, 8, 16 or 32), f(i, Lanes).
  template <class F>
  static void for_each_lanes(std::int64_t n, int lanes, F f) {
    if (lanes <= 1) return for_each(n, f);
    if (n <= 0) return;
    int log2_lanes = 0;
    while ((1 << log2_lanes) < lanes) ++log2_lanes;
    if ((1 << log2_lanes) != lanes || lanes > 32) throw std::invalid_argument("lanes must be a power of two up to 32");
    const std::int64_t threads = n << log2_lanes;
    const int blocks = static_cast<int>((threads + block_size - 1) / block_size);
    detail::for_each_lanes_kernel<<<blocks, block_size>>>(static_cast<int>(n), log2_lanes, f);
    cuda_check(cudaGetLastError(), "kernel launch");
  }
  // Threads the device holds at once at 1024 per SM (8 blocks of 128, the artificial-viscosity
  // force pass's bound): what a scene's walkers are measured against when choosing lanes.
  static std::int64_t resident_threads();

  // out[k] = max(out[k], max_i v_k(i)) (exec_cpu.h); out is device memory.
  template <int K, class F>
  static void max_reduce(std::int64_t n, F f, real* out) {
    if (n <= 0) return;
    constexpr int threads = 256;
    const int blocks = static_cast<int>(std::min<std::int64_t>((n + threads - 1) / threads, 1024));
    detail::max_reduce_kernel<K><<<blocks, threads>>>(static_cast<int>(n), f, out);
    cuda_check(cudaGetLastError(), "max_reduce launch");
  }

  static void* allocate(std::size_t bytes);
  static void release(void* p);
  static void copy(void* dst, const void* src, std::size_t bytes);
  static void to_host(void* dst, const void* src, std::size_t bytes);
  static void to_device(void* dst, const void* src, std::size_t bytes);
  static void fill_bytes(void* dst, int value, std::size_t bytes);
  static void synchronize();
  // The step's read of its limits (Engine::step, run.step_overlap): start() queues the copy
  // into pinned host memory behind the work before it and records an event; wait() blocks
  // until that copy is done, not the work queued since.
  struct HostRead {
    void* pinned = nullptr;
    std::size_t capacity = 0;
    void* dst = nullptr;
    std::size_t bytes = 0;
    cudaEvent_t done = nullptr;
    void start(void* dst, const void* src, std::size_t bytes);
    void wait();
    HostRead() = default;
    HostRead(const HostRead&) = delete;
    HostRead& operator=(const HostRead&) = delete;
    ~HostRead();
  };

  struct ReduceScratch {
    void* temp = nullptr;
    std::size_t bytes = 0;
    void* out = nullptr;
    void ensure(std::size_t b);
    ~ReduceScratch();
  };
  static real reduce_max(const real* a, std::int64_t n, ReduceScratch& s);
  static std::int64_t reduce_sum(const std::int32_t* a, std::int64_t n, ReduceScratch& s);

  struct SortScratch {
    void* temp = nullptr;
    std::size_t temp_bytes = 0;
    std::uint32_t* keys_alt = nullptr;
    std::uint32_t* values_alt = nullptr;
    std::int64_t capacity = 0;
    ~SortScratch();
  };
  static void sort_pairs(std::uint32_t* keys, std::uint32_t* values, std::int64_t n,
                         std::uint32_t n_keys, SortScratch& s);

  static std::string device_name();
};

}  // namespace breach
