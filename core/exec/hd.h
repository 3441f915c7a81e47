// Breach: host/device qualifiers and the small vector types every formula uses.
//
// Every formula in Breach is written once, as an inline function marked BREACH_HD, and is
// called from the CPU (OpenMP) and the CUDA launchers alike (DESIGN.md, "One formula, one
// place"). Nothing in this header depends on CUDA being present.
#pragma once

#include <cmath>
#include <cstdint>

#if defined(__CUDACC__)
#define BREACH_HD __host__ __device__ __forceinline__
#define BREACH_DEVICE_CODE 1
#else
#define BREACH_HD inline
#endif

namespace breach {

// Working precision of particle fields. Single precision on both backends, so that CPU
// and GPU runs of one scene compute the same arithmetic (agreement tests depend on it).
using real = float;

struct Vec3 {
  real x, y, z;
};

// 16-byte aligned quadruple: one aligned load on the GPU brings a position with its
// particle code, or a velocity with its density.
struct alignas(16) Real4 {
  real x, y, z, w;
};

BREACH_HD Vec3 make_vec3(real x, real y, real z) { return Vec3{x, y, z}; }
BREACH_HD Vec3 xyz(const Real4& a) { return Vec3{a.x, a.y, a.z}; }
BREACH_HD Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
BREACH_HD Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
BREACH_HD Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
BREACH_HD Vec3 operator*(real s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
BREACH_HD Vec3 operator*(Vec3 a, real s) { return {s * a.x, s * a.y, s * a.z}; }
BREACH_HD Vec3& operator+=(Vec3& a, Vec3 b) {
  a.x += b.x; a.y += b.y; a.z += b.z;
  return a;
}
BREACH_HD Vec3& operator-=(Vec3& a, Vec3 b) {
  a.x -= b.x; a.y -= b.y; a.z -= b.z;
  return a;
}
BREACH_HD real dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
BREACH_HD real norm2(Vec3 a) { return dot(a, a); }

// Arithmetic whose rounding does not depend on the kernel it is inlined into. nvcc contracts
// a multiply and an add into one FMA where it can see both, and what it can see depends on
// the code around (after inlining, a branch's tail may be duplicated into each arm): the same
// expression then rounds once in one kernel and twice in another. A value that one kernel
// computes and another must reproduce bit for bit (SolverSetup::fused_passes) uses these: on
// the GPU each operation is rounded as written (__fmul_rn and __fadd_rn are never contracted);
// the CPU build has no contraction (no FMA in its target).
BREACH_HD real mul_rn(real a, real b) {
#if defined(__CUDA_ARCH__)
  return __fmul_rn(a, b);
#else
  return a * b;
#endif
}
BREACH_HD real add_rn(real a, real b) {
#if defined(__CUDA_ARCH__)
  return __fadd_rn(a, b);
#else
  return a + b;
#endif
}
// a * b + c: one FMA on the GPU (as nvcc writes it), a multiply and an add on the CPU.
BREACH_HD real fma_rn(real a, real b, real c) {
#if defined(__CUDA_ARCH__)
  return __fmaf_rn(a, b, c);
#else
  return a * b + c;
#endif
}
// |a|^2 as (x^2 + y^2) + z^2, with the GPU's two FMAs, in every kernel.
BREACH_HD real norm2_rn(Vec3 a) { return fma_rn(a.z, a.z, fma_rn(a.y, a.y, mul_rn(a.x, a.x))); }

BREACH_HD real rmax(real a, real b) { return a > b ? a : b; }
BREACH_HD real rmin(real a, real b) { return a < b ? a : b; }

// Whether a boundary particle's ghost offset g_b (xyz; boundaries/normals) names a ghost
// node: g_b = 0 marks a particle with no wetted wall surface, which keeps its DBC state.
BREACH_HD bool has_ghost_node(const Real4& g) { return g.x != real(0) || g.y != real(0) || g.z != real(0); }

// One particle's neighbour walk shared by `count` adjacent threads of a warp (CUDA kernels
// launched with Exec::for_each_lanes; always one lane on the CPU). Lane k takes the
// candidates k, k + count, k + 2 count, ... of every candidate range, so the lanes together
// visit each candidate once, and their partial sums meet in lane_sum / lane_max / lane_any,
// which leave the whole result in every lane. Why: a scene of about 10^5 particles gives a
// GPU too few threads with the heavy walks (the fluid's) to hide their load latency;
// count > 1 multiplies them (tests/benchmarks/README.md, session 19). `mask` names the
// group's threads in their warp (count is a power of two up to 32, groups aligned).
struct Lanes {
  int lane = 0;
  int count = 1;
  unsigned mask = 0xffffffffu;
};
// v combined over the lanes of the group by `op` (a butterfly of warp shuffles); T is real
// or int.
template <class T, class Op>
BREACH_HD T lane_fold(T v, const Lanes& l, Op op) {
#if defined(__CUDA_ARCH__)
  for (int o = l.count >> 1; o > 0; o >>= 1) v = op(v, __shfl_xor_sync(l.mask, v, o, l.count));
#else
  (void)l;
  (void)op;
#endif
  return v;
}
struct LaneAdd {
  BREACH_HD real operator()(real a, real b) const { return a + b; }
};
struct LaneMax {
  BREACH_HD real operator()(real a, real b) const { return rmax(a, b); }
};
struct LaneMin {
  template <class T>
  BREACH_HD T operator()(T a, T b) const { return b < a ? b : a; }
};
BREACH_HD real lane_sum(real v, const Lanes& l) { return lane_fold(v, l, LaneAdd{}); }
BREACH_HD Vec3 lane_sum(Vec3 v, const Lanes& l) { return Vec3{lane_sum(v.x, l), lane_sum(v.y, l), lane_sum(v.z, l)}; }
BREACH_HD real lane_max(real v, const Lanes& l) { return lane_fold(v, l, LaneMax{}); }
BREACH_HD real lane_min(real v, const Lanes& l) { return lane_fold(v, l, LaneMin{}); }
BREACH_HD int lane_min(int v, const Lanes& l) { return lane_fold(v, l, LaneMin{}); }
// The sums over the lanes of the group of N values, in the group's first lane only (the
// others keep their partial sums): eight values at a time, each lane writes its values to
// shared memory (a column per thread of a block of kLaneScratchThreads, the CUDA block size),
// and lane 0 adds them in the butterfly's order, so it gets the bits lane_sum would give it.
// Why not lane_sum: a warp shuffle over a group's mask is about a dozen instructions (nvcc 13,
// sm_90: a check that the warp's groups agree on their masks, then the level loop), and the
// boundary modules' passes reduce 23 to 40 values (ncu, session 23: 22 % of MdbcPass's stall
// samples were in those reductions; validation/scripts/ncu_sass_stalls.py).
inline constexpr int kLaneScratchThreads = 128;
inline constexpr int kLaneScratchRows = 8;
#if defined(__CUDACC__)
// One scratch per block for every caller in a kernel (4 kB).
__device__ __forceinline__ real (*lane_scratch())[kLaneScratchThreads] {
  __shared__ real s[kLaneScratchRows][kLaneScratchThreads];
  return s;
}
#endif
template <int N>
BREACH_HD void lane_sum_first(real (&v)[N], const Lanes& l) {
#if defined(__CUDA_ARCH__)
  if (l.count <= 1) return;
  real(*s)[kLaneScratchThreads] = lane_scratch();
  const int t = threadIdx.x;
#pragma unroll
  for (int c = 0; c < N; c += kLaneScratchRows) {
#pragma unroll
    for (int r = 0; r < kLaneScratchRows; ++r)
      if (c + r < N) s[r][t] = v[c + r];
    __syncwarp(l.mask);
    if (l.lane == 0) {
      if (l.count == 2) {
#pragma unroll
        for (int r = 0; r < kLaneScratchRows; ++r)
          if (c + r < N) v[c + r] = v[c + r] + s[r][t + 1];
      } else if (l.count == 4) {
#pragma unroll
        for (int r = 0; r < kLaneScratchRows; ++r)
          if (c + r < N) v[c + r] = (v[c + r] + s[r][t + 2]) + (s[r][t + 1] + s[r][t + 3]);
      } else if (l.count == 8) {
#pragma unroll
        for (int r = 0; r < kLaneScratchRows; ++r)
          if (c + r < N)
            v[c + r] = ((v[c + r] + s[r][t + 4]) + (s[r][t + 2] + s[r][t + 6])) +
                       ((s[r][t + 1] + s[r][t + 5]) + (s[r][t + 3] + s[r][t + 7]));
      } else {  // 16, 32: the butterfly's levels in place
        for (int o = l.count >> 1; o > 0; o >>= 1)
          for (int m = 0; m < o; ++m)
#pragma unroll
            for (int r = 0; r < kLaneScratchRows; ++r)
              if (c + r < N) s[r][t + m] = s[r][t + m] + s[r][t + m + o];
#pragma unroll
        for (int r = 0; r < kLaneScratchRows; ++r)
          if (c + r < N) v[c + r] = s[r][t];
      }
    }
    __syncwarp(l.mask);  // the scratch is free again
  }
#else
  (void)v;
  (void)l;
#endif
}
BREACH_HD bool lane_any(bool v, const Lanes& l) {
#if defined(__CUDA_ARCH__)
  return l.count > 1 ? __any_sync(l.mask, v) != 0 : v;
#else
  (void)l;
  return v;
#endif
}

// Particle codes, stored bit-exactly in the w component of the position.
//   kFluid               an ordinary fluid particle
//   kFixedWall           a wall particle that never moves
//   kBodyBase + b        a particle of body b, whose motion the scene imposes
//   kOut                 a particle that left the domain: frozen, excluded, counted
using code_t = std::int32_t;
inline constexpr code_t kFluid = 0;
inline constexpr code_t kFixedWall = 1;
inline constexpr code_t kBodyBase = 2;
inline constexpr code_t kOut = -1;

BREACH_HD bool is_fluid(code_t c) { return c == kFluid; }
BREACH_HD bool is_boundary(code_t c) { return c >= kFixedWall; }
BREACH_HD bool is_body(code_t c) { return c >= kBodyBase; }

BREACH_HD code_t code_of(const Real4& p) {
  union { real f; code_t i; } u;
  u.f = p.w;
  return u.i;
}
BREACH_HD real code_as_real(code_t c) {
  union { real f; code_t i; } u;
  u.i = c;
  return u.f;
}

}  // namespace breach
