// Breach: the fused neighbour pass of one step (DESIGN.md "interact"): continuity with
// density diffusion, pressure gradient, viscous terms, and the per-particle time-step terms.
// One functor, compiled per configuration (kernel x viscosity x density diffusion); a
// disabled effect is removed by `if constexpr` and costs no instruction.
//
// Formulas (PHYSICS.md):
//   continuity         drho_i/dt = rho_i sum_j V_j v_ij . grad W_ij               (section 4)
//   pressure           a_i -= sum_j m_j (p_i + p_j)/(rho_i rho_j) grad W_ij       (section 3)
//   artificial visc.   Monaghan (1992), a_i -= sum_j m_j Pi_ij grad W_ij           (3.1)
//   laminar visc.      Lo & Shao (2002), a_i += sum_j m_j 4 nu (r.gradW)/((rho_i+rho_j)(r^2+eta^2)) v_ij (3.2)
//   SPS                Dalrymple & Rogers (2006), a_i += sum_j m_j (tau_i/rho_i^2 + tau_j/rho_j^2) grad W (3.2)
//   Molteni-Colagrossi (2009) and Fourtakas et al. (2019) density diffusion          (section 4)
// Boundary particles (DBC family) take part as ordinary neighbours; a boundary particle i
// sums continuity over its fluid neighbours only. How they enter is the boundary module's
// pair rule (boundaries/boundary_module.h), passed here as data, never as a type switch.
#pragma once

#include <cstdint>

#include "boundaries/boundary_module.h"
#include "core/exec/hd.h"
#include "core/neighbours/cell_grid.h"
#include "core/physics/eos_tait.h"
#include "core/scene/scene.h"

namespace breach {

struct InteractionParams {
  GridView grid;
  TaitEos eos;
  real mass_fluid, mass_bound;
  real h, eta2;                 // eta^2 = 0.01 h^2
  real alpha, alpha_bound;      // artificial viscosity, fluid-fluid and fluid-boundary
  real cbar;                    // speed of sound used in artificial viscosity and DDT
  real nu;                      // kinematic viscosity of the laminar term, m^2/s
  real ddt_coef;                // delta * 2h * cbar
  real ddt_gz;                  // rho0 |g| / B (Fourtakas hydrostatic correction)
  real tensile_coef_pos, tensile_coef_neg;  // 0.01 and 0.2 (Monaghan 2000)
  BoundaryPairRule rule;
};

// Symmetric SPS stress tau/rho per particle, six components xx, xy, xz, yy, yz, zz.
struct SpsTensor {
  real xx, xy, xz, yy, yz, zz;
};

template <class Kernel, ViscosityKind Visc, DensityDiffusionKind Ddt>
struct ForcePass {
  InteractionParams p;
  Kernel kernel;
  const Real4* pos;
  const Real4* vel_rho;
  const SpsTensor* sps;  // only with laminar_sps
  Real4* ace_drho;       // out: acceleration without gravity (xyz), drho/dt (w)
  real* visc_dt;         // out: max_j h v_ij.r_ij / (r^2 + eta^2)

