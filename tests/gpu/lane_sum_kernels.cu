// Breach: device side of tests/gpu/test_lane_sums.cpp (built into breach_gpu_tests with the
// CUDA backend only): lane_sum and lane_sum_first (core/exec/hd.h) over groups of lanes.
#include <cuda_runtime.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "core/exec/hd.h"
#include "tests/gpu/lane_sums.h"

namespace breach::testing {
namespace {

constexpr int kValues = 11;  // more than one chunk of lane_sum_first's scratch

// Thread t of a block of kLaneScratchThreads holds values in[t * kValues + k]; in a group of
// `lanes`, lane 0 writes both reductions. Groups whose index is odd return before reducing,
// as walkers without work do in the passes (their warps then reduce with part of their
// threads gone).
__global__ void lane_sums_kernel(int lanes, const float* in, float* by_shuffle, float* by_scratch) {
  const int t = blockIdx.x * blockDim.x + threadIdx.x;
  Lanes ln;
  ln.count = lanes;
  ln.lane = t & (lanes - 1);
  const unsigned group = lanes == 32 ? 0xffffffffu : (1u << lanes) - 1u;
  ln.mask = group << ((threadIdx.x & 31) & ~(lanes - 1));
  const int g = t / lanes;
  if (g % 2 == 1) return;
  float a[kValues], b[kValues];
  for (int k = 0; k < kValues; ++k) a[k] = b[k] = in[t * kValues + k];
  for (int k = 0; k < kValues; ++k) a[k] = lane_sum(a[k], ln);
  lane_sum_first(b, ln);
  if (ln.lane != 0) return;
  for (int k = 0; k < kValues; ++k) {
    by_shuffle[g * kValues + k] = a[k];
    by_scratch[g * kValues + k] = b[k];
  }
}

void check(cudaError_t e, const char* what) {
  if (e != cudaSuccess) throw std::runtime_error(std::string(what) + ": " + cudaGetErrorString(e));
}

}  // namespace

LaneSums lane_sums_on_device(int lanes, const std::vector<float>& values) {
  const int threads = 4 * kLaneScratchThreads;
  if (values.size() != std::size_t(threads) * kValues) throw std::invalid_argument("lane_sums_on_device: size");
  const int groups = threads / lanes;
  float *in = nullptr, *a = nullptr, *b = nullptr;
  check(cudaMalloc(&in, values.size() * sizeof(float)), "cudaMalloc");
  check(cudaMalloc(&a, std::size_t(groups) * kValues * sizeof(float)), "cudaMalloc");
  check(cudaMalloc(&b, std::size_t(groups) * kValues * sizeof(float)), "cudaMalloc");
  check(cudaMemcpy(in, values.data(), values.size() * sizeof(float), cudaMemcpyHostToDevice), "copy");
  check(cudaMemset(a, 0, std::size_t(groups) * kValues * sizeof(float)), "memset");
  check(cudaMemset(b, 0, std::size_t(groups) * kValues * sizeof(float)), "memset");
  lane_sums_kernel<<<threads / kLaneScratchThreads, kLaneScratchThreads>>>(lanes, in, a, b);
  check(cudaGetLastError(), "launch");
  check(cudaDeviceSynchronize(), "kernel");
  LaneSums r;
  r.values_per_thread = kValues;
  r.by_shuffle.resize(std::size_t(groups) * kValues);
  r.by_scratch.resize(r.by_shuffle.size());
  check(cudaMemcpy(r.by_shuffle.data(), a, r.by_shuffle.size() * sizeof(float), cudaMemcpyDeviceToHost), "copy");
  check(cudaMemcpy(r.by_scratch.data(), b, r.by_scratch.size() * sizeof(float), cudaMemcpyDeviceToHost), "copy");
  cudaFree(in);
  cudaFree(a);
  cudaFree(b);
  return r;
}

}  // namespace breach::testing
