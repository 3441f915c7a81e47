// Breach: the device-side helper of tests/gpu/test_lane_sums.cpp (tests/gpu/lane_sum_kernels.cu).
#pragma once

#include <vector>

namespace breach::testing {

struct LaneSums {
  int values_per_thread = 0;
  std::vector<float> by_shuffle;  // lane_sum, per group (odd groups: zeros, they return early)
  std::vector<float> by_scratch;  // lane_sum_first's lane 0
};

// 4 x 128 threads, each with values_per_thread values (values: thread-major), in groups of
// `lanes` (2 ... 32); CUDA builds only.
LaneSums lane_sums_on_device(int lanes, const std::vector<float>& values);

}  // namespace breach::testing
