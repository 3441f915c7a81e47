// Breach: a turbulent wall-shear model (a wall function) for any wall module
// (physics.wall_shear = "log-law"; cases/README.md). Off by default: a scene asks for it.
//
// Why. At laboratory scale a dam break's bed is a turbulent boundary layer whose viscous
// sublayer is microns thick (Re = U H / nu ~ 10^5-10^6); no particle spacing resolves it, so
// the wall's friction is either absent (the artificial viscosity acts on approach only; a
// laminar nu of water gives nu U / y, two orders too small) or set by whatever the boundary
// module's repulsion does. A shallow-water estimate with a smooth bed's turbulent friction
// (validation/results/cpu-2026-12-25-s37/swe_bed_friction.md) puts the laboratory bed's
// friction at the size of the measured front's lag behind inviscid computations. This pass
// puts that friction into SPH, the way a finite-volume code's wall function does: from the
// velocity of the fluid next to the wall and its distance from it, the law of the wall gives
// the friction velocity u_tau, and the wall shear stress tau_w = rho u_tau^2 acts on that
// fluid, against its velocity relative to the wall.
//
// The law (smooth wall): Spalding (1961), one formula from the viscous sublayer through the
// buffer layer to the log layer,
//     y+ = u+ + e^{-kappa B} [ e^{kappa u+} - 1 - kappa u+ - (kappa u+)^2 / 2 - (kappa u+)^3 / 6 ],
// with u+ = U / u_tau, y+ = y u_tau / nu, kappa = 0.41, B = 5.2 (Pope, Turbulent Flows, 7.1).
// Given U, y and nu, the unknown u_tau enters both sides; the product Re_y = U y / nu =
// u+ y+(u+) is increasing in u+, and spalding_uplus solves it by Newton's method in ln u+.
// For y+ below about 5 it is the sublayer's tau_w = mu U / y, in the log layer
// u+ = ln(y+) / kappa + B.
//
// The discretisation. The wall's surface is sampled by its first layer of wall particles k
// (those whose depth behind the surface d_k = |g_k| / 2 is below dp; g_k the ghost offset of
// boundaries/normals, also computed for DBC walls in this mode), each standing for a patch of
// area A = dp^(dim-1) at x_s = x_k + g_k / 2 with outward normal n_k = g_k / |g_k|. Patch k's
// force, A tau_w, is shared among the fluid particles i in its kernel support in proportion to
// V_i W_ik, so that they carry it whole:
//     S_k = sum_i V_i W_ik            (WallShearNodePass, over fluid in front of x_k)
//     a_i -= sum_k A u_tau,ik^2 W_ik / max(S_k, S_full) t_ik   (WallShearPass)
// with u_tau,ik from the law at U = |u_t| and y = max((x_i - x_s) . n_k, y_floor), u_t the
// tangential part of v_i - v_wall(k), t_ik = u_t / |u_t|. S_full is S_k under a film one
// particle thick at rest on the lattice (wall_shear_full_share: about 0.23 in 2D and 0.25 in 3D
// with the Wendland kernel at h = sqrt(dim) dp), the least fluid that covers a patch. Where
// S_k >= S_full (a film or a deeper layer), the fluid loses sum_k A rho u_tau^2 when u_tau is
// uniform: the wall's stress on its area, however the particles lie. Where the fluid covers a
// patch only in part (spray, a broken front: S_k < S_full) it takes the share S_k / S_full of
// the patch's stress, the wetted fraction: fluid columns every 2 dp take half the bed's stress,
// not all of it. The dry bed ahead of a front takes none, and the force does not jump as a patch
// wets. y_floor = dp / 4.
//
// What it is not. The wall function assumes a boundary layer in local equilibrium with the
// velocity of the first particles; the front of a dam break is a developing layer, whose
// friction is higher. The laminar term's wall pairs (with physics.viscosity = "laminar") are
// kept, which adds the sublayer's stress once more where the flow is laminar (tau_w = mu U / y
// is what both give there): use a wall module whose viscous velocity slips (mdbc_slip =
// "free-slip") to let the law carry the whole stress, as tests/boundaries/test_wall_shear.cpp's
// Nusselt film does. The artificial viscosity's wall pairs are also kept
// (physics.viscosity_bound_factor = 0 removes them).
#pragma once

#include <cmath>

#include "core/exec/hd.h"
#include "core/neighbours/cell_grid.h"
#include "core/neighbours/neighbour_list.h"
#include "core/time/integrators.h"

