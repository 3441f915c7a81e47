// Breach: the CUDA launcher. Same loop bodies as exec_cpu.h, run as kernels; device sort and
// reductions through CUB. Only translation units compiled by nvcc include this header.
#pragma once

#include <cuda_runtime.h>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/exec/hd.h"

namespace breach {

void cuda_check(cudaError_t e, const char* what);

namespace detail {
template <class F>
__global__ void for_each_kernel(int n, F f) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) f(i);
}
}  // namespace detail

struct CudaExec {
  // Neighbour-grid cells per kernel support (cell_grid.h): the GPU gains from fewer,
  // longer contiguous ranges; the CPU (exec_cpu.h) from smaller cells.
  static constexpr int cell_reach = 1;
  static constexpr const char* name = "cuda";
  static constexpr int block_size = 128;

  template <class F>
  static void for_each(std::int64_t n, F f) {
    if (n <= 0) return;
    const int blocks = static_cast<int>((n + block_size - 1) / block_size);
    detail::for_each_kernel<<<blocks, block_size>>>(static_cast<int>(n), f);
    cuda_check(cudaGetLastError(), "kernel launch");
  }
  template <class F>
  static void for_each_dynamic(std::int64_t n, F f) { for_each(n, f); }

  static void* allocate(std::size_t bytes);
  static void release(void* p);
  static void copy(void* dst, const void* src, std::size_t bytes);
  static void to_host(void* dst, const void* src, std::size_t bytes);
  static void to_device(void* dst, const void* src, std::size_t bytes);
  static void fill_bytes(void* dst, int value, std::size_t bytes);
  static void synchronize();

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