  BREACH_HD void operator()(int i) const {
    const Real4 pi4 = pos[i];
    const code_t ci = code_of(pi4);
    if (ci == kOut) {
      ace_drho[i] = Real4{0, 0, 0, 0};
      visc_dt[i] = 0;
      return;
    }
    const bool fluid_i = is_fluid(ci);
    const Vec3 xi = xyz(pi4);
    const Real4 vi4 = vel_rho[i];
    const Vec3 vi = xyz(vi4);
    const real rho_i = vi4.w;
    const real p_i = p.eos.pressure(rho_i);
    real tensile_i = 0;
    if constexpr (Kernel::has_tensile_correction)
      tensile_i = (p_i > 0 ? p.tensile_coef_pos : p.tensile_coef_neg) * fabsf(p_i) / (rho_i * rho_i);
    SpsTensor tau_i{};
    if constexpr (Visc == ViscosityKind::laminar_sps) tau_i = sps[i];

    Vec3 acc{0, 0, 0};
    real drho = 0, ddt = 0, visc_max = 0;
    bool boundary_nb = false;

    auto pair = [&](int j, Vec3 r, real r2) {
      const Real4 pj4 = pos[j];
      const code_t cj = code_of(pj4);
      const bool fluid_j = is_fluid(cj);
      const Real4 vj4 = vel_rho[j];
      const real rho_j = vj4.w;
      const real rr = sqrtf(r2);
      const real fr = kernel.f(rr);
      const Vec3 gw = fr * r;
      const Vec3 vij = vi - xyz(vj4);
      const real m_j = fluid_j ? p.mass_fluid : p.mass_bound;
      const real vdotr = dot(vij, r);
      const real inv_r2e = real(1) / (r2 + p.eta2);

      visc_max = rmax(visc_max, p.h * vdotr * inv_r2e);
      if (!fluid_i) {  // a boundary particle integrates continuity only (if its rule says so)
        if (p.rule.boundary_continuity) drho += m_j * dot(vij, gw) * (rho_i / rho_j);
        return;
      }
      drho += m_j * dot(vij, gw) * (rho_i / rho_j);

      const real p_j = p.eos.pressure(rho_j);
      real pterm = (p_i + p_j) / (rho_i * rho_j);
      if constexpr (Kernel::has_tensile_correction) {
        const real tensile_j =
            (p_j > 0 ? p.tensile_coef_pos : p.tensile_coef_neg) * fabsf(p_j) / (rho_j * rho_j);
        pterm += kernel.tensile_factor(rr) * (tensile_i + tensile_j);
      }
      acc -= (m_j * pterm) * gw;

      if constexpr (Visc == ViscosityKind::artificial) {
        if (vdotr < 0) {
          const real mu = p.h * vdotr * inv_r2e;
          const real alpha = fluid_j ? p.alpha : p.alpha_bound;
          const real pi_ij = -alpha * p.cbar * mu / (real(0.5) * (rho_i + rho_j));
          acc -= (m_j * pi_ij) * gw;
        }
      } else {
        acc += (m_j * real(4) * p.nu * (fr * r2) * inv_r2e / (rho_i + rho_j)) * vij;
        if constexpr (Visc == ViscosityKind::laminar_sps) {
          SpsTensor t = tau_i;
          if (fluid_j) {
            const SpsTensor tj = sps[j];
            t = SpsTensor{t.xx + tj.xx, t.xy + tj.xy, t.xz + tj.xz, t.yy + tj.yy, t.yz + tj.yz, t.zz + tj.zz};
          }
          acc += m_j * Vec3{t.xx * gw.x + t.xy * gw.y + t.xz * gw.z,
                            t.xy * gw.x + t.yy * gw.y + t.yz * gw.z,
                            t.xz * gw.x + t.yz * gw.y + t.zz * gw.z};
        }
      }

      if constexpr (Ddt == DensityDiffusionKind::molteni) {
        if (!fluid_j) boundary_nb = true;
        else ddt += m_j * (rho_i / rho_j - real(1)) * (fr * r2) * inv_r2e;
      } else if constexpr (Ddt == DensityDiffusionKind::fourtakas ||
                           Ddt == DensityDiffusionKind::fourtakas_full) {
        if (!fluid_j) {
          boundary_nb = true;
        } else {
          const real rho_h =
              p.eos.rho0 * (powf(real(1) + p.ddt_gz * (xi.z - pj4.z), real(1) / p.eos.gamma) - real(1));
          ddt -= (m_j / rho_j) * ((rho_j - rho_i) - rho_h) * (fr * r2) * inv_r2e;
        }
      }
    };
    // Fluid neighbours for everyone; boundary neighbours only for fluid particles (a
    // boundary particle never interacts with another boundary particle).
    for_each_neighbour_in(p.grid, NeighbourPart::fluid, pos, xi, pair);
    if (fluid_i) for_each_neighbour_in(p.grid, NeighbourPart::boundary, pos, xi, pair);

    if constexpr (Ddt != DensityDiffusionKind::none) {
      const bool cancel = Ddt != DensityDiffusionKind::fourtakas_full && boundary_nb &&
                          p.rule.ddt_off_near_boundary;
      if (fluid_i && !cancel) drho += p.ddt_coef * ddt;
    }
    ace_drho[i] = Real4{acc.x, acc.y, acc.z, drho};
    visc_dt[i] = visc_max;
  }
};

// SPS sub-particle stress (Dalrymple & Rogers 2006), a pass before the force pass:
// velocity gradient -> strain rate S -> nu_t = (Cs Delta)^2 |S| -> tau/rho.
template <class Kernel>
struct SpsPass {
  GridView grid;
  Kernel kernel;
  real mass_fluid, mass_bound;
  real smag;  // (Cs Delta)^2
  real blin;  // (2/3) C_I Delta^2
  const Real4* pos;
  const Real4* vel_rho;
  SpsTensor* sps;