namespace breach {

// The constants of the smooth-wall law (Pope 2000, section 7.1.4: kappa = 0.41, B = 5.2).
inline constexpr real kWallKappa = real(0.41);
inline constexpr real kWallB = real(5.2);

// Spalding's y+(u+) and its derivative.
BREACH_HD real spalding_yplus(real up) {
  const real x = kWallKappa * up;
  return up + expf(-kWallKappa * kWallB) * (expf(x) - real(1) - x - real(0.5) * x * x - x * x * x / real(6));
}
BREACH_HD real spalding_dyplus(real up) {
  const real x = kWallKappa * up;
  return real(1) + expf(-kWallKappa * kWallB) * kWallKappa * (expf(x) - real(1) - x - real(0.5) * x * x);
}

// u+ = U / u_tau at Re_y = U y / nu > 0: the root of u+ y+(u+) = Re_y, by Newton's method in
// s = ln u+ (H(s) = s + ln y+(e^s) - ln Re_y, H' >= 1). The start is the sublayer's sqrt(Re_y),
// an upper bound of the root (y+ >= u+), or above Re_y = 100 the log law's estimate
// ln(Re_y / 15) / kappa + B where that is lower; it converges in at most four steps for
// Re_y from 1e-5 to 1e10 in float (tests/boundaries/test_wall_shear.cpp), in up to the eight
// it is allowed near Re_y = 1e-6, where the result is good to 1e-5.
BREACH_HD real spalding_uplus(real re_y) {
  real u0 = sqrtf(re_y);
  if (re_y > real(100)) u0 = rmin(u0, logf(re_y / real(15)) / kWallKappa + kWallB);
  real s = logf(u0);
  const real ln_re = logf(re_y);
  for (int it = 0; it < 8; ++it) {
    const real u = expf(s);
    const real y = spalding_yplus(u);
    const real ds = (s + logf(y) - ln_re) / (real(1) + u * spalding_dyplus(u) / y);
    s -= ds;
    if (fabsf(ds) < real(3e-6)) break;
  }
  return expf(s);
}

// u_tau^2 = tau_w / rho of a wall at distance y (m) below fluid moving at U (m/s) along it,
// kinematic viscosity nu (m^2/s). 0 for U = 0.
BREACH_HD real wall_shear_utau2(real U, real y, real nu) {
  if (!(U > real(0))) return real(0);
  const real up = spalding_uplus(U * y / nu);
  return (U / up) * (U / up);
}

// The distance floor of the law (header comment), in dp.
inline constexpr real kWallShearYFloor = real(0.25);

// S_full (header comment): sum_i V_i W(|x_i - x_k|) over one row of fluid particles on the
// lattice, a spacing dp above the first-layer wall particle k (dp / 2 above the surface), V = dp^dim.
template <class Kernel>
real wall_shear_full_share(const Kernel& kernel, double dp, int dim) {
  const int m = int(kernel.h / dp * 2) + 2;  // beyond the kernel's support 2h
  double s = 0;
  for (int i = -m; i <= m; ++i)
    for (int j = (dim == 3 ? -m : 0); j <= (dim == 3 ? m : 0); ++j)
      s += std::pow(dp, dim) * double(kernel.w(real(dp * std::sqrt(double(i * i + j * j + 1)))));
  return real(s);
}

// Whether boundary particle k is a surface patch (its ghost offset g, depth |g| / 2 < dp).
BREACH_HD bool is_shear_patch(const Real4& g, real dp) {
  const real gl2 = g.x * g.x + g.y * g.y + g.z * g.z;
  return gl2 > real(0) && gl2 < real(4) * dp * dp;
}

// Pass 1, over boundary particles: S_k = sum_i V_i W_ik over the fluid in front of x_k
// ((x_i - x_k) . g_k > 0), for surface patches; 0 for every other boundary particle (fluid
// particles' entries are neither written by the engine's launch, over the boundary only, nor
// read). The walk is a cell query (nl empty): a wall's own list may be one around its ghost
// node (mDBC).
template <class Kernel>
struct WallShearNodePass {
  static constexpr int cuda_min_blocks_per_sm = 0;  // the default bound (OnBoundary, cell_list.h)
  GridView grid;
  Kernel kernel;
  real mass_fluid;
  real dp;
  const Real4* pos;
  const Real4* vel_rho;
  const Real4* ghost;
  real* share;  // out: S_k

