// Breach: Tait (Cole) equation of state, p = B [(rho/rho0)^gamma - 1] + p_b, B = c0^2 rho0 / gamma
// (Monaghan 1994; PHYSICS.md section 2). p_b is an optional background pressure
// (physics.background_pressure, default 0): uniform, it adds no force to a particle whose
// support is full and ordered, and pushes a disordered one back apart; so it keeps a flow
// without free surface (a periodic channel) out of tension, where particles would pair up
// (the tensile instability; Morris et al. 1997 wrote p = c^2 rho, a background pressure of
// c^2 rho0, for their Poiseuille flows). A free surface must keep p_b = 0 (the surface would
// be pulled outwards). It does not cure the Carbopol channel's layer break-up
// (validation/results/poiseuille_shear_instability.md).
#pragma once

#include <cmath>

#include "core/exec/hd.h"

namespace breach {

struct TaitEos {
  real rho0, b, gamma, inv_rho0, c0;
  real p_back = 0;  // background pressure p_b (Pa)

  static TaitEos make(double rho0, double c0, double gamma, double p_back = 0) {
    return TaitEos{real(rho0), real(c0 * c0 * rho0 / gamma), real(gamma), real(1.0 / rho0), real(c0), real(p_back)};
  }
  // Rounded as written in every kernel (mul_rn, core/exec/hd.h): the kernels that write a
  // density store its pressure (store), and a force pass after them must read what PressurePass
  // would have computed. With plain operators nvcc fused x^7 - 1 into one FMA in the Symplectic
  // corrector's kernel and not in PressurePass's (H200, session 28, CudaFusedPasses).
  BREACH_HD real pressure(real rho) const {
    const real x = mul_rn(rho, inv_rho0);
    real xg;
    if (gamma == real(7)) {  // the common case, without a pow()
      const real x2 = mul_rn(x, x), x4 = mul_rn(x2, x2);
      xg = mul_rn(mul_rn(x4, x2), x);
    } else {
      xg = powf(x, gamma);
    }
    return fma_rn(b, add_rn(xg, real(-1)), p_back);
  }
  // Inverse: the density at which the EOS gives pressure p (p > p_b - B).
  BREACH_HD real density(real p) const { return rho0 * powf(real(1) + (p - p_back) / b, real(1) / gamma); }
  // A kernel that writes particle i's density rho keeps the pressure buffer `press` (null:
  // none) in step: press[i] = pressure(rho), as PressurePass would compute it.
  BREACH_HD void store(real* press, int i, real rho) const {
    if (press) press[i] = pressure(rho);
  }
};

}  // namespace breach
