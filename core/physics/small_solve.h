// Breach: the first-order corrected interpolation of the boundary modules (mDBC and ghost
// particles) at a node x_g, device-callable: the moment system summed over the fluid
// neighbours j of the node, and the small dense solve.
//   [ sum V W            sum V W (x_j - x_g)^T       ] [ f_g      ]   [ sum w_f W      ]
//   [ sum V grad W       sum V grad W (x_j - x_g)^T  ] [ grad f_g ] = [ sum w_f grad W ]
// (4 x 4 in 3D, 3 x 3 on x-z in 2D), for up to five fields f at once (the ghosts' pressure,
// density and, for the quadratic no-slip velocity, the three velocity components), each with
// its right-hand-side weight w_f (V_j f_j; mDBC's density passes m_j, the same thing).
#pragma once

#include "core/exec/hd.h"

namespace breach {

// The pivot of column c: the row r in [c, n) with the largest |a[r][c]| (the first of equals);
// best receives that value.
BREACH_HD int pivot_row(const real (*a)[4], int c, int n, real& best) {
  int p = c;
  best = fabsf(a[c][c]);
#pragma unroll
  for (int r = 1; r < 4; ++r)
    if (r > c && r < n && fabsf(a[r][c]) > best) {
      p = r;
      best = fabsf(a[r][c]);
    }
  return p;
}
// Swaps rows c and p > c of an array with W columns, by comparison (compile-time indices).
template <int W>
BREACH_HD void swap_rows(real (*m)[W], int c, int p) {
#pragma unroll
  for (int r = 1; r < 4; ++r) {
    if (r != p || r <= c) continue;
#pragma unroll
    for (int q = 0; q < W; ++q) {
      const real t = m[c][q];
      m[c][q] = m[r][q];
      m[r][q] = t;
    }
  }
}

// Solves a x = b for the K right-hand sides (n <= 4) by Gaussian elimination with partial
// pivoting, in place; returns the determinant of a (0 when singular; x is then left unset).
// Each right-hand side is eliminated on its own, so a column's result does not depend on K.
// Every array index is a compile-time constant once the loops unroll (the pivot row is
// swapped in by comparison, not by indexing with it), so on a GPU the matrices stay in
// registers: indexed by the pivot, they went to local memory (MdbcPass had a 224-byte stack
// frame, GhostPass 416 B with spills; nvcc 13, sm_90, `-Xptxas -v`).
template <int K>
BREACH_HD real solve_small_rhs(real a[4][4], real b[4][K], int n, real x[4][K]) {
  real det = 1;
#pragma unroll
  for (int c = 0; c < 4; ++c) {
    if (c >= n) break;
    real best;
    const int p = pivot_row(a, c, n, best);
    if (best == real(0)) return 0;
    if (p != c) {
      swap_rows<4>(a, c, p);
      swap_rows<K>(b, c, p);
      det = -det;
    }
    det *= a[c][c];
#pragma unroll
    for (int r = c + 1; r < 4; ++r) {
      if (r >= n) break;
      const real f = a[r][c] / a[c][c];
#pragma unroll
      for (int q = c; q < 4; ++q)
        if (q < n) a[r][q] -= f * a[c][q];
#pragma unroll
      for (int q = 0; q < K; ++q) b[r][q] -= f * b[c][q];
    }
  }
#pragma unroll
  for (int q = 0; q < K; ++q)
#pragma unroll
    for (int r = 3; r >= 0; --r) {
      if (r >= n) continue;
      real s = b[r][q];
#pragma unroll
      for (int c = r + 1; c < 4; ++c)
        if (c < n) s -= a[r][c] * x[c][q];
      x[r][q] = s / a[r][r];
    }
  return det;
}

// The infinity-norm condition number ||a|| ||a^-1|| of an n x n matrix (n <= 4), by
// Gauss-Jordan elimination with partial pivoting on a copy; 3e38 when a is singular.
// Register-resident as solve_small_rhs.
BREACH_HD real condition_inf(const real (&a_in)[4][4], int n) {
  real a[4][4], inv[4][4];
  real norm_a = 0;
#pragma unroll
  for (int r = 0; r < 4; ++r) {
    real row = 0;
#pragma unroll
    for (int c = 0; c < 4; ++c) {
      a[r][c] = a_in[r][c];
      inv[r][c] = r == c ? real(1) : real(0);
      if (r < n && c < n) row += fabsf(a_in[r][c]);
    }
    if (r < n) norm_a = rmax(norm_a, row);
  }
#pragma unroll
  for (int c = 0; c < 4; ++c) {
    if (c >= n) break;
    real best;
    const int p = pivot_row(a, c, n, best);
    if (best == real(0)) return real(3.0e38);
    if (p != c) {
      swap_rows<4>(a, c, p);
      swap_rows<4>(inv, c, p);
    }
    const real d = real(1) / a[c][c];
#pragma unroll
    for (int q = 0; q < 4; ++q) { a[c][q] *= d; inv[c][q] *= d; }
#pragma unroll
    for (int r = 0; r < 4; ++r) {
      if (r == c || r >= n) continue;
      const real f = a[r][c];
      if (f == real(0)) continue;
#pragma unroll
      for (int q = 0; q < 4; ++q) { a[r][q] -= f * a[c][q]; inv[r][q] -= f * inv[c][q]; }
    }
  }
  real norm_inv = 0;
#pragma unroll
  for (int r = 0; r < 4; ++r) {
    if (r >= n) break;
    real row = 0;
#pragma unroll
    for (int c = 0; c < 4; ++c)
      if (c < n) row += fabsf(inv[r][c]);
    norm_inv = rmax(norm_inv, row);
  }
  return norm_a * norm_inv;
}

// The largest condition number (of the moment matrix made dimensionless with h, see
// CorrectedSystem::condition) at which the boundary modules trust the first-order corrected
// values; above it they take the smaller of the first-order and Shepard values (a node may
// soften the wall, never push harder than Shepard: a wall particle above a free surface, whose
// node is ill-conditioned too, keeps its first-order value, floored at rho0). With a full
// kernel support the matrix is the identity (condition 1); a node at a thin film or a free-surface corner sees fluid
// on one side only, its matrix is nearly singular in one direction, and the extrapolation
// rho_b = rho_g + (x_b - x_g) . grad rho_g then amplifies the noise of that film: on the
// coarse 2D gate scene (tests/stability) a wall particle under the front's thin tip took
// 1265 kg/m^3 from a matrix whose determinant passed the 1e-3 test, and its pressure kicked
// the tip upwards at 9 m/s. DualSPHysics 5.4's mDBC has the same kind of guard (a condition
// number of 50 with its own scaling, PHYSICS.md 7.2); this bound was set by the measurements
// in validation/results/mdbc_condition.md.
inline constexpr real kCorrectedConditionMax = real(20);

// The moment system of the corrected interpolation for K <= 5 fields, summed pair by pair.
template <int K>
struct CorrectedSystem {
  static_assert(K >= 1 && K <= 5, "one to five fields");
  int dim;
  real a[4][4] = {};
  real b[4][K] = {};

