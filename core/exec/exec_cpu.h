// Breach: the CPU launcher. One loop body (a BREACH_HD lambda or functor) runs here under
// OpenMP, or on the GPU through exec_cuda.cuh with the same body (DESIGN.md, "one loop
// body, two launchers"). Also the few collective operations the step needs.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <string>
#include <vector>

#include "core/exec/hd.h"

namespace breach {

struct CpuExec {
  // Neighbour-grid cells per kernel support (cell_grid.h): the CPU gains from smaller cells
  // (fewer candidates), the GPU from fewer, longer contiguous ranges.
  static constexpr int cell_reach = 2;
  static constexpr const char* name = "cpu";
  // The neighbour list (neighbour_list.h) is on by default, one list serving up to
  // run.neighbour_list_steps steps: on this project's 2-core machine the DualSPHysics case at
  // 107 k ran 127.5 ms per step against 179.4 without a list (50 steps from rest) and 199.9
  // with a list built every step, which is why it was off before (tests/benchmarks/README.md,
  // session 20).
  static constexpr bool neighbour_list_default = true;

  template <class F>
  static void for_each(std::int64_t n, F f) {
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) f(static_cast<int>(i));
  }
  // For loops whose work per item varies (neighbour passes near walls and free surfaces).
  template <class F>
  static void for_each_dynamic(std::int64_t n, F f) {
#pragma omp parallel for schedule(dynamic, 256)
    for (std::int64_t i = 0; i < n; ++i) f(static_cast<int>(i));
  }
  // One thread per particle on the CPU: the lanes of a GPU walk (Lanes, hd.h) are ignored.
  template <class F>
  static void for_each_lanes(std::int64_t n, int /*lanes*/, F f) { for_each_dynamic(n, f); }
  static std::int64_t resident_threads() { return 0; }

  static void* allocate(std::size_t bytes) {
    if (bytes == 0) return nullptr;
    void* p = std::aligned_alloc(64, (bytes + 63) / 64 * 64);
    if (!p) throw std::bad_alloc();
    return p;
  }
  static void release(void* p) { std::free(p); }
  static void copy(void* dst, const void* src, std::size_t bytes) { std::memcpy(dst, src, bytes); }
  static void to_host(void* dst, const void* src, std::size_t bytes) { std::memcpy(dst, src, bytes); }
  static void to_device(void* dst, const void* src, std::size_t bytes) { std::memcpy(dst, src, bytes); }
  // The step's read of its limits, queued behind the work before it (CudaExec: into pinned
  // memory, so that the host may queue more work before it waits). Here it is a copy.
  struct HostRead {
    void start(void* dst, const void* src, std::size_t bytes) { std::memcpy(dst, src, bytes); }
    void wait() {}
  };
  static void fill_bytes(void* dst, int value, std::size_t bytes) { std::memset(dst, value, bytes); }
  static void synchronize() {}

  struct ReduceScratch {};
  static real reduce_max(const real* a, std::int64_t n, ReduceScratch&) {
    real m = -std::numeric_limits<real>::infinity();
#pragma omp parallel for reduction(max : m) schedule(static)
    for (std::int64_t i = 0; i < n; ++i) m = a[i] > m ? a[i] : m;
    // A NaN never compares greater: report it explicitly so the watchdog sees it.
    bool nan = false;
#pragma omp parallel for reduction(|| : nan) schedule(static)
    for (std::int64_t i = 0; i < n; ++i) nan = nan || (a[i] != a[i]);
    return nan ? std::numeric_limits<real>::quiet_NaN() : m;
  }
  // out[k] = max(out[k], max_i v_k(i)) for K non-negative quantities that f(i, v) writes
  // into v[0..K); a NaN in any v_k makes out[k] NaN. out lives in this backend's memory (for
  // the GPU: device memory, read back once per step).
  template <int K, class F>
  static void max_reduce(std::int64_t n, F f, real* out) {
    real m[K];
    bool nan[K];
    for (int k = 0; k < K; ++k) {
      m[k] = out[k];
      nan[k] = out[k] != out[k];
    }
#pragma omp parallel
    {
      real lm[K];
      bool ln[K];
      for (int k = 0; k < K; ++k) {
        lm[k] = 0;
        ln[k] = false;
      }
#pragma omp for schedule(static)
      for (std::int64_t i = 0; i < n; ++i) {
        real v[K];
        f(static_cast<int>(i), v);
        for (int k = 0; k < K; ++k) {
          if (v[k] != v[k]) ln[k] = true;
          else if (v[k] > lm[k]) lm[k] = v[k];
        }
      }
#pragma omp critical(breach_max_reduce)
      for (int k = 0; k < K; ++k) {
        nan[k] = nan[k] || ln[k];
        if (lm[k] > m[k]) m[k] = lm[k];
      }
    }
    for (int k = 0; k < K; ++k) out[k] = nan[k] ? std::numeric_limits<real>::quiet_NaN() : m[k];
  }
  static std::int64_t reduce_sum(const std::int32_t* a, std::int64_t n, ReduceScratch&) {
    std::int64_t s = 0;
#pragma omp parallel for reduction(+ : s) schedule(static)
    for (std::int64_t i = 0; i < n; ++i) s += a[i];
    return s;
  }

  // Stable sort of (key, value) pairs by key, keys in [0, n_keys]. Counting sort: O(n).
  struct SortScratch {
    std::vector<std::uint32_t> count;
    std::vector<std::uint32_t> keys, values;
  };
  static void sort_pairs(std::uint32_t* keys, std::uint32_t* values, std::int64_t n,
                         std::uint32_t n_keys, SortScratch& s) {
    s.count.assign(std::size_t(n_keys) + 2, 0);
    s.keys.resize(n);
    s.values.resize(n);
    for (std::int64_t i = 0; i < n; ++i) ++s.count[keys[i] + 1];
    for (std::size_t k = 1; k < s.count.size(); ++k) s.count[k] += s.count[k - 1];
    for (std::int64_t i = 0; i < n; ++i) {
      const std::uint32_t dst = s.count[keys[i]]++;
      s.keys[dst] = keys[i];
      s.values[dst] = values[i];
    }
    std::memcpy(keys, s.keys.data(), n * sizeof(std::uint32_t));
    std::memcpy(values, s.values.data(), n * sizeof(std::uint32_t));
  }

  static std::string device_name() {
    return "CPU, " + std::to_string(omp_get_max_threads()) + " OpenMP threads";
  }
};

}  // namespace breach
