// Breach: non-template parts of the CUDA backend (memory, CUB sort and reductions).
#include "core/exec/exec_cuda.cuh"

#include <cub/device/device_radix_sort.cuh>
#include <cub/device/device_reduce.cuh>

#include <cstring>
#include <limits>
#include <new>

namespace breach {

void cuda_check(cudaError_t e, const char* what) {
  if (e != cudaSuccess)
    throw std::runtime_error(std::string("CUDA error in ") + what + ": " + cudaGetErrorString(e));
}

void* CudaExec::allocate(std::size_t bytes) {
  if (bytes == 0) return nullptr;
  void* p = nullptr;
  cuda_check(cudaMalloc(&p, bytes), "cudaMalloc");
  return p;
}
void CudaExec::release(void* p) {
  if (p) cudaFree(p);
}
void CudaExec::copy(void* dst, const void* src, std::size_t bytes) {
  cuda_check(cudaMemcpy(dst, src, bytes, cudaMemcpyDeviceToDevice), "cudaMemcpy D2D");
}
void CudaExec::to_host(void* dst, const void* src, std::size_t bytes) {
  cuda_check(cudaMemcpy(dst, src, bytes, cudaMemcpyDeviceToHost), "cudaMemcpy D2H");
}
void CudaExec::to_device(void* dst, const void* src, std::size_t bytes) {
  cuda_check(cudaMemcpy(dst, src, bytes, cudaMemcpyHostToDevice), "cudaMemcpy H2D");
}
void CudaExec::fill_bytes(void* dst, int value, std::size_t bytes) {
  cuda_check(cudaMemset(dst, value, bytes), "cudaMemset");
}
void CudaExec::synchronize() { cuda_check(cudaDeviceSynchronize(), "synchronize"); }

void CudaExec::HostRead::start(void* to, const void* src, std::size_t n) {
  if (n > capacity) {
    if (pinned) cudaFreeHost(pinned);
    pinned = nullptr;
    cuda_check(cudaMallocHost(&pinned, n), "cudaMallocHost");
    capacity = n;
  }
  if (!done) cuda_check(cudaEventCreateWithFlags(&done, cudaEventDisableTiming), "cudaEventCreate");
  cuda_check(cudaMemcpyAsync(pinned, src, n, cudaMemcpyDeviceToHost, 0), "cudaMemcpyAsync D2H");
  cuda_check(cudaEventRecord(done, 0), "cudaEventRecord");
  dst = to;
  bytes = n;
}
void CudaExec::HostRead::wait() {
  if (!dst) return;
  cuda_check(cudaEventSynchronize(done), "cudaEventSynchronize");
  std::memcpy(dst, pinned, bytes);
  dst = nullptr;
}
CudaExec::HostRead::~HostRead() {
  if (done) cudaEventDestroy(done);
  if (pinned) cudaFreeHost(pinned);
}

namespace {
// Max that propagates NaN, so the watchdog sees a NaN anywhere in the array.
struct NanMax {
  __device__ real operator()(real a, real b) const {
    if (a != a || b != b) return __int_as_float(0x7fc00000);
    return a > b ? a : b;
  }
};
}  // namespace

CudaExec::ReduceScratch::~ReduceScratch() {
  if (temp) cudaFree(temp);
  if (out) cudaFree(out);
}
void CudaExec::ReduceScratch::ensure(std::size_t b) {
  if (!out) cuda_check(cudaMalloc(&out, 16), "cudaMalloc reduce out");
  if (b > bytes) {
    if (temp) cudaFree(temp);
    cuda_check(cudaMalloc(&temp, b), "cudaMalloc reduce temp");
    bytes = b;
  }
}

real CudaExec::reduce_max(const real* a, std::int64_t n, ReduceScratch& s) {
  if (n <= 0) return -std::numeric_limits<real>::infinity();
  std::size_t bytes = 0;
  const real init = -std::numeric_limits<real>::infinity();
  cub::DeviceReduce::Reduce(nullptr, bytes, a, (real*)nullptr, (int)n, NanMax{}, init);
  s.ensure(bytes);
  cuda_check(cub::DeviceReduce::Reduce(s.temp, bytes, a, static_cast<real*>(s.out), (int)n,
                                       NanMax{}, init), "reduce max");
  real h = 0;
  to_host(&h, s.out, sizeof(real));
  return h;
}

std::int64_t CudaExec::reduce_sum(const std::int32_t* a, std::int64_t n, ReduceScratch& s) {
  if (n <= 0) return 0;
  std::size_t bytes = 0;
  cub::DeviceReduce::Sum(nullptr, bytes, a, (std::int64_t*)nullptr, (int)n);
  s.ensure(bytes);
  cuda_check(cub::DeviceReduce::Sum(s.temp, bytes, a, static_cast<std::int64_t*>(s.out), (int)n),
             "reduce sum");
  std::int64_t h = 0;
  to_host(&h, s.out, sizeof(h));
  return h;
}

CudaExec::SortScratch::~SortScratch() {
  if (temp) cudaFree(temp);
  if (keys_alt) cudaFree(keys_alt);
  if (values_alt) cudaFree(values_alt);
}

void CudaExec::sort_pairs(std::uint32_t* keys, std::uint32_t* values, std::int64_t n,
                          std::uint32_t n_keys, SortScratch& s) {
  if (n <= 0) return;
  if (s.capacity < n) {
    if (s.keys_alt) cudaFree(s.keys_alt);
    if (s.values_alt) cudaFree(s.values_alt);
    cuda_check(cudaMalloc(&s.keys_alt, n * sizeof(std::uint32_t)), "cudaMalloc sort keys");
    cuda_check(cudaMalloc(&s.values_alt, n * sizeof(std::uint32_t)), "cudaMalloc sort values");
    s.capacity = n;
  }
  int end_bit = 1;
  while (end_bit < 32 && (std::uint64_t(1) << end_bit) <= n_keys) ++end_bit;
  cub::DoubleBuffer<std::uint32_t> k(keys, s.keys_alt), v(values, s.values_alt);
  std::size_t bytes = 0;
  cub::DeviceRadixSort::SortPairs(nullptr, bytes, k, v, (int)n, 0, end_bit);
  if (bytes > s.temp_bytes) {
    if (s.temp) cudaFree(s.temp);
    cuda_check(cudaMalloc(&s.temp, bytes), "cudaMalloc sort temp");
    s.temp_bytes = bytes;
  }
  cuda_check(cub::DeviceRadixSort::SortPairs(s.temp, bytes, k, v, (int)n, 0, end_bit), "radix sort");
  if (k.Current() != keys) copy(keys, k.Current(), n * sizeof(std::uint32_t));
  if (v.Current() != values) copy(values, v.Current(), n * sizeof(std::uint32_t));
}

std::string CudaExec::device_name() {
  int dev = 0;
  cudaDeviceProp p{};
  cuda_check(cudaGetDevice(&dev), "cudaGetDevice");
  cuda_check(cudaGetDeviceProperties(&p, dev), "cudaGetDeviceProperties");
  return p.name;
}

std::int64_t CudaExec::resident_threads() {
  int dev = 0, sms = 0;
  cuda_check(cudaGetDevice(&dev), "cudaGetDevice");
  cuda_check(cudaDeviceGetAttribute(&sms, cudaDevAttrMultiProcessorCount, dev), "cudaDeviceGetAttribute");
  return std::int64_t(sms) * 1024;
}

}  // namespace breach