  BREACH_HD explicit CorrectedSystem(int d) : dim(d) {}
  BREACH_HD int size() const { return dim == 2 ? 3 : 4; }
  // The Shepard sum sum V W (how much fluid the node sees).
  BREACH_HD real shepard() const { return a[0][0]; }

  // One neighbour j: r = x_g - x_j, W and grad W (with respect to x_g), its volume V_j and
  // the fields' right-hand-side weights. All 16 entries are summed with fixed indices, in
  // 2D too, where row and column 2 (y) are dropped afterwards (system()): on the GPU an
  // index that depends on dim put these sums in local memory (a 304 B stack frame per
  // thread), and MdbcPass cost half a force pass on the DualSPHysics case at 107 k
  // (validation/results/gpu-h100-2026-12-21-s18/). The kept entries are the same sums in
  // the same order as before, so the results are unchanged.
  BREACH_HD void add(Vec3 r, real w, Vec3 gw, real vol, const real (&rhs)[K]) {
    const real d[4] = {real(1), -r.x, -r.y, -r.z};  // 1, x_j - x_g
    const real gr[4] = {w, gw.x, gw.y, gw.z};
#pragma unroll
    for (int row = 0; row < 4; ++row) {
#pragma unroll
      for (int col = 0; col < 4; ++col) a[row][col] += vol * gr[row] * d[col];
#pragma unroll
      for (int k = 0; k < K; ++k) b[row][k] += rhs[k] * gr[row];
    }
  }