  BREACH_HD void operator()(int k) const {
    const Real4 pk = pos[k];
    const code_t ck = code_of(pk);
    const Real4 g = ghost[k];
    if (is_fluid(ck) || ck == kOut || !is_shear_patch(g, dp)) {
      share[k] = 0;
      return;
    }
    real s = 0;
    for_each_neighbour_in(grid, NeighbourPart::fluid, pos, xyz(pk), [&](int i, Vec3 d, real r2) {
      // d = x_k - x_i
      if (d.x * g.x + d.y * g.y + d.z * g.z >= real(0)) return;  // behind the wall particle
      s += (mass_fluid / vel_rho[i].w) * kernel.w(sqrtf(r2));
    });
    share[k] = s;
  }
  // As a boundary module's pass is launched (Exec::for_each_lanes over on_boundary), one lane.
  BREACH_HD void operator()(int k, Lanes ln) const {
    if (ln.lane == 0) (*this)(k);
  }
};

// Pass 2, over fluid particles, after the force pass: adds the wall shear to ace_drho (and
// the pairs with body force_code to body_force, the force probe's share).
template <class Kernel>
struct WallShearPass {
  GridView grid;
  NeighbourListView nl;
  Kernel kernel;
  real dp;
  real area;     // dp^(dim-1), m^(dim-1)
  real nu;       // kinematic viscosity of the fluid, m^2/s
  BodyKinematics bodies;
  const Real4* pos;
  const Real4* vel_rho;
  const Real4* ghost;
  const real* share;
  real share_full;  // S_full (wall_shear_full_share)
  Real4* ace_drho;
  code_t force_code = code_t(-2);
  Real4* body_force = nullptr;

  BREACH_HD void operator()(int i) const {
    const Real4 pi4 = pos[i];
    if (!is_fluid(code_of(pi4))) return;
    const Vec3 xi = xyz(pi4);
    const Vec3 vi = xyz(vel_rho[i]);
    Vec3 acc{0, 0, 0}, acc_body{0, 0, 0};
    // The law's u+ of the last pair: on a flat face every patch gives the same Re_y (the same
    // distance to the same plane, the same wall velocity) but for rounding, so the inversion is
    // done once per face and reused while Re_y stays within 1e-6 of it (u+ then within 1e-6
    // too: d ln u+ / d ln Re_y < 1). It made the passes 2-3x cheaper on the 3D gate.
    real re_last = real(-1), up_last = real(1);
    auto load = [&](int k) { return ghost[k]; };
    for_each_neighbour_loading(grid, nl, i, NeighbourPart::boundary, pos, xi, load,
                               [&](int k, Vec3 r, real r2, const Real4& pk, const Real4& g) {
      if (!is_shear_patch(g, dp)) return;
      if (dot(r, xyz(g)) <= real(0)) return;  // r = x_i - x_k: i behind the wall particle
      const real s = share[k];
      if (!(s > real(0))) return;
      const real gl = sqrtf(norm2(xyz(g)));
      const Vec3 n{g.x / gl, g.y / gl, g.z / gl};
      const code_t ck = code_of(pk);
      const Vec3 u = vi - wall_velocity_of(ck);
      const Vec3 ut = u - dot(u, n) * n;
      const real U = sqrtf(norm2(ut));
      if (!(U > real(0))) return;
      const real y = rmax(dot(r, n) - real(0.5) * gl, kWallShearYFloor * dp);
      const real w = kernel.w(sqrtf(r2));
      const real re = U * y / nu;
      if (!(fabsf(re - re_last) <= real(1e-6) * re)) {
        up_last = spalding_uplus(re);
        re_last = re;
      }
      const real u_tau = U / up_last;
      const real a = area * u_tau * u_tau * w / rmax(s, share_full);
      const Vec3 da = (-a / U) * ut;
      acc += da;
      if (ck == force_code) acc_body += da;
    });
    Real4 ad = ace_drho[i];
    ad.x += acc.x;
    ad.y += acc.y;
    ad.z += acc.z;
    ace_drho[i] = ad;
    if (body_force && force_code != code_t(-2)) {
      Real4 bf = body_force[i];
      bf.x += acc_body.x;
      bf.y += acc_body.y;
      bf.z += acc_body.z;
      body_force[i] = bf;
    }
  }

  BREACH_HD Vec3 wall_velocity_of(code_t c) const {
    return is_body(c) ? bodies.velocity[c - kBodyBase] : Vec3{0, 0, 0};
  }
};

}  // namespace breach