  BREACH_HD void operator()(int i) const {
    const Real4 pi4 = pos[i];
    if (!is_fluid(code_of(pi4))) {
      sps[i] = SpsTensor{};
      return;
    }
    const Real4 vi4 = vel_rho[i];
    const Vec3 vi = xyz(vi4);
    // grad v, as sum_j V_j (v_j - v_i) (x) grad W_ij
    real gxx = 0, gxy = 0, gxz = 0, gyx = 0, gyy = 0, gyz = 0, gzx = 0, gzy = 0, gzz = 0;
    for_each_neighbour(grid, pos, xyz(pi4), [&](int j, Vec3 r, real r2) {
      const Real4 vj4 = vel_rho[j];
      const real m_j = is_fluid(code_of(pos[j])) ? mass_fluid : mass_bound;
      const Vec3 gw = kernel.f(sqrtf(r2)) * r;
      const Vec3 vji = xyz(vj4) - vi;
      const real vol = m_j / vj4.w;
      gxx += vol * vji.x * gw.x; gxy += vol * vji.x * gw.y; gxz += vol * vji.x * gw.z;
      gyx += vol * vji.y * gw.x; gyy += vol * vji.y * gw.y; gyz += vol * vji.y * gw.z;
      gzx += vol * vji.z * gw.x; gzy += vol * vji.z * gw.y; gzz += vol * vji.z * gw.z;
    });
    const real sxx = gxx, syy = gyy, szz = gzz;
    const real sxy = real(0.5) * (gxy + gyx), sxz = real(0.5) * (gxz + gzx), syz = real(0.5) * (gyz + gzy);
    const real s2 = real(2) * (sxx * sxx + syy * syy + szz * szz) + real(4) * (sxy * sxy + sxz * sxz + syz * syz);
    const real s_mod = sqrtf(s2);  // |S| = sqrt(2 S:S)
    const real nu_t = smag * s_mod;
    const real tr3 = (sxx + syy + szz) / real(3);
    const real iso = blin * s2;
    // tau/rho = 2 nu_t (S - tr(S)/3 I) - (2/3) C_I Delta^2 |S|^2 I
    const real rho = vi4.w;
    const real inv_rho = real(1) / rho;  // stored as tau/rho^2 for the symmetric sum
    SpsTensor t;
    t.xx = (real(2) * nu_t * (sxx - tr3) - iso) * inv_rho;
    t.yy = (real(2) * nu_t * (syy - tr3) - iso) * inv_rho;
    t.zz = (real(2) * nu_t * (szz - tr3) - iso) * inv_rho;
    t.xy = real(2) * nu_t * sxy * inv_rho;
    t.xz = real(2) * nu_t * sxz * inv_rho;
    t.yz = real(2) * nu_t * syz * inv_rho;
    sps[i] = t;
  }
};

}  // namespace breach