  // The sums of a walk split over lanes (Lanes, hd.h), and E more sums of the caller's
  // alongside: the whole sums in the group's first lane only (lane_sum_first).
  template <int E>
  BREACH_HD void lane_reduce_first(const Lanes& ln, real (&extra)[E]) {
    if (ln.count <= 1) return;
    real v[16 + 4 * K + E];
#pragma unroll
    for (int row = 0; row < 4; ++row) {
#pragma unroll
      for (int col = 0; col < 4; ++col) v[4 * row + col] = a[row][col];
#pragma unroll
      for (int k = 0; k < K; ++k) v[16 + K * row + k] = b[row][k];
    }
#pragma unroll
    for (int e = 0; e < E; ++e) v[16 + 4 * K + e] = extra[e];
    lane_sum_first(v, ln);
#pragma unroll
    for (int row = 0; row < 4; ++row) {
#pragma unroll
      for (int col = 0; col < 4; ++col) a[row][col] = v[4 * row + col];
#pragma unroll
      for (int k = 0; k < K; ++k) b[row][k] = v[16 + K * row + k];
    }
#pragma unroll
    for (int e = 0; e < E; ++e) extra[e] = v[16 + 4 * K + e];
  }

  // The condition number of the matrix made dimensionless with the length h (the gradient
  // rows times h, the position columns over h; determinant unchanged): 1 for a full support.
  BREACH_HD real condition(real h) const {
    const int n = size();
    real s[4][4], rb[4][K];
    system(s, rb);
#pragma unroll
    for (int r = 0; r < 4; ++r)  // fixed bounds, so that s stays in registers (see solve_small_rhs)
#pragma unroll
      for (int c = 0; c < 4; ++c)
        if (r < n && c < n) s[r][c] = s[r][c] * (r > 0 ? h : real(1)) / (c > 0 ? h : real(1));
    return condition_inf(s, n);
  }

  // Solves the system (on a copy: the sums stay): x[0][k] is f_k at the node, x[1..][k] its
  // gradient (see gradient()). Returns the determinant (0 when singular, x then unset).
  BREACH_HD real solve(real x[4][K]) const {
    real m[4][4], rb[4][K];
    system(m, rb);
    return solve_small_rhs<K>(m, rb, size(), x);
  }

  // The system as its leading size() x size() block: a copy of the sums with fixed indices
  // (so that the sums themselves are never indexed at run time and stay in registers), in
  // 2D with row and column 3 (z) moved into 2.
  BREACH_HD void system(real m[4][4], real rb[4][K]) const {
#pragma unroll
    for (int r = 0; r < 4; ++r) {
#pragma unroll
      for (int c = 0; c < 4; ++c) m[r][c] = a[r][c];
#pragma unroll
      for (int k = 0; k < K; ++k) rb[r][k] = b[r][k];
    }
    if (dim == 2) {
#pragma unroll
      for (int r = 0; r < 4; ++r) m[r][2] = m[r][3];
#pragma unroll
      for (int c = 0; c < 4; ++c) m[2][c] = m[3][c];
#pragma unroll
      for (int k = 0; k < K; ++k) rb[2][k] = rb[3][k];
    }
  }

  // The gradient of field k from a solution, as a 3-vector (y component 0 in 2D).
  BREACH_HD Vec3 gradient(const real x[4][K], int k) const {
    return dim == 2 ? Vec3{x[1][k], real(0), x[2][k]} : Vec3{x[1][k], x[2][k], x[3][k]};
  }
};

}  // namespace breach
